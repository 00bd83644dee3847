// MetricsLog: metrics.csv and metrics.jsonl in a run folder, one row per
// iteration with every value (episode return, each reward component, expert
// reward, assist, diagnostics...). When a new column appears (a swapped reward
// program brings new components) the CSV is rewritten with the wider header;
// the JSONL rows are appended as they come.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace grove::learn {

struct MetricsRow {
  int64_t iteration = 0;
  int64_t env_steps = 0;
  double wall_time = 0;  // seconds since the epoch
  std::vector<std::pair<std::string, double>> values;
};

class MetricsLog {
 public:
  // Opens (creating) run_dir/metrics.{csv,jsonl}. With resume_after >= 0 the
  // existing rows with iteration <= resume_after are kept and later ones dropped
  // (a resumed run re-writes them); otherwise the files start empty.
  explicit MetricsLog(std::string run_dir, int64_t resume_after = -1);
  void append(const MetricsRow& row);
  const std::vector<MetricsRow>& rows() const { return rows_; }
  std::string csv_path() const;
  std::string jsonl_path() const;

  // Parses a metrics.jsonl (for resume, reports and tests).
  static std::vector<MetricsRow> read_jsonl(const std::string& path);

 private:
  void rewrite_csv();
  std::string dir_;
  std::vector<std::string> columns_;  // value columns, first-seen order
  std::vector<MetricsRow> rows_;
};

}  // namespace grove::learn
