// Issue #21, LLM replies: seeded mutations of replies as models write them (fenced code, prose
// around it, idioms the normaliser rewrites) through code extraction and the normaliser — the
// grove-side text handling of every reply before the sandbox compiles it. Each ends in a
// program or an error that says what went wrong: no throw, no crash, bounded time.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "engine/reward/author/llm_author.h"
#include "engine/reward/program/normalize.h"

using namespace grove::reward;

namespace {

std::string testdata(const std::string& name) {
  std::ifstream in(std::string(GROVE_TESTDATA_DIR) + "/reward/" + name, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Structural mutations a model (or an attacker posing as one) produces.
std::string mutate(std::string s, std::mt19937& rng) {
  static const std::vector<std::string> pieces = {
      "```", "```python\n", "\n```\n", "def ", "@torch.jit.script\n", "self.", "infos[\"state_embeds\"][:, :15, :3]",
      "SMPL_BONE_ORDER_NAMES.index(\"left_hand\")", "torch.norm(x, dim=1)", "(", ")", "[", "]", "{", "}", "\t",
      "\n    ", "'", "\"", "\"\"\"", "#", "\\", "return ", ",", ":", "\xff\xfe", std::string(1, '\0'), "line 99999999999"};
  const int n = 1 + static_cast<int>(rng() % 6);
  for (int k = 0; k < n; ++k) {
    const size_t at = s.empty() ? 0 : rng() % (s.size() + 1);
    switch (rng() % 5) {
      case 0: s.insert(at, pieces[rng() % pieces.size()]); break;
      case 1: if (!s.empty()) s.erase(at, 1 + rng() % 40); break;
      case 2: if (!s.empty() && at < s.size()) s[at] = static_cast<char>(rng()); break;
      case 3: s.insert(at, std::string(1 + rng() % 3000, "( [{'\n"[rng() % 6])); break;  // long runs
      default: if (!s.empty()) { const size_t b = rng() % s.size(); s.insert(at, s.substr(b, 1 + rng() % 200)); } break;
    }
  }
  return s;
}

}  // namespace

TEST(LlmReplyFuzz, MutatedRepliesExtractAndNormaliseWithoutThrowing) {
  const RewardModelInfo info = humanoid15_info();
  std::vector<std::string> replies;
  for (const char* f : {"gpt_o1_boxing.py", "gpt4o_boxing.py", "gemini_boxing.py"}) {
    const std::string code = testdata(f);
    ASSERT_FALSE(code.empty()) << f;
    replies.push_back("Here is the reward:\n```python\n" + code + "```\nIt rewards punching.");
    replies.push_back(code);  // no fence: the plain-text path
  }
  std::mt19937 rng(2021);
  int tried = 0, programs = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 3000; ++i) {
    const std::string reply = mutate(replies[i % replies.size()], rng);
    ++tried;
    std::string code;
    ASSERT_NO_THROW(code = extract_code(reply)) << "mutation " << i;
    if (code.empty()) continue;
    NormalizeResult r;
    ASSERT_NO_THROW(r = normalize_reward_source(code, info)) << "mutation " << i << ":\n" << code.substr(0, 400);
    if (r.ok) {
      ++programs;
      EXPECT_FALSE(r.source.empty()) << "mutation " << i;
    } else {
      EXPECT_FALSE(r.error.empty()) << "mutation " << i;
    }
    // Compiler errors quote the source: mapping them back must hold for any text too.
    ASSERT_NO_THROW((void)r.map_error(code.substr(0, 2000))) << "mutation " << i;
    ASSERT_NO_THROW((void)r.first_error_line(code.substr(0, 2000))) << "mutation " << i;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(programs, 0);  // the mutations are not all refused at the door
  EXPECT_LT(programs, tried);
  std::cout << "[ llm reply mutations ] " << tried << " tried, " << programs << " normalised, " << (tried - programs)
            << " refused with a reason, " << s << " s\n";
}

TEST(LlmReplyFuzz, CompilerLineReferencesBeyondIntAreKeptVerbatim) {
  NormalizeResult r = normalize_reward_source(
      "def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n    return h, {'h': h}\n",
      humanoid15_info());
  ASSERT_TRUE(r.ok) << r.error;
  const std::string e = "error at line 99999999999999999999: x; line 2: y";
  std::string mapped;
  ASSERT_NO_THROW(mapped = r.map_error(e));
  EXPECT_NE(mapped.find("line 99999999999999999999"), std::string::npos) << mapped;
  EXPECT_EQ(r.first_error_line("line 99999999999999999999"), 0);
}
