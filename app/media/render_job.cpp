#include "app/media/render_job.h"

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/model/body_state.h"
#include "engine/model/input_file.h"
#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"
#include "engine/model/pose_file.h"
#include "engine/model/toml_bounds.h"
#include "render/camera.h"
#include "render/frame_source_gl.h"
#include "render/image_io.h"
#include "render/scene.h"
#include "engine/sim/state_csv.h"

namespace grove::render {

namespace fs = std::filesystem;

Trajectory read_states_csv(const std::string& path, const model::ModelSpec& spec) {
  // One trajectory format for the whole project: engine/sim/state_csv.h.
  sim::StateTrajectory st;
  try {
    st = sim::read_state_csv(path);
  } catch (const sim::StateCsvError& e) {
    throw RenderInputError(e.what());
  }
  if (st.bodies() != static_cast<int>(spec.bodies.size()))
    throw RenderInputError(path + ": " + std::to_string(st.bodies()) + " bodies; model '" + spec.name + "' has " +
                                std::to_string(spec.bodies.size()));
  for (int b = 0; b < st.bodies(); ++b)
    if (st.body_names[b] != spec.bodies[b].name)
      throw RenderInputError(path + ": body " + std::to_string(b) + " is '" + st.body_names[b] + "', model '" +
                                  spec.name + "' has '" + spec.bodies[b].name + "' there");
  if (st.frames() == 0) throw RenderInputError(path + ": no frames");
  Trajectory t;
  const size_t stride = spec.bodies.size() * model::kBodyStateWidth;
  for (int f = 0; f < st.frames(); ++f)
    t.frames.emplace_back(st.states.begin() + f * stride, st.states.begin() + (f + 1) * stride);
  t.times = st.times;
  return t;
}

std::vector<float> pose_states(const model::ModelSpec& spec, const std::string& pose) {
  if (pose.empty() || pose == "zero") return model::forward_kinematics(spec, model::default_dof_positions(spec));
  const model::Pose p = model::load_pose(pose, spec);
  return model::forward_kinematics(spec, p.dofs, p.root_pos, p.root_quat);
}

void parse_size(const std::string& text, int* w, int* h) {
  auto num = [&](const std::string& s) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("-0123456789") != std::string::npos)
      throw std::invalid_argument("bad size '" + text + "': use N or WxH, e.g. 224 or 640x480");
    return std::stoi(s);
  };
  const auto x = text.find('x');
  if (x == std::string::npos) *w = *h = num(text);
  else *w = num(text.substr(0, x)), *h = num(text.substr(x + 1));
  check_frame_size(*w, *h);
}

std::string CameraView::label() const {
  return ring_count(camera) ? camera + "/" + std::to_string(view) : camera;
}

std::vector<CameraView> expand_cameras(const std::vector<std::string>& names, const model::ModelSpec& spec) {
  std::vector<CameraView> out;
  const Scene probe = build_scene(spec, defined_pose_states(spec));
  for (const auto& n : names) {
    resolve_camera(n, 0, spec, probe);  // throws UnknownCamera with the valid names
    const int ring = ring_count(n);
    for (int v = 0; v < std::max(ring, 1); ++v) out.push_back({n, v});
  }
  return out;
}

namespace {

std::string file_safe(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return s;
}

const toml::node* get(const toml::table& t, const std::string& key, const std::string& file,
                      const std::set<std::string>& allowed) {
  for (const auto& [k, v] : t)
    if (!allowed.count(std::string(k.str())))
      throw RenderInputError(file + ":" + std::to_string(v.source().begin.line) + ": unknown key '" +
                                  std::string(k.str()) + "'");
  return t.get(key);
}

std::string str_field(const toml::table& t, const std::string& key, const std::string& file, const std::string& def) {
  const toml::node* n = t.get(key);
  if (!n) return def;
  if (!n->is_string())
    throw RenderInputError(file + ":" + std::to_string(n->source().begin.line) + ": '" + key + "' must be a string");
  return std::string(*n->value<std::string>());
}

std::vector<std::string> str_list(const toml::table& t, const std::string& key, const std::string& file,
                                  std::vector<std::string> def) {
  const toml::node* n = t.get(key);
  if (!n) return def;
  const toml::array* a = n->as_array();
  if (!a) throw RenderInputError(file + ":" + std::to_string(n->source().begin.line) + ": '" + key + "' must be an array of strings");
  std::vector<std::string> out;
  for (const auto& e : *a) {
    if (!e.is_string()) throw RenderInputError(file + ":" + std::to_string(e.source().begin.line) + ": '" + key + "' must hold strings");
    out.push_back(std::string(*e.value<std::string>()));
  }
  return out;
}

}  // namespace

