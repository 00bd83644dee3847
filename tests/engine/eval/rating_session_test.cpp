// A scripted rating session (C.3): seeded order, repeated items, CSV, summary.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "engine/eval/rating_session.h"

using namespace grove::eval;

TEST(RatingSession, PlanIsSeededWithNonAdjacentRepeats) {
  auto a = plan_rating_session(6, 42, "ann", 2);
  auto b = plan_rating_session(6, 42, "ann", 2);
  auto c = plan_rating_session(6, 42, "bob", 2);
  ASSERT_EQ(a.size(), 8u);
  std::vector<int> ia, ib, ic;
  for (auto& p : a) ia.push_back(p.item);
  for (auto& p : b) ib.push_back(p.item);
  for (auto& p : c) ic.push_back(p.item);
  EXPECT_EQ(ia, ib);
  EXPECT_NE(ia, ic);  // each rater has their own order
  std::set<int> seen;
  int repeats = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    if (a[k].repeat) {
      ++repeats;
      EXPECT_TRUE(seen.count(a[k].item));
      EXPECT_NE(a[k - 1].item, a[k].item);
    } else {
      seen.insert(a[k].item);
    }
  }
  EXPECT_EQ(repeats, 2);
  EXPECT_EQ(seen.size(), 6u);
}

TEST(RatingSession, ScriptedSessionWritesCsvAndSummary) {
  const auto dir = std::filesystem::temp_directory_path() / ("grove_eval_rate_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string items_path = (dir / "items.csv").string();
  std::ofstream(items_path) << "clip,instruction,method\nc1.mp4,wave,grove\nc2.mp4,wave,clip\nc3.mp4,\"bow, deeply\",grove\n";
  auto items = read_rating_items(items_path);
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[2].instruction, "bow, deeply");
  auto plan = plan_rating_session(items.size(), 7, "ann", 1);
  ASSERT_EQ(plan.size(), 4u);
  // Answers: an invalid one first ("11", "x"), then the ratings.
  std::stringstream script;
  script << "11\nx\n8\n7\n6\n";
  for (int k = 1; k < 4; ++k) script << "5\n5\n5\n";
  std::stringstream out;
  auto records = run_terminal_session(items, plan, "ann", script, out);
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(records[0].task, 8);
  EXPECT_NE(out.str().find("0 to 10"), std::string::npos);
  const std::string csv = (dir / "ratings.csv").string();
  append_ratings_csv(csv, records);
  auto back = read_ratings_csv(csv);
  ASSERT_EQ(back.size(), 4u);
  EXPECT_EQ(back[0].what.clip, records[0].what.clip);
  RatingSummary s = summarize_ratings(back);
  ASSERT_EQ(s.raters.size(), 1u);
  EXPECT_EQ(s.raters[0].rated, 3);
  EXPECT_EQ(s.raters[0].repeated_pairs, 1);
  // The repeated item is one of the first showings; its difference decides consistency.
  const RatingRecord* rep = nullptr;
  const RatingRecord* first = nullptr;
  for (auto& r : back)
    if (r.repeat) rep = &r;
  for (auto& r : back)
    if (!r.repeat && r.item == rep->item) first = &r;
  double mad = (std::abs(rep->task - first->task) + std::abs(rep->naturalness - first->naturalness) +
                std::abs(rep->physics - first->physics)) / 3.0;
  EXPECT_NEAR(s.raters[0].mean_abs_diff, mad, 1e-12);
  EXPECT_NEAR(s.raters[0].consistency, 1 - mad / 10, 1e-12);
  std::stringstream sum;
  write_rating_summary(sum, s);
  EXPECT_NE(sum.str().find("rater,rated,repeated_pairs"), std::string::npos);
  EXPECT_NE(sum.str().find("grove,2,"), std::string::npos) << sum.str();

  // Quitting early keeps what was rated.
  std::stringstream quit("4\n4\n4\nq\n");
  auto partial = run_terminal_session(items, plan, "bob", quit, out);
  EXPECT_EQ(partial.size(), 1u);
  std::filesystem::remove_all(dir);
}
