// Renderer tests, headless through OSMesa: golden images for both styles and three cameras,
// the frame source, MP4 round trip, contact sheets, the mannequin asset, batch rendering and
// bad input. GROVE_UPDATE_GOLDEN=1 rewrites the golden PNGs instead of comparing.
#include <gtest/gtest.h>

#include "engine/sim/state_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"
#include "render/camera.h"
#include "render/contact_sheet.h"
#include "render/frame_source_gl.h"
#include "render/gl_renderer.h"
#include "render/image_io.h"
#include "render/mannequin.h"
#include "render/mannequin_builder.h"
#include "app/media/render_job.h"
#include "render/video_writer.h"
#include "tests/render/fixtures.h"

namespace fs = std::filesystem;
using namespace grove;
using namespace grove::render;

namespace {

const std::string kHumanoid = std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml";
const std::string kGolden = std::string(GROVE_TESTDATA_DIR) + "/render/golden";

model::ModelSpec humanoid() { return model::load_model(kHumanoid); }

// A deterministic non-trivial pose: every limited dof swung to a point of its range.
std::vector<float> test_pose(const model::ModelSpec& spec, int k) {
  const auto layout = model::dof_layout(spec);
  auto q = model::default_dof_positions(spec);
  for (size_t d = 0; d < q.size(); ++d)
    if (layout[d].limited) q[d] = layout[d].lo + (0.5 + 0.35 * std::sin(0.7 * k + 1.3 * double(d))) * (layout[d].hi - layout[d].lo);
  return model::forward_kinematics(spec, q);
}

double pixel_stddev(const reward::Image& img) {
  double s = 0, s2 = 0;
  for (uint8_t v : img.rgb) s += v, s2 += double(v) * v;
  const double n = double(img.rgb.size());
  return std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n)));
}

fs::path scratch(const std::string& name) {
  fs::path p = fs::path(GROVE_BINARY_DIR) / "test_scratch" / "render" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

}  // namespace

class GoldenTest : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(GoldenTest, MatchesWithinTolerance) {
  const auto [style, camera] = GetParam();
  const auto spec = humanoid();
  GlFrameSource gl;
  reward::FrameRequest req;
  req.style = style;
  req.camera = camera;
  req.view = 1;
  req.width = 160;
  req.height = 160;
  const reward::Image img = gl.render(spec, test_pose(spec, 3), req);
  std::string cam = camera;
  for (char& c : cam) if (c == ':') c = '_';
  const std::string path = kGolden + "/" + style + "_" + cam + ".png";
  if (std::getenv("GROVE_UPDATE_GOLDEN")) {
    write_png(path, img);
    GTEST_SKIP() << "golden image rewritten: " << path;
  }
  ASSERT_TRUE(fs::exists(path)) << path << " missing; run with GROVE_UPDATE_GOLDEN=1";
  const ImageDiff d = compare_images(img, read_png(path));
  if (d.mean_abs > 2.0 || d.differing_fraction > 0.01)
    write_png((fs::path(GROVE_BINARY_DIR) / ("golden_actual_" + style + "_" + cam + ".png")).string(), img);
  EXPECT_TRUE(d.same_size);
  EXPECT_LE(d.mean_abs, 2.0) << path;
  EXPECT_LE(d.differing_fraction, 0.01) << path;
}

INSTANTIATE_TEST_SUITE_P(Render, GoldenTest,
                         ::testing::Combine(::testing::Values("sim", "studio"),
                                            ::testing::Values("free", "track", "ring:5")));

TEST(FrameSource, Returns224NonBlankFramesInBothStyles) {
  const auto spec = humanoid();
  GlFrameSource gl;
  for (const char* style : {"sim", "studio"}) {
    reward::FrameRequest req;
    req.style = style;
    const reward::Image img = gl.render(spec, test_pose(spec, 1), req);
    EXPECT_EQ(img.width, 224);
    EXPECT_EQ(img.height, 224);
    ASSERT_EQ(img.rgb.size(), 224u * 224u * 3u);
    EXPECT_GT(pixel_stddev(img), 10.0) << style;
  }
}

