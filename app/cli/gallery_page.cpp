#include "app/cli/gallery_page.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "engine/project/run_folder.h"
#include "render/contact_sheet.h"
#include "render/image_io.h"

namespace grove::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool read_json(const fs::path& p, json* out) {
  if (!fs::exists(p)) return false;
  try {
    *out = json::parse(read_text(p));
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// The run folder written by `grove run --out DIR/run` (the one holding report.json).
fs::path find_run(const fs::path& entry_dir) {
  fs::path root = entry_dir / "run";
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return {};
  for (const auto& e : fs::directory_iterator(root, ec))
    if (e.is_directory() && fs::exists(e.path() / "report.json")) return e.path();
  return {};
}

std::string cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string num(double v, int digits = 3) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

double figure(const json& nat, const char* key) {
  if (!nat.is_object() || !nat.contains(key) || !nat.at(key).is_number()) return NAN;
  return nat.at(key).get<double>();
}

std::string figures_text(const json& nat) {
  if (!nat.is_object()) return "";
  std::string s = "slide " + num(figure(nat, "foot_slide_mps")) + " m/s, stance " + num(figure(nat, "stance_width_ratio")) +
                  "x (max " + num(figure(nat, "stance_width_max_ratio")) + "x), limits " +
                  num(100 * figure(nat, "joint_limit_share")) + "%, jerk " + num(figure(nat, "mean_jerk_mps3"));
  if (nat.contains("symmetry_error_m")) s += ", symmetry " + num(figure(nat, "symmetry_error_m")) + " m";
  if (nat.contains("assist_mean_share"))
    s += ", assist " + num(100 * figure(nat, "assist_mean_share")) + "% (max " + num(100 * figure(nat, "assist_max_share")) + "%)";
  return s;
}

struct Row {
  json j;
  std::string sheet;  // contact sheet path, "" when none
  bool passed = false;
};

Row read_row(const GalleryEntry& e) {
  Row row;
  json& j = row.j;
  j["index"] = e.index;
  j["instruction"] = e.instruction;
  j["slug"] = fs::path(e.dir).filename().string();
  json outcome;
  if (!read_json(fs::path(e.dir) / "outcome.json", &outcome)) {
    j["status"] = "missing";
    j["reasons"] = json::array({"not run yet (or interrupted): run grove gallery again to resume"});
    return row;
  }
  int code = outcome.value("exit_code", -1);
  j["exit_code"] = code;
  fs::path run = find_run(e.dir);
  json report;
  if (run.empty() || !read_json(run / "report.json", &report)) {
    j["status"] = "error";
    std::string tail = outcome.value("output_tail", std::string());
    j["reasons"] = json::array({"the run did not finish (exit " + std::to_string(code) + "): " + tail});
    return row;
  }
  j["run_dir"] = fs::relative(run, fs::path(e.dir).parent_path().parent_path()).string();
  json checks = report.value("checks", json::array());
  json reasons = json::array();
  json skill = json::array();
  j["no_fall"] = nullptr;
  bool all = true;
  for (const auto& c : checks) {
    bool ok = c.value("passed", false);
    all = all && ok;
    std::string name = c.value("name", std::string());
    if (name == "no_fall") j["no_fall"] = {{"passed", ok}, {"detail", c.value("detail", std::string())}};
    else skill.push_back({{"name", name}, {"passed", ok}, {"value", c.value("value", 0.0)}, {"detail", c.value("detail", std::string())}});
    if (!ok) reasons.push_back(name + ": " + c.value("detail", std::string()));
  }
  if (checks.empty()) {
    all = false;
    reasons.push_back("no check applies to this instruction");
  }
  j["checks"] = skill;
  j["naturalness"] = report.value("naturalness", json(nullptr));
  j["reasons"] = reasons;
  j["status"] = all ? "pass" : "fail";
  row.passed = all;
  for (const char* style : {"studio", "sim"}) {
    fs::path s = run / "result" / (std::string("sheet_") + style + ".png");
    if (fs::exists(s)) {
      row.sheet = s.string();
      j["sheet"] = fs::relative(s, fs::path(e.dir).parent_path().parent_path()).string();
      break;
    }
  }
  return row;
}

reward::Image shrink(const reward::Image& img, int width) {
  cv::Mat bgr = render::to_bgr(img), out;
  int h = std::max(1, static_cast<int>(std::lround(double(img.height) * width / std::max(1, img.width))));
  cv::resize(bgr, out, cv::Size(width, h), 0, 0, cv::INTER_AREA);
  return render::from_bgr(out);
}

}  // namespace

std::string gallery_slug(int index, const std::string& instruction) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%02d-", index);
  std::string s = buf;
  bool dash = false;
  for (char c : instruction) {
    unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u)) {
      if (dash && s.back() != '-') s += '-';
      s += static_cast<char>(std::tolower(u));
      dash = false;
    } else {
      dash = true;
    }
    if (s.size() >= 48) break;
  }
  while (!s.empty() && s.back() == '-') s.pop_back();
  return s;
}

std::vector<std::string> read_instruction_list(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the instruction list");
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    size_t a = line.find_first_not_of(" \t\r");
    if (a == std::string::npos || line[a] == '#') continue;
    size_t b = line.find_last_not_of(" \t\r");
    out.push_back(line.substr(a, b - a + 1));
  }
  if (out.empty()) throw std::runtime_error(path + ": no instructions (one per line; '#' starts a comment)");
  return out;
}

