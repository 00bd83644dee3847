#include "engine/learn/checkpoint.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/learn/sha256.h"

namespace grove::learn {
namespace fs = std::filesystem;

namespace {
constexpr const char* kMagic = "GROVECKPT 1";

std::string errno_text() { return std::strerror(errno); }

void fsync_path(const std::string& path, int flags) {
  int fd = ::open(path.c_str(), flags);
  if (fd < 0) return;  // best effort for directories on odd filesystems
  ::fsync(fd);
  ::close(fd);
}
}  // namespace

std::string encode_checkpoint(const Checkpoint& ckpt) {
  std::map<std::string, std::string> sections = ckpt.blobs;
  sections["meta"] = ckpt.meta.dump();
  std::string payload;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [name, data] : sections) {
    list.push_back({{"name", name}, {"offset", payload.size()}, {"size", data.size()}, {"sha256", sha256_hex(data)}});
    payload += data;
  }
  nlohmann::json manifest = {{"format", "grove-checkpoint"},
                             {"version", 1},
                             {"payload_size", payload.size()},
                             {"payload_sha256", sha256_hex(payload)},
                             {"sections", list}};
  const std::string line = manifest.dump();
  std::string out = std::string(kMagic) + "\n" + line + "\n" + sha256_hex(line) + "\n";
  out += payload;
  return out;
}

Checkpoint decode_checkpoint(const std::string& bytes, const std::string& origin) {
  auto fail = [&](const std::string& what) -> CheckpointError {
    return CheckpointError("checkpoint " + origin + " rejected: " + what);
  };
  const size_t l1 = bytes.find('\n');
  if (l1 == std::string::npos || bytes.compare(0, l1, kMagic) != 0)
    throw fail(bytes.empty() ? "the file is empty" : "not a Grove checkpoint (bad magic line)");
  const size_t l2 = bytes.find('\n', l1 + 1);
  if (l2 == std::string::npos) throw fail("the file is truncated inside the manifest");
  const size_t l3 = bytes.find('\n', l2 + 1);
  if (l3 == std::string::npos) throw fail("the file is truncated inside the manifest checksum");
  const std::string line = bytes.substr(l1 + 1, l2 - l1 - 1);
  const std::string line_hash = bytes.substr(l2 + 1, l3 - l2 - 1);
  if (sha256_hex(line) != line_hash) throw fail("manifest SHA-256 mismatch (the file is corrupt)");
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(line);
  } catch (const std::exception& e) {
    throw fail(std::string("manifest is not JSON: ") + e.what());
  }
  const size_t start = l3 + 1;
  const size_t have = bytes.size() - start;
  try {
    const size_t want = manifest.at("payload_size").get<size_t>();
    if (have < want)
      throw fail("the file is truncated: payload is " + std::to_string(have) + " bytes, the manifest says " +
                 std::to_string(want));
    if (have > want)
      throw fail("the file has " + std::to_string(have - want) + " unexpected trailing bytes");
    const std::string payload_hash = sha256_hex(bytes.data() + start, want);
    if (payload_hash != manifest.at("payload_sha256").get<std::string>())
      throw fail("payload SHA-256 mismatch (expected " + manifest.at("payload_sha256").get<std::string>() +
                 ", got " + payload_hash + "): the file is corrupt");
    Checkpoint ckpt;
    bool have_meta = false;
    for (const auto& s : manifest.at("sections")) {
      const std::string name = s.at("name").get<std::string>();
      const size_t off = s.at("offset").get<size_t>(), size = s.at("size").get<size_t>();
      if (off > want || size > want - off) throw fail("section '" + name + "' lies outside the payload");
      std::string data = bytes.substr(start + off, size);
      if (sha256_hex(data) != s.at("sha256").get<std::string>())
        throw fail("section '" + name + "' SHA-256 mismatch");
      if (name == "meta") {
        ckpt.meta = nlohmann::json::parse(data);
        have_meta = true;
      } else {
        ckpt.blobs[name] = std::move(data);
      }
    }
    if (!have_meta) throw fail("no 'meta' section");
    return ckpt;
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    throw fail(std::string("malformed manifest: ") + e.what());
  }
}

void write_file_atomic(const std::string& path, const std::string& bytes) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string tmp = (dir / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()))).string();
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot create " + tmp + ": " + errno_text());
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      std::string err = errno_text();
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error("cannot write " + tmp + ": " + err);
    }
    done += static_cast<size_t>(w);
  }
  if (::fsync(fd) != 0) {
    std::string err = errno_text();
    ::close(fd);
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot fsync " + tmp + ": " + err);
  }
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    std::string err = errno_text();
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + err);
  }
  fsync_path(dir.string(), O_RDONLY | O_DIRECTORY);
}

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Checkpoint load_checkpoint_file(const std::string& path) {
  std::string bytes;
  try {
    bytes = read_file_bytes(path);
  } catch (const std::exception& e) {
    throw CheckpointError("checkpoint " + path + " rejected: " + e.what());
  }
  return decode_checkpoint(bytes, path);
}

CheckpointStore::CheckpointStore(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create checkpoint folder " + dir_ + ": " + ec.message());
  // Temp files of a writer that was killed mid-write (one trainer per run folder).
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 1 && name[0] == '.' && name.find(".ckpt.tmp.") != std::string::npos) fs::remove(e.path(), ec);
  }
}

std::string CheckpointStore::latest_path() const { return (fs::path(dir_) / "latest.ckpt").string(); }
std::string CheckpointStore::previous_path() const { return (fs::path(dir_) / "latest.prev.ckpt").string(); }
std::string CheckpointStore::best_path() const { return (fs::path(dir_) / "best.ckpt").string(); }

std::string CheckpointStore::save_latest(const Checkpoint& ckpt) {
  const std::string bytes = encode_checkpoint(ckpt);
  const std::string latest = latest_path(), prev = previous_path();
  // Rotate only a latest that verifies: a corrupt latest must not push out a good prev.
  if (fs::exists(latest)) {
    bool good = true;
    try {
      load_checkpoint_file(latest);
    } catch (const CheckpointError&) {
      good = false;
    }
    if (good && ::rename(latest.c_str(), prev.c_str()) != 0)
      throw std::runtime_error("cannot rename " + latest + " to " + prev + ": " + errno_text());
  }
  // A crash between the rotation and this write leaves latest.prev: the loader falls back to it.
  write_file_atomic(latest, bytes);
  return latest;
}

std::string CheckpointStore::save_best(const Checkpoint& ckpt) {
  write_file_atomic(best_path(), encode_checkpoint(ckpt));
  return best_path();
}

namespace {
std::optional<CheckpointStore::Loaded> first_good(const std::vector<std::string>& paths,
                                                  std::vector<std::string>* why) {
  std::vector<std::string> rejected;
  for (const auto& p : paths) {
    if (!fs::exists(p)) continue;
    try {
      CheckpointStore::Loaded out{load_checkpoint_file(p), p, rejected};
      if (why) *why = rejected;
      return out;
    } catch (const CheckpointError& e) {
      rejected.push_back(e.what());
    }
  }
  if (why) *why = rejected;
  return std::nullopt;
}
}  // namespace

std::optional<CheckpointStore::Loaded> CheckpointStore::load_latest(std::vector<std::string>* why) const {
  return first_good({latest_path(), previous_path(), best_path()}, why);
}

std::optional<CheckpointStore::Loaded> CheckpointStore::load_best(std::vector<std::string>* why) const {
  return first_good({best_path()}, why);
}

}  // namespace grove::learn
