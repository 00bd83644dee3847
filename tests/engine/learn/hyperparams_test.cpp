#include <gtest/gtest.h>

#include "engine/learn/algorithm.h"
#include "engine/learn/hyperparams.h"

using namespace grove::learn;

TEST(Hyperparams, SeedDefaults) {
  PpoConfig p;
  EXPECT_DOUBLE_EQ(p.gamma, 0.99);
  EXPECT_DOUBLE_EQ(p.gae_lambda, 0.95);
  EXPECT_DOUBLE_EQ(p.clip, 0.2);
  EXPECT_DOUBLE_EQ(p.kl_threshold, 0.008);
  EXPECT_EQ(p.net.activation, "elu");
  DqnConfig d;
  EXPECT_EQ(d.net.hidden, (std::vector<int>{512, 512}));
  EXPECT_EQ(d.net.activation, "relu");
  EXPECT_EQ(d.bins, 5);
  EXPECT_EQ(d.replay_capacity, 200000);
  EXPECT_DOUBLE_EQ(d.epsilon_start, 1.0);
  EXPECT_DOUBLE_EQ(d.epsilon_end, 0.1);
  EXPECT_EQ(default_hidden_for_model("humanoid15"), (std::vector<int>{400, 200, 100}));
  EXPECT_EQ(default_hidden_for_model("ant"), (std::vector<int>{256, 128, 64}));
  EXPECT_EQ(default_hidden_for_model("quadruped"), (std::vector<int>{256, 128, 64}));
}

template <class C>
void round_trip() {
  const C defaults;
  KeyValues kv = to_kv(defaults);
  EXPECT_FALSE(kv.empty());
  EXPECT_TRUE(kv.count("net.hidden"));
  C back;
  back.net.hidden = {1};  // make sure from_kv really writes
  std::string err;
  ASSERT_TRUE(from_kv(back, kv, &err)) << err;
  EXPECT_EQ(to_kv(back), kv);
}

TEST(Hyperparams, DefaultsRoundTrip) {
  round_trip<PpoConfig>();
  round_trip<SacConfig>();
  round_trip<DqnConfig>();
}

TEST(Hyperparams, FromKvAppliesAndReportsErrors) {
  PpoConfig p;
  std::string err;
  ASSERT_TRUE(from_kv(p, {{"clip", "0.1"}, {"net.hidden", "[400, 200, 100]"}, {"adaptive_lr", "false"}}, &err)) << err;
  EXPECT_DOUBLE_EQ(p.clip, 0.1);
  EXPECT_EQ(p.net.hidden, (std::vector<int>{400, 200, 100}));
  EXPECT_FALSE(p.adaptive_lr);
  EXPECT_FALSE(from_kv(p, {{"clip", "abc"}, {"no_such_key", "1"}, {"epochs", "2.5"}}, &err));
  EXPECT_NE(err.find("clip"), std::string::npos);
  EXPECT_NE(err.find("no_such_key: unknown key"), std::string::npos);
  EXPECT_NE(err.find("epochs"), std::string::npos);
  EXPECT_DOUBLE_EQ(p.clip, 0.1);  // unchanged by the bad value
}

TEST(Hyperparams, MakeAlgorithmRejectsBadConfig) {
  EXPECT_THROW(make_algorithm("ppo", {{"net.activation", "swish"}}, 2, 1, 1), std::invalid_argument);
  EXPECT_THROW(make_algorithm("ppo", {{"bogus", "1"}}, 2, 1, 1), std::invalid_argument);
  EXPECT_THROW(make_algorithm("a2c", {}, 2, 1, 1), std::invalid_argument);
  for (const auto& n : algorithm_names()) {
    auto a = make_algorithm(n, KeyValues{{"net.hidden", "8"}}, 3, 2, 1);
    EXPECT_EQ(a->name(), n);
    EXPECT_EQ(a->obs_dim(), 3);
    EXPECT_EQ(a->config_kv().at("net.hidden"), "8");
  }
}