BatchSpec load_batch(const std::string& path) {
  toml::table root;
  try {
    // Read bounded (regular file, size) and nesting checked before toml++ recurses into it.
    const std::string text = model::read_input_file(path, model::kMaxTomlBytes, "render batch file");
    model::check_toml_bounds(text, path);
    root = toml::parse(text, path);
  } catch (const model::InputFileError& e) {
    throw RenderInputError(e.what());
  } catch (const toml::parse_error& e) {
    throw RenderInputError(path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const fs::path dir = fs::path(path).parent_path();
  auto rel = [&](const std::string& p) { return p.empty() || fs::path(p).is_absolute() ? p : (dir / p).string(); };
  get(root, "model", path, {"model", "out", "size", "styles", "cameras", "pose", "trajectory"});
  BatchSpec b;
  b.model_path = rel(str_field(root, "model", path, ""));
  if (b.model_path.empty()) throw RenderInputError(path + ": 'model' is required");
  b.out_dir = rel(str_field(root, "out", path, "renders"));
  if (const toml::node* n = root.get("size")) {
    std::string s = n->is_integer() ? std::to_string(*n->value<int64_t>()) : n->is_string() ? std::string(*n->value<std::string>()) : "";
    if (s.empty()) throw RenderInputError(path + ": 'size' must be an integer or \"WxH\"");
    try {
      parse_size(s, &b.width, &b.height);
    } catch (const std::invalid_argument& e) {
      throw RenderInputError(path + ":" + std::to_string(n->source().begin.line) + ": " + e.what());
    }
  }
  b.styles.clear();
  for (const auto& s : str_list(root, "styles", path, {"sim", "studio"})) b.styles.push_back(parse_style(s));
  b.cameras = str_list(root, "cameras", path, {"ring:5"});
  auto tables = [&](const char* key, auto fn) {
    const toml::node* n = root.get(key);
    if (!n) return;
    const toml::array* a = n->as_array();
    if (!a) throw RenderInputError(path + ": '" + key + "' must be an array of tables ([[" + key + "]])");
    for (const auto& e : *a) {
      const toml::table* t = e.as_table();
      if (!t) throw RenderInputError(path + ": '" + key + "' entries must be tables");
      fn(*t);
    }
  };
  tables("pose", [&](const toml::table& t) {
    get(t, "name", path, {"name", "file"});
    BatchSpec::PoseEntry p;
    p.file = str_field(t, "file", path, "zero");
    if (p.file != "zero") p.file = rel(p.file);
    p.name = str_field(t, "name", path, fs::path(p.file).stem().string());
    b.poses.push_back(p);
  });
  tables("trajectory", [&](const toml::table& t) {
    get(t, "name", path, {"name", "states", "every"});
    BatchSpec::TrajectoryEntry e;
    e.states = rel(str_field(t, "states", path, ""));
    if (e.states.empty()) throw RenderInputError(path + ": a [[trajectory]] needs 'states'");
    e.name = str_field(t, "name", path, fs::path(e.states).stem().string());
    if (const toml::node* n = t.get("every")) {
      if (!n->is_integer() || *n->value<int64_t>() < 1)
        throw RenderInputError(path + ":" + std::to_string(n->source().begin.line) + ": 'every' must be an integer >= 1");
      e.every = int(*n->value<int64_t>());
    }
    b.trajectories.push_back(e);
  });
  if (b.poses.empty() && b.trajectories.empty()) throw RenderInputError(path + ": no [[pose]] or [[trajectory]] entries");
  return b;
}

BatchResult run_batch(const BatchSpec& b, const std::function<void(int, int)>& progress, const Shard& shard) {
  const model::ModelSpec spec = model::load_model(b.model_path);
  const std::vector<CameraView> views = expand_cameras(b.cameras, spec);
  // The item list, in a fixed order: sources, then frames, then styles, then cameras.
  std::vector<BatchItem> items;
  auto add_states = [&](const std::string& source, const std::string& pose, const std::vector<float>& st) {
    for (Style s : b.styles)
      for (const auto& v : views) {
        BatchItem it;
        it.source = source;
        it.pose = pose;
        it.style = s;
        it.camera = v;
        it.path = file_safe(source) + "/" + file_safe(pose) + "_" + to_string(s) + "_" + file_safe(v.label()) + ".png";
        it.states = st;
        items.push_back(std::move(it));
      }
  };
  for (const auto& p : b.poses) add_states("pose:" + p.name, p.name, pose_states(spec, p.file));
  for (const auto& t : b.trajectories) {
    const Trajectory traj = read_states_csv(t.states, spec);
    for (size_t f = 0; f < traj.frames.size(); f += size_t(t.every)) {
      char frame[32];
      std::snprintf(frame, sizeof frame, "%05zu", f);
      add_states("trajectory:" + t.name, t.name + "@" + frame, traj.frames[f]);
    }
  }
  if (shard.count > 1) {  // this shard's items, in the same order
    std::vector<BatchItem> mine;
    for (size_t i = 0; i < items.size(); ++i)
      if (in_shard(i, shard)) mine.push_back(std::move(items[i]));
    items = std::move(mine);
  }
  fs::create_directories(b.out_dir);
  BatchResult r;
  std::unique_ptr<GlFrameSource> gl;  // created only when something is left to draw
  int done = 0;
  for (const auto& it : items) {
    const fs::path out = fs::path(b.out_dir) / it.path;
    if (fs::exists(out)) {
      ++r.skipped;
    } else {
      if (!gl) gl = std::make_unique<GlFrameSource>();
      const Scene scene = build_scene(spec, it.states);
      const CameraPose cam = resolve_camera(it.camera.camera, it.camera.view, spec, scene, float(b.width) / float(b.height));
      const reward::Image img = gl->renderer().render_image(scene, cam, it.style, b.width, b.height);
      const fs::path tmp = out.string() + ".tmp.png";
      write_png(tmp.string(), img);
      fs::rename(tmp, out);
      ++r.rendered;
    }
    if (progress) progress(++done, int(items.size()));
  }
  r.manifest = (fs::path(b.out_dir) / shard_manifest_name(shard)).string();
  const std::string tmp = r.manifest + ".tmp";
  {
    std::ofstream m(tmp);
    for (const auto& it : items)
      m << nlohmann::json{{"source", it.source}, {"pose", it.pose}, {"style", to_string(it.style)},
                          {"camera", it.camera.label()}, {"path", it.path}}.dump() << "\n";
    if (!m) throw std::runtime_error("cannot write " + tmp);
  }
  fs::rename(tmp, r.manifest);
  return r;
}

}  // namespace grove::render
