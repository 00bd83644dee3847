// grove gallery end to end: two short instructions (one the offline author refuses),
// the page, the JSON, the overview image, resume, and the reason of every failure.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/app/cli_test_util.h"

using namespace grove::clitest;

TEST(CliGallery, RunsAListWritesThePageAndResumes) {
  fs::path dir = temp_dir("gallery");
  write_text(dir / "list.txt", "# two instructions\nraise both arms above the head\n\njuggle three flaming torches\n");
  auto with = [&](const char* seconds) {
    return "gallery --instructions '" + (dir / "list.txt").string() + "' --out '" + (dir / "g").string() +
           "' --seconds " + seconds + " --jobs 2";
  };
  const std::string args = with("0.5");
  CliResult r = run_grove(args);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("2 to run"), std::string::npos) << r.output;
  for (const char* f : {"gallery.md", "gallery.json", "gallery.png"}) EXPECT_TRUE(fs::exists(dir / "g" / f)) << f << r.output;
  EXPECT_GT(fs::file_size(dir / "g" / "gallery.png"), 1000u);

  auto j = nlohmann::json::parse(read_text(dir / "g" / "gallery.json"));
  EXPECT_EQ(j.at("total").get<int>(), 2);
  EXPECT_EQ(j.at("solver"), "mpc");
  ASSERT_EQ(j.at("entries").size(), 2u);
  const auto& arms = j.at("entries")[0];
  EXPECT_EQ(arms.at("instruction"), "raise both arms above the head");
  ASSERT_TRUE(arms.at("status") == "pass" || arms.at("status") == "fail") << arms.dump(2);
  ASSERT_TRUE(arms.at("no_fall").is_object()) << arms.dump(2);
  ASSERT_EQ(arms.at("checks").size(), 1u);
  EXPECT_EQ(arms.at("checks")[0].at("name"), "hands_above_head");
  EXPECT_TRUE(arms.at("naturalness").contains("foot_slide_mps"));
  EXPECT_TRUE(fs::exists(dir / "g" / arms.at("sheet").get<std::string>())) << arms.dump(2);
  // Every failed check is a reason, with its detail.
  size_t failed = (arms.at("no_fall").at("passed").get<bool>() ? 0 : 1) + (arms.at("checks")[0].at("passed").get<bool>() ? 0 : 1);
  EXPECT_EQ(arms.at("reasons").size(), failed) << arms.dump(2);
  if (failed) {
    EXPECT_NE(arms.at("reasons")[0].get<std::string>().find(" s"), std::string::npos);
  }
  // The refused instruction fails with the author's reason.
  const auto& juggle = j.at("entries")[1];
  EXPECT_EQ(juggle.at("status"), "error") << juggle.dump(2);
  EXPECT_EQ(juggle.at("exit_code").get<int>(), 3);
  ASSERT_EQ(juggle.at("reasons").size(), 1u);
  EXPECT_NE(juggle.at("reasons")[0].get<std::string>().find("juggle"), std::string::npos) << juggle.dump(2);

  std::string md = read_text(dir / "g" / "gallery.md");
  EXPECT_NE(md.find("| 1 | [raise both arms above the head]"), std::string::npos) << md;
  EXPECT_NE(md.find("hands_above_head"), std::string::npos) << md;
  EXPECT_NE(md.find("juggle"), std::string::npos) << md;
  EXPECT_NE(md.find("gallery.png"), std::string::npos) << md;

  // Resume: a second invocation re-runs nothing and writes the same table.
  auto stamp = fs::last_write_time(dir / "g" / "runs" / "01-raise-both-arms-above-the-head" / "outcome.json");
  CliResult again = run_grove(args);
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("2 complete, 0 to run"), std::string::npos) << again.output;
  EXPECT_EQ(fs::last_write_time(dir / "g" / "runs" / "01-raise-both-arms-above-the-head" / "outcome.json"), stamp);
  EXPECT_EQ(read_text(dir / "g" / "gallery.md"), md);

  // An interrupted run (no outcome) is run again; the complete one is not.
  fs::remove(dir / "g" / "runs" / "02-juggle-three-flaming-torches" / "outcome.json");
  CliResult third = run_grove(args);
  EXPECT_NE(third.output.find("1 complete, 1 to run"), std::string::npos) << third.output;
  // Another budget is another result: both run again.
  CliResult longer = run_grove(with("0.6"));
  EXPECT_NE(longer.output.find("0 complete, 2 to run"), std::string::npos) << longer.output;
  fs::remove_all(dir);
}

TEST(CliGallery, BadListIsAnInputError) {
  fs::path dir = temp_dir("gallery-bad");
  write_text(dir / "empty.txt", "# nothing\n\n");
  CliResult r = run_grove("gallery --instructions '" + (dir / "empty.txt").string() + "' --out '" + (dir / "g").string() + "'");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("no instructions"), std::string::npos) << r.output;
  CliResult s = run_grove("gallery --solver sac --out '" + (dir / "g").string() + "'");
  EXPECT_EQ(s.code, 2) << s.output;
  fs::remove_all(dir);
}
