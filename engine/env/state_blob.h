// StateWriter / StateReader: the little binary format of Env and VecEnv save_state()
// blobs. Little-endian fixed-width integers, IEEE doubles/floats bit for bit (exact
// round trip), length-prefixed strings. Every blob starts with a tag and a version that
// the reader checks; a short, truncated or foreign blob throws std::runtime_error naming
// what was expected.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace grove::env {

class StateWriter {
 public:
  StateWriter(const std::string& tag, uint32_t version);
  void u32(uint32_t v);
  void u64(uint64_t v);
  void i64(int64_t v) { u64((uint64_t)v); }
  void f64(double v);
  void f32(float v);
  void str(const std::string& s);
  void f64s(const std::vector<double>& v);
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

class StateReader {
 public:
  // Checks the tag and version; `what` names the blob in error messages.
  StateReader(const std::string& bytes, const std::string& tag, uint32_t version, std::string what);
  uint32_t u32();
  uint64_t u64();
  int64_t i64() { return (int64_t)u64(); }
  double f64();
  float f32();
  std::string str();
  std::vector<double> f64s();
  // Throws unless every byte was read.
  void finish() const;
  // Throws std::runtime_error("<what>: <message>").
  [[noreturn]] void fail(const std::string& message) const;

 private:
  void need(size_t n, const char* field) const;
  const std::string& in_;
  size_t pos_ = 0;
  std::string what_;
};

}  // namespace grove::env
