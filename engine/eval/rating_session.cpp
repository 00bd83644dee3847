#include "engine/eval/rating_session.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

#include "engine/eval/matrix_score.h"

namespace grove::eval {

std::vector<RatingItem> read_rating_items(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read rating items '" + path + "'");
  std::vector<RatingItem> items;
  std::string line;
  int line_no = 0;
  bool header = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f = split_csv_line(line);
    if (header) {
      header = false;
      if (f.size() < 2 || f[0] != "clip" || f[1] != "instruction")
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": header must be clip,instruction[,method]");
      continue;
    }
    if (f.size() < 2) throw std::runtime_error(path + ":" + std::to_string(line_no) + ": expected clip,instruction[,method]");
    items.push_back({f[0], f[1], f.size() > 2 ? f[2] : ""});
  }
  if (items.empty()) throw std::runtime_error("no rating items in '" + path + "'");
  return items;
}

std::vector<PlannedItem> plan_rating_session(size_t n, uint64_t seed, const std::string& rater, int repeats) {
  std::vector<PlannedItem> plan;
  if (n == 0) return plan;
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32),
                    static_cast<uint32_t>(std::hash<std::string>{}(rater))};
  std::mt19937_64 rng(seq);
  std::vector<int> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
  std::shuffle(order.begin(), order.end(), rng);
  for (int i : order) plan.push_back({i, false});
  // Repeats: chosen items inserted again at a later, non-adjacent position.
  repeats = std::clamp(repeats, 0, static_cast<int>(n));
  std::vector<int> chosen(order.begin(), order.begin() + repeats);
  for (int item : chosen) {
    size_t first = 0;
    while (plan[first].item != item || plan[first].repeat) ++first;
    size_t lo = first + 2;  // not immediately after
    size_t hi = plan.size();
    size_t pos = lo >= hi ? plan.size() : lo + rng() % (hi - lo + 1);
    plan.insert(plan.begin() + std::min(pos, plan.size()), PlannedItem{item, true});
  }
  return plan;
}

namespace {

// Reads one 0-10 rating; returns -1 on quit, -2 on giving up.
int ask(std::istream& in, std::ostream& out, const char* label) {
  for (int attempt = 0; attempt < 5; ++attempt) {
    out << "  " << label << " (0-10, q to quit): " << std::flush;
    std::string line;
    if (!std::getline(in, line)) return -1;
    line.erase(0, line.find_first_not_of(" \t"));
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if (line == "q" || line == "quit") return -1;
    try {
      size_t used = 0;
      int v = std::stoi(line, &used);
      if (used == line.size() && v >= 0 && v <= 10) return v;
    } catch (const std::exception&) {
    }
    out << "  please answer with a whole number from 0 to 10\n";
  }
  return -2;
}

}  // namespace

std::vector<RatingRecord> run_terminal_session(const std::vector<RatingItem>& items,
                                               const std::vector<PlannedItem>& plan, const std::string& rater,
                                               std::istream& in, std::ostream& out) {
  std::vector<RatingRecord> records;
  out << "Rating session for " << rater << ": " << plan.size() << " clips. Rate each on three criteria, 0-10:\n"
      << "  task completion    - how faithfully the motion embodies the instruction\n"
      << "  motion naturalness - smooth, continuous, anatomically plausible movement\n"
      << "  physics            - no floating, ground penetration or impossible joints\n";
  for (size_t k = 0; k < plan.size(); ++k) {
    const RatingItem& it = items.at(plan[k].item);
    out << "\n[" << (k + 1) << "/" << plan.size() << "] clip: " << it.clip << "\n  instruction: \"" << it.instruction
        << "\"\n";
    RatingRecord r;
    r.rater = rater;
    r.order = static_cast<int>(k + 1);
    r.item = plan[k].item;
    r.what = it;
    r.repeat = plan[k].repeat;
    int v[3];
    const char* labels[3] = {"task completion", "motion naturalness", "physics"};
    for (int c = 0; c < 3; ++c) {
      v[c] = ask(in, out, labels[c]);
      if (v[c] < 0) {
        out << (v[c] == -1 ? "\nsession ended early: " : "\ntoo many invalid answers; session stopped: ")
            << records.size() << " clips rated\n";
        return records;
      }
    }
    r.task = v[0];
    r.naturalness = v[1];
    r.physics = v[2];
    records.push_back(r);
  }
  out << "\nthank you: " << records.size() << " clips rated\n";
  return records;
}