// A batch is drawn as atlas tiles; every frame must equal the one rendered alone,
// across styles, sizes, ring views and more frames than one atlas holds.
TEST(FrameSource, BatchEqualsFramesRenderedAlone) {
  const auto spec = humanoid();
  GlFrameSource gl;
  std::vector<std::vector<float>> poses;
  for (int k = 0; k < 14; ++k) poses.push_back(test_pose(spec, k));
  std::vector<reward::FrameJob> jobs;
  auto add = [&](const char* style, int size, int views) {
    for (const auto& p : poses)
      for (int v = 0; v < views; ++v) {
        reward::FrameJob j;
        j.body_states = &p;
        j.request.style = style;
        j.request.camera = "ring:5";
        j.request.view = v;
        j.request.width = j.request.height = size;
        jobs.push_back(j);
      }
  };
  add("sim", 256, 5);     // 70 frames: two 8x8 atlases
  add("studio", 96, 1);   // multisampled atlas
  add("sim", 640, 1);     // too big to tile: one frame per read-back
  const std::vector<reward::Image> batch = gl.render_batch(spec, jobs);
  ASSERT_EQ(batch.size(), jobs.size());
  for (size_t i = 0; i < jobs.size(); ++i) {
    const reward::Image alone = gl.render(spec, *jobs[i].body_states, jobs[i].request);
    ASSERT_EQ(batch[i].width, alone.width);
    ASSERT_EQ(batch[i].height, alone.height);
    // A tile's vertices land at large window offsets, so edge pixels may snap differently by a
    // sub-pixel step; anything beyond a few edge pixels is a wrong tile.
    size_t differing = 0;
    for (size_t k = 0; k < alone.rgb.size(); k += 3) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(batch[i].rgb[k + c]) - int(alone.rgb[k + c])));
      differing += d > 2;
    }
    EXPECT_LE(double(differing) / (alone.width * alone.height), 0.002)
        << "frame " << i << " (" << jobs[i].request.style << ", view " << jobs[i].request.view << ")";
  }
  // Different poses and views really are different frames (the tiles were not mixed up).
  EXPECT_NE(batch[0].rgb, batch[1].rgb);
  EXPECT_NE(batch[0].rgb, batch[5].rgb);
}

TEST(FrameSource, BadJobFailsTheBatchWithAClearError) {
  const auto spec = humanoid();
  GlFrameSource gl;
  const auto pose = test_pose(spec, 0);
  std::vector<reward::FrameJob> jobs(2);
  jobs[0].body_states = &pose;
  jobs[1].body_states = &pose;
  jobs[1].request.style = "watercolour";
  try {
    gl.render_batch(spec, jobs);
    FAIL() << "an unknown style must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("watercolour"), std::string::npos) << e.what();
  }
  jobs[1] = reward::FrameJob{};
  EXPECT_THROW(gl.render_batch(spec, jobs), std::invalid_argument);
}

// humanoid15's own tracking camera is reachable by its name; a model camera named like a
// built-in is not listed (the built-in wins).
TEST(Cameras, ModelCamerasAreListedOnceAndReachable) {
  auto spec = humanoid();
  const auto names = camera_names(spec);
  EXPECT_EQ(std::count(names.begin(), names.end(), "track"), 1);
  EXPECT_NE(std::find(names.begin(), names.end(), "follow"), names.end());
  const Scene scene = build_scene(spec, test_pose(spec, 0));
  const CameraPose follow = resolve_camera("follow", 0, spec, scene);
  const CameraPose track = resolve_camera("track", 0, spec, scene);
  EXPECT_GT((follow.eye - track.eye).norm(), 1e-3f) << "the model camera is not the built-in";
  spec.cameras.front().name = "track";
  const auto shadowed = camera_names(spec);
  EXPECT_EQ(std::count(shadowed.begin(), shadowed.end(), "track"), 1);
}

TEST(FrameSource, StudioStyleUsesTheMannequinForHumanoid15Only) {
  auto ctx = create_offscreen_context();
  GlRenderer r(*ctx);
  const auto spec = humanoid();
  const Scene scene = build_scene(spec, test_pose(spec, 0));
  RenderStats stats;
  r.render_image(scene, resolve_camera("track", 0, spec, scene), Style::Studio, 64, 64, &stats);
  EXPECT_TRUE(stats.used_mannequin);
  // A model without the humanoid15 bodies falls back to smooth primitives.
  model::ModelSpec other = fixtures::humanoid15_fixture();
  other.bodies[2].name = "skull";
  const Scene s2 = build_scene(other, defined_pose_states(other));
  const auto img = r.render_image(s2, resolve_camera("free", 0, other, s2), Style::Studio, 64, 64, &stats);
  EXPECT_FALSE(stats.used_mannequin);
  EXPECT_GT(pixel_stddev(img), 5.0);
}

