#include "engine/reward/score/pose2clip_dataset.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

#include "engine/model/body_state.h"
#include "engine/reward/score/clip_model.h"
#include "engine/reward/score/clip_preprocess.h"
#include "engine/reward/score/model_store.h"
#include "engine/reward/score/pose_angles.h"

namespace fs = std::filesystem;

namespace grove::reward::score {

void PoseLibrary::add_random(int count, uint64_t seed, const ForwardFn& forward) {
  // 1-DoF joint ranges in dof order (hinge/slide; ball joints as 3 dofs).
  std::vector<std::pair<double, double>> ranges;
  for (const model::JointSpec& j : spec_->joints) {
    int k = j.type == model::JointType::Ball ? 3 : (j.type == model::JointType::Hinge || j.type == model::JointType::Slide) ? 1 : 0;
    for (int i = 0; i < k; ++i)
      ranges.emplace_back(j.limited ? j.range_lo : -M_PI / 2, j.limited ? j.range_hi : M_PI / 2);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int c = 0; c < count; ++c) {
    std::vector<double> q(ranges.size());
    for (size_t i = 0; i < q.size(); ++i) q[i] = ranges[i].first + u(rng) * (ranges[i].second - ranges[i].first);
    poses_.push_back({forward(q), "random"});
  }
}

void PoseLibrary::add_rollout(const std::vector<float>& states, int frames, int sample_rate, const std::string& name) {
  const size_t row = spec_->bodies.size() * model::kBodyStateWidth;
  if (states.size() != row * frames) throw std::invalid_argument("rollout '" + name + "': size mismatch");
  if (sample_rate < 1) sample_rate = 1;
  for (int f = 0; f < frames; f += sample_rate)
    poses_.push_back({std::vector<float>(states.begin() + f * row, states.begin() + (f + 1) * row), "rollout:" + name});
}

void PoseLibrary::add_pose(const std::vector<float>& body_states, const std::string& name) {
  if (body_states.size() != spec_->bodies.size() * model::kBodyStateWidth) throw std::invalid_argument("pose '" + name + "': size mismatch");
  poses_.push_back({body_states, "pose:" + name});
}

int PoseLibrary::deduplicate(double cell) {
  if (cell <= 0) return 0;
  std::unordered_set<std::string> seen;
  std::vector<PoseSample> kept;
  for (PoseSample& p : poses_) {
    std::vector<float> a = body_euler_angles(*spec_, p.body_states.data());
    std::string key;
    key.reserve(a.size() * 4);
    for (float v : a) {
      int32_t q = static_cast<int32_t>(std::floor(v / cell));
      key.append(reinterpret_cast<const char*>(&q), sizeof(q));
    }
    if (seen.insert(key).second) kept.push_back(std::move(p));
  }
  int dropped = static_cast<int>(poses_.size() - kept.size());
  poses_.swap(kept);
  return dropped;
}

std::string PoseLibrary::fingerprint() const {
  std::string all;
  for (const PoseSample& p : poses_)
    all.append(reinterpret_cast<const char*>(p.body_states.data()), p.body_states.size() * sizeof(float));
  return sha256_hex(all.data(), all.size());
}

void print_progress(const std::string& label, int64_t done, int64_t total) {
  if (total <= 0) return;
  const int width = 30;
  int filled = static_cast<int>(width * done / total);
  std::string bar(filled, '#');
  bar.append(width - filled, '.');
  std::fprintf(stderr, "\r[%s] %lld/%lld %s", bar.c_str(), static_cast<long long>(done),
               static_cast<long long>(total), label.c_str());
  if (done >= total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

namespace {

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

void write_json_atomic(const fs::path& p, const nlohmann::json& j) {
  fs::path tmp = p;
  tmp += ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
  }
  fs::rename(tmp, p);
}

}  // namespace

DatasetSummary build_pose2clip_dataset(const model::ModelSpec& spec, const PoseLibrary& library, ClipModel& clip,
                                       FrameSource& frames, const DatasetOptions& o) {
  if (o.out_dir.empty()) throw std::invalid_argument("dataset: no output folder");
  fs::create_directories(o.out_dir);
  const fs::path manifest_path = fs::path(o.out_dir) / "manifest.json";
  const int input_dim = pose2clip_input_dim(o.variant, spec);
  const std::string fingerprint = library.fingerprint();
  const int total = static_cast<int>(library.size());

  nlohmann::json manifest = {{"format", "grove-pose2clip-dataset"}, {"version", 1},
                             {"variant", o.variant},               {"model", spec.name},
                             {"input_dim", input_dim},             {"feature_dim", clip.feature_dim()},
                             {"views", o.views},                   {"style", o.style},
                             {"camera", o.camera},                 {"image_size", o.image_size},
                             {"clip_model", o.clip_model_id},      {"library_fingerprint", fingerprint},
                             {"library_size", total},              {"euler", "XYZ local-to-parent (root global)"},
                             {"shards", nlohmann::json::array()},  {"complete", false}};
  // Resume: keep complete shards of an earlier run over the same library.
  int done = 0;
  if (fs::exists(manifest_path)) {
    nlohmann::json old = read_json(manifest_path);
    if (old.value("library_fingerprint", "") == fingerprint && old.value("variant", "") == o.variant &&
        old.value("feature_dim", 0) == clip.feature_dim()) {
      for (const auto& s : old["shards"]) {
        fs::path f = fs::path(o.out_dir) / s.value("file", "");
        if (!fs::exists(f) || sha256_file(f.string()) != s.value("sha256", "")) break;
        manifest["shards"].push_back(s);
        done += s.value("count", 0);
      }
    }
  }
  DatasetSummary summary;
  summary.resumed_pairs = done;
  summary.input_dim = input_dim;
  summary.feature_dim = clip.feature_dim();
  const int d = clip.feature_dim();
  const int s = clip.input_resolution();
  const int views = std::max(1, o.views);
  const int per_batch = std::max(1, o.batch_size / views);
  auto t0 = std::chrono::steady_clock::now();

  std::vector<float> shard;
  int shard_count = 0;
  auto flush = [&]() {
    if (shard_count == 0) return;
    char name[64];
    std::snprintf(name, sizeof(name), "shard_%05d.bin", static_cast<int>(manifest["shards"].size()));
    fs::path f = fs::path(o.out_dir) / name;
    fs::path tmp = f;
    tmp += ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary);
      out.write(reinterpret_cast<const char*>(shard.data()), static_cast<std::streamsize>(shard.size() * sizeof(float)));
      if (!out) throw std::runtime_error("cannot write shard " + f.string());
    }
    fs::rename(tmp, f);
    manifest["shards"].push_back({{"file", name}, {"count", shard_count}, {"sha256", sha256_file(f.string())}});
    write_json_atomic(manifest_path, manifest);
    shard.clear();
    shard_count = 0;
  };

