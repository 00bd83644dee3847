#include "engine/reward/score/model_store.h"

#include <nlohmann/json.hpp>
#include <openssl/evp.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>

#include "engine/reward/score/http_fetch.h"

namespace fs = std::filesystem;

namespace grove::reward::score {
namespace {

// Incremental SHA-256 over OpenSSL's EVP interface.
class Sha256 {
 public:
  Sha256() : ctx_(EVP_MD_CTX_new(), EVP_MD_CTX_free) {
    if (!ctx_ || EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr) != 1)
      throw std::runtime_error("OpenSSL SHA-256 unavailable");
  }
  void update(const void* data, size_t n) { EVP_DigestUpdate(ctx_.get(), data, n); }
  std::string hex() {
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int len = 0;
    EVP_DigestFinal_ex(ctx_.get(), md, &len);
    static const char* digits = "0123456789abcdef";
    std::string out;
    for (unsigned i = 0; i < len; ++i) {
      out += digits[md[i] >> 4];
      out += digits[md[i] & 15];
    }
    return out;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx_;
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool valid_name(const std::string& n) {
  if (n.empty() || n.size() > 64 || n[0] == '.') return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) return false;
  return true;
}

nlohmann::json read_index(const std::string& dir) {
  fs::path p = fs::path(dir) / "index.json";
  if (!fs::exists(p)) return nlohmann::json::object();
  std::ifstream in(p);
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    return j.is_object() ? j : nlohmann::json::object();
  } catch (const std::exception& e) {
    throw std::runtime_error("model store index '" + p.string() + "' is corrupt: " + e.what());
  }
}

void write_index(const std::string& dir, const nlohmann::json& j) {
  fs::path p = fs::path(dir) / "index.json";
  fs::path tmp = fs::path(dir) / ".index.json.tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    if (!out) throw std::runtime_error("cannot write '" + tmp.string() + "'");
  }
  fs::rename(tmp, p);
}

std::string temp_name(const std::string& dir, const std::string& name) {
  std::random_device rd;
  std::ostringstream ss;
  ss << "." << name << ".part-" << std::hex << rd();
  return (fs::path(dir) / ss.str()).string();
}

std::string human_size(int64_t n) {
  std::ostringstream ss;
  ss << n << " bytes";
  return ss.str();
}

}  // namespace

const std::vector<KnownModel>& known_models() {
  static const std::vector<KnownModel> models = {
      {"clip-vit-b32", "ViT-B-32.pt", "40d365715913c9da98579312b702a82c18be219cc2a73407c4526f58eba950af",
       353976522,
       "https://openaipublic.azureedge.net/clip/models/"
       "40d365715913c9da98579312b702a82c18be219cc2a73407c4526f58eba950af/ViT-B-32.pt",
       "OpenAI CLIP ViT-B/32 TorchScript archive (encode_image, encode_text)"},
      {"clip-bpe-vocab", "bpe_simple_vocab_16e6.txt.gz",
       "924691ac288e54409236115652ad4aa250f48203de50a9e4722a6ecd48d6804a", 1356917,
       "https://github.com/openai/CLIP/raw/main/clip/bpe_simple_vocab_16e6.txt.gz",
       "CLIP byte-level BPE merges (49408-token vocabulary)"},
  };
  return models;
}

const KnownModel* find_known_model(const std::string& name) {
  for (const KnownModel& m : known_models())
    if (m.name == name) return &m;
  return nullptr;
}

std::string default_data_dir() {
  if (const char* d = std::getenv("GROVE_DATA_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_DATA_HOME"); x && *x) return (fs::path(x) / "grove").string();
  const char* home = std::getenv("HOME");
  return (fs::path(home && *home ? home : ".") / ".local" / "share" / "grove").string();
}

std::string default_models_dir() { return (fs::path(default_data_dir()) / "models").string(); }

std::string sha256_hex(const void* data, size_t size) {
  Sha256 h;
  h.update(data, size);
  return h.hex();
}

