// The Gloo communicator with two ranks in one process (two threads, each its own TCPStore
// connection and ProcessGroupGloo on 127.0.0.1): collectives, the rendezvous timeout, a
// stopped rank named by the survivor, and PPO's distributed update (ranks stay identical).
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <future>
#include <thread>

#include "engine/learn/algorithm.h"
#include "engine/learn/distributed/communicator.h"
#include "engine/learn/distributed/iteration_stats_reduce.h"
#include "test_envs.h"

using namespace grove;
using namespace grove::learn;

namespace {

DistOptions rank_options(int rank, int port) {
  DistOptions o;
  o.rank = rank;
  o.world_size = 2;
  o.master_port = port;
  o.rendezvous_timeout_s = 60;
  o.collective_timeout_s = 20;
  o.heartbeat_timeout_s = 2;
  return o;
}

// Both ranks' communicators, connected concurrently (rendezvous needs both).
std::pair<std::unique_ptr<Communicator>, std::unique_ptr<Communicator>> connect_pair() {
  const int port = grove::learn::free_loopback_port();
  auto f1 = std::async(std::launch::async, [port] { return connect_gloo(rank_options(1, port)); });
  auto c0 = connect_gloo(rank_options(0, port));
  return {std::move(c0), f1.get()};
}

}  // namespace

TEST(GlooCommunicator, SumsBroadcastsAndMeets) {
  auto [c0, c1] = connect_pair();
  EXPECT_EQ(c0->rank(), 0);
  EXPECT_EQ(c1->rank(), 1);
  std::vector<float> a = {1.f, 2.f, 3.f}, b = {10.f, 20.f, 30.f};
  std::vector<double> x = {0.25, -1}, y = {0.5, 4};
  std::string big(3'000'000, 'x'), got = "stale";
  for (size_t i = 0; i < big.size(); i += 4099) big[i] = static_cast<char>(i % 251);
  auto r1 = std::async(std::launch::async, [&] {
    c1->allreduce_sum(b.data(), b.size(), "test");
    c1->allreduce_sum(y.data(), y.size(), "test");
    c1->broadcast_bytes(&got, "test");
    c1->arrive(1);
  });
  c0->allreduce_sum(a.data(), a.size(), "test");
  c0->allreduce_sum(x.data(), x.size(), "test");
  c0->broadcast_bytes(&big, "test");
  c0->arrive(1);
  r1.get();
  EXPECT_EQ(a, (std::vector<float>{11.f, 22.f, 33.f}));
  EXPECT_EQ(b, a);
  EXPECT_EQ(x, (std::vector<double>{0.75, 3}));
  EXPECT_EQ(y, x);
  EXPECT_EQ(got, big);
  EXPECT_EQ(c0->arrived(1), 2);
}

TEST(GlooCommunicator, RendezvousTimesOutNamingTheStore) {
  DistOptions o = rank_options(0, grove::learn::free_loopback_port());
  o.rendezvous_timeout_s = 1;
  try {
    connect_gloo(o);
    FAIL() << "rank 0 alone formed a world of 2";
  } catch (const DistributedError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("rank 0: the rendezvous store at 127.0.0.1:"), std::string::npos) << m;
    EXPECT_NE(m.find("not every rank joined within 1 s"), std::string::npos) << m;
  }
}

// Rank 1 goes away while rank 0 waits for it: rank 0 names it within the heartbeat timeout.
TEST(GlooCommunicator, AStoppedRankIsNamed) {
  auto [c0, c1] = connect_pair();
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));  // a few heartbeats
  c1.reset();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    c0->arrive(1);
    FAIL() << "arrive() returned without rank 1";
  } catch (const DistributedError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("rank 0 of 2: rank 1 stopped responding"), std::string::npos) << m;
    EXPECT_NE(m.find("--resume"), std::string::npos) << m;
  }
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(took, 10.0);
}

TEST(GlooCommunicator, IterationStatsAreReducedOverRanks) {
  auto [c0, c1] = connect_pair();
  IterationStats a, b;
  a.steps_this_iteration = 100, b.steps_this_iteration = 300;
  a.episodes_finished = 1, b.episodes_finished = 3;
  a.mean_episode_return = 2, b.mean_episode_return = 6;
  a.mean_step_reward = 1, b.mean_step_reward = 3;
  a.components = {{"x", 4.0}}, b.components = {{"x", 0.0}};
  a.collect_seconds = 1, b.collect_seconds = 2;
  auto r1 = std::async(std::launch::async, [&] { reduce_iteration_stats(b, *c1); });
  reduce_iteration_stats(a, *c0);
  r1.get();
  EXPECT_EQ(a.steps_this_iteration, 400);
  EXPECT_EQ(a.episodes_finished, 4);
  EXPECT_DOUBLE_EQ(a.mean_episode_return, (2 + 18) / 4.0);  // per episode
  EXPECT_DOUBLE_EQ(a.mean_step_reward, (100 + 900) / 400.0);  // per step
  EXPECT_DOUBLE_EQ(a.components[0].second, 1.0);
  EXPECT_DOUBLE_EQ(a.collect_seconds, 2.0);  // the slowest rank
  EXPECT_DOUBLE_EQ(b.mean_episode_return, a.mean_episode_return);
}

