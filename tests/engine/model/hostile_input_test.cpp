// Hostile inputs against the model readers (issue #21): non-regular files never hang or
// fill the memory, oversized files are refused, messages stay short whatever the input.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/model/input_file.h"
#include "engine/model/model_loader.h"
#include "engine/model/pose_file.h"
#include "tests/temp_cleanup.h"

using namespace grove::model;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("grove_hostile_" + std::to_string(::getpid()));
  fs::create_directories(d);
  grove::test::TempCleanup::remove_at_exit(d);
  return d;
}

std::string load_error(const std::string& path) {
  try {
    load_model(path);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

}  // namespace

TEST(HostileInput, DeviceIsRefusedNotRead) {
  auto t0 = std::chrono::steady_clock::now();
  std::string e = load_error("/dev/zero");
  EXPECT_NE(e.find("/dev/zero"), std::string::npos) << e;
  EXPECT_NE(e.find("not a regular file"), std::string::npos) << e;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
}

TEST(HostileInput, FifoIsRefusedWithoutWaiting) {
  fs::path fifo = temp_dir() / "model.xml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string e = load_error(fifo.string());  // would block forever on open/read before
  EXPECT_NE(e.find("not a regular file"), std::string::npos) << e;
}

TEST(HostileInput, IncludedDeviceNamesTheIncludingFileAndLine) {
  fs::path d = temp_dir();
  write(d / "main.xml",
        "<mujoco>\n  <worldbody>\n    <include file=\"/dev/zero\"/>\n  </worldbody>\n</mujoco>\n");
  std::string e = load_error((d / "main.xml").string());
  EXPECT_NE(e.find("main.xml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("/dev/zero"), std::string::npos) << e;
  EXPECT_NE(e.find("not a regular file"), std::string::npos) << e;
}

TEST(HostileInput, ErrorInsideAnIncludedFileNamesTheInclude) {
  fs::path d = temp_dir();
  write(d / "main.xml", "<mujoco>\n  <worldbody>\n    <include file=\"part.xml\"/>\n  </worldbody>\n</mujoco>\n");
  write(d / "part.xml",
        "<mujoco>\n  <body name=\"b\" pos=\"0 0 1\">\n    <freejoint/>\n    <geom size=\"-1\"/>\n  </body>\n</mujoco>\n");
  std::string e = load_error((d / "main.xml").string());
  EXPECT_NE(e.find("part.xml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("included at " + (d / "main.xml").string() + ":3"), std::string::npos) << e;
}

TEST(HostileInput, OversizedFileIsRefusedBeforeReading) {
  fs::path p = temp_dir() / "big.txt";
  write(p, std::string(5000, 'x'));
  try {
    read_input_file(p.string(), 4096, "test file");
    FAIL() << "no error";
  } catch (const InputFileError& e) {
    EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("4 KiB"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_input_file(p.string(), 5000, "test file").size(), 5000u);
  EXPECT_THROW(read_input_file("/nonexistent/x", 10, "test file"), InputFileError);
  EXPECT_THROW(read_input_file(temp_dir().string(), 10, "test file"), InputFileError);
}

TEST(HostileInput, LongAttributeGivesAShortMessage) {
  std::string junk(1 << 20, '7');
  junk += "x";
  std::string xml = "<mujoco>\n<worldbody><body pos=\"" + junk + "\"><geom size=\"0.1\"/></body></worldbody></mujoco>";
  try {
    load_model_from_string(xml, "long.xml");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    std::string m = e.what();
    EXPECT_LT(m.size(), 600u) << m.substr(0, 600);
    EXPECT_NE(m.find("long.xml:2"), std::string::npos) << m.substr(0, 300);
    EXPECT_NE(m.find("more characters"), std::string::npos) << m.substr(0, 300);
  }
}

TEST(HostileInput, PoseWithHugeKeysGivesAShortMessage) {
  ModelSpec s = load_model_from_string(
      "<mujoco><worldbody><body name='root' pos='0 0 1'><freejoint/><geom size='0.1'/>"
      "<body name='a'><joint name='knee' range='-90 0'/><geom size='0.1'/></body></body></worldbody></mujoco>",
      "m.xml");
  std::string big(1 << 20, 'k');
  for (const std::string& json :
       {"{\"" + big + "\": 1}", "{\"joints\": {\"" + big + "\": 1, \"" + big + "2\": 2}}"}) {
    try {
      pose_from_json(json, s, "p.json");
      FAIL() << "no error";
    } catch (const ModelError& e) {
      EXPECT_LT(std::string(e.what()).size(), 600u);
      EXPECT_NE(std::string(e.what()).find("p.json"), std::string::npos);
    }
  }
  EXPECT_THROW(load_pose("/dev/zero", s), ModelError);
}

// Found by fuzz/fuzz_pose: a number beyond double threw json out_of_range, not a ModelError.
TEST(HostileInput, PoseNumberOverflowIsAModelError) {
  ModelSpec s = load_model_from_string(
      "<mujoco><worldbody><body name='root' pos='0 0 1'><freejoint/><geom size='0.1'/></body></worldbody></mujoco>",
      "m.xml");
  for (const char* json : {"{\"joints\": 1e999}", "{\"root_pos\": [1e400, 0, 0]}"}) {
    try {
      pose_from_json(json, s, "p.json");
      FAIL() << json;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find("p.json"), std::string::npos) << e.what();
    }
  }
}

TEST(HostileInput, QuoteForMessage) {
  EXPECT_EQ(quote_for_message("abc", 10), "abc");
  EXPECT_EQ(quote_for_message("a\nb\x01", 10), "a?b?");
  EXPECT_EQ(quote_for_message(std::string(15, 'z'), 10), std::string(10, 'z') + "... (5 more characters)");
}
