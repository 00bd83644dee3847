// The front ends keep only presentation (issue 14): no trainer, author or play-loop assembly
// in app/ and no external program run by the studio (scripts/lint_front_ends.sh).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

TEST(FrontEnds, NoEngineAssemblyAndNoExternalPrograms) {
  const std::string cmd = std::string(GROVE_SOURCE_DIR) + "/scripts/lint_front_ends.sh > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "run scripts/lint_front_ends.sh for the offending lines";
}

// The lint flags each kind of line it exists for (all three checks), in a file of a fixture
// tree, and passes the same tree without it.
TEST(FrontEnds, LintCatchesAssemblyExternalProgramsAndLayering) {
  namespace fs = std::filesystem;
  const std::string lint = std::string(GROVE_SOURCE_DIR) + "/scripts/lint_front_ends.sh";
  const fs::path root = fs::temp_directory_path() / ("grove_lint_front_ends_" + std::to_string(::getpid()));
  const auto flags = [&](const std::string& file, const std::string& line) {
    fs::remove_all(root);
    fs::create_directories((root / file).parent_path());
    std::ofstream(root / file) << "// fixture\n" << line << "\n";
    const std::string cmd = lint + " " + root.string() + " > /dev/null 2>&1";
    return std::system(cmd.c_str()) != 0;
  };
  // 1. engine assembly anywhere in app/
  EXPECT_TRUE(flags("app/cli/cmd_x.cpp", "auto algo = learn::make_algorithm(cfg);"));
  EXPECT_TRUE(flags("app/studio/parts/x.cpp", "learn::Trainer trainer(opts);"));
  EXPECT_TRUE(flags("app/bench/bench_x.cpp", "env::VecEnv envs(n, make);"));
  EXPECT_TRUE(flags("app/studio/parts/x.cpp", "reward::OfflineAuthor author;"));
  EXPECT_TRUE(flags("app/cli/cmd_x.cpp", "#include <httplib.h>"));
  // 2. an external program from what the studio compiles
  EXPECT_TRUE(flags("app/studio/parts/x.cpp", "std::system(\"grove render\");"));
  EXPECT_TRUE(flags("app/panels/x.cpp", "int rc = system(cmd.c_str());"));
  EXPECT_TRUE(flags("app/studio/ui/x.cpp", "FILE* p = popen(cmd, \"r\");"));
  EXPECT_TRUE(flags("app/media/x.cpp", "execvp(argv[0], argv);"));
  EXPECT_TRUE(flags("app/studio/core/x.cpp", "posix_spawn(&pid, exe, nullptr, nullptr, argv, environ);"));
  EXPECT_TRUE(flags("app/studio/core/x.cpp", "pid_t pid = fork();"));
  // 3. layering: the renderer below the project layer and the app, the engine below both
  EXPECT_TRUE(flags("render/x.cpp", "#include \"engine/project/project.h\""));
  EXPECT_TRUE(flags("render/x.cpp", "#include \"app/media/render_job.h\""));
  EXPECT_TRUE(flags("engine/eval/x.cpp", "#include \"render/scene.h\""));
  EXPECT_TRUE(flags("engine/project/x.cpp", "#include \"app/media/trajectory_video.h\""));
  // ... and not the lines that only look alike
  EXPECT_FALSE(flags("app/studio/parts/x.cpp", "std::filesystem::path p(dir);"));
  EXPECT_FALSE(flags("app/cli/cmd_x.cpp", "std::system(cmd.c_str());  // the CLI may run programs"));
  EXPECT_FALSE(flags("render/x.cpp", "#include \"engine/sim/state_csv.h\""));
  EXPECT_FALSE(flags("app/cli/cmd_x.cpp", "#include \"render/scene.h\""));
  fs::remove_all(root);
}
