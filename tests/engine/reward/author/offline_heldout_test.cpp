// Issue #13 acceptance: the held-out phrasing set (engine/reward/author/OFFLINE_HELDOUT.txt).
// Every line's instruction is parsed and authored; the produced skill calls, rendered as
// the file renders them, must equal the expected ones exactly (>= 90% of the lines), or
// the author must refuse, naming the expected words as not understood or as a negation.
// Every word must be accounted for (used, filler, not understood or negation: 0 silent
// drops), every program the author writes must need zero normalisation rewrites and
// compile. The confusion table (expected skill -> produced) is printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "engine/reward/author/instruction_parser.h"
#include "engine/reward/author/instruction_rules.h"
#include "engine/reward/program/normalize.h"
#include "engine/reward/author/offline_author.h"
#include "engine/reward/program/reward_program.h"

using namespace grove::reward;
using grove::reward::offline::SkillCall;

namespace {

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// The rendering of OFFLINE_HELDOUT.txt's header.
std::string render(const SkillCall& c) {
  std::vector<std::string> f;
  if (offline::takes_side(c.skill) && c.part != "head") f.push_back(c.side);
  if (!c.direction.empty()) f.push_back(c.direction);
  if (c.skill == "raise_arms") f.push_back(c.relation.empty() ? "head" : c.relation);
  if (c.degrees > 0) f.push_back(fmt(c.degrees) + " deg");
  if (c.speed > 0) f.push_back(fmt(c.speed) + " m/s");
  if (!c.part.empty())
    f.push_back(c.part + " " + c.spatial + " " + (c.target_side.empty() ? "" : c.target_side + " ") + c.target);
  if (c.letter) f.push_back(std::string(1, c.letter));
  if (c.count > 0) f.push_back("x" + std::to_string(c.count));
  if (c.duration > 0) f.push_back(fmt(c.duration) + " s");
  std::string s = c.skill + "(";
  for (size_t i = 0; i < f.size(); ++i) s += (i ? ", " : "") + f[i];
  s += ")";
  if (c.step > 0) s += "@" + std::to_string(c.step + 1);
  return s;
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> split_calls(const std::string& s) {
  std::vector<std::string> out;
  size_t a = 0;
  for (size_t b; (b = s.find(" + ", a)) != std::string::npos; a = b + 3) out.push_back(trim(s.substr(a, b - a)));
  out.push_back(trim(s.substr(a)));
  std::sort(out.begin(), out.end());
  return out;
}

std::string skill_of(const std::string& rendered) { return rendered.substr(0, rendered.find('(')); }

struct Line {
  std::string instruction, expected;
  int number;
};

std::vector<Line> load() {
  std::ifstream f(GROVE_TESTDATA_DIR "/../../engine/reward/author/OFFLINE_HELDOUT.txt");
  std::vector<Line> out;
  int n = 0;
  for (std::string line; std::getline(f, line);) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    auto bar = line.find(" | ");
    if (bar == std::string::npos) continue;
    out.push_back({trim(line.substr(0, bar)), trim(line.substr(bar + 3)), n});
  }
  return out;
}

// Words that carry meaning: never allowed to vanish as filler.
const std::set<std::string> kMeaning = {"left", "right", "both", "up", "down", "forward", "backward", "backwards",
                                        "hand", "hands", "arm", "arms", "leg", "legs", "foot", "feet", "knee",
                                        "knees", "not", "never", "dont", "without", "slowly", "fast", "high",
                                        "three", "twice", "head", "hips", "toes", "still", "then"};

}  // namespace