std::string sha256_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  Sha256 h;
  std::vector<char> buf(1 << 20);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    if (in.gcount() > 0) h.update(buf.data(), static_cast<size_t>(in.gcount()));
  }
  return h.hex();
}

std::string install_hint(const std::string& name) {
  if (const KnownModel* k = find_known_model(name))
    return "grove models install " + name + "   (downloads " + k->url + "; or --from FILE)";
  return "grove models install " + name + " --from FILE --sha256 HEX";
}

ModelStore::ModelStore(std::string dir) : dir_(std::move(dir)) {}

StoreEntry ModelStore::install(const std::string& name, const std::string& from, const InstallOptions& options) {
  if (!valid_name(name))
    throw std::runtime_error("invalid model name '" + name + "' (letters, digits, '-', '_', '.')");
  const KnownModel* known = find_known_model(name);
  std::string source = from;
  if (source.empty()) {
    if (!known) throw std::runtime_error("model '" + name + "' is not a known model: give --from FILE|URL");
    source = known->url;
  }
  // Expected checksum: explicit, else the known table, else FILE.json's "sha256".
  std::string expected = lower(options.sha256);
  int64_t expected_size = -1;
  if (expected.empty() && known) {
    expected = known->sha256;
    expected_size = known->size;
  }
  if (expected.empty() && !is_url(source)) {
    fs::path side = source + ".json";
    if (fs::exists(side)) {
      try {
        std::ifstream in(side);
        nlohmann::json j = nlohmann::json::parse(in);
        if (j.contains("sha256") && j["sha256"].is_string()) expected = lower(j["sha256"].get<std::string>());
      } catch (const std::exception&) {
      }
    }
  }
  if (expected.empty())
    throw std::runtime_error("no checksum known for '" + name + "': pass --sha256 HEX (the SHA-256 of the file)");
  if (expected.size() != 64 || expected.find_first_not_of("0123456789abcdef") != std::string::npos)
    throw std::runtime_error("--sha256 must be 64 hex digits, got '" + expected + "'");

  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create model folder '" + dir_ + "': " + ec.message());
  const std::string file_name = known ? known->file_name : name + fs::path(source).extension().string();
  const std::string tmp = temp_name(dir_, name);
  Sha256 hash;
  int64_t written = 0;
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write into '" + dir_ + "'");
    auto sink = [&](const char* data, size_t n) {
      hash.update(data, n);
      out.write(data, static_cast<std::streamsize>(n));
      written += static_cast<int64_t>(n);
      return static_cast<bool>(out);
    };
    try {
      if (is_url(source)) {
        HttpResponse r = http_get_stream(source, sink, options.progress, options.timeout_s, options.deadline_s);
        if (r.status == 0 && r.error.empty()) r.error = "no response";
        if (r.status / 100 != 2 && r.status != 0)
          throw std::runtime_error("download of '" + name + "' from " + source + " failed: HTTP " +
                                   std::to_string(r.status));
        if (!r.error.empty())
          throw std::runtime_error("download of '" + name + "' from " + source + " failed: " + r.error + " after " +
                                   human_size(written));
        if (r.content_length >= 0 && written != r.content_length)
          throw std::runtime_error("download of '" + name + "' was truncated: got " + human_size(written) + " of " +
                                   human_size(r.content_length));
      } else {
        std::ifstream in(source, std::ios::binary);
        if (!in) throw std::runtime_error("cannot read '" + source + "'");
        int64_t total = static_cast<int64_t>(fs::file_size(source));
        std::vector<char> buf(1 << 20);
        while (in) {
          in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
          if (in.gcount() > 0 && !sink(buf.data(), static_cast<size_t>(in.gcount())))
            throw std::runtime_error("write failed");
          if (options.progress && !options.progress(written, total)) throw std::runtime_error("aborted");
        }
      }
      out.close();
      if (!out) throw std::runtime_error("cannot write '" + tmp + "' (disk full?)");
    } catch (...) {
      out.close();
      fs::remove(tmp, ec);
      throw;
    }
  }
  const std::string actual = hash.hex();
  if (expected_size >= 0 && written != expected_size) {
    fs::remove(tmp, ec);
    throw std::runtime_error("refused '" + name + "': the file is " + human_size(written) + ", expected " +
                             human_size(expected_size) + " (" + (written < expected_size ? "truncated" : "wrong file") +
                             "); nothing installed");
  }
  if (actual != expected) {
    fs::remove(tmp, ec);
    throw std::runtime_error("refused '" + name + "': SHA-256 mismatch (expected " + expected + ", got " + actual +
                             ", " + human_size(written) + "): the file is wrong or truncated; nothing installed");
  }
  const fs::path final_path = fs::path(dir_) / file_name;
  fs::rename(tmp, final_path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot move the model into place: " + final_path.string());
  }
  nlohmann::json index = read_index(dir_);
  index[name] = {{"file", file_name}, {"sha256", actual}, {"size", written}, {"source", source}};
  write_index(dir_, index);
  return StoreEntry{name, fs::absolute(final_path).string(), actual, written, source};
}