// Two ranks of 4 envs train PPO on the point mass: after each update both hold the same
// policy (bitwise: the same averaged gradients), env steps count both ranks, and it learns.
TEST(GlooCommunicator, PpoRanksStayIdenticalAndLearn) {
  set_torch_deterministic(1);
  auto [c0, c1] = connect_pair();
  KeyValues kv = {{"net.hidden", "32,32"}, {"rollout_steps", "25"}, {"learning_rate", "3e-3"}, {"epochs", "4"}};
  auto run = [&](Communicator* c, int rank) {
    auto venv = test::make_vec<test::PointMassEnv>(4);
    auto ppo = make_algorithm("ppo", kv, 2, 1, 7);
    ppo->start(*venv, 3 + 4 * rank);
    ppo->set_communicator(c);
    std::vector<double> returns;
    for (int i = 0; i < 40; ++i) {
      IterationStats s = ppo->iterate(*venv);
      reduce_iteration_stats(s, *c);
      returns.push_back(s.mean_episode_return);
    }
    EXPECT_EQ(ppo->env_steps(), 40 * 25 * 8);
    std::vector<float> a = ppo->act({0.8f, 0.f, -0.8f, 0.f, 0.1f, 0.3f}, 3, true);
    return std::make_pair(a, returns);
  };
  auto f1 = std::async(std::launch::async, [&] { return run(c1.get(), 1); });
  auto r0 = run(c0.get(), 0);
  auto r1 = f1.get();
  EXPECT_EQ(r0.first, r1.first) << "the ranks' policies differ";
  EXPECT_EQ(r0.second, r1.second) << "the reduced statistics differ";
  const auto& ret = r0.second;
  const double first = (ret[0] + ret[1] + ret[2]) / 3, last = (ret[37] + ret[38] + ret[39]) / 3;
  EXPECT_GT(last, first + 2.0) << first << " -> " << last;
  EXPECT_LT(r0.first[0], 0.f);
  EXPECT_GT(r0.first[1], 0.f);
}

TEST(GlooCommunicator, SacRefusesACommunicator) {
  auto sac = make_algorithm("sac", {{"net.hidden", "8"}}, 2, 1, 1);
  auto [c0, c1] = connect_pair();
  EXPECT_THROW(sac->set_communicator(c0.get()), std::invalid_argument);
}

namespace {
// The point mass at 10 ms per step: a straggler.
class SlowPointMass : public test::PointMassEnv {
 public:
  env::StepResult step(const std::vector<float>& a) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return PointMassEnv::step(a);
  }
};
}  // namespace

// DD-PPO preemption: with preempt_fraction 0.5 of 2 ranks, the straggler stops its rollout once
// the fast rank has arrived (not before 25 % of it); without it, it collects the full rollout.
TEST(GlooCommunicator, PreemptionShortensTheStragglersRollout) {
  set_torch_deterministic(1);
  KeyValues kv = {{"net.hidden", "16"}, {"rollout_steps", "24"}, {"epochs", "2"}};
  auto rollout = [](const IterationStats& s) {
    for (const auto& [k, v] : s.diagnostics)
      if (k == "rollout_steps") return v;
    return -1.0;
  };
  for (double preempt : {0.0, 0.5}) {
    const int port = free_loopback_port();
    DistOptions o0 = rank_options(0, port), o1 = rank_options(1, port);
    o0.preempt_fraction = o1.preempt_fraction = preempt;
    auto f1 = std::async(std::launch::async, [&] { return connect_gloo(o1); });
    auto c0 = connect_gloo(o0);
    auto c1 = f1.get();
    auto slow = std::async(std::launch::async, [&] {
      auto venv = test::make_vec<SlowPointMass>(2);
      auto ppo = make_algorithm("ppo", kv, 2, 1, 5);
      ppo->start(*venv, 9);
      ppo->set_communicator(c1.get());
      std::vector<double> r;
      for (int i = 0; i < 2; ++i) r.push_back(rollout(ppo->iterate(*venv)));
      return std::make_pair(r, ppo->act({0.5f, 0.f}, 1, true));
    });
    auto venv = test::make_vec<test::PointMassEnv>(2);
    auto ppo = make_algorithm("ppo", kv, 2, 1, 5);
    ppo->start(*venv, 7);
    ppo->set_communicator(c0.get());
    std::vector<double> fast;
    for (int i = 0; i < 2; ++i) fast.push_back(rollout(ppo->iterate(*venv)));
    auto [straggler, act1] = slow.get();
    EXPECT_EQ(fast, (std::vector<double>{24, 24}));
    for (double t : straggler) {
      if (preempt > 0) {
        EXPECT_GE(t, 6);  // at least 25 % of 24
        EXPECT_LT(t, 24);
      } else {
        EXPECT_EQ(t, 24);
      }
    }
    EXPECT_EQ(ppo->act({0.5f, 0.f}, 1, true), act1) << "the ranks' policies differ (preempt " << preempt << ")";
  }
}
