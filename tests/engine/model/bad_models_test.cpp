// Every file in tests/testdata/models/bad/ must fail to load with a ModelError whose
// message names the file, the line (per EXPECTED.txt) and the expected substring.
#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/stat.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "engine/model/model_loader.h"

using namespace grove::model;

namespace {
const std::string kBadDir = std::string(GROVE_TESTDATA_DIR) + "/models/bad";

struct Expect {
  std::string line;  // number, "-" (none required) or "?" (any)
  std::string substring;
};

std::map<std::string, Expect> read_table() {
  std::map<std::string, Expect> t;
  std::ifstream in(kBadDir + "/EXPECTED.txt");
  EXPECT_TRUE(in.good()) << "missing " << kBadDir << "/EXPECTED.txt";
  std::string row;
  auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t\r") + 1);
    return s;
  };
  while (std::getline(in, row)) {
    if (row.empty() || row[0] == '#') continue;
    auto a = row.find('|'), b = row.find('|', a + 1);
    EXPECT_NE(b, std::string::npos) << "bad row: " << row;
    if (b == std::string::npos) continue;
    t[trim(row.substr(0, a))] = {trim(row.substr(a + 1, b - a - 1)), trim(row.substr(b + 1))};
  }
  return t;
}

std::set<std::string> model_files() {
  std::set<std::string> out;
  DIR* d = opendir(kBadDir.c_str());
  EXPECT_TRUE(d) << kBadDir;
  if (!d) return out;
  while (dirent* e = readdir(d)) {
    std::string n = e->d_name;
    struct stat st;
    if (stat((kBadDir + "/" + n).c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    if (n == "EXPECTED.txt") continue;
    out.insert(n);
  }
  closedir(d);
  return out;
}

std::string load_error(const std::string& path) {
  try {
    load_model(path);
  } catch (const ModelError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": threw a non-ModelError: " << e.what();
    return e.what();
  }
  return "";
}
}  // namespace

TEST(BadModels, TableCoversEveryFile) {
  auto table = read_table();
  auto files = model_files();
  EXPECT_GE(files.size(), 30u);
  for (const auto& f : files) EXPECT_TRUE(table.count(f)) << f << " is not listed in EXPECTED.txt";
  for (const auto& [f, e] : table) EXPECT_TRUE(files.count(f)) << "EXPECTED.txt lists missing file " << f;
}

TEST(BadModels, EachFailsWithLocationAndReason) {
  auto table = read_table();
  for (const auto& f : model_files()) {
    SCOPED_TRACE(f);
    std::string msg = load_error(kBadDir + "/" + f);
    ASSERT_FALSE(msg.empty()) << f << " loaded without an error";
    EXPECT_NE(msg.find(f), std::string::npos) << "message does not name the file: " << msg;
    auto it = table.find(f);
    if (it == table.end()) continue;
    EXPECT_NE(msg.find(it->second.substring), std::string::npos)
        << "expected '" << it->second.substring << "' in: " << msg;
    if (it->second.line == "?") {
      EXPECT_TRUE(std::regex_search(msg, std::regex(":[0-9]+:"))) << "no line in: " << msg;
    } else if (it->second.line != "-") {
      EXPECT_NE(msg.find(f + ":" + it->second.line + ":"), std::string::npos)
          << "expected line " << it->second.line << " in: " << msg;
    }
  }
}

TEST(BadModels, TenThousandDeepMjcfNesting) {
  std::string text = "<mujoco><worldbody>\n";
  for (int i = 0; i < 10000; ++i) text += "<body><joint/><geom size='0.1'/>\n";
  for (int i = 0; i < 10000; ++i) text += "</body>";
  text += "</worldbody></mujoco>\n";
  std::string path = testing::TempDir() + "grove_deep.xml";
  std::ofstream(path) << text;
  std::string msg = load_error(path);
  EXPECT_NE(msg.find("too deep"), std::string::npos) << msg;
  EXPECT_NE(msg.find("grove_deep.xml:"), std::string::npos) << msg;
}

TEST(BadModels, TenThousandLinkUrdfChain) {
  std::ostringstream s;
  s << "<robot name='deep'>\n";
  for (int i = 0; i <= 10000; ++i)
    s << "<link name='l" << i << "'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='1'/></inertial></link>\n";
  for (int i = 0; i < 10000; ++i)
    s << "<joint name='j" << i << "' type='continuous'><parent link='l" << i << "'/><child link='l" << i + 1
      << "'/></joint>\n";
  s << "</robot>\n";
  std::string path = testing::TempDir() + "grove_deep.urdf";
  std::ofstream(path) << s.str();
  std::string msg = load_error(path);
  EXPECT_NE(msg.find("deeper than 1000"), std::string::npos) << msg;
  EXPECT_NE(msg.find("grove_deep.urdf:"), std::string::npos) << msg;
}

TEST(BadModels, MissingFileAndDirectory) {
  std::string msg = load_error(kBadDir + "/no_such_model.xml");
  EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
  msg = load_error(kBadDir);
  EXPECT_NE(msg.find("directory"), std::string::npos) << msg;
}