TEST(Video, Mp4WrittenAndReadBack) {
  const auto spec = humanoid();
  const fs::path dir = scratch("video");
  // A trajectory CSV in the states layout (time + bodies x kBodyStateWidth), rendered to MP4.
  const fs::path csv = dir / "states.csv";
  {
    // Written the way `grove sim --out` writes it (engine/sim/state_csv.h).
    std::vector<std::string> names;
    for (const auto& b : spec.bodies) names.push_back(b.name);
    grove::sim::StateCsvWriter out(csv.string(), names);
    for (int f = 0; f < 24; ++f) out.write(f, f / 30.0, test_pose(spec, f).data());
    out.close();
  }
  const Trajectory traj = read_states_csv(csv.string(), spec);
  ASSERT_EQ(traj.frames.size(), 24u);
  GlFrameSource gl;
  const std::string mp4 = (dir / "traj.mp4").string();
  VideoWriter video(mp4, 224, 224, 30);
  for (const auto& st : traj.frames) {
    const Scene scene = build_scene(spec, st);
    video.write(gl.renderer().render_image(scene, track_camera(scene), Style::Sim, 224, 224));
  }
  video.close();
  const VideoInfo info = probe_video(mp4);
  EXPECT_EQ(info.frames, 24) << "codec " << video.codec();
  EXPECT_EQ(info.width, 224);
  EXPECT_EQ(info.height, 224);
  EXPECT_THROW(video.write(reward::Image{64, 64, std::vector<uint8_t>(64 * 64 * 3)}), std::invalid_argument);
}

TEST(ContactSheet, GridWithCaptions) {
  std::vector<SheetCell> cells;
  for (int i = 0; i < 5; ++i) {
    reward::Image img{40, 30, std::vector<uint8_t>(40 * 30 * 3, uint8_t(40 * i))};
    cells.push_back({img, "frame " + std::to_string(i)});
  }
  const reward::Image sheet = contact_sheet(cells, 3, "title");
  EXPECT_GE(sheet.width, 3 * 40);
  EXPECT_GE(sheet.height, 2 * 30);
  EXPECT_EQ(sheet.width % 2, 0);
  EXPECT_EQ(sheet.height % 2, 0);
  const reward::Image sbs = side_by_side({cells[0].image, cells[4].image}, {"sim", "studio"});
  EXPECT_GE(sbs.width, 80);
  EXPECT_THROW(contact_sheet({}), std::invalid_argument);
}

TEST(Mannequin, AssetLoadsSkinnedToHumanoid15) {
  const MannequinMesh m = load_mannequin(default_mannequin_path());
  EXPECT_EQ(m.bone_names, humanoid15_bones());
  EXPECT_GT(m.indices.size() / 3, 10000u);
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    float s = 0;
    for (int k = 0; k < 4; ++k) s += m.weights[4 * v + k];
    ASSERT_NEAR(s, 1.0f, 1e-4f);
  }
  // The bind pose is humanoid15's defined pose: skinning to it leaves the mesh in place.
  const auto spec = humanoid();
  const Scene bind = build_scene(spec, defined_pose_states(spec));
  const std::vector<int> map = bind_bones_to_bodies(m, bind.bones);
  ASSERT_EQ(map.size(), 15u);
  std::vector<Mat4f> world;
  for (int b : map) world.push_back(bind.bones[size_t(b)].world);
  const auto skinned = skin_positions(m, world);
  double worst = 0;
  for (size_t i = 0; i < skinned.size(); ++i) worst = std::max(worst, double(std::abs(skinned[i] - m.positions[i])));
  EXPECT_LT(worst, 1e-3) << "mannequin bind pose differs from models/humanoid15.xml: run grove render --build-mannequin";
}

TEST(Mannequin, ArmsAreNotWeldedToTheHips) {
  // No triangle may join an arm vertex to a pelvis or thigh vertex (they would tear when the
  // arm moves).
  const MannequinMesh m = load_mannequin(default_mannequin_path());
  auto dominant = [&](unsigned v) {
    int best = 0;
    for (int k = 1; k < 4; ++k)
      if (m.weights[4 * v + k] > m.weights[4 * v + best]) best = k;
    return m.bone_names[size_t(m.joints[4 * v + best])];
  };
  auto arm = [](const std::string& n) { return n.find("arm") != std::string::npos || n.find("hand") != std::string::npos; };
  auto hip = [](const std::string& n) { return n == "pelvis" || n.find("thigh") != std::string::npos; };
  int welded = 0;
  std::string example;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int a = 0; a < 3; ++a) {
      const std::string x = dominant(m.indices[t + a]), y = dominant(m.indices[t + (a + 1) % 3]);
      if ((arm(x) && hip(y)) || (arm(y) && hip(x))) ++welded, example = x + "-" + y;
    }
  EXPECT_EQ(welded, 0) << "e.g. " << example;
}

