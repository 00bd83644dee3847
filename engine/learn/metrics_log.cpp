#include "engine/learn/metrics_log.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace grove::learn {
namespace fs = std::filesystem;

namespace {
std::string num(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
// ordered_json keeps keys in insertion order, so a resumed run reads its columns back in the
// order they were first written and metrics.csv keeps its header.
nlohmann::ordered_json row_json(const MetricsRow& r) {
  nlohmann::ordered_json j = {{"iteration", r.iteration}, {"env_steps", r.env_steps}, {"wall_time", r.wall_time}};
  // JSON has no NaN: non-finite values are written as null.
  for (const auto& [k, v] : r.values) j[k] = std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
  return j;
}
}  // namespace

std::string MetricsLog::csv_path() const { return (fs::path(dir_) / "metrics.csv").string(); }
std::string MetricsLog::jsonl_path() const { return (fs::path(dir_) / "metrics.jsonl").string(); }

std::vector<MetricsRow> MetricsLog::read_jsonl(const std::string& path) {
  std::vector<MetricsRow> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    nlohmann::ordered_json j;
    try {
      j = nlohmann::ordered_json::parse(line);
    } catch (const std::exception&) {
      break;  // a torn last line after a crash: keep what precedes it
    }
    MetricsRow r;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() == "iteration") r.iteration = it.value().get<int64_t>();
      else if (it.key() == "env_steps") r.env_steps = it.value().get<int64_t>();
      else if (it.key() == "wall_time") r.wall_time = it.value().get<double>();
      else r.values.emplace_back(it.key(), it.value().is_number() ? it.value().get<double>() : NAN);
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

MetricsLog::MetricsLog(std::string run_dir, int64_t resume_after) : dir_(std::move(run_dir)) {
  fs::create_directories(dir_);
  if (resume_after >= 0 && fs::exists(jsonl_path())) {
    for (auto& r : read_jsonl(jsonl_path()))
      if (r.iteration <= resume_after) rows_.push_back(std::move(r));
  }
  for (const auto& r : rows_)
    for (const auto& kv : r.values)
      if (std::find(columns_.begin(), columns_.end(), kv.first) == columns_.end()) columns_.push_back(kv.first);
  std::ofstream j(jsonl_path(), std::ios::trunc);
  for (const auto& r : rows_) j << row_json(r).dump() << "\n";
  rewrite_csv();
}

void MetricsLog::rewrite_csv() {
  std::ofstream c(csv_path(), std::ios::trunc);
  c << "iteration,env_steps,wall_time";
  for (const auto& col : columns_) c << "," << csv_field(col);
  c << "\n";
  for (const auto& r : rows_) {
    c << r.iteration << "," << r.env_steps << "," << num(r.wall_time);
    for (const auto& col : columns_) {
      c << ",";
      for (const auto& kv : r.values)
        if (kv.first == col) {
          c << num(kv.second);
          break;
        }
    }
    c << "\n";
  }
}

void MetricsLog::append(const MetricsRow& row) {
  rows_.push_back(row);
  bool widened = false;
  for (const auto& kv : row.values)
    if (std::find(columns_.begin(), columns_.end(), kv.first) == columns_.end()) {
      columns_.push_back(kv.first);
      widened = true;
    }
  {
    std::ofstream j(jsonl_path(), std::ios::app);
    j << row_json(row).dump() << "\n";
  }
  if (widened) {
    rewrite_csv();
    return;
  }
  std::ofstream c(csv_path(), std::ios::app);
  c << row.iteration << "," << row.env_steps << "," << num(row.wall_time);
  for (const auto& col : columns_) {
    c << ",";
    for (const auto& kv : row.values)
      if (kv.first == col) {
        c << num(kv.second);
        break;
      }
  }
  c << "\n";
}

}  // namespace grove::learn