void append_ratings_csv(const std::string& path, const std::vector<RatingRecord>& records) {
  bool fresh = !std::filesystem::exists(path) || std::filesystem::file_size(path) == 0;
  std::ofstream out(path, std::ios::app);
  if (!out) throw std::runtime_error("cannot write ratings '" + path + "'");
  if (fresh) out << "rater,order,item,clip,instruction,method,repeat,task,naturalness,physics\n";
  for (const RatingRecord& r : records)
    out << csv_field(r.rater) << "," << r.order << "," << r.item << "," << csv_field(r.what.clip) << ","
        << csv_field(r.what.instruction) << "," << csv_field(r.what.method) << "," << (r.repeat ? 1 : 0) << ","
        << r.task << "," << r.naturalness << "," << r.physics << "\n";
}

std::vector<RatingRecord> read_ratings_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read ratings '" + path + "'");
  std::vector<RatingRecord> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    if (++line_no == 1 || line.empty()) continue;
    std::vector<std::string> f = split_csv_line(line);
    if (f.size() != 10) throw std::runtime_error(path + ":" + std::to_string(line_no) + ": expected 10 fields");
    RatingRecord r;
    try {
      r.rater = f[0];
      r.order = std::stoi(f[1]);
      r.item = std::stoi(f[2]);
      r.what = {f[3], f[4], f[5]};
      r.repeat = f[6] == "1";
      r.task = std::stoi(f[7]);
      r.naturalness = std::stoi(f[8]);
      r.physics = std::stoi(f[9]);
    } catch (const std::exception&) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": malformed rating");
    }
    out.push_back(r);
  }
  return out;
}

RatingSummary summarize_ratings(const std::vector<RatingRecord>& records) {
  RatingSummary s;
  std::map<std::string, std::vector<const RatingRecord*>> by_method;
  std::vector<std::string> method_order, rater_order;
  for (const RatingRecord& r : records) {
    if (!r.repeat) {
      if (!by_method.count(r.what.method)) method_order.push_back(r.what.method);
      by_method[r.what.method].push_back(&r);
    }
    if (std::find(rater_order.begin(), rater_order.end(), r.rater) == rater_order.end()) rater_order.push_back(r.rater);
  }
  auto stats = [](const std::vector<const RatingRecord*>& v, int RatingRecord::*field) {
    CriterionStats c;
    c.n = static_cast<int>(v.size());
    if (v.empty()) return c;
    for (auto* r : v) c.mean += r->*field;
    c.mean /= c.n;
    for (auto* r : v) c.sd += (r->*field - c.mean) * (r->*field - c.mean);
    c.sd = c.n > 1 ? std::sqrt(c.sd / (c.n - 1)) : 0.0;
    return c;
  };
  for (const std::string& m : method_order) {
    MethodSummary ms;
    ms.method = m;
    ms.task = stats(by_method[m], &RatingRecord::task);
    ms.naturalness = stats(by_method[m], &RatingRecord::naturalness);
    ms.physics = stats(by_method[m], &RatingRecord::physics);
    s.methods.push_back(ms);
  }
  for (const std::string& who : rater_order) {
    RaterSummary rs;
    rs.rater = who;
    std::map<int, const RatingRecord*> first;
    double diff = 0;
    for (const RatingRecord& r : records) {
      if (r.rater != who) continue;
      if (!r.repeat) {
        ++rs.rated;
        first[r.item] = &r;
      }
    }
    for (const RatingRecord& r : records) {
      if (r.rater != who || !r.repeat || !first.count(r.item)) continue;
      const RatingRecord* f = first[r.item];
      diff += std::abs(r.task - f->task) + std::abs(r.naturalness - f->naturalness) + std::abs(r.physics - f->physics);
      ++rs.repeated_pairs;
    }
    if (rs.repeated_pairs > 0) {
      rs.mean_abs_diff = diff / (3.0 * rs.repeated_pairs);
      rs.consistency = 1.0 - rs.mean_abs_diff / 10.0;
    }
    s.raters.push_back(rs);
  }
  return s;
}

void write_rating_summary(std::ostream& out, const RatingSummary& s) {
  out << std::fixed << std::setprecision(2);
  out << "method,n,task_mean,task_sd,naturalness_mean,naturalness_sd,physics_mean,physics_sd\n";
  for (const MethodSummary& m : s.methods)
    out << csv_field(m.method.empty() ? "-" : m.method) << "," << m.task.n << "," << m.task.mean << "," << m.task.sd
        << "," << m.naturalness.mean << "," << m.naturalness.sd << "," << m.physics.mean << "," << m.physics.sd << "\n";
  out << "\nrater,rated,repeated_pairs,mean_abs_diff,consistency\n";
  for (const RaterSummary& r : s.raters)
    out << csv_field(r.rater) << "," << r.rated << "," << r.repeated_pairs << "," << r.mean_abs_diff << ","
        << r.consistency << "\n";
}

}  // namespace grove::eval
