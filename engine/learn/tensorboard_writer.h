// TensorBoardWriter: scalar summaries in TensorBoard's event-file format, encoded
// by hand (no protobuf dependency), readable by TensorBoard and W&B sync.
//
// File: <dir>/events.out.tfevents.<unix seconds>.<hostname>; a sequence of
// TFRecords (uint64 length, masked CRC32C of the length, data, masked CRC32C of
// the data; mask(c) = ((c >> 15) | (c << 17)) + 0xa282ead8), each holding one
// Event protobuf: wall_time (1, double), step (2, int64), file_version (3,
// string; the first record says "brain.Event:2"), summary (5) with repeated
// Summary.Value (1) {tag (1, string), simple_value (2, float)}.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace grove::learn {

uint32_t crc32c(const void* data, size_t size);
uint32_t masked_crc32c(const void* data, size_t size);

class TensorBoardWriter {
 public:
  // Creates dir if needed and opens a new event file there.
  explicit TensorBoardWriter(const std::string& dir);
  ~TensorBoardWriter();
  TensorBoardWriter(const TensorBoardWriter&) = delete;
  TensorBoardWriter& operator=(const TensorBoardWriter&) = delete;

  // One Event holding all the scalars of this step. Non-finite values are skipped.
  void add_scalars(int64_t step, const std::vector<std::pair<std::string, double>>& scalars,
                   double wall_time = -1);
  void flush();
  const std::string& path() const { return path_; }

 private:
  void write_record(const std::string& data);
  std::string path_;
  FILE* file_ = nullptr;
};

// Decoding, for tests and tools: every record's CRCs are checked (throws
// std::runtime_error naming the file and record index on a mismatch).
struct DecodedEvent {
  double wall_time = 0;
  int64_t step = 0;
  std::string file_version;
  std::vector<std::pair<std::string, float>> scalars;
};
std::vector<DecodedEvent> read_event_file(const std::string& path);

}  // namespace grove::learn
