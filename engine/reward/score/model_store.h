// ModelStore: model weights that cannot ship with Grove, installed by the user
// (`grove models install NAME --from FILE|URL`) and verified by SHA-256.
//
// Location: $GROVE_DATA_DIR/models, else $XDG_DATA_HOME/grove/models, else
// ~/.local/share/grove/models. The folder holds the model files and index.json
// ({name: {file, sha256, size, source}}). Promises:
//   - install() never leaves a partial file under a model's name: data goes to a
//     temporary file in the same folder, is checked (size, SHA-256), then renamed;
//   - a wrong, truncated or aborted download is refused with a message that says
//     which check failed (expected vs actual checksum and size);
//   - resolve() re-checks the checksum of what it hands out (a flipped byte in a
//     torch checkpoint would otherwise load silently).
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace grove::reward::score {

struct KnownModel {
  std::string name;         // store name, e.g. "clip-vit-b32"
  std::string file_name;    // file name inside the store
  std::string sha256;       // lower-case hex
  int64_t size = 0;         // bytes
  std::string url;          // official download location
  std::string description;
};

// The official models the store knows checksums for (CLIP ViT-B/32, BPE vocab).
const std::vector<KnownModel>& known_models();
const KnownModel* find_known_model(const std::string& name);

// $GROVE_DATA_DIR | $XDG_DATA_HOME/grove | ~/.local/share/grove
std::string default_data_dir();
std::string default_models_dir();  // default_data_dir() + "/models"

std::string sha256_hex(const void* data, size_t size);
std::string sha256_file(const std::string& path);  // throws when unreadable

// A model is missing or failed verification; what() names the install command.
struct ModelUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct StoreEntry {
  std::string name;
  std::string path;      // absolute path of the installed file
  std::string sha256;
  int64_t size = 0;
  std::string source;    // where it was installed from
};

struct VerifyResult {
  std::string name;
  bool ok = false;
  std::string message;   // "ok" or what is wrong
};

struct InstallOptions {
  std::string sha256;          // expected checksum; empty: known table, else FILE.json's "sha256"
  double timeout_s = 60.0;     // per network read; also the grace before the stall rule (http_fetch.h)
  double deadline_s = 3600.0;  // the whole download
  // Progress (bytes so far, total or -1); return false to abort.
  std::function<bool(int64_t, int64_t)> progress;
};

class ModelStore {
 public:
  explicit ModelStore(std::string dir = default_models_dir());
  const std::string& dir() const { return dir_; }

  // from: a local file path or an http(s):// URL; empty = the known model's URL.
  // Throws std::runtime_error with a clear message on any failure (nothing installed).
  StoreEntry install(const std::string& name, const std::string& from, const InstallOptions& options = {});
  std::vector<StoreEntry> list() const;
  // Recomputes every installed file's checksum.
  std::vector<VerifyResult> verify() const;
  bool installed(const std::string& name) const;
  // name_or_path: an existing file path is returned as is; otherwise the store
  // entry's path after a checksum check. Throws ModelUnavailable naming
  // `grove models install NAME ...` when missing or corrupt.
  std::string resolve(const std::string& name_or_path, bool verify_checksum = true) const;
  bool remove(const std::string& name);

 private:
  std::string dir_;
};

// The command line that installs `name` (used in ModelUnavailable messages).
std::string install_hint(const std::string& name);

}  // namespace grove::reward::score
