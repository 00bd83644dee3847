#include "engine/learn/tensorboard_writer.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "engine/learn/checkpoint.h"  // read_file_bytes

namespace grove::learn {
namespace {

// CRC-32C (Castagnoli), reflected polynomial 0x82F63B78, table-driven.
struct Crc32cTable {
  uint32_t t[256];
  Crc32cTable() {
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
      t[i] = c;
    }
  }
};
const Crc32cTable& table() {
  static const Crc32cTable tab;
  return tab;
}

void put_varint(std::string& s, uint64_t v) {
  while (v >= 0x80) {
    s += static_cast<char>((v & 0x7f) | 0x80);
    v >>= 7;
  }
  s += static_cast<char>(v);
}
void put_tag(std::string& s, int field, int wire) { put_varint(s, (static_cast<uint64_t>(field) << 3) | wire); }
void put_fixed(std::string& s, const void* p, size_t n) { s.append(static_cast<const char*>(p), n); }  // little endian host
void put_bytes(std::string& s, int field, const std::string& b) {
  put_tag(s, field, 2);
  put_varint(s, b.size());
  s += b;
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string event_header(double wall_time, int64_t step) {
  std::string e;
  put_tag(e, 1, 1);
  put_fixed(e, &wall_time, 8);
  put_tag(e, 2, 0);
  put_varint(e, static_cast<uint64_t>(step));
  return e;
}

// Minimal protobuf reader over a byte range.
struct Reader {
  const unsigned char* p;
  const unsigned char* end;
  bool done() const { return p >= end; }
  uint64_t varint() {
    uint64_t v = 0;
    int shift = 0;
    while (p < end) {
      unsigned char b = *p++;
      v |= static_cast<uint64_t>(b & 0x7f) << shift;
      if (!(b & 0x80)) return v;
      shift += 7;
      if (shift > 63) break;
    }
    throw std::runtime_error("bad varint");
  }
  void need(size_t n) {
    if (static_cast<size_t>(end - p) < n) throw std::runtime_error("truncated field");
  }
  std::string bytes() {
    uint64_t n = varint();
    need(n);
    std::string s(reinterpret_cast<const char*>(p), n);
    p += n;
    return s;
  }
  void skip(int wire) {
    if (wire == 0) varint();
    else if (wire == 1) { need(8); p += 8; }
    else if (wire == 2) bytes();
    else if (wire == 5) { need(4); p += 4; }
    else throw std::runtime_error("unsupported wire type");
  }
};

}  // namespace

uint32_t crc32c(const void* data, size_t size) {
  const auto& t = table().t;
  uint32_t c = 0xFFFFFFFFu;
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) c = t[(c ^ p[i]) & 0xff] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

uint32_t masked_crc32c(const void* data, size_t size) {
  const uint32_t c = crc32c(data, size);
  return ((c >> 15) | (c << 17)) + 0xa282ead8u;
}

TensorBoardWriter::TensorBoardWriter(const std::string& dir) {
  std::filesystem::create_directories(dir);
  char host[256] = "localhost";
  ::gethostname(host, sizeof host - 1);
  const double t = now_seconds();
  // Several writers in one second (tests, resumes) must not share a file.
  std::string base = (std::filesystem::path(dir) / ("events.out.tfevents." + std::to_string(static_cast<int64_t>(t)) + "." + host)).string();
  path_ = base;
  for (int k = 1; std::filesystem::exists(path_); ++k) path_ = base + "." + std::to_string(k);
  file_ = std::fopen(path_.c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot create TensorBoard event file " + path_);
  std::string e = event_header(t, 0);
  put_bytes(e, 3, "brain.Event:2");
  write_record(e);
  flush();
}

TensorBoardWriter::~TensorBoardWriter() {
  if (file_) std::fclose(file_);
}

void TensorBoardWriter::write_record(const std::string& data) {
  const uint64_t len = data.size();
  const uint32_t len_crc = masked_crc32c(&len, 8);
  const uint32_t data_crc = masked_crc32c(data.data(), data.size());
  std::fwrite(&len, 8, 1, file_);
  std::fwrite(&len_crc, 4, 1, file_);
  std::fwrite(data.data(), 1, data.size(), file_);
  std::fwrite(&data_crc, 4, 1, file_);
}

void TensorBoardWriter::add_scalars(int64_t step, const std::vector<std::pair<std::string, double>>& scalars,
                                    double wall_time) {
  std::string summary;
  for (const auto& [tag, value] : scalars) {
    if (!std::isfinite(value)) continue;
    std::string v;
    put_bytes(v, 1, tag);
    const float f = static_cast<float>(value);
    put_tag(v, 2, 5);
    put_fixed(v, &f, 4);
    put_bytes(summary, 1, v);
  }
  std::string e = event_header(wall_time >= 0 ? wall_time : now_seconds(), step);
  put_bytes(e, 5, summary);
  write_record(e);
  flush();
}

void TensorBoardWriter::flush() {
  if (file_) std::fflush(file_);
}

std::vector<DecodedEvent> read_event_file(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  std::vector<DecodedEvent> out;
  size_t pos = 0;
  int index = 0;
  auto fail = [&](const std::string& what) {
    return std::runtime_error("event file " + path + ", record " + std::to_string(index) + ": " + what);
  };
  while (pos < bytes.size()) {
    if (bytes.size() - pos < 12) throw fail("truncated record header");
    uint64_t len;
    uint32_t len_crc, data_crc;
    std::memcpy(&len, bytes.data() + pos, 8);
    std::memcpy(&len_crc, bytes.data() + pos + 8, 4);
    if (masked_crc32c(&len, 8) != len_crc) throw fail("length CRC mismatch");
    if (bytes.size() - pos - 12 < len + 4) throw fail("truncated record data");
    const char* data = bytes.data() + pos + 12;
    std::memcpy(&data_crc, data + len, 4);
    if (masked_crc32c(data, len) != data_crc) throw fail("data CRC mismatch");
    pos += 12 + len + 4;

    DecodedEvent ev;
    try {
      Reader r{reinterpret_cast<const unsigned char*>(data), reinterpret_cast<const unsigned char*>(data) + len};
      while (!r.done()) {
        const uint64_t key = r.varint();
        const int field = static_cast<int>(key >> 3), wire = static_cast<int>(key & 7);
        if (field == 1 && wire == 1) {
          r.need(8);
          std::memcpy(&ev.wall_time, r.p, 8);
          r.p += 8;
        } else if (field == 2 && wire == 0) {
          ev.step = static_cast<int64_t>(r.varint());
        } else if (field == 3 && wire == 2) {
          ev.file_version = r.bytes();
        } else if (field == 5 && wire == 2) {
          const std::string s = r.bytes();
          Reader rs{reinterpret_cast<const unsigned char*>(s.data()), reinterpret_cast<const unsigned char*>(s.data()) + s.size()};
          while (!rs.done()) {
            const uint64_t k2 = rs.varint();
            if ((k2 >> 3) != 1 || (k2 & 7) != 2) {
              rs.skip(static_cast<int>(k2 & 7));
              continue;
            }
            const std::string vb = rs.bytes();
            Reader rv{reinterpret_cast<const unsigned char*>(vb.data()), reinterpret_cast<const unsigned char*>(vb.data()) + vb.size()};
            std::string tag;
            float value = NAN;
            while (!rv.done()) {
              const uint64_t k3 = rv.varint();
              if ((k3 >> 3) == 1 && (k3 & 7) == 2) tag = rv.bytes();
              else if ((k3 >> 3) == 2 && (k3 & 7) == 5) {
                rv.need(4);
                std::memcpy(&value, rv.p, 4);
                rv.p += 4;
              } else rv.skip(static_cast<int>(k3 & 7));
            }
            ev.scalars.emplace_back(tag, value);
          }
        } else {
          r.skip(wire);
        }
      }
    } catch (const std::runtime_error& e) {
      throw fail(std::string("malformed Event: ") + e.what());
    }
    out.push_back(std::move(ev));
    ++index;
  }
  return out;
}

}  // namespace grove::learn
