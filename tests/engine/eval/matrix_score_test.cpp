// Matrix similarity score (seed 000 D.2) against a hand-computed fixture.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "engine/eval/matrix_score.h"
#include "tests/temp_cleanup.h"

using namespace grove::eval;

namespace {
std::string write(const std::string& name, const std::string& text) {
  auto p = std::filesystem::temp_directory_path() / ("grove_eval_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  grove::test::TempCleanup::remove_at_exit(p);
  return p.string();
}
}  // namespace

TEST(MatrixScore, HandComputedFixture) {
  // Ground truth raw [[0,1],[1,0.5],[0.5,0]] -> normalised columns [0,1,.5], [1,.5,0].
  // Method raw [[.2,.9],[.4,.7],[.3,.1]] -> [0,1,.5], [1,.75,0].
  // Only (1,1) differs by 0.25; sum M_k^2 = 2.8125, sum M_GT^2 = 2.5:
  // score = 1 - 0.25 / sqrt(5.3125) = 0.8915348...
  std::string gt = write("gt.csv", "pose,raise arms,\"sit, relax\"\narms_up,0,1\narms_side,1,0.5\nsquat,0.5,0\n");
  std::string mk = write("mk.csv", "pose,\"sit, relax\",raise arms\nsquat,0.1,0.3\narms_up,0.9,0.2\narms_side,0.7,0.4\n");
  SimilarityMatrix g = read_matrix_csv(gt);
  SimilarityMatrix m = read_matrix_csv(mk);
  ASSERT_EQ(g.cols.size(), 2u);
  EXPECT_EQ(g.cols[1], "sit, relax");
  const double expected = 1.0 - 0.25 / std::sqrt(5.3125);
  EXPECT_NEAR(matrix_score(m, g), expected, 1e-12);
  EXPECT_NEAR(expected, 0.8915348, 1e-7);
  EXPECT_NEAR(matrix_score(g, g), 1.0, 1e-12);

  SimilarityMatrix n = normalize_columns(g);
  EXPECT_DOUBLE_EQ(n.at(2, 0), 0.5);
  // A constant column normalises to zeros; all-zero matrices compare as 1.
  SimilarityMatrix flat = g;
  for (double& v : flat.values) v = 0.3;
  SimilarityMatrix nf = normalize_columns(flat);
  for (double v : nf.values) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(matrix_similarity(nf, nf), 1.0);
  // Opposite matrices score 0 when nothing overlaps.
  SimilarityMatrix a = g, b = g;
  a.values = {1, 0, 0, 0, 0, 0};
  b.values = {0, 1, 0, 0, 0, 0};
  EXPECT_NEAR(matrix_similarity(a, b), 1.0 - std::sqrt(2.0) / std::sqrt(2.0), 1e-12);
}

TEST(MatrixScore, GroundTruthFromRatingsAndErrors) {
  std::string r = write("ratings.csv",
                        "rater,pose,description,similarity\n"
                        "ann,p1,up,1\nbob,p1,up,0.5\nann,p1,down,0\nann,p2,up,0.2\nann,p2,down,0.9\n");
  SimilarityMatrix g = ground_truth_from_ratings(r);
  ASSERT_EQ(g.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(g.at(0, 0), 0.75);
  EXPECT_DOUBLE_EQ(g.at(1, 1), 0.9);
  std::string missing = write("missing.csv", "rater,pose,description,similarity\na,p1,up,1\na,p2,down,1\n");
  EXPECT_THROW(ground_truth_from_ratings(missing), std::runtime_error);
  std::string bad = write("bad.csv", "pose,a\nx,zz\n");
  try {
    read_matrix_csv(bad);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
  }
  SimilarityMatrix g2 = read_matrix_csv(write("gt2.csv", "pose,up\np1,1\n"));
  EXPECT_THROW(matrix_score(g2, g), std::runtime_error);  // rows/cols must match by name
}
