// Trajectory CSV: body states over time, one row per recorded step.
//
// Format (text, UTF-8, '\n' line ends, '.' decimal point):
//   line 1 (optional comment): "# grove states v1"
//   header: step,time,<b>_px,<b>_py,<b>_pz,<b>_qx,<b>_qy,<b>_qz,<b>_qw,<b>_vx,<b>_vy,<b>_vz,
//           <b>_wx,<b>_wy,<b>_wz   for every body <b> in model order
//   rows:   integer step, time in seconds, then kBodyStateWidth numbers per body (the World's
//           [bodies x kBodyStateWidth] body-state layout: pos, quat xyzw, linear and angular velocity).
// Other lines starting with '#' are comments. Values are written with 9 significant digits
// (float round-trip). The reader rejects anything else with "file:line:column: message"
// (column = 1-based field number, with the header name of the field).
#pragma once

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>
#include "engine/model/body_state.h"

namespace grove::sim {

struct StateCsvError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct StateTrajectory {
  std::vector<std::string> body_names;
  std::vector<int64_t> steps;
  std::vector<double> times;
  std::vector<float> states;  // [frames, bodies, kBodyStateWidth]
  int frames() const { return (int)steps.size(); }
  int bodies() const { return (int)body_names.size(); }
};

class StateCsvWriter {
 public:
  // Throws StateCsvError when the file cannot be created.
  StateCsvWriter(const std::string& path, const std::vector<std::string>& body_names);
  // `states` holds bodies x kBodyStateWidth floats.
  void write(int64_t step, double time, const float* states);
  void close();  // flushes; throws StateCsvError on a write error

 private:
  std::string path_;
  std::ofstream out_;
  size_t bodies_ = 0;
};

StateTrajectory read_state_csv(const std::string& path);
StateTrajectory parse_state_csv(const std::string& text, const std::string& name);

}  // namespace grove::sim
