// A scripted studio session under Xvfb: the real grove-studio binary, driven by --script
// through the same command queue as its widgets. Opens the quickstart project, authors a
// reward, previews it, changes two weights, trains a few iterations in the background, saves
// the project and writes screenshots; then this test checks the saved project and that the
// screenshots are not blank.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include "engine/learn/metrics_log.h"
#include "engine/project/project_file.h"
#include "engine/project/run_folder.h"
#include "render/image_io.h"
#include "tests/sanitizer_slowdown.h"
#include "tests/wall_clock_metrics.h"

namespace fs = std::filesystem;

namespace {

bool have_xvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// Per-channel variance over all pixels: a blank (single-colour) image has 0.
double pixel_variance(const grove::reward::Image& img) {
  double sum = 0, sum2 = 0;
  for (uint8_t v : img.rgb) {
    sum += v;
    sum2 += double(v) * v;
  }
  double n = static_cast<double>(img.rgb.size());
  if (n == 0) return 0;
  double mean = sum / n;
  return sum2 / n - mean * mean;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Session {
  fs::path dir;
  int rc = -1;
  std::string output;
  double seconds = 0;
};

fs::path session_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("grove_studio_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Session run_script(const std::string& name, const std::string& script, int timeout_s = 90) {
  Session s;
  s.dir = fs::temp_directory_path() / ("grove_studio_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(s.dir);
  std::ofstream(s.dir / "session.txt") << script;
  // The studio's own exit code goes to rc.txt: xvfb-run's can differ from it (it exits 5
  // when cleaning up its temporary folder fails, which happens with parallel sessions).
  // The kill bound is for Release; the sanitizer build gets it scaled (tests/sanitizer_slowdown.h).
  std::string cmd = "cd '" + s.dir.string() + "' && rm -f rc.txt && timeout " +
                    std::to_string(grove::test::scaled_seconds(timeout_s)) +
                    " xvfb-run -a -s '-screen 0 1280x720x24' sh -c '\"$0\" \"$@\"; echo $? > rc.txt' '" GROVE_STUDIO
                    "' --script session.txt --settings '" + (s.dir / "studio.toml").string() + "' > out.txt 2>&1";
  auto t0 = std::chrono::steady_clock::now();
  int status = std::system(cmd.c_str());
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (fs::exists(s.dir / "rc.txt")) s.rc = std::stoi("0" + read(s.dir / "rc.txt"));
  s.output = read(s.dir / "out.txt");
  return s;
}

}  // namespace

TEST(StudioSession, ScriptedSessionUnderXvfb) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb)";
  // The quickstart project, with its runs going into the test's folder.
  fs::path dir = session_dir("session");
  auto qs = grove::project::load_project(std::string(GROVE_SOURCE_DIR) + "/projects/quickstart.toml");
  qs.model.path = qs.resolve(qs.model.path);
  qs.output.dir = (dir / "runs").string();
  const std::string quickstart = (dir / "quickstart.toml").string();
  grove::project::save_project(qs, quickstart);
  Session s = run_script("session",
                         "# scripted session (tests/app/studio_session_test.cpp)\n"
                         "open " + quickstart + "\n"
                         "instruction raise both arms above your head\n"
                         "author offline\n"
                         "preview on\n"
                         "wait 1.5\n"
                         "screenshot preview.png\n"
                         "weight language 0.5\n"
                         "weight language/left_hand_height_reward 2.5\n"
                         "style studio\n"
                         "solver ppo\n"
                         "train 2\n"
                         "screenshot trained.png\n"
                         "save saved/project.toml\n"
                         "quit\n");
  ASSERT_EQ(s.rc, 0) << s.output;
  EXPECT_LT(s.seconds, grove::test::scaled_seconds(80.0));
  // The preview plans with the project's MPC settings, as `grove run` does.
  EXPECT_NE(s.output.find("preview: " + std::to_string(qs.solver.mpc.rollouts) + " rollouts"), std::string::npos)
      << s.output;

