// Issue 18, "state that stays true": scripted sessions of the real studio under Xvfb check
// that the widgets follow the script and the project (the Instruction box after a scripted
// `instruction`, the Training panel showing the project's solver and iterations), that a
// saved file holds what the session holds (no stale description, no float noise, no empty
// `program`), that `video PATH SECONDS` writes that many seconds, that a refused instruction
// can be asserted with `expect-fail`, and that no window's text is clipped at 1280x720 and
// 1920x1080 (the layout check compares each window's content width with its width).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <utility>

#include "engine/project/project_file.h"
#include "render/video_writer.h"
#include "tests/app/studio_test_util.h"

using namespace grove::studio_test;

namespace {

// The quickstart project (solver mpc, 200 iterations) with its paths made absolute.
std::string quickstart_copy(const fs::path& dir) {
  auto qs = grove::project::load_project(std::string(GROVE_SOURCE_DIR) + "/projects/quickstart.toml");
  qs.model.path = qs.resolve(qs.model.path);
  qs.output.dir = (dir / "runs").string();
  const std::string path = (dir / "quickstart.toml").string();
  grove::project::save_project(qs, path);
  return path;
}

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(read(p)); }

}  // namespace

TEST(StudioState, WidgetsFollowTheScriptAndTheSavedFileHoldsTheSession) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb)";
  const fs::path dir = fresh_dir("state");
  const std::string project = quickstart_copy(dir);
  Session s = run_studio_script(dir,
                                "open " + project + "\n"
                                "layout-check opened.json\n"
                                "instruction wave the right hand\n"
                                "wait 0.3\n"
                                "layout-check instructed.json\n"
                                "author offline\n"
                                "weight language 0.7\n"
                                "save saved.toml\n"
                                "solver ppo\n"
                                "wait 0.3\n"
                                "layout-check ppo.json\n"
                                "quit\n");
  ASSERT_EQ(s.rc, 0) << s.output;
  // The Training panel shows the project's solver and budget, not the studio's defaults.
  const auto opened = read_json(dir / "opened.json")["widgets"];
  EXPECT_EQ(opened["training"]["solver"], "mpc") << opened;
  EXPECT_EQ(opened["training"]["iterations"], 200) << opened;
  EXPECT_EQ(opened["instruction_box"], "raise both arms above your head");
  // The Instruction box follows a scripted instruction.
  EXPECT_EQ(read_json(dir / "instructed.json")["widgets"]["instruction_box"], "wave the right hand");
  // A solver chosen later shows that solver's settings from the project.
  const auto ppo = read_json(dir / "ppo.json")["widgets"]["training"];
  EXPECT_EQ(ppo["solver"], "ppo");
  EXPECT_DOUBLE_EQ(ppo["learning_rate"].get<double>(), grove::project::Project{}.solver.ppo.learning_rate);

  // The saved file: the session's instruction and weight, the project's solver unchanged,
  // a description of the new instruction, floats as written, no empty program key.
  const std::string text = read(dir / "saved.toml");
  EXPECT_EQ(text.find("0.69999999999999996"), std::string::npos) << text;
  EXPECT_EQ(text.find("program = ''"), std::string::npos) << text;
  EXPECT_EQ(text.find("raises both arms above its head"), std::string::npos) << "stale description:\n" << text;
  EXPECT_NE(text.find("w_language = 0.7\n"), std::string::npos) << text;
  const auto p = grove::project::load_project((dir / "saved.toml").string());
  EXPECT_EQ(p.task.instruction, "wave the right hand");
  EXPECT_NE(p.description.find("wave the right hand"), std::string::npos) << p.description;
  EXPECT_EQ(p.solver.name, "mpc");
  EXPECT_EQ(p.solver.iterations, 200);
  EXPECT_DOUBLE_EQ(p.reward.w_language, 0.7);
  fs::remove_all(dir);
}

// `video PATH 2` holds 2 s of motion at the control rate, however slowly the preview runs;
// a refused instruction is asserted with expect-fail and the session goes on (exit 0).
TEST(StudioState, VideoLengthAndExpectedRefusal) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb)";
  const fs::path dir = fresh_dir("video");
  const std::string project = quickstart_copy(dir);
  Session s = run_studio_script(dir,
                                "open " + project + "\n"
                                "instruction do a backflip into the sea\n"
                                "expect-fail author offline\n"
                                "instruction raise both arms above your head\n"
                                "author offline\n"
                                "preview on\n"
                                "video clip.mp4 2\n"
                                "quit\n",
                                1280, 720, 240);
  ASSERT_EQ(s.rc, 0) << s.output;
  EXPECT_NE(s.output.find("failed as expected"), std::string::npos) << s.output;
  const auto info = grove::render::probe_video((dir / "clip.mp4").string());
  const auto p = grove::project::load_project(project);
  EXPECT_EQ(info.frames, static_cast<int>(std::lround(2 * p.sim.control_hz))) << s.output;
  fs::remove_all(dir);
}

