// The studio's UI-free pieces: script parsing (errors name the line), the script runner's
// waiting rules, frame statistics, ring buffers for plots, settings round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/studio/core/commands.h"
#include "app/studio/core/frame_stats.h"
#include "app/studio/core/script.h"
#include "app/studio/core/settings.h"
#include "app/studio/core/studio_state.h"

using namespace grove::studio;

TEST(StudioScript, ParsesEveryCommandKind) {
  auto steps = parse_script(
      "# a session\n"
      "open projects/quickstart.toml\n"
      "\n"
      "instruction raise both arms above your head\n"
      "author offline\n"
      "preview on\n"
      "rollouts 32\n"
      "wait 0.5\n"
      "weight upright 0.5\n"
      "train 3\n"
      "style studio\n"
      "overlay skeleton on\n"
      "screenshot out dir/shot.png\n"
      "save /tmp/x.toml\n"
      "quit\n",
      "s.txt");
  // `author offline` is two steps (choose, author).
  ASSERT_EQ(steps.size(), 14u);
  EXPECT_EQ(steps[0].line, 2);
  EXPECT_EQ(std::get<OpenProject>(*steps[0].command).path, "projects/quickstart.toml");
  EXPECT_EQ(std::get<SetInstruction>(*steps[1].command).text, "raise both arms above your head");
  EXPECT_TRUE(std::get<SetAuthor>(*steps[2].command).kind_only);
  EXPECT_TRUE(std::holds_alternative<Author>(*steps[3].command));
  EXPECT_TRUE(std::get<SetPreview>(*steps[4].command).on);
  EXPECT_EQ(std::get<PreviewSettings>(*steps[5].command).rollouts, 32);
  EXPECT_FALSE(steps[6].command.has_value());
  EXPECT_DOUBLE_EQ(steps[6].wait_s, 0.5);
  EXPECT_EQ(std::get<SetWeight>(*steps[7].command).component, "upright");
  EXPECT_EQ(steps[8].train_iterations, 3);
  EXPECT_EQ(std::get<Screenshot>(*steps[11].command).path, "out dir/shot.png");
  EXPECT_TRUE(std::holds_alternative<Quit>(*steps[13].command));  // lint: not a body state
  EXPECT_EQ(steps[13].line, 15);  // lint: not a body state
}