std::vector<StoreEntry> ModelStore::list() const {
  std::vector<StoreEntry> out;
  nlohmann::json index = read_index(dir_);
  for (auto it = index.begin(); it != index.end(); ++it) {
    const nlohmann::json& e = it.value();
    StoreEntry s;
    s.name = it.key();
    s.path = (fs::path(dir_) / e.value("file", std::string())).string();
    s.sha256 = e.value("sha256", std::string());
    s.size = e.value("size", int64_t{0});
    s.source = e.value("source", std::string());
    out.push_back(s);
  }
  return out;
}

std::vector<VerifyResult> ModelStore::verify() const {
  std::vector<VerifyResult> out;
  for (const StoreEntry& e : list()) {
    VerifyResult r{e.name, false, ""};
    std::error_code ec;
    if (!fs::exists(e.path)) {
      r.message = "file missing: " + e.path;
    } else if (static_cast<int64_t>(fs::file_size(e.path, ec)) != e.size) {
      r.message = "size changed: " + human_size(static_cast<int64_t>(fs::file_size(e.path, ec))) + ", expected " +
                  human_size(e.size);
    } else {
      std::string h = sha256_file(e.path);
      if (h != e.sha256) r.message = "SHA-256 mismatch: expected " + e.sha256 + ", got " + h;
      else {
        r.ok = true;
        r.message = "ok";
      }
    }
    out.push_back(r);
  }
  return out;
}

bool ModelStore::installed(const std::string& name) const {
  for (const StoreEntry& e : list())
    if (e.name == name) return fs::exists(e.path);
  return false;
}

std::string ModelStore::resolve(const std::string& name_or_path, bool verify_checksum) const {
  if (name_or_path.empty()) throw ModelUnavailable("no model given");
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  for (const StoreEntry& e : list()) {
    if (e.name != name_or_path) continue;
    if (!fs::exists(e.path))
      throw ModelUnavailable("model '" + e.name + "' is registered but its file is missing (" + e.path +
                             "); reinstall: " + install_hint(e.name));
    if (verify_checksum && sha256_file(e.path) != e.sha256)
      throw ModelUnavailable("model '" + e.name + "' failed its SHA-256 check (" + e.path +
                             " changed on disk); reinstall: " + install_hint(e.name));
    return e.path;
  }
  throw ModelUnavailable("model '" + name_or_path + "' is not installed (store: " + dir_ +
                         "); install it with: " + install_hint(name_or_path));
}

bool ModelStore::remove(const std::string& name) {
  nlohmann::json index = read_index(dir_);
  if (!index.contains(name)) return false;
  std::error_code ec;
  fs::remove(fs::path(dir_) / index[name].value("file", std::string()), ec);
  index.erase(name);
  write_index(dir_, index);
  return true;
}

}  // namespace grove::reward::score
