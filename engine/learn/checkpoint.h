// Resume checkpoints on disk, safe against crashes and corruption.
//
// File format (one file per checkpoint, everything covered by a SHA-256):
//   line 1  "GROVECKPT 1"
//   line 2  manifest: one-line JSON {"format":"grove-checkpoint","version":1,
//           "payload_size":N,"payload_sha256":"..","sections":[{"name","offset",
//           "size","sha256"}...]}
//   line 3  SHA-256 hex of line 2 (so a flipped byte in the manifest is caught too)
//   payload N bytes: the sections back to back ("meta" is JSON text, the others
//           opaque: "algorithm" = Algorithm::save_state(), "reward_program", ...)
// The manifest travels inside the file rather than beside it: one rename makes a
// checkpoint and its checksums appear together, so no crash can leave them out of
// step. A flipped byte anywhere or a truncated file is rejected with a message
// naming the file and what failed.
//
// Folder layout (CheckpointStore): latest.ckpt, latest.prev.ckpt (the previous
// latest), best.ckpt. Writes go to a temp file in the same folder, are fsynced,
// renamed over the target, and the folder is fsynced.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace grove::learn {

struct Checkpoint {
  nlohmann::json meta = nlohmann::json::object();  // algorithm, config, counters, hashes...
  std::map<std::string, std::string> blobs;         // named opaque sections
};

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string encode_checkpoint(const Checkpoint& ckpt);
// `origin` names the file in error messages. Throws CheckpointError.
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& origin);

// tmp file + fsync + rename + fsync(dir). Throws std::runtime_error (with errno text).
void write_file_atomic(const std::string& path, const std::string& bytes);
std::string read_file_bytes(const std::string& path);  // throws std::runtime_error

// Reads and verifies one checkpoint file. Throws CheckpointError.
Checkpoint load_checkpoint_file(const std::string& path);

class CheckpointStore {
 public:
  // Creates the folder if needed and removes temp files left by a killed writer
  // (so: one writer per folder).
  explicit CheckpointStore(std::string dir);
  const std::string& dir() const { return dir_; }
  std::string latest_path() const;
  std::string previous_path() const;
  std::string best_path() const;

  // Writes latest.ckpt, keeping the old latest as latest.prev.ckpt. Returns the path.
  std::string save_latest(const Checkpoint& ckpt);
  std::string save_best(const Checkpoint& ckpt);

  struct Loaded {
    Checkpoint ckpt;
    std::string path;
    std::vector<std::string> rejected;  // one clear message per bad file skipped
  };
  // The newest good resume checkpoint: latest, then latest.prev, then best.
  // nullopt when none is usable (`rejected` messages are then in *why).
  std::optional<Loaded> load_latest(std::vector<std::string>* why = nullptr) const;
  std::optional<Loaded> load_best(std::vector<std::string>* why = nullptr) const;

 private:
  std::string dir_;
};

}  // namespace grove::learn
