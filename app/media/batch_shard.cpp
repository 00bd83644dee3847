#include "app/media/batch_shard.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace grove::render {

namespace fs = std::filesystem;

Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  Shard s;
  try {
    size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    s.index = std::stoi(text.substr(0, slash), &a);
    s.count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard \"" + text + "\": expected I/N, e.g. 0/4");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw std::invalid_argument("--shard \"" + text + "\": needs 0 <= I < N");
  return s;
}

std::string shard_manifest_name(const Shard& s) {
  if (s.count == 1) return "manifest.jsonl";
  return "manifest.shard-" + std::to_string(s.index) + "-of-" + std::to_string(s.count) + ".jsonl";
}

std::string merge_batch_shards(const std::string& out_dir, int n) {
  if (n < 1) throw std::invalid_argument("merge needs at least one shard");
  std::vector<std::vector<std::string>> lines(static_cast<size_t>(n));
  size_t total = 0;
  for (int k = 0; k < n; ++k) {
    const fs::path p = fs::path(out_dir) / shard_manifest_name({k, n});
    std::ifstream in(p);
    if (!in)
      throw std::runtime_error(p.string() + " is missing: shard " + std::to_string(k) + "/" + std::to_string(n) +
                               " has not finished (run grove render --batch ... --shard " + std::to_string(k) + "/" +
                               std::to_string(n) + ")");
    for (std::string l; std::getline(in, l);)
      if (!l.empty()) lines[k].push_back(l);
    total += lines[k].size();
  }
  // Item i is line i / n of shard i % n: the shard sizes must be those of a round-robin split.
  for (int k = 0; k < n; ++k) {
    const size_t want = total / n + (size_t(k) < total % n ? 1 : 0);
    if (lines[k].size() != want)
      throw std::runtime_error("shard " + std::to_string(k) + "/" + std::to_string(n) + " lists " +
                               std::to_string(lines[k].size()) + " images, a split of " + std::to_string(total) +
                               " gives it " + std::to_string(want) + ": the shards come from different batch files");
  }
  const fs::path manifest = fs::path(out_dir) / "manifest.jsonl";
  const fs::path tmp = manifest.string() + ".tmp";
  {
    std::ofstream out(tmp);
    for (size_t i = 0; i < total; ++i) {
      const std::string& l = lines[i % n][i / n];
      const std::string path = nlohmann::json::parse(l).at("path").get<std::string>();
      if (!fs::exists(fs::path(out_dir) / path))
        throw std::runtime_error((fs::path(out_dir) / path).string() + " is listed by shard " + std::to_string(i % n) +
                                 "/" + std::to_string(n) + " but missing: run that shard again (it resumes)");
      out << l << "\n";
    }
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, manifest);
  return manifest.string();
}

}  // namespace grove::render