// A failed line without expect-fail still ends the session with exit 1, naming the line.
TEST(StudioState, UnexpectedFailureStillFailsTheSession) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb)";
  const fs::path dir = fresh_dir("unexpected");
  const std::string project = quickstart_copy(dir);
  Session s = run_studio_script(dir, "open " + project + "\ninstruction do a backflip into the sea\nauthor offline\nquit\n");
  EXPECT_EQ(s.rc, 1) << s.output;
  EXPECT_NE(s.output.find("session.txt:3: author offline:"), std::string::npos) << s.output;
  fs::remove_all(dir);
}

// Every window's text fits at the README's 1280x720 and at 1920x1080, with a preview running
// and a refusal's suggestions shown; the plots carry axes and legends by construction.
TEST(StudioState, NoPanelTextIsClippedAt1280x720And1920x1080) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb)";
  for (auto [w, h] : {std::pair{1280, 720}, std::pair{1920, 1080}}) {
    const fs::path dir = fresh_dir("layout" + std::to_string(w));
    const std::string project = quickstart_copy(dir);
    Session s = run_studio_script(dir,
                                  "open " + project + "\n"
                                  "instruction do a backflip into the sea\n"
                                  "expect-fail author offline\n"
                                  "wait 0.3\n"
                                  "layout-check refused.json\n"
                                  "instruction raise both arms above your head\n"
                                  "author offline\n"
                                  "preview on\n"
                                  "wait 3\n"
                                  "layout-check preview.json\n"
                                  "screenshot shot.png\n"
                                  "quit\n",
                                  w, h, 180);
    ASSERT_EQ(s.rc, 0) << s.output;
    for (const char* f : {"refused.json", "preview.json"}) {
      const auto j = read_json(dir / f);
      EXPECT_EQ(j["width"], w);
      EXPECT_GE(j["windows"].size(), 7u) << j.dump(1);
      EXPECT_TRUE(j["clipped"].empty()) << w << "x" << h << " " << f << ": " << j.dump(1);
    }
    fs::remove_all(dir);
  }
}

// The viewport while the preview runs, with the inspection overlays on: images are drawn in the
// interactive quality (no MSAA resolve), every part is timed, the report carries the viewport
// and the UI frame's parts, and the info overlay's text fits the image.
TEST(StudioState, ViewportReportWhilePreviewingWithOverlays) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb)";
  const fs::path dir = fresh_dir("viewport_report");
  const std::string project = quickstart_copy(dir);
  Session s = run_studio_script(dir,
                                "open " + project + "\n"
                                "author offline\n"
                                "style studio\n"
                                "camera track\n"
                                "overlay forces on\n"
                                "overlay support on\n"
                                "overlay com on\n"
                                "preview on\n"
                                "wait 1\n"
                                "measure\n"
                                "wait 3\n"
                                "layout-check layout.json\n"
                                "quit\n",
                                1280, 720, 240, "--report ui.json");
  ASSERT_EQ(s.rc, 0) << s.output;
  const auto j = read_json(dir / "ui.json");
  const auto& v = j["viewport"];
  EXPECT_EQ(v["style"], "studio");
  EXPECT_GT(v["images"].get<int>(), 0) << j.dump(1);
  EXPECT_GT(v["interactive_images"].get<int>(), 0) << "a running preview draws interactive images";
  EXPECT_GT(v["parts_ms"]["draw"].get<double>(), 0.0);
  EXPECT_GT(v["parts_ms"]["shadow_pass"].get<double>(), 0.0);
  EXPECT_LE(v["ms_per_image"].get<double>() * v["images_per_second"].get<double>(), 1000.0 * 1.05)
      << "one worker cannot finish more image-time than wall time";
  EXPECT_TRUE(j["preview"]["on"].get<bool>());
  EXPECT_GT(j["preview"]["sim_time"].get<double>(), 0.0);
  for (const char* part : {"layout", "upload", "draw", "swap", "idle"}) EXPECT_TRUE(j["ui_frame_parts_ms"].contains(part));
  EXPECT_EQ(j["max_fps"], 60.0);
  const auto layout = read_json(dir / "layout.json");
  EXPECT_FALSE(layout["viewport_overlay"]["clipped"].get<bool>()) << layout["viewport_overlay"].dump();
  EXPECT_GT(layout["viewport_overlay"]["w"].get<double>(), 100.0) << "the info overlay was drawn";
  fs::remove_all(dir);
}
