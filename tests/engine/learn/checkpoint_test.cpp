#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/learn/checkpoint.h"
#include "engine/learn/sha256.h"

using namespace grove::learn;
namespace fs = std::filesystem;

namespace {
std::string temp_dir(const std::string& name) {
  auto d = fs::temp_directory_path() / ("grove_learn_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}
Checkpoint sample(int iteration) {
  Checkpoint c;
  c.meta = {{"algorithm", "ppo"}, {"iteration", iteration}};
  c.blobs["algorithm"] = std::string("\0\1\2weights", 10) + std::to_string(iteration);
  c.blobs["reward_program"] = "def reward(x):\n    return x\n";
  return c;
}
void flip_byte(const std::string& path, size_t offset_from_end) {
  std::string b = read_file_bytes(path);
  b[b.size() - 1 - offset_from_end] ^= 0x20;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << b;
}
}  // namespace

TEST(Sha256, KnownVector) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Checkpoint, EncodeDecodeRoundTrip) {
  Checkpoint c = sample(7);
  Checkpoint d = decode_checkpoint(encode_checkpoint(c), "mem");
  EXPECT_EQ(d.meta, c.meta);
  EXPECT_EQ(d.blobs, c.blobs);
}

TEST(Checkpoint, EveryFlippedByteIsDetected) {
  const std::string bytes = encode_checkpoint(sample(3));
  for (size_t i = 0; i < bytes.size(); ++i) {
    std::string bad = bytes;
    bad[i] ^= 0x01;
    EXPECT_THROW(decode_checkpoint(bad, "x.ckpt"), CheckpointError) << "byte " << i;
  }
}

TEST(Checkpoint, StoreRotatesAndFallsBack) {
  const std::string dir = temp_dir("store");
  CheckpointStore store(dir);
  store.save_latest(sample(1));
  store.save_latest(sample(2));
  store.save_best(sample(1));
  EXPECT_TRUE(fs::exists(store.latest_path()));
  EXPECT_TRUE(fs::exists(store.previous_path()));
  auto l = store.load_latest();
  ASSERT_TRUE(l);
  EXPECT_EQ(l->path, store.latest_path());
  EXPECT_EQ(l->ckpt.meta["iteration"], 2);
  EXPECT_TRUE(l->rejected.empty());

  // A flipped byte in latest: rejected with a message naming the file, prev used.
  flip_byte(store.latest_path(), 3);
  l = store.load_latest();
  ASSERT_TRUE(l);
  EXPECT_EQ(l->path, store.previous_path());
  EXPECT_EQ(l->ckpt.meta["iteration"], 1);
  ASSERT_EQ(l->rejected.size(), 1u);
  EXPECT_NE(l->rejected[0].find(store.latest_path()), std::string::npos);
  EXPECT_NE(l->rejected[0].find("SHA-256 mismatch"), std::string::npos) << l->rejected[0];

  // A truncated prev as well: best is the last resort.
  const std::string prev = read_file_bytes(store.previous_path());
  std::ofstream(store.previous_path(), std::ios::binary | std::ios::trunc) << prev.substr(0, prev.size() - 5);
  l = store.load_latest();
  ASSERT_TRUE(l);
  EXPECT_EQ(l->path, store.best_path());
  ASSERT_EQ(l->rejected.size(), 2u);
  EXPECT_NE(l->rejected[1].find("truncated"), std::string::npos) << l->rejected[1];

  // A new save does not rotate the corrupt latest over the (now truncated) prev... and loads.
  store.save_latest(sample(5));
  l = store.load_latest();
  ASSERT_TRUE(l);
  EXPECT_EQ(l->ckpt.meta["iteration"], 5);

  // Nothing usable: nullopt with all reasons.
  fs::remove(store.latest_path());
  fs::remove(store.best_path());
  std::vector<std::string> why;
  EXPECT_FALSE(store.load_latest(&why));
  EXPECT_EQ(why.size(), 1u);
  fs::remove_all(dir);
}

TEST(Checkpoint, AtomicWriteLeavesNoTempFiles) {
  const std::string dir = temp_dir("atomic");
  write_file_atomic(dir + "/a.bin", "hello");
  write_file_atomic(dir + "/a.bin", "world");
  EXPECT_EQ(read_file_bytes(dir + "/a.bin"), "world");
  int files = 0;
  for (auto& e : fs::directory_iterator(dir)) { (void)e; ++files; }
  EXPECT_EQ(files, 1);
  EXPECT_THROW(write_file_atomic(dir + "/no/such/dir/x", "x"), std::runtime_error);
  fs::remove_all(dir);
}
