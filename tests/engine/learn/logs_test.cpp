#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/learn/checkpoint.h"
#include "engine/learn/metrics_log.h"
#include "engine/learn/tensorboard_writer.h"

using namespace grove::learn;
namespace fs = std::filesystem;

namespace {
std::string temp_dir(const std::string& name) {
  auto d = fs::temp_directory_path() / ("grove_learn_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}
}  // namespace

TEST(Crc32c, KnownValues) {
  EXPECT_EQ(crc32c("123456789", 9), 0xE3069283u);
  EXPECT_EQ(crc32c("", 0), 0u);
}

TEST(TensorBoard, WritesDecodableEvents) {
  const std::string dir = temp_dir("tb");
  std::string path;
  {
    TensorBoardWriter w(dir);
    path = w.path();
    EXPECT_EQ(fs::path(path).filename().string().rfind("events.out.tfevents.", 0), 0u);
    w.add_scalars(10, {{"episode_return", -3.5}, {"reward/position", 0.25}, {"skipped", NAN}}, 1700000000.5);
    w.add_scalars(20, {{"episode_return", -1.0}});
  }
  auto events = read_event_file(path);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].file_version, "brain.Event:2");
  EXPECT_EQ(events[1].step, 10);
  EXPECT_DOUBLE_EQ(events[1].wall_time, 1700000000.5);
  ASSERT_EQ(events[1].scalars.size(), 2u);
  EXPECT_EQ(events[1].scalars[0].first, "episode_return");
  EXPECT_FLOAT_EQ(events[1].scalars[0].second, -3.5f);
  EXPECT_EQ(events[1].scalars[1].first, "reward/position");
  EXPECT_FLOAT_EQ(events[1].scalars[1].second, 0.25f);
  EXPECT_EQ(events[2].step, 20);

  // A flipped byte fails the CRC check.
  std::string b = read_file_bytes(path);
  b[b.size() - 7] ^= 1;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << b;
  EXPECT_THROW(read_event_file(path), std::runtime_error);
  fs::remove_all(dir);
}

TEST(MetricsLog, WidensColumnsAndTruncatesOnResume) {
  const std::string dir = temp_dir("metrics");
  {
    MetricsLog log(dir);
    log.append({1, 100, 1.0, {{"episode_return", -2}, {"reward/a", 0.5}}});
    log.append({2, 200, 2.0, {{"episode_return", -1}, {"reward/a", 0.6}, {"reward/b", 0.1}}});  // new column
    log.append({3, 300, 3.0, {{"episode_return", NAN}, {"reward/a", 0.7}, {"reward/b", 0.2}}});
  }
  std::ifstream csv(dir + "/metrics.csv");
  std::string header, row1, row2, row3;
  std::getline(csv, header);
  std::getline(csv, row1);
  std::getline(csv, row2);
  std::getline(csv, row3);
  EXPECT_EQ(header, "iteration,env_steps,wall_time,episode_return,reward/a,reward/b");
  EXPECT_EQ(row1, "1,100,1,-2,0.5,");
  EXPECT_EQ(row3, "3,300,3,nan,0.7,0.2");
  auto rows = MetricsLog::read_jsonl(dir + "/metrics.jsonl");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].env_steps, 200);

  // Resuming after iteration 2 drops row 3 from both files.
  {
    MetricsLog log(dir, 2);
    EXPECT_EQ(log.rows().size(), 2u);
    log.append({3, 300, 3.5, {{"episode_return", -0.5}, {"reward/a", 0.8}, {"reward/b", 0.3}}});
  }
  rows = MetricsLog::read_jsonl(dir + "/metrics.jsonl");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_DOUBLE_EQ(rows[2].wall_time, 3.5);
  fs::remove_all(dir);
}

TEST(MetricsLog, ResumeKeepsTheColumnOrder) {
  const std::string dir = temp_dir("metrics_order");
  {
    MetricsLog log(dir);
    log.append({1, 10, 1.0, {{"zeta", 1.0}, {"alpha", 2.0}}});
    log.append({2, 20, 2.0, {{"zeta", 1.5}, {"alpha", 2.5}}});
  }
  {
    MetricsLog log(dir, 1);  // resume after iteration 1: rows come back from metrics.jsonl
    log.append({2, 20, 2.0, {{"zeta", 1.5}, {"alpha", 2.5}}});
  }
  std::ifstream csv(dir + "/metrics.csv");
  std::string header, row1;
  std::getline(csv, header);
  std::getline(csv, row1);
  EXPECT_EQ(header, "iteration,env_steps,wall_time,zeta,alpha");
  EXPECT_EQ(row1, "1,10,1,1,2");
  fs::remove_all(dir);
}
