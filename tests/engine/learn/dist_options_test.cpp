// Distributed settings: the conventional variables, --master, range checks, rank seeds.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "engine/learn/distributed/dist_options.h"

using namespace grove::learn;

namespace {

struct EnvVars {
  explicit EnvVars(std::initializer_list<std::pair<const char*, const char*>> vars) {
    for (auto [k, v] : vars) {
      names.push_back(k);
      setenv(k, v, 1);
    }
  }
  ~EnvVars() {
    for (const char* k : names) unsetenv(k);
  }
  std::vector<const char*> names;
};

}  // namespace

TEST(DistOptions, ReadsTheConventionalVariables) {
  EnvVars e({{"RANK", "3"}, {"WORLD_SIZE", "8"}, {"MASTER_ADDR", "node7"}, {"MASTER_PORT", "29611"}});
  DistOptions o = dist_options_from_environment();
  EXPECT_EQ(o.rank, 3);
  EXPECT_EQ(o.world_size, 8);
  EXPECT_EQ(o.master_addr, "node7");
  EXPECT_EQ(o.master_port, 29611);
  EXPECT_TRUE(o.distributed());
  EXPECT_NO_THROW(validate(o));
}

TEST(DistOptions, BadValuesNameTheVariable) {
  {
    EnvVars e({{"WORLD_SIZE", "two"}});
    try {
      dist_options_from_environment();
      FAIL();
    } catch (const std::invalid_argument& x) {
      EXPECT_NE(std::string(x.what()).find("WORLD_SIZE = \"two\""), std::string::npos) << x.what();
    }
  }
  EnvVars e({{"MASTER_PORT", "70000"}});
  EXPECT_THROW(dist_options_from_environment(), std::invalid_argument);
}

TEST(DistOptions, MasterAndRanges) {
  DistOptions o;
  parse_master("10.0.0.2:1234", &o);
  EXPECT_EQ(o.master_addr, "10.0.0.2");
  EXPECT_EQ(o.master_port, 1234);
  parse_master("headnode", &o);
  EXPECT_EQ(o.master_addr, "headnode");
  EXPECT_EQ(o.master_port, 1234);
  EXPECT_THROW(parse_master(":1", &o), std::invalid_argument);
  EXPECT_THROW(parse_master("h:0", &o), std::invalid_argument);
  o.world_size = 2;
  o.rank = 2;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o.rank = 1;
  o.preempt_fraction = 1.0;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o.preempt_fraction = 0.6;
  EXPECT_NO_THROW(validate(o));
}

// Rank 0 keeps the project's seed; the ranks' episode seed streams (seed + i + n k, as the
// VecEnv draws them) never overlap, nor do those of restarts; rank 0 keeps the algorithm's
// sampler seed, the others get distinct ones.
TEST(DistOptions, RankSeeds) {
  EXPECT_EQ(rank_env_seed(5, 0, 8, 2), 5u);
  std::set<uint64_t> seeds;
  size_t draws = 0;
  for (int64_t restart = 0; restart < 3; ++restart)
    for (int r = 0; r < 4; ++r) {
      if (restart > 0 && r == 0) continue;  // rank 0 resumes its saved envs
      const uint64_t base = rank_env_seed(1, r, 8, 4, restart);
      for (int i = 0; i < 8; ++i)
        for (int k = 0; k < 1000; ++k, ++draws) seeds.insert(base + i + 8 * k);
    }
  EXPECT_EQ(seeds.size(), draws);  // no episode seed drawn twice
  EXPECT_EQ(rank_sampler_seed(9, 0, 100), 9u);
  EXPECT_NE(rank_sampler_seed(9, 1, 0), rank_sampler_seed(9, 2, 0));
  EXPECT_NE(rank_sampler_seed(9, 1, 0), rank_sampler_seed(9, 1, 10));
}
