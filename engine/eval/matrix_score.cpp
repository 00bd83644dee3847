#include "engine/eval/matrix_score.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

namespace grove::eval {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

SimilarityMatrix normalize_columns(const SimilarityMatrix& m) {
  SimilarityMatrix out = m;
  for (size_t c = 0; c < m.cols.size(); ++c) {
    double lo = INFINITY, hi = -INFINITY;
    for (size_t r = 0; r < m.rows.size(); ++r) {
      lo = std::min(lo, m.at(r, c));
      hi = std::max(hi, m.at(r, c));
    }
    for (size_t r = 0; r < m.rows.size(); ++r) out.at(r, c) = hi > lo ? (m.at(r, c) - lo) / (hi - lo) : 0.0;
  }
  return out;
}

double matrix_similarity(const SimilarityMatrix& a, const SimilarityMatrix& b) {
  if (a.values.size() != b.values.size() || a.cols.size() != b.cols.size())
    throw std::invalid_argument("matrix_similarity: shapes differ");
  double diff = 0, norm = 0;
  for (size_t i = 0; i < a.values.size(); ++i) {
    double d = a.values[i] - b.values[i];
    diff += d * d;
    norm += a.values[i] * a.values[i] + b.values[i] * b.values[i];
  }
  if (norm <= 0) return 1.0;
  return 1.0 - std::sqrt(diff) / std::sqrt(norm);
}

double matrix_score(const SimilarityMatrix& method, const SimilarityMatrix& gt) {
  // Reorder the method's matrix to the ground truth's row/column order.
  SimilarityMatrix m;
  m.rows = gt.rows;
  m.cols = gt.cols;
  m.values.assign(gt.values.size(), 0.0);
  std::map<std::string, size_t> ri, ci;
  for (size_t r = 0; r < method.rows.size(); ++r) ri[method.rows[r]] = r;
  for (size_t c = 0; c < method.cols.size(); ++c) ci[method.cols[c]] = c;
  for (size_t r = 0; r < gt.rows.size(); ++r) {
    auto rit = ri.find(gt.rows[r]);
    if (rit == ri.end()) throw std::runtime_error("method matrix has no pose '" + gt.rows[r] + "'");
    for (size_t c = 0; c < gt.cols.size(); ++c) {
      auto cit = ci.find(gt.cols[c]);
      if (cit == ci.end()) throw std::runtime_error("method matrix has no description '" + gt.cols[c] + "'");
      m.at(r, c) = method.at(rit->second, cit->second);
    }
  }
  return matrix_similarity(normalize_columns(m), normalize_columns(gt));
}

SimilarityMatrix read_matrix_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read matrix '" + path + "'");
  SimilarityMatrix m;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f = split_csv_line(line);
    if (m.cols.empty()) {
      if (f.size() < 2) throw std::runtime_error(path + ":" + std::to_string(line_no) + ": header needs pose + descriptions");
      m.cols.assign(f.begin() + 1, f.end());
      continue;
    }
    if (f.size() != m.cols.size() + 1)
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": expected " + std::to_string(m.cols.size() + 1) +
                               " fields, got " + std::to_string(f.size()));
    m.rows.push_back(f[0]);
    for (size_t k = 1; k < f.size(); ++k) {
      try {
        size_t used = 0;
        double v = std::stod(f[k], &used);
        if (!std::isfinite(v)) throw std::invalid_argument("not finite");
        m.values.push_back(v);
      } catch (const std::exception&) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": '" + f[k] + "' is not a number");
      }
    }
  }
  if (m.rows.empty()) throw std::runtime_error("matrix '" + path + "' has no rows");
  return m;
}

void write_matrix_csv(const std::string& path, const SimilarityMatrix& m) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << "pose";
  for (const auto& c : m.cols) out << "," << csv_field(c);
  out << "\n";
  out.precision(9);
  for (size_t r = 0; r < m.rows.size(); ++r) {
    out << csv_field(m.rows[r]);
    for (size_t c = 0; c < m.cols.size(); ++c) out << "," << m.at(r, c);
    out << "\n";
  }
}

SimilarityMatrix ground_truth_from_ratings(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read ratings '" + path + "'");
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  std::map<std::pair<std::string, std::string>, std::pair<double, int>> sums;
  SimilarityMatrix m;
  auto add_unique = [](std::vector<std::string>& v, const std::string& s) {
    if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
  };
  int ip = -1, id = -1, is = -1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<std::string> f = split_csv_line(line);
    if (header.empty()) {
      header = f;
      for (size_t k = 0; k < f.size(); ++k) {
        if (f[k] == "pose") ip = static_cast<int>(k);
        if (f[k] == "description") id = static_cast<int>(k);
        if (f[k] == "similarity") is = static_cast<int>(k);
      }
      if (ip < 0 || id < 0 || is < 0)
        throw std::runtime_error(path + ":1: needs columns pose, description, similarity");
      continue;
    }
    if (static_cast<int>(f.size()) <= std::max({ip, id, is}))
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": too few fields");
    double v;
    try {
      v = std::stod(f[is]);
    } catch (const std::exception&) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": similarity '" + f[is] + "' is not a number");
    }
    if (v < 0 || v > 1) throw std::runtime_error(path + ":" + std::to_string(line_no) + ": similarity must be in [0, 1]");
    add_unique(m.rows, f[ip]);
    add_unique(m.cols, f[id]);
    auto& s = sums[{f[ip], f[id]}];
    s.first += v;
    s.second += 1;
  }
  m.values.assign(m.rows.size() * m.cols.size(), 0.0);
  for (size_t r = 0; r < m.rows.size(); ++r)
    for (size_t c = 0; c < m.cols.size(); ++c) {
      auto it = sums.find({m.rows[r], m.cols[c]});
      if (it == sums.end())
        throw std::runtime_error(path + ": nobody rated pose '" + m.rows[r] + "' with '" + m.cols[c] + "'");
      m.at(r, c) = it->second.first / it->second.second;
    }
  return m;
}

}  // namespace grove::eval