TEST(Mannequin, BuilderNeedsHumanoid15Bodies) {
  model::ModelSpec spec = fixtures::humanoid15_fixture();
  spec.bodies[5].name = "paw";
  EXPECT_THROW(build_mannequin(spec), std::invalid_argument);
}

TEST(Batch, ManifestDeterministicAndResumable) {
  const fs::path dir = scratch("batch");
  const fs::path toml = dir / "batch.toml";
  std::ofstream(toml) << "model = \"" << kHumanoid << "\"\nout = \"out\"\nsize = 64\nstyles = [\"sim\", \"studio\"]\n"
                      << "cameras = [\"ring:2\", \"track\"]\n[[pose]]\nname = \"zero\"\nfile = \"zero\"\n";
  const BatchSpec b = load_batch(toml.string());
  int calls = 0;
  const BatchResult r1 = run_batch(b, [&](int, int) { ++calls; });
  EXPECT_EQ(r1.rendered, 6);
  EXPECT_EQ(calls, 6);
  std::ifstream m1(r1.manifest);
  std::string first((std::istreambuf_iterator<char>(m1)), {});
  EXPECT_NE(first.find("\"camera\":\"ring:2/1\""), std::string::npos) << first;
  EXPECT_NE(first.find("\"source\":\"pose:zero\""), std::string::npos);
  EXPECT_EQ(std::count(first.begin(), first.end(), '\n'), 6);
  const BatchResult r2 = run_batch(b);
  EXPECT_EQ(r2.rendered, 0);
  EXPECT_EQ(r2.skipped, 6);
  std::ifstream m2(r2.manifest);
  EXPECT_EQ(first, std::string((std::istreambuf_iterator<char>(m2)), {}));
}

TEST(Batch, BadFilesAreClearErrors) {
  const fs::path dir = scratch("batch_bad");
  auto write = [&](const std::string& text) {
    std::ofstream(dir / "b.toml") << text;
    return (dir / "b.toml").string();
  };
  EXPECT_THROW(load_batch(write("model = \"m.xml\"\ncolour = 1\n[[pose]]\n")), std::invalid_argument);
  EXPECT_THROW(load_batch(write("model = \"m.xml\"\nsize = 7\n[[pose]]\n")), std::invalid_argument);
  EXPECT_THROW(load_batch(write("model = \"m.xml\"\nstyles = [\"fancy\"]\n[[pose]]\n")), std::invalid_argument);
  EXPECT_THROW(load_batch(write("model = \"m.xml\"\n")), std::invalid_argument);
  EXPECT_THROW(load_batch(write("model = [\n")), std::invalid_argument);
}