TEST(StudioScript, ErrorsNameTheLine) {
  auto expect_error = [](const std::string& text, const std::string& needle) {
    try {
      parse_script(text, "s.txt");
      FAIL() << "no error for: " << text;
    } catch (const ScriptError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("open a.toml\nfly away\n", "s.txt:2: unknown command 'fly'");
  expect_error("\n\nweight upright lots\n", "s.txt:3: weight must be a number");
  expect_error("train 0\n", "s.txt:1: train needs at least 1");
  expect_error("wait -1\n", "s.txt:1: wait must be >= 0");
  expect_error("preview maybe\n", "s.txt:1: expected on or off");
  expect_error("style cartoon\n", "s.txt:1: style must be sim or studio");
  expect_error("overlay ghosts on\n", "s.txt:1: overlay must be skeleton, contacts, forces, com, support, info or timings");
  // The inspection overlays parse to their names.
  const auto ov = parse_script("overlay forces on\noverlay support off\n", "s.txt");
  EXPECT_EQ(std::get<ViewOverlay>(*ov[0].command).name, "forces");
  EXPECT_FALSE(std::get<ViewOverlay>(*ov[1].command).on);
  expect_error("program /no/such/file.ts\n", "s.txt:1: cannot read program file");
}

TEST(StudioScript, RunnerWaitsForAcksAndNamesFailedLine) {
  auto steps = parse_script("log one\nsave\nlog three\n", "s.txt");
  ScriptRunner r(steps, "s.txt");
  Commands q;
  StudioState st;
  Acks acks;
  EXPECT_EQ(r.step(st, acks, q, 0.0), ScriptRunner::Status::Running);
  auto first = q.drain();
  ASSERT_EQ(first.size(), 1u);
  // Not acknowledged: nothing new is pushed.
  EXPECT_EQ(r.step(st, acks, q, 0.1), ScriptRunner::Status::Running);
  EXPECT_TRUE(q.drain().empty());
  acks.controller_done = first[0].seq;
  EXPECT_EQ(r.step(st, acks, q, 0.2), ScriptRunner::Status::Running);
  auto second = q.drain();
  ASSERT_EQ(second.size(), 1u);
  acks.failed_seq = second[0].seq;
  acks.failed_reason = "no project to save";
  EXPECT_EQ(r.step(st, acks, q, 0.3), ScriptRunner::Status::Failed);
  EXPECT_EQ(r.error(), "s.txt:2: save: no project to save");
}

TEST(StudioScript, WaitLetsTimePassAndTrainWaitsForIterations) {
  auto steps = parse_script("wait 1.0\ntrain 3\nquit\n", "s.txt");
  ScriptRunner r(steps, "s.txt");
  Commands q;
  StudioState st;
  Acks acks;
  EXPECT_EQ(r.step(st, acks, q, 0.0), ScriptRunner::Status::Running);
  EXPECT_EQ(r.step(st, acks, q, 0.5), ScriptRunner::Status::Running);
  EXPECT_TRUE(q.drain().empty());
  EXPECT_EQ(r.step(st, acks, q, 1.1), ScriptRunner::Status::Running);  // wait over: train pushed
  auto train = q.drain();
  ASSERT_EQ(train.size(), 1u);
  acks.controller_done = train[0].seq;
  st.training.phase = TrainingView::Phase::Running;
  st.training.iteration = 2;
  EXPECT_EQ(r.step(st, acks, q, 1.2), ScriptRunner::Status::Running);
  EXPECT_TRUE(q.drain().empty());
  st.training.iteration = 3;
  EXPECT_EQ(r.step(st, acks, q, 1.3), ScriptRunner::Status::Running);  // still finishing
  EXPECT_TRUE(q.drain().empty());
  st.training.phase = TrainingView::Phase::Done;
  EXPECT_EQ(r.step(st, acks, q, 1.4), ScriptRunner::Status::Done);  // quit pushed, script ends
  EXPECT_TRUE(std::holds_alternative<Quit>(q.drain().at(0).command));
}

TEST(StudioScript, TrainingFailureFailsTheLine) {
  auto steps = parse_script("train 5\n", "s.txt");
  ScriptRunner r(steps, "s.txt");
  Commands q;
  StudioState st;
  Acks acks;
  r.step(st, acks, q, 0.0);
  acks.controller_done = q.drain().at(0).seq;
  st.training.phase = TrainingView::Phase::Failed;
  st.training.status = "reward returned NaN";
  EXPECT_EQ(r.step(st, acks, q, 0.1), ScriptRunner::Status::Failed);
  EXPECT_NE(r.error().find("s.txt:1: train 5: training failed: reward returned NaN"), std::string::npos);
}

TEST(StudioCommands, QueueIsOrderedAndWindowCommandsAreKnown) {
  Commands q;
  EXPECT_EQ(q.push(OpenProject{"a"}), 1u);
  EXPECT_EQ(q.push(Screenshot{"b.png"}), 2u);
  auto d = q.drain();
  ASSERT_EQ(d.size(), 2u);
  EXPECT_FALSE(is_window_command(d[0].command));
  EXPECT_TRUE(is_window_command(d[1].command));
  EXPECT_EQ(command_name(d[0].command), "open");
  EXPECT_EQ(q.last_seq(), 2u);
}

TEST(StudioFrameStats, PercentilesAndFps) {
  FrameStats fs(2);
  fs.add(1.0);  // warm-up, ignored
  fs.add(1.0);
  for (int i = 1; i <= 100; ++i) fs.add(i / 1000.0);  // 1..100 ms
  auto s = fs.summary();
  EXPECT_EQ(s.frames, 100);
  EXPECT_EQ(s.warmup, 2);
  EXPECT_NEAR(s.mean_ms, 50.5, 1e-9);
  EXPECT_NEAR(s.p50_ms, 50.5, 1e-9);
  EXPECT_NEAR(s.p99_ms, 99.01, 1e-9);
  EXPECT_NEAR(s.max_ms, 100.0, 1e-9);
  EXPECT_NEAR(s.fps, 100 / 5.05, 1e-9);
  auto j = nlohmann::json::parse(report_json(s, 1280, 720, "llvmpipe", true, 3));
  EXPECT_EQ(j["width"], 1280);
  EXPECT_NEAR(j["frame_ms"]["p95"].get<double>(), 95.05, 1e-9);
}

TEST(StudioRing, PlotsOldestFirstWhenFull) {
  Ring r(4);
  for (int i = 1; i <= 6; ++i) r.push(static_cast<float>(i));
  EXPECT_EQ(r.size(), 4u);
  EXPECT_EQ(r.values(), (std::vector<float>{3, 4, 5, 6}));
  EXPECT_EQ(r.data()[r.offset()], 3.0f);
  EXPECT_EQ(r.last(), 6.0f);
  EXPECT_EQ(r.min(), 3.0f);
  EXPECT_EQ(r.max(), 6.0f);
}

TEST(StudioSettings, RoundTripWithoutKey) {
  auto dir = std::filesystem::temp_directory_path() / "grove_studio_settings_test";
  std::filesystem::remove_all(dir);
  std::string path = (dir / "sub" / "studio.toml").string();
  Settings s;
  s.author = "llm";
  s.llm_base_url = "http://127.0.0.1:8080/v1";
  s.llm_key_env = "MY_KEY";
  s.add_recent("/a/one.toml");
  s.add_recent("/a/two.toml");
  s.add_recent("/a/one.toml");
  ASSERT_EQ(save_settings(s, path), "");
  std::string warning;
  Settings t = load_settings(path, &warning);
  EXPECT_EQ(warning, "");
  EXPECT_EQ(t.author, "llm");
  EXPECT_EQ(t.llm_base_url, s.llm_base_url);
  EXPECT_EQ(t.llm_key_env, "MY_KEY");
  EXPECT_EQ(t.recent, (std::vector<std::string>{"/a/one.toml", "/a/two.toml"}));
  // A broken file falls back to defaults with a warning.
  { std::ofstream(path) << "author = \n"; }
  t = load_settings(path, &warning);
  EXPECT_EQ(t.author, "offline");
  EXPECT_NE(warning.find("using defaults"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// Issue 18: `expect-fail LINE` asserts a failure and goes on; a success there fails the script.
TEST(StudioScript, ExpectFailAssertsAFailureAndContinues) {
  auto steps = parse_script("instruction do a backflip\nexpect-fail author offline\nlog after\n", "s.txt");
  ASSERT_EQ(steps.size(), 4u);  // instruction, choose author, author, log
  EXPECT_FALSE(steps[1].expect_fail);  // choosing the author cannot fail
  EXPECT_TRUE(steps[2].expect_fail);
  ScriptRunner r(steps, "s.txt");
  Commands q;
  StudioState st;
  Acks acks;
  for (int i = 0; i < 2; ++i) {  // instruction, choose author: acknowledged
    EXPECT_EQ(r.step(st, acks, q, 0.1 * i), ScriptRunner::Status::Running);
    acks.controller_done = q.drain().at(0).seq;
  }
  EXPECT_EQ(r.step(st, acks, q, 0.3), ScriptRunner::Status::Running);
  auto author = q.drain();
  ASSERT_EQ(author.size(), 1u);
  ASSERT_TRUE(std::holds_alternative<Author>(author[0].command));
  acks.failed_seq = author[0].seq;
  acks.failed_reason = "outside the offline vocabulary";
  EXPECT_EQ(r.step(st, acks, q, 0.4), ScriptRunner::Status::Running);  // goes on: log pushed
  auto log = q.drain();
  ASSERT_EQ(log.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<LogMessage>(log[0].command));
  auto notes = r.take_notes();
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("s.txt:2: failed as expected: outside the offline vocabulary"), std::string::npos);
  acks.controller_done = log[0].seq;
  EXPECT_EQ(r.step(st, acks, q, 0.5), ScriptRunner::Status::Done);
  EXPECT_TRUE(r.failures().empty());
}

TEST(StudioScript, ExpectFailOnASucceedingLineFailsTheScript) {
  auto steps = parse_script("expect-fail log fine\n", "s.txt");
  ScriptRunner r(steps, "s.txt");
  Commands q;
  StudioState st;
  Acks acks;
  r.step(st, acks, q, 0.0);
  acks.controller_done = q.drain().at(0).seq;
  EXPECT_EQ(r.step(st, acks, q, 0.1), ScriptRunner::Status::Failed);
  EXPECT_EQ(r.error(), "s.txt:1: log fine: expected this line to fail, but it succeeded");
}

// `on-error continue`: failed lines are recorded (the session exits 1) and the rest runs.
TEST(StudioScript, OnErrorContinueRecordsFailuresAndGoesOn) {
  auto steps = parse_script("on-error continue\nsave\nlog still here\non-error stop\nsave\n", "s.txt");
  ScriptRunner r(steps, "s.txt");
  Commands q;
  StudioState st;
  Acks acks;
  r.step(st, acks, q, 0.0);
  auto save = q.drain().at(0);
  acks.failed_seq = save.seq;
  acks.failed_reason = "no project to save";
  EXPECT_EQ(r.step(st, acks, q, 0.1), ScriptRunner::Status::Running);
  ASSERT_EQ(r.failures().size(), 1u);
  EXPECT_EQ(r.failures()[0], "s.txt:2: save: no project to save");
  auto log = q.drain().at(0);
  EXPECT_TRUE(std::holds_alternative<LogMessage>(log.command));
  acks.controller_done = log.seq;
  r.step(st, acks, q, 0.2);  // on-error stop, then the second save
  auto save2 = q.drain().at(0);
  acks.failed_seq = save2.seq;
  EXPECT_EQ(r.step(st, acks, q, 0.3), ScriptRunner::Status::Failed);
  EXPECT_EQ(r.error(), "s.txt:5: save: no project to save");
}

TEST(StudioScript, VideoWaitsForTheFileAndSolverAndLayoutCheckParse) {
  auto steps = parse_script("video out.mp4 2\nsolver ppo\nlayout-check l.json\n", "s.txt");
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_DOUBLE_EQ(std::get<RecordVideo>(*steps[0].command).seconds, 2.0);
  EXPECT_TRUE(steps[0].wait_export);
  EXPECT_EQ(std::get<TrainSettings>(*steps[1].command).solver, "ppo");
  EXPECT_EQ(std::get<LayoutCheck>(*steps[2].command).path, "l.json");
  EXPECT_TRUE(is_window_command(*steps[2].command));
  EXPECT_THROW(parse_script("video a.mp4 0\n", "s.txt"), ScriptError);
  EXPECT_THROW(parse_script("solver adam\n", "s.txt"), ScriptError);
  EXPECT_THROW(parse_script("expect-fail wait 1\n", "s.txt"), ScriptError);
  EXPECT_THROW(parse_script("on-error maybe\n", "s.txt"), ScriptError);
  // The runner holds the line until the recording is written.
  ScriptRunner r(steps, "s.txt");
  Commands q;
  StudioState st;
  Acks acks;
  r.step(st, acks, q, 0.0);
  acks.controller_done = q.drain().at(0).seq;
  st.exports.recording = true;
  EXPECT_EQ(r.step(st, acks, q, 0.1), ScriptRunner::Status::Running);
  EXPECT_TRUE(q.drain().empty());
  st.exports.recording = false;
  EXPECT_EQ(r.step(st, acks, q, 0.2), ScriptRunner::Status::Running);
  EXPECT_EQ(q.drain().size(), 1u);  // solver pushed
}