  // The saved project loads with the same reader the CLI uses, with the changes.
  auto p = grove::project::load_project((s.dir / "saved/project.toml").string());
  EXPECT_EQ(p.task.instruction, "raise both arms above your head");
  EXPECT_EQ(p.name, "quickstart");
  EXPECT_DOUBLE_EQ(p.reward.w_language, 0.5);  // the weights the script changed
  // A program component's weight is saved too (only the ones not 1), so `grove run` replays it.
  EXPECT_EQ(p.reward.component_weights, (std::map<std::string, double>{{"left_hand_height_reward", 2.5}}));
  EXPECT_EQ(p.reward.author, "offline");
  // Training ran in the background and wrote a checkpoint into the project's output dir.
  fs::path ckpt = s.dir / "runs" / "studio-quickstart" / "checkpoints";
  EXPECT_TRUE(fs::exists(ckpt) && !fs::is_empty(ckpt)) << ckpt;
  // Paths were rebased onto the new folder: the model still resolves.
  EXPECT_TRUE(fs::exists(p.resolve(p.model.path))) << p.resolve(p.model.path);

  for (const char* shot : {"preview.png", "trained.png"}) {
    auto img = grove::render::read_png((s.dir / shot).string());
    EXPECT_EQ(img.width, 1280);
    EXPECT_EQ(img.height, 720);
    EXPECT_GT(pixel_variance(img), 100.0) << shot << " looks blank";
  }
  fs::remove_all(s.dir);
}

TEST(StudioSession, BadScriptLineFailsWithItsLineNumber) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb)";
  session_dir("badline");
  Session s = run_script("badline", "log hello\nopen /no/such/project.toml\nquit\n", 30);
  EXPECT_EQ(s.rc, 1) << s.output;
  EXPECT_NE(s.output.find("session.txt:2: open /no/such/project.toml:"), std::string::npos) << s.output;
  fs::remove_all(s.dir);
}

// The viewport scorer is built from the project's [scorer] section.
TEST(StudioSession, ScorerFollowsTheProjectsScorerSection) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb)";
  fs::path dir = session_dir("scorer");
  auto qs = grove::project::load_project(std::string(GROVE_SOURCE_DIR) + "/projects/quickstart.toml");
  qs.model.path = qs.resolve(qs.model.path);
  qs.scorer.config.kind = "pose2clip";
  qs.scorer.config.pose2clip_model = (dir / "no_such_pose2clip.pt").string();
  const std::string project = (dir / "scorer.toml").string();
  grove::project::save_project(qs, project);
  Session s = run_script("scorer", "open " + project + "\nquit\n", 30);
  EXPECT_EQ(s.rc, 0) << s.output;
  EXPECT_NE(s.output.find("no_such_pose2clip.pt"), std::string::npos) << s.output;
  fs::remove_all(dir);
}

TEST(StudioSession, FramesReportHasFrameTimes) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb)";
  fs::path dir = fs::temp_directory_path() / ("grove_studio_frames_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string cmd = "cd '" + dir.string() + "' && timeout " + std::to_string(grove::test::scaled_seconds(60)) +
                    " xvfb-run -a -s '-screen 0 1280x720x24' '" GROVE_STUDIO
                    "' --frames 40 --report ui.json --settings studio.toml > out.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(dir / "out.txt");
  std::string report = read(dir / "ui.json");
  for (const char* key : {"\"fps\"", "\"p50\"", "\"p95\"", "\"p99\"", "\"max\"", "\"mean\""})
    EXPECT_NE(report.find(key), std::string::npos) << key << " missing in " << report;
  fs::remove_all(dir);
}

