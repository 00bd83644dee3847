// Model store: local installs and real downloads from a local HTTP server
// (good file, wrong checksum, truncated transfer, 404), atomic installs, verify.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/reward/score/model_store.h"
#include "tests/engine/reward/score/local_server.h"
#include "tests/engine/reward/score/score_fixtures.h"

namespace fs = std::filesystem;
using namespace grove::reward::score;

namespace {

std::string payload() {
  std::string s;
  for (int i = 0; i < 100000; ++i) s += static_cast<char>('a' + i % 26);
  return s;
}

// Files in the store folder other than index.json (no partial leftovers).
int stray_files(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string()[0] == '.') ++n;
  return n;
}

}  // namespace

TEST(ModelStore, Sha256KnownVector) {
  EXPECT_EQ(sha256_hex("abc", 3), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(ModelStore, DataDirFollowsEnvironment) {
  setenv("GROVE_DATA_DIR", "/tmp/grove-data-x", 1);
  EXPECT_EQ(default_models_dir(), "/tmp/grove-data-x/models");
  unsetenv("GROVE_DATA_DIR");
  setenv("XDG_DATA_HOME", "/tmp/xdg", 1);
  EXPECT_EQ(default_models_dir(), "/tmp/xdg/grove/models");
  unsetenv("XDG_DATA_HOME");
}

TEST(ModelStore, InstallFromFileListVerifyResolve) {
  const std::string dir = grove::test::temp_dir("store_file");
  const std::string src = dir + "/src.bin";
  std::ofstream(src, std::ios::binary) << payload();
  const std::string sha = sha256_file(src);
  ModelStore store(dir + "/models");
  // Unknown model without a checksum: refused.
  EXPECT_THROW(store.install("mine", src), std::runtime_error);
  // Wrong checksum: refused with both sums in the message, nothing installed.
  try {
    store.install("mine", src, InstallOptions{std::string(64, '0')});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("SHA-256 mismatch"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(sha), std::string::npos);
  }
  EXPECT_FALSE(store.installed("mine"));
  StoreEntry e = store.install("mine", src, InstallOptions{sha});
  EXPECT_EQ(e.size, 100000);
  EXPECT_TRUE(store.installed("mine"));
  EXPECT_EQ(store.list().size(), 1u);
  EXPECT_EQ(store.resolve("mine"), e.path);
  EXPECT_EQ(stray_files(store.dir()), 0);
  auto v = store.verify();
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(v[0].ok);
  // A flipped byte on disk is caught by verify() and resolve().
  {
    std::fstream f(e.path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(10);
    f.put('#');
  }
  EXPECT_FALSE(store.verify()[0].ok);
  EXPECT_THROW(store.resolve("mine"), ModelUnavailable);
  // Missing models name the install command.
  try {
    store.resolve("clip-vit-b32");
    FAIL();
  } catch (const ModelUnavailable& u) {
    EXPECT_NE(std::string(u.what()).find("grove models install clip-vit-b32"), std::string::npos) << u.what();
  }
  // A known model from a wrong file: refused by size before the checksum.
  try {
    store.install("clip-bpe-vocab", src);
    FAIL();
  } catch (const std::runtime_error& x) {
    EXPECT_NE(std::string(x.what()).find("expected 1356917 bytes"), std::string::npos) << x.what();
  }
  // A sidecar FILE.json with "sha256" (as the Pose2CLIP trainer writes) is accepted.
  std::ofstream(src + ".json") << "{\"sha256\": \"" << sha << "\"}";
  EXPECT_NO_THROW(store.install("other", src));
}

TEST(ModelStore, DownloadsFromLocalServer) {
  grove::test::LocalServer srv;
  const std::string body = payload();
  srv.server.Get("/good.bin", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(body, "application/octet-stream");
  });
  srv.server.Get("/moved.bin", [&](const httplib::Request&, httplib::Response& res) {
    res.set_redirect("/good.bin");
  });
  srv.server.Get("/truncated.bin", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content_provider(body.size(), "application/octet-stream",
                             [&](size_t offset, size_t, httplib::DataSink& sink) {
                               if (offset >= body.size() / 2) return false;  // abort mid-transfer
                               sink.write(body.data() + offset, 1000);
                               return true;
                             });
  });
  srv.start();
  const std::string sha = sha256_hex(body.data(), body.size());
  const std::string dir = grove::test::temp_dir("store_http");
  ModelStore store(dir);

  int64_t last_progress = 0;
  InstallOptions ok{sha};
  ok.timeout_s = 5;
  ok.progress = [&](int64_t done, int64_t) {
    last_progress = done;
    return true;
  };
  StoreEntry e = store.install("remote", srv.url("/good.bin"), ok);
  EXPECT_EQ(e.size, static_cast<int64_t>(body.size()));
  EXPECT_EQ(sha256_file(e.path), sha);
  EXPECT_GT(last_progress, 0);
  EXPECT_NO_THROW(store.install("redirected", srv.url("/moved.bin"), ok));

  // Wrong checksum.
  InstallOptions bad{std::string(64, 'a')};
  bad.timeout_s = 5;
  try {
    store.install("wrong", srv.url("/good.bin"), bad);
    FAIL();
  } catch (const std::runtime_error& x) {
    EXPECT_NE(std::string(x.what()).find("SHA-256 mismatch"), std::string::npos) << x.what();
  }
  // Truncated / aborted transfer.
  try {
    store.install("cut", srv.url("/truncated.bin"), ok);
    FAIL();
  } catch (const std::runtime_error& x) {
    std::string m = x.what();
    EXPECT_TRUE(m.find("truncated") != std::string::npos || m.find("interrupted") != std::string::npos ||
                m.find("failed") != std::string::npos)
        << m;
  }
  // 404.
  try {
    store.install("missing", srv.url("/nope.bin"), ok);
    FAIL();
  } catch (const std::runtime_error& x) {
    EXPECT_NE(std::string(x.what()).find("HTTP 404"), std::string::npos) << x.what();
  }
  // Nothing but the two good installs, and no partial files.
  EXPECT_EQ(store.list().size(), 2u);
  EXPECT_FALSE(store.installed("cut"));
  EXPECT_EQ(stray_files(dir), 0);
}
