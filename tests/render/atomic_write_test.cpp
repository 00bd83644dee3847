// Issue #21 item 8, the render batch manifest: written to a temporary file and renamed, so a
// write that fails leaves the previous manifest whole (here the temporary's path is taken by a
// folder, as a full disk or a crash would leave it unwritable) and says which file it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/media/render_job.h"

namespace fs = std::filesystem;
using namespace grove::render;

TEST(AtomicWrite, BatchManifestIsNeverHalfWritten) {
  const fs::path dir = fs::path(GROVE_BINARY_DIR) / "test_scratch" / "render" / "atomic_manifest";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "batch.toml") << "model = \"" << GROVE_SOURCE_DIR << "/models/humanoid15.xml\"\nout = \"out\"\n"
                                    << "size = 32\nstyles = [\"sim\"]\ncameras = [\"ring:1\"]\n"
                                    << "[[pose]]\nname = \"zero\"\nfile = \"zero\"\n";
  const BatchSpec b = load_batch((dir / "batch.toml").string());
  const BatchResult first = run_batch(b);
  ASSERT_EQ(first.rendered, 1);
  EXPECT_FALSE(fs::exists(first.manifest + ".tmp"));  // nothing left behind
  std::stringstream before;
  before << std::ifstream(first.manifest).rdbuf();
  ASSERT_FALSE(before.str().empty());
  fs::create_directories(first.manifest + ".tmp");  // the temporary cannot be written
  try {
    run_batch(b);
    ADD_FAILURE() << "a manifest that could not be written was reported as written";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("manifest.jsonl.tmp"), std::string::npos) << e.what();
  }
  std::stringstream after;
  after << std::ifstream(first.manifest).rdbuf();
  EXPECT_EQ(after.str(), before.str());
  fs::remove_all(dir);
}
