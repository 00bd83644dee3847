#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "engine/reward/program/normalize.h"

using namespace grove::reward;

namespace {
std::string read(const std::string& name) {
  std::ifstream f(std::string(GROVE_TESTDATA_DIR) + "/reward/" + name);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
bool has_rule(const NormalizeResult& r, const std::string& rule) {
  for (const auto& w : r.rewrites)
    if (w.rule == rule) return true;
  return false;
}
}  // namespace

TEST(Normalize, GptO1SelfStateEmbedsNormAndTotalOnly) {
  auto r = normalize_reward_source(read("gpt_o1_boxing.py"), humanoid15_info());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.entry, "compute_llm_reward");
  EXPECT_TRUE(has_rule(r, "decorator"));
  EXPECT_TRUE(has_rule(r, "signature"));
  EXPECT_TRUE(has_rule(r, "state-embeds"));
  EXPECT_TRUE(has_rule(r, "norm"));
  EXPECT_TRUE(has_rule(r, "return-total-only"));
  EXPECT_NE(r.source.find("body_pos = body_pos"), std::string::npos) << r.source;
  EXPECT_NE(r.source.find("torch.norm(left_hand_pos - torso_pos, p=2, dim=1)"), std::string::npos);
  EXPECT_NE(r.source.find("return llm_rewards, reward_components"), std::string::npos);
  EXPECT_EQ(r.source.find("self"), std::string::npos);
  // Every rewrite names an original line.
  for (const auto& w : r.rewrites) EXPECT_GT(w.line, 0);
  EXPECT_FALSE(r.rewrites_text().empty());
}

TEST(Normalize, Gpt4oRigidBodyAttributesAndMultilineHeader) {
  auto r = normalize_reward_source(read("gpt4o_boxing.py"), humanoid15_info());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.entry, "compute_boxing_reward");
  EXPECT_TRUE(has_rule(r, "self-attr"));
  EXPECT_NE(r.source.find("body_pos = body_pos"), std::string::npos);
}

TEST(Normalize, GeminiBoneIndexAndColumnZeroHeaderClose) {
  auto r = normalize_reward_source(read("gemini_boxing.py"), humanoid15_info());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(has_rule(r, "name-index"));
  EXPECT_NE(r.source.find("body_pos[:, 8, :]"), std::string::npos);
  EXPECT_NE(r.source.find("body_pos[:, 2, :]"), std::string::npos);
}

TEST(Normalize, LineMapPointsBackToOriginal) {
  std::string src =
      "import torch\n"
      "from typing import Tuple, Dict\n"
      "@torch.jit.script\n"
      "def f(self):\n"
      "    x = self._rigid_body_pos\n"
      "    return x[:, 0, 0]\n";
  auto r = normalize_reward_source(src, humanoid15_info());
  ASSERT_TRUE(r.ok) << r.error;
  // Normalised line 2 is `x = body_pos` from original line 5.
  ASSERT_GE(r.line_map.size(), 2u);
  EXPECT_EQ(r.line_map[0], 4);
  EXPECT_EQ(r.line_map[1], 5);
  EXPECT_EQ(r.map_error("File \"<string>\", line 2"), "File \"<string>\", line 5 (normalised line 2)");
}

TEST(Normalize, ErrorsAreExplicit) {
  auto info = humanoid15_info();
  auto a = normalize_reward_source("def f(root_states: torch.Tensor):\n    return root_states\n", info);
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.error.find("root_states"), std::string::npos);
  EXPECT_NE(a.error.find("body_pos"), std::string::npos);  // lists the inputs
  auto b = normalize_reward_source("def f(self):\n    return self.foo\n", info);
  EXPECT_FALSE(b.ok);
  EXPECT_NE(b.error.find("self.foo"), std::string::npos);
  EXPECT_EQ(b.error_line, 2);
  auto c = normalize_reward_source(
      "def f(body_pos):\n    return body_pos[:, SMPL_BONE_ORDER_NAMES.index(\"tail\"), 0]\n", info);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.error.find("tail"), std::string::npos);
  auto d = normalize_reward_source("x = 3\n", info);
  EXPECT_FALSE(d.ok);
  auto e = normalize_reward_source("just prose, no code\n", info);
  EXPECT_FALSE(e.ok);
}

TEST(Normalize, NormVariantsDeviceConstantsDedent) {
  std::string src =
      "    def my_fn(body_pos: float, progress) -> torch.Tensor:\n"
      "        a = body_pos[:, 0].norm(dim=-1)\n"
      "        b = torch.linalg.norm(body_pos[:, 1], dim=1, keepdim=False)\n"
      "        c = torch.tensor([1.0, 0.0], device=\"cuda:0\") * math.pi\n"
      "        d = torch.norm(body_pos[:, 2], 2, 1)\n"
      "        return a + b + d + c.sum(), {}\n";
  auto r = normalize_reward_source(src, humanoid15_info());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(has_rule(r, "dedent"));
  EXPECT_NE(r.source.find("body_pos[:, 0].norm(p=2, dim=-1)"), std::string::npos) << r.source;
  EXPECT_NE(r.source.find("torch.norm(body_pos[:, 1], p=2, dim=1, keepdim=False)"), std::string::npos) << r.source;
  EXPECT_NE(r.source.find("device=body_pos.device"), std::string::npos);
  EXPECT_NE(r.source.find("3.14159"), std::string::npos);
  EXPECT_NE(r.source.find("torch.norm(body_pos[:, 2], 2, 1)"), std::string::npos);
}