// Closing while training (a script `quit` takes the same path as the window's close
// button): the studio stops the run, which writes a checkpoint, and exits 0.
TEST(StudioSession, QuitWhileTrainingStopsWithCheckpoint) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb)";
  fs::path dir = session_dir("quit");
  auto qs = grove::project::load_project(std::string(GROVE_SOURCE_DIR) + "/projects/quickstart.toml");
  qs.model.path = qs.resolve(qs.model.path);
  qs.output.dir = (dir / "runs").string();
  grove::project::save_project(qs, (dir / "quickstart.toml").string());
  Session s = run_script("quit",
                         "open " + (dir / "quickstart.toml").string() + "\n"
                         "author offline\n"
                         "solver ppo\n"
                         "train-start 0\n"
                         "wait 2\n"
                         "quit\n");
  ASSERT_EQ(s.rc, 0) << s.output;
  fs::path ckpt = s.dir / "runs" / "studio-quickstart" / "checkpoints";
  ASSERT_TRUE(fs::exists(ckpt)) << ckpt;
  bool latest = false;
  for (auto& e : fs::directory_iterator(ckpt)) latest |= e.path().filename().string().rfind("latest", 0) == 0;
  EXPECT_TRUE(latest) << "no latest checkpoint in " << ckpt;
  fs::remove_all(s.dir);
}

// Issue 14: a studio session and `grove run` of the project it saved optimise the same reward
// with the same settings — every logged value of the deterministic iterations is identical
// (throughput aside). The session changes two weights first, so the saved file carries them.
TEST(StudioSession, SavedSessionTrainsLikeGroveRun) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb)";
  fs::path dir = session_dir("same");
  auto qs = grove::project::load_project(std::string(GROVE_SOURCE_DIR) + "/projects/quickstart.toml");
  qs.model.path = qs.resolve(qs.model.path);
  qs.output.dir = (dir / "runs").string();
  qs.output.video = false;
  qs.solver.name = "ppo";
  qs.solver.eval_episodes = 1;
  qs.solver.ppo.rollout_steps = 16;
  qs.solver.ppo.minibatches = 2;
  qs.solver.ppo.epochs = 2;
  qs.sim.num_envs = 2;
  qs.task.episode_seconds = 1.0;
  const std::string project = (dir / "small.toml").string();
  grove::project::save_project(qs, project);
  Session s = run_script("same",
                         "open " + project + "\n"
                         "author offline\n"
                         "weight language 0.5\n"
                         "weight language/left_hand_height_reward 2.5\n"
                         "train 3\n"
                         "save saved/project.toml\n"
                         "quit\n",
                         120);
  ASSERT_EQ(s.rc, 0) << s.output;
  const fs::path saved = s.dir / "saved" / "project.toml";
  const std::string cmd = std::string("'" GROVE_CLI "' run '") + saved.string() + "' --iterations 3 --no-video -q > '" +
                          (s.dir / "run.txt").string() + "' 2>&1";
  int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc)) << read(s.dir / "run.txt");
  // The run folder grove run made (the one that is not the studio's).
  fs::path cli_run;
  for (auto& e : fs::directory_iterator(s.dir / "runs"))
    if (e.path().filename().string().rfind("studio-", 0) != 0) cli_run = e.path();
  ASSERT_FALSE(cli_run.empty()) << read(s.dir / "run.txt");
  auto rows = [](const fs::path& run) {
    return grove::learn::MetricsLog::read_jsonl(grove::project::RunFolder(run.string()).metrics_jsonl());
  };
  const auto studio = rows(s.dir / "runs" / "studio-quickstart");
  const auto cli = rows(cli_run);
  ASSERT_EQ(studio.size(), 3u) << s.output;
  ASSERT_EQ(cli.size(), studio.size()) << read(s.dir / "run.txt");
  size_t compared = 0;
  for (size_t i = 0; i < cli.size(); ++i) {
    EXPECT_EQ(cli[i].iteration, studio[i].iteration);
    EXPECT_EQ(cli[i].env_steps, studio[i].env_steps);
    ASSERT_EQ(cli[i].values.size(), studio[i].values.size()) << "iteration " << i;
    for (size_t k = 0; k < cli[i].values.size(); ++k) {
      const auto& [name, a] = cli[i].values[k];
      const double b = studio[i].values[k].second;
      EXPECT_EQ(name, studio[i].values[k].first);
      if (grove::test::is_wall_clock_metric(name)) continue;
      EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b)))
          << name << " at iteration " << i << ": grove run " << a << ", studio " << b;
      ++compared;
    }
  }
  EXPECT_GT(compared, 30u);
  fs::remove_all(s.dir);
}