TEST(BadInput, FrameSizes) {
  for (auto [w, h] : {std::pair{0, 224}, {-2, 224}, {223, 224}, {224, 8194}, {8200, 8200}})
    EXPECT_THROW(check_frame_size(w, h), std::invalid_argument) << w << "x" << h;
  EXPECT_NO_THROW(check_frame_size(8192, 2));
  int w, h;
  EXPECT_THROW(parse_size("big", &w, &h), std::invalid_argument);
  EXPECT_THROW(parse_size("-224", &w, &h), std::invalid_argument);
  parse_size("640x480", &w, &h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  GlFrameSource gl;
  const auto spec = humanoid();
  reward::FrameRequest req;
  req.width = 0;
  EXPECT_THROW(gl.render(spec, defined_pose_states(spec), req), std::invalid_argument);
  req.width = 9000;
  EXPECT_THROW(gl.render(spec, defined_pose_states(spec), req), std::invalid_argument);
}

TEST(BadInput, UnknownStyleAndCamera) {
  EXPECT_THROW(parse_style("fancy"), std::invalid_argument);
  const auto spec = humanoid();
  const Scene scene = build_scene(spec, defined_pose_states(spec));
  try {
    resolve_camera("overhead", 0, spec, scene);
    FAIL() << "no throw";
  } catch (const UnknownCamera& e) {
    EXPECT_NE(std::string(e.what()).find("valid: free, track, ring:N"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolve_camera("ring:0", 0, spec, scene), UnknownCamera);
  EXPECT_THROW(resolve_camera("ring:x", 0, spec, scene), UnknownCamera);
  // Model cameras resolve by name.
  const auto fx = fixtures::humanoid15_fixture();
  const Scene fs2 = build_scene(fx, defined_pose_states(fx));
  const CameraPose side = resolve_camera("side", 0, fx, fs2);
  EXPECT_GT((side.target - side.eye).normalized().y(), 0.99f);
}

TEST(BadInput, BodyStatesOfTheWrongShapeOrNotFinite) {
  const auto spec = humanoid();
  EXPECT_THROW(build_scene(spec, std::vector<float>(model::kBodyStateWidth, 0.0f)), std::invalid_argument);
  auto st = defined_pose_states(spec);
  st[0] = std::nanf("");
  EXPECT_THROW(build_scene(spec, st), std::invalid_argument);
}

TEST(BadInput, MissingMannequinAsset) {
  auto ctx = create_offscreen_context();
  RendererOptions opt;
  opt.mannequin_path = "/nonexistent/mannequin.gltf";
  GlRenderer r(*ctx, opt);
  const auto spec = humanoid();
  const Scene scene = build_scene(spec, defined_pose_states(spec));
  EXPECT_THROW(r.render_image(scene, track_camera(scene), Style::Studio, 64, 64), AssetError);
  // The sim style does not need it.
  EXPECT_NO_THROW(r.render_image(scene, track_camera(scene), Style::Sim, 64, 64));
  // A corrupt file is an error too, not a crash.
  const fs::path bad = scratch("asset") / "bad.gltf";
  std::ofstream(bad) << "{ not gltf";
  EXPECT_THROW(load_mannequin(bad.string()), AssetError);
}

TEST(BadInput, NoUsableGlBackend) {
  EXPECT_THROW(create_offscreen_context("vulkan-nope"), GlUnavailable);
  setenv("GROVE_GL_BACKEND", "nope", 1);
  EXPECT_THROW(GlFrameSource{}, GlUnavailable);
  unsetenv("GROVE_GL_BACKEND");
  try {
    create_offscreen_context("nope");
  } catch (const GlUnavailable& e) {
    EXPECT_NE(std::string(e.what()).find("valid: osmesa"), std::string::npos);
  }
}

TEST(Window, RendersIntoTheBoundFramebuffer) {
  auto ctx = create_offscreen_context();
  GlRenderer r(*ctx);
  const auto spec = humanoid();
  const Scene scene = build_scene(spec, defined_pose_states(spec));
  EXPECT_NO_THROW(r.render_to_bound_framebuffer(scene, track_camera(scene), Style::Studio, 16, 16));
}

TEST(Overlays, SkeletonComAndLabelsDraw) {
  const auto spec = humanoid();
  SceneOptions o;
  o.skeleton = true;
  o.com = true;
  o.contacts.assign(spec.bodies.size(), 0);
  o.contacts[11] = 1;  // lint: not a body state
  Label l;
  l.text = "hello";
  l.screen = true;
  l.x = 4, l.y = 4;
  o.labels.push_back(l);
  const Scene with = build_scene(spec, defined_pose_states(spec), o);
  const Scene without = build_scene(spec, defined_pose_states(spec));
  EXPECT_EQ(with.overlays.lines.size(), spec.bodies.size() - 1 + 1);
  auto ctx = create_offscreen_context();
  GlRenderer r(*ctx);
  const auto a = r.render_image(with, track_camera(with), Style::Sim, 96, 96);
  const auto b = r.render_image(without, track_camera(without), Style::Sim, 96, 96);
  EXPECT_GT(compare_images(a, b).differing_fraction, 0.005);
}

// Two shards rendered separately and merged give the unsharded batch, file by file; a
// missing shard is named by the merge.
TEST(Batch, TwoShardsEqualTheWholeBatch) {
  const fs::path dir = scratch("batch_shards");
  auto batch = [&](const std::string& out) {
    const fs::path toml = dir / (out + ".toml");
    std::ofstream(toml) << "model = \"" << kHumanoid << "\"\nout = \"" << out << "\"\nsize = 48\n"
                        << "styles = [\"sim\"]\ncameras = [\"ring:3\", \"track\"]\n[[pose]]\nname = \"zero\"\nfile = \"zero\"\n";
    return load_batch(toml.string());
  };
  const BatchSpec whole = batch("whole"), sharded = batch("sharded");
  const BatchResult w = run_batch(whole);
  EXPECT_EQ(w.rendered, 4);
  const BatchResult s0 = run_batch(sharded, {}, parse_shard("0/2"));
  EXPECT_THROW(merge_batch_shards(sharded.out_dir, 2), std::runtime_error);  // shard 1 not run yet
  const BatchResult s1 = run_batch(sharded, {}, parse_shard("1/2"));
  EXPECT_EQ(s0.rendered, 2);
  EXPECT_EQ(s1.rendered, 2);
  const BatchResult again = run_batch(sharded, {}, parse_shard("1/2"));  // resumable: nothing left
  EXPECT_EQ(again.skipped, 2);
  merge_batch_shards(sharded.out_dir, 2);
  auto read = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  const std::string manifest = read(fs::path(whole.out_dir) / "manifest.jsonl");
  EXPECT_EQ(manifest, read(fs::path(sharded.out_dir) / "manifest.jsonl"));
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(whole.out_dir)) {
    if (!e.is_regular_file() || e.path().extension() != ".png") continue;
    const fs::path other = fs::path(sharded.out_dir) / fs::relative(e.path(), whole.out_dir);
    EXPECT_EQ(read(e.path()), read(other)) << other;
    ++files;
  }
  EXPECT_EQ(files, 4);
  EXPECT_THROW(parse_shard("2/2"), std::invalid_argument);
  EXPECT_THROW(parse_shard("1"), std::invalid_argument);
}

// The interactive quality (the studio viewport while moving) keeps the studio look: the same
// picture up to anti-aliased edges and shadow softness, and no MSAA resolve. Timed frames
// report each part.
TEST(Quality, InteractiveKeepsTheLookAndTimesEachPart) {
  const auto spec = humanoid();
  const Scene scene = build_scene(spec, test_pose(spec, 3));
  const CameraPose cam = track_camera(scene, 1.0f);
  auto ctx = create_offscreen_context();
  GlRenderer r(*ctx);
  r.set_timed(true);
  RenderStats full_stats, fast_stats;
  const auto full = r.render_image(scene, cam, Style::Studio, 160, 160, &full_stats);
  r.set_quality(RenderQuality::interactive());
  EXPECT_EQ(r.quality().msaa_samples, 0);
  const auto fast = r.render_image(scene, cam, Style::Studio, 160, 160, &fast_stats);
  const ImageDiff d = compare_images(full, fast);
  EXPECT_GT(d.mean_abs, 0.0) << "the interactive quality drew the same pixels";
  EXPECT_LT(d.differing_fraction, 0.05);
  EXPECT_GT(full_stats.timings.shadow_ms, 0.0);
  EXPECT_GT(full_stats.timings.draw_ms, 0.0);
  EXPECT_GT(full_stats.timings.resolve_ms, 0.0);
  EXPECT_GT(full_stats.timings.readback_ms, 0.0);
  EXPECT_GE(full_stats.timings.total_ms, full_stats.timings.draw_ms);
  EXPECT_EQ(fast_stats.timings.resolve_ms, 0.0);  // nothing to resolve without MSAA
  // No shadow pass: the floor under the figure is lit, so the image brightens there.
  RenderQuality none = RenderQuality::interactive();
  none.shadow_map_size = 0;
  r.set_quality(none);
  RenderStats none_stats;
  const auto unshadowed = r.render_image(scene, cam, Style::Studio, 160, 160, &none_stats);
  EXPECT_EQ(none_stats.timings.shadow_ms, 0.0);
  EXPECT_GT(compare_images(fast, unshadowed).differing_fraction, 0.001);
  // Back to full: the first picture again.
  r.set_quality(RenderQuality{});
  EXPECT_EQ(compare_images(full, r.render_image(scene, cam, Style::Studio, 160, 160)).differing_fraction, 0.0);
  RenderQuality bad;
  bad.msaa_samples = -1;
  EXPECT_THROW(r.set_quality(bad), std::invalid_argument);
  // Untimed frames leave the timings at zero.
  r.set_timed(false);
  RenderStats quiet;
  r.render_image(scene, cam, Style::Studio, 160, 160, &quiet);
  EXPECT_EQ(quiet.timings.total_ms, 0.0);
}