std::string gallery_digest(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

bool gallery_entry_complete(const GalleryEntry& e, const std::string& settings) {
  json outcome;
  if (!read_json(fs::path(e.dir) / "outcome.json", &outcome)) return false;
  if (outcome.value("settings", std::string()) != settings) return false;
  int code = outcome.value("exit_code", -1);
  if (code == 3) return true;  // refused or invalid: deterministic, running again gives the same
  return (code == 0 || code == 1) && !find_run(e.dir).empty();
}

void write_gallery_outcome(const GalleryEntry& e, int exit_code, const std::string& tail, const std::string& settings) {
  json j = {{"instruction", e.instruction}, {"exit_code", exit_code}, {"settings", settings}, {"output_tail", tail}};
  project::write_file_atomic((fs::path(e.dir) / "outcome.json").string(), j.dump(2) + "\n");
}

GallerySummary write_gallery_page(const std::string& out_dir, const std::vector<GalleryEntry>& entries,
                                  const std::string& solver) {
  GallerySummary sum;
  sum.total = static_cast<int>(entries.size());
  std::vector<Row> rows;
  for (const auto& e : entries) {
    rows.push_back(read_row(e));
    sum.passed += rows.back().passed ? 1 : 0;
    std::string st = rows.back().j.value("status", std::string());
    sum.ran += st == "pass" || st == "fail" ? 1 : 0;
  }
  fs::path out(out_dir);
  // gallery.json
  json j = {{"solver", solver}, {"total", sum.total}, {"passed", sum.passed}, {"ran", sum.ran}, {"entries", json::array()}};
  for (const auto& r : rows) j["entries"].push_back(r.j);
  sum.json_path = (out / "gallery.json").string();
  project::write_file_atomic(sum.json_path, j.dump(2) + "\n");

  // gallery.png: each contact sheet, captioned with its verdict.
  sum.png_path = (out / "gallery.png").string();
  try {
    std::vector<render::SheetCell> cells;
    for (const auto& r : rows) {
      reward::Image img;
      if (!r.sheet.empty()) img = shrink(render::read_png(r.sheet), 480);
      else img = {480, 300, std::vector<uint8_t>(480 * 300 * 3, 40)};
      std::string verdict = r.j.value("status", std::string());
      for (auto& c : verdict) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      std::string fails;
      for (const auto& reason : r.j.value("reasons", json::array())) {
        std::string s = reason.get<std::string>();
        fails += (fails.empty() ? " (" : ", ") + s.substr(0, s.find(':'));
      }
      if (!fails.empty()) fails += ")";
      char idx[8];
      std::snprintf(idx, sizeof idx, "%02d ", r.j.value("index", 0));
      // Verdict first: a long caption is cut at its end.
      cells.push_back({img, idx + verdict + fails + " " + r.j.value("instruction", std::string())});
    }
    render::write_png(sum.png_path, render::contact_sheet(cells, std::min<int>(4, static_cast<int>(cells.size())),
                                                          "grove gallery (" + solver + "): " + std::to_string(sum.passed) +
                                                              "/" + std::to_string(sum.total) + " pass"));
  } catch (const std::exception& e) {
    sum.png_error = e.what();
    sum.png_path.clear();
  }

  // gallery.md
  std::ostringstream md;
  md << "# Gallery (" << solver << ")\n\n"
     << sum.passed << " of " << sum.total << " instructions pass both their skill checks and the no-fall check ("
     << sum.ran << " ran).\n\n";
  if (!sum.png_path.empty()) md << "![overview](gallery.png)\n\n";
  md << "| # | instruction | skill checks | no-fall | figures | reasons for failure |\n|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    const json& e = r.j;
    std::string checks;
    for (const auto& c : e.value("checks", json::array()))
      checks += (checks.empty() ? "" : ", ") + c.value("name", std::string()) + " " + (c.value("passed", false) ? "PASS" : "FAIL");
    std::string nofall = e.contains("no_fall") && e.at("no_fall").is_object()
                             ? (e.at("no_fall").value("passed", false) ? "PASS" : "FAIL")
                             : (e.value("status", std::string()) == "pass" || e.value("status", std::string()) == "fail" ? "n/a (goes down)" : "");
    std::string reasons;
    for (const auto& s : e.value("reasons", json::array())) reasons += (reasons.empty() ? "" : "; ") + s.get<std::string>();
    std::string status = e.value("status", std::string());
    std::string name = e.value("instruction", std::string());
    if (e.contains("run_dir")) name = "[" + name + "](" + e.at("run_dir").get<std::string>() + "/report.md)";
    md << "| " << e.value("index", 0) << " | " << cell(name) << (status == "pass" ? " ✓" : "") << " | " << cell(checks)
       << " | " << nofall << " | " << cell(figures_text(e.value("naturalness", json(nullptr)))) << " | " << cell(reasons)
       << " |\n";
  }
  md << "\nFigures (engine/eval/naturalness.h): foot slide while in contact, stance width over hip width, share of "
        "frames x dofs within 5 deg of a joint limit, mean jerk (m/s^3), left/right symmetry error for symmetric "
        "instructions, upright-assist torque over body weight x standing height.\n";
  if (!sum.png_error.empty()) md << "\nOverview image not written: " << sum.png_error << "\n";
  sum.markdown_path = (out / "gallery.md").string();
  project::write_file_atomic(sum.markdown_path, md.str());
  return sum;
}

}  // namespace grove::cli