  std::vector<float> pixels;
  for (int start = done, end = done; start < total; start = end) {
    end = std::min(total, start + per_batch);
    // Keep shard boundaries at multiples of shard_size so resuming is exact.
    int shard_room = o.shard_size - shard_count;
    end = std::min(end, start + shard_room);
    pixels.clear();
    std::vector<FrameJob> jobs;
    for (int i = start; i < end; ++i) {
      for (int v = 0; v < views; ++v) {
        FrameJob j;
        j.body_states = &library.poses()[i].body_states;
        j.request.style = o.style;
        j.request.camera = o.camera;
        j.request.view = v;
        j.request.width = j.request.height = o.image_size;
        jobs.push_back(j);
      }
    }
    for (const Image& img : frames.render_batch(spec, jobs)) clip_preprocess(img, s, pixels);
    std::vector<float> f = clip.encode_images(pixels, (end - start) * views);
    normalize_rows(f, d);
    for (int i = start; i < end; ++i) {
      std::vector<float> in = pose2clip_input(o.variant, spec, library.poses()[i].body_states.data());
      std::vector<float> mean(d, 0.0f);
      for (int v = 0; v < views; ++v)
        for (int k = 0; k < d; ++k) mean[k] += f[(static_cast<size_t>(i - start) * views + v) * d + k];
      normalize_rows(mean, d);
      shard.insert(shard.end(), in.begin(), in.end());
      shard.insert(shard.end(), mean.begin(), mean.end());
      ++shard_count;
    }
    if (shard_count >= o.shard_size) flush();
    if (o.progress) {
      double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char label[64];
      std::snprintf(label, sizeof(label), "poses (%.1f/s)", sec > 0 ? (end - done) / sec : 0.0);
      print_progress(label, end, total);
    }
  }
  flush();
  manifest["complete"] = true;
  int pairs = 0;
  for (const auto& sh : manifest["shards"]) pairs += sh.value("count", 0);
  manifest["pairs"] = pairs;
  write_json_atomic(manifest_path, manifest);
  summary.pairs = pairs;
  summary.shards = static_cast<int>(manifest["shards"].size());
  summary.manifest_path = manifest_path.string();
  return summary;
}

Pose2ClipData load_pose2clip_dataset(const std::string& dir) {
  fs::path mp = fs::path(dir) / "manifest.json";
  if (!fs::exists(mp)) throw std::runtime_error("no Pose2CLIP dataset in '" + dir + "' (manifest.json missing)");
  nlohmann::json m = read_json(mp);
  Pose2ClipData data;
  data.input_dim = m.value("input_dim", 0);
  data.feature_dim = m.value("feature_dim", 0);
  data.variant = m.value("variant", "pose2clip");
  data.model_name = m.value("model", "");
  const int row = data.input_dim + data.feature_dim;
  if (data.input_dim <= 0 || data.feature_dim <= 0) throw std::runtime_error("dataset manifest without dimensions");
  for (const auto& s : m["shards"]) {
    fs::path f = fs::path(dir) / s.value("file", "");
    if (sha256_file(f.string()) != s.value("sha256", ""))
      throw std::runtime_error("dataset shard " + f.string() + " failed its SHA-256 check");
    int count = s.value("count", 0);
    std::vector<float> buf(static_cast<size_t>(count) * row);
    std::ifstream in(f, std::ios::binary);
    in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size() * sizeof(float)));
    if (!in) throw std::runtime_error("dataset shard " + f.string() + " is truncated");
    for (int i = 0; i < count; ++i) {
      const float* r = buf.data() + static_cast<size_t>(i) * row;
      data.inputs.insert(data.inputs.end(), r, r + data.input_dim);
      data.features.insert(data.features.end(), r + data.input_dim, r + row);
    }
    data.n += count;
  }
  return data;
}

}  // namespace grove::reward::score
