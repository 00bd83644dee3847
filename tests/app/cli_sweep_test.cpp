// grove sweep through the binary: a 3 x 2 sweep (learning rates x seeds) of a tiny cartpole
// PPO project runs locally, records every job and summarises them; a second run has nothing
// left to do; the Slurm script passes `bash -n` and, with a faked SLURM_ARRAY_TASK_ID, runs
// that array task's job of the same expansion (dry run).
#include <gtest/gtest.h>

#include "tests/app/cli_test_util.h"

using namespace grove::clitest;

namespace {

fs::path sweep_file(const fs::path& dir, const std::string& extra = "") {
  cartpole_ppo_project(dir, 10);
  const fs::path p = dir / "lr.toml";
  write_text(p, "project = \"cartpole_ppo.toml\"\ncommand = \"train\"\niterations = 2\nseeds = [1, 2]\n" + extra +
                    "[settings]\n\"solver.ppo.learning_rate\" = [1e-3, 3e-3, 1e-2]\n");
  return p;
}

// A shell command (stdout + stderr).
CliResult run_shell(const std::string& cmd) {
  CliResult r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int st = pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(CliSweep, ThreeByTwoRunsLocallyAndSummarises) {
  fs::path dir = temp_dir("sweep");
  const fs::path sweep = sweep_file(dir);
  CliResult r = run_grove("sweep '" + sweep.string() + "' --jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;
  const fs::path out = dir / "sweeps/lr";
  for (int i = 0; i < 6; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "job-%03d", i);
    const std::string proj = read_text(out / name / "project.toml");
    // seeds outer, learning rates inner: job i = seed (i / 3), rate (i % 3)
    EXPECT_NE(proj.find("seed = " + std::to_string(1 + i / 3)), std::string::npos) << name << "\n" << proj;
    const char* rates[] = {"0.001", "0.003", "0.01"};
    EXPECT_NE(proj.find(std::string("learning_rate = ") + rates[i % 3]), std::string::npos) << name << "\n" << proj;
    EXPECT_NE(proj.find("iterations = 2"), std::string::npos) << proj;
    EXPECT_TRUE(fs::exists(out / name / "finished.json"));
    EXPECT_EQ(only_run(out / name / "runs").empty(), false);
  }
  const std::string csv = read_text(out / "summary.csv");
  EXPECT_EQ(lines(csv), 7) << csv;
  EXPECT_NE(csv.find("5,done,\"seed=2 solver.ppo.learning_rate=0.01\",2,"), std::string::npos) << csv;
  EXPECT_NE(r.output.find("best_return"), std::string::npos) << r.output;

  CliResult again = run_grove("sweep '" + sweep.string() + "'");
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("6 jobs, 0 to run"), std::string::npos) << again.output;
  fs::remove_all(dir);
}

TEST(CliSweep, SlurmScriptIsValidBashAndRunsItsArrayTask) {
  fs::path dir = temp_dir("sweep_slurm");
  const fs::path sweep = sweep_file(dir);
  CliResult r = run_grove("sweep '" + sweep.string() + "' --slurm");
  ASSERT_EQ(r.code, 0) << r.output;
  const fs::path script = dir / "sweeps/lr/sweep.sbatch";
  const std::string text = read_text(script);
  EXPECT_NE(text.find("#SBATCH --array=0-5"), std::string::npos) << text;
  const std::string q = "'" + script.string() + "'";
  CliResult syntax = run_shell("bash -n " + q);
  EXPECT_EQ(syntax.code, 0) << syntax.output << text;
  CliResult outside = run_shell("env -u SLURM_ARRAY_TASK_ID bash " + q);  // no SLURM_ARRAY_TASK_ID: refuses
  EXPECT_NE(outside.code, 0);
  EXPECT_NE(outside.output.find("SLURM_ARRAY_TASK_ID is not set"), std::string::npos) << outside.output;
  CliResult task = run_shell("SLURM_ARRAY_TASK_ID=4 GROVE_SWEEP_DRY_RUN=1 bash " + q);
  EXPECT_EQ(task.code, 0) << task.output;
  EXPECT_NE(task.output.find("job 4: seed=2 solver.ppo.learning_rate=0.003"), std::string::npos) << task.output;
  EXPECT_NE(task.output.find("job-004/project.toml"), std::string::npos) << task.output;
  fs::remove_all(dir);
}

TEST(CliSweep, BadSweepFilesAreClearErrors) {
  fs::path dir = temp_dir("sweep_bad");
  cartpole_ppo_project(dir, 2);
  write_text(dir / "a.toml", "project = \"cartpole_ppo.toml\"\n[settings]\n\"solver.ppo.learning_rat\" = [1e-3]\n");
  CliResult a = run_grove("sweep '" + (dir / "a.toml").string() + "' --dry-run");
  EXPECT_EQ(a.code, 3) << a.output;
  EXPECT_NE(a.output.find("learning_rat"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("learning_rate"), std::string::npos) << a.output;  // the nearest valid key
  write_text(dir / "b.toml", "project = \"cartpole_ppo.toml\"\nseeds = [1, -2]\n");
  CliResult b = run_grove("sweep '" + (dir / "b.toml").string() + "'");
  EXPECT_EQ(b.code, 3) << b.output;
  EXPECT_NE(b.output.find("b.toml:2"), std::string::npos) << b.output;
  write_text(dir / "c.toml", "project = \"nope.toml\"\n");
  CliResult c = run_grove("sweep '" + (dir / "c.toml").string() + "'");
  EXPECT_EQ(c.code, 3) << c.output;
  EXPECT_NE(c.output.find("does not exist"), std::string::npos) << c.output;
  fs::remove_all(dir);
}