TEST(OfflineHeldout, UserPhrasingsParseExactlyOrAreRefusedWithTheirWords) {
  const auto lines = load();
  ASSERT_GE(lines.size(), 150u) << "the held-out set must hold at least 150 instructions";
  auto info = humanoid15_info();
  OfflineAuthor author({}, false);
  int exact = 0, silent = 0;
  std::map<std::string, std::map<std::string, int>> confusion;  // expected skill -> produced -> count
  std::vector<std::string> failures;
  for (const auto& l : lines) {
    SCOPED_TRACE(l.instruction);
    const auto p = offline::parse_instruction(l.instruction);
    // Word accounting: every word is in exactly one list; no meaningful word is filler.
    size_t words = 0;
    {
      std::istringstream in(p.normalized);
      for (std::string w; in >> w;) ++words;
    }
    size_t accounted = p.used_words.size() + p.filler_words.size() + p.unknown_words.size() + p.negation_words.size();
    bool drop = accounted != words;
    for (const auto& w : p.filler_words) drop |= kMeaning.count(w) > 0;
    if (drop) {
      ++silent;
      ADD_FAILURE() << "silent drop in \"" << l.instruction << "\"";
    }
    auto r = author.author(l.instruction, info);
    std::vector<std::string> got;
    for (const auto& c : p.skills) got.push_back(render(c));
    std::sort(got.begin(), got.end());
    std::string got_text;
    for (const auto& g : got) got_text += (got_text.empty() ? "" : " + ") + g;
    bool ok;
    std::string exp_skill, got_skill;
    if (l.expected.rfind("REFUSE", 0) == 0) {
      exp_skill = "REFUSE";
      std::set<std::string> reported(p.unknown_words.begin(), p.unknown_words.end());
      reported.insert(p.negation_words.begin(), p.negation_words.end());
      ok = !r.ok;
      std::istringstream in(l.expected.substr(6));
      for (std::string w; in >> w;) ok &= reported.count(w) > 0;
      got_skill = r.ok ? (got.empty() ? "none" : skill_of(got.front())) : "REFUSE";
      if (!r.ok) {
        EXPECT_NE(r.message.find("cannot write a reward"), std::string::npos);
      }
    } else {
      auto want = split_calls(l.expected);
      exp_skill = skill_of(want.front());
      ok = r.ok && got == want;
      got_skill = !r.ok ? "REFUSE" : got.empty() ? "none" : skill_of(got.front());
      if (r.ok && got != want && got_skill == exp_skill) got_skill += "*";  // right skill, other parameters
      if (r.ok) {
        // Normal form: no rewrites; and it compiles.
        auto n = normalize_reward_source(r.source, info);
        EXPECT_TRUE(n.ok) << n.error;
        EXPECT_TRUE(n.rewrites.empty()) << n.rewrites_text() << "\n" << r.source;
        EXPECT_NO_THROW(RewardProgram::create(r.source, info)) << r.source;
      }
    }
    confusion[exp_skill][got_skill]++;
    if (ok) ++exact;
    else
      failures.push_back("line " + std::to_string(l.number) + ": \"" + l.instruction + "\"\n      expected " +
                         l.expected + "\n      got      " + (r.ok ? got_text : "refusal: " + r.message.substr(0, 240)) +
                         (p.unknown_words.empty() ? "" : "\n      unknown:") +
                         [&] {
                           std::string u;
                           for (const auto& w : p.unknown_words) u += " " + w;
                           return u;
                         }());
  }
  // The confusion table: rows are the expected first skill, columns what was produced
  // ("*": the right skill with other parameters).
  std::printf("\nheld-out set: %d / %zu exact (%.1f%%), %d silent drops\n", exact, lines.size(),
              100.0 * exact / lines.size(), silent);
  std::printf("%-18s %5s %5s  %s\n", "expected", "lines", "exact", "produced instead");
  for (const auto& [exp, row] : confusion) {
    int total = 0, right = 0;
    std::string other;
    for (const auto& [got, n] : row) {
      total += n;
      if (got == exp) right += n;
      else other += " " + got + ":" + std::to_string(n);
    }
    std::printf("%-18s %5d %5d %s\n", exp.c_str(), total, right, other.c_str());
  }
  for (const auto& f : failures) std::printf("  MISS %s\n", f.c_str());
  EXPECT_EQ(silent, 0);
  EXPECT_GE(exact * 10, static_cast<int>(lines.size()) * 9) << exact << " of " << lines.size();
}
