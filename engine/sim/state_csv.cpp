#include "engine/sim/state_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "engine/model/body_state.h"
#include "engine/model/input_file.h"

namespace grove::sim {

namespace {

const char* kSuffix[model::kBodyStateWidth] = {"px", "py", "pz", "qx", "qy", "qz", "qw", "vx", "vy", "vz", "wx", "wy", "wz"};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

[[noreturn]] void fail(const std::string& name, int line, int column, const std::string& msg) {
  std::string where = name + ":" + std::to_string(line);
  if (column > 0) where += ":" + std::to_string(column);
  throw StateCsvError(where + ": " + model::quote_for_message(msg, 300));  // fields quoted in msg are untrusted
}

}  // namespace

StateCsvWriter::StateCsvWriter(const std::string& path, const std::vector<std::string>& body_names)
    : path_(path), out_(path), bodies_(body_names.size()) {
  if (!out_) throw StateCsvError(path + ": cannot create the file");
  out_ << "# grove states v1\nstep,time";
  for (const std::string& b : body_names)
    for (const char* s : kSuffix) out_ << ',' << b << '_' << s;
  out_ << '\n';
}

void StateCsvWriter::write(int64_t step, double time, const float* states) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%lld,%.9g", (long long)step, time);
  out_ << buf;
  for (size_t k = 0; k < bodies_ * model::kBodyStateWidth; ++k) {
    float v = std::isfinite(states[k]) ? states[k] : 0.0f;
    std::snprintf(buf, sizeof buf, ",%.9g", (double)v);
    out_ << buf;
  }
  out_ << '\n';
}

void StateCsvWriter::close() {
  out_.flush();
  if (!out_) throw StateCsvError(path_ + ": write failed");
  out_.close();
}

StateTrajectory parse_state_csv(const std::string& text, const std::string& name) {
  StateTrajectory t;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f = split(line);
    if (header.empty()) {
      header = f;
      if (f.size() < 2 || f[0] != "step" || f[1] != "time")
        fail(name, lineno, 1, "the header must start with 'step,time'");
      if ((f.size() - 2) % model::kBodyStateWidth != 0)
        fail(name, lineno, 0, "the header has " + std::to_string(f.size() - 2) +
                                  " state columns, not a multiple of " + std::to_string(model::kBodyStateWidth));
      for (size_t b = 0; b < (f.size() - 2) / model::kBodyStateWidth; ++b) {
        const std::string& first = f[2 + b * model::kBodyStateWidth];
        const std::string suffix = "_px";
        if (first.size() <= suffix.size() || first.compare(first.size() - 3, 3, suffix) != 0)
          fail(name, lineno, (int)(3 + b * model::kBodyStateWidth), "expected a '<body>_px' column, found '" + first + "'");
        std::string body = first.substr(0, first.size() - 3);
        for (int k = 0; k < model::kBodyStateWidth; ++k) {
          const std::string want = body + "_" + kSuffix[k];
          if (f[2 + b * model::kBodyStateWidth + k] != want)
            fail(name, lineno, (int)(3 + b * model::kBodyStateWidth + k), "expected column '" + want + "', found '" +
                                                          f[2 + b * model::kBodyStateWidth + k] + "'");
        }
        t.body_names.push_back(body);
      }
      continue;
    }
    if (f.size() != header.size())
      fail(name, lineno, 0, "expected " + std::to_string(header.size()) + " fields, found " +
                                std::to_string(f.size()));
    for (size_t c = 0; c < f.size(); ++c) {
      const std::string& s = f[c];
      const char* p = s.c_str();
      char* end = nullptr;
      errno = 0;
      if (c == 0) {
        long long v = std::strtoll(p, &end, 10);
        if (s.empty() || *end != '\0' || errno == ERANGE)
          fail(name, lineno, 1, "step: '" + s + "' is not an integer");
        t.steps.push_back(v);
        continue;
      }
      double v = std::strtod(p, &end);
      if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        fail(name, lineno, (int)c + 1, header[c] + ": '" + s + "' is not a finite number");
      if (c == 1) t.times.push_back(v);
      else t.states.push_back((float)v);
    }
  }
  if (header.empty()) fail(name, lineno, 0, "no header line (expected 'step,time,...')");
  return t;
}

StateTrajectory read_state_csv(const std::string& path) {
  std::string text;
  try {
    text = model::read_input_file(path, model::kMaxDataFileBytes, "states file");
  } catch (const model::InputFileError& e) {
    throw StateCsvError(e.what());
  }
  return parse_state_csv(text, path);
}

}  // namespace grove::sim
