#include "engine/env/state_blob.h"

#include <cstring>
#include <stdexcept>

namespace grove::env {

namespace {
constexpr uint32_t kMagic = 0x53565247u;  // "GRVS"
}

StateWriter::StateWriter(const std::string& tag, uint32_t version) {
  u32(kMagic);
  str(tag);
  u32(version);
}

void StateWriter::u32(uint32_t v) {
  for (int k = 0; k < 4; ++k) out_.push_back((char)((v >> (8 * k)) & 0xff));
}

void StateWriter::u64(uint64_t v) {
  for (int k = 0; k < 8; ++k) out_.push_back((char)((v >> (8 * k)) & 0xff));
}

void StateWriter::f64(double v) {
  uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  u64(b);
}

void StateWriter::f32(float v) {
  uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  u32(b);
}

void StateWriter::str(const std::string& s) {
  u64(s.size());
  out_ += s;
}

void StateWriter::f64s(const std::vector<double>& v) {
  u64(v.size());
  for (double x : v) f64(x);
}

StateReader::StateReader(const std::string& bytes, const std::string& tag, uint32_t version,
                         std::string what)
    : in_(bytes), what_(std::move(what)) {
  if (in_.size() < 4) fail("empty or truncated state (" + std::to_string(in_.size()) + " bytes)");
  if (u32() != kMagic) fail("not a GROVE state blob (bad magic)");
  std::string t;
  try {
    t = str();
  } catch (const std::runtime_error&) {
    fail("not a GROVE state blob (bad header)");
  }
  if (t != tag) fail("expected a '" + tag + "' state, got a '" + t + "' state");
  uint32_t v = u32();
  if (v != version)
    fail("state version " + std::to_string(v) + " is not supported (expected " + std::to_string(version) + ")");
}

void StateReader::fail(const std::string& message) const {
  throw std::runtime_error(what_ + ": " + message);
}

void StateReader::need(size_t n, const char* field) const {
  if (in_.size() - pos_ < n)
    fail(std::string("truncated state: ") + field + " needs " + std::to_string(n) + " bytes at offset " +
         std::to_string(pos_) + ", " + std::to_string(in_.size() - pos_) + " left");
}

uint32_t StateReader::u32() {
  need(4, "u32");
  uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= (uint32_t)(unsigned char)in_[pos_ + k] << (8 * k);
  pos_ += 4;
  return v;
}

uint64_t StateReader::u64() {
  need(8, "u64");
  uint64_t v = 0;
  for (int k = 0; k < 8; ++k) v |= (uint64_t)(unsigned char)in_[pos_ + k] << (8 * k);
  pos_ += 8;
  return v;
}

double StateReader::f64() {
  uint64_t b = u64();
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

float StateReader::f32() {
  uint32_t b = u32();
  float v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

std::string StateReader::str() {
  uint64_t n = u64();
  need(n, "string");
  std::string s = in_.substr(pos_, n);
  pos_ += n;
  return s;
}

std::vector<double> StateReader::f64s() {
  uint64_t n = u64();
  if (n > (in_.size() - pos_) / 8)
    fail("truncated state: an array of " + std::to_string(n) + " doubles at offset " + std::to_string(pos_) +
         ", " + std::to_string(in_.size() - pos_) + " bytes left");
  std::vector<double> v(n);
  for (double& x : v) x = f64();
  return v;
}

void StateReader::finish() const {
  if (pos_ != in_.size())
    fail(std::to_string(in_.size() - pos_) + " unexpected bytes after the state");
}

}  // namespace grove::env
