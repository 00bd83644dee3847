// Matrix similarity score of seed 000 D.2 (Table A2).
//
// Rows are poses p_i, columns text descriptions t_j, m_ij = sim(p_i, t_j). Each
// column is min-max normalised to [0, 1] (a constant column becomes all 0), for
// the ground truth and for every method, then
//   sim(M_k, M_GT) = 1 - sqrt(sum (M_k - M_GT)^2) / sqrt(sum (M_k^2 + M_GT^2))
// (1 when both matrices are all zero).
#pragma once

#include <string>
#include <vector>

namespace grove::eval {

struct SimilarityMatrix {
  std::vector<std::string> rows;  // pose names
  std::vector<std::string> cols;  // descriptions
  std::vector<double> values;     // row-major rows x cols
  double at(size_t r, size_t c) const { return values[r * cols.size() + c]; }
  double& at(size_t r, size_t c) { return values[r * cols.size() + c]; }
};

// Per-column min-max normalisation (returns a copy).
SimilarityMatrix normalize_columns(const SimilarityMatrix& m);
// The D.2 formula on two matrices of the same shape, used as given (normalise first).
double matrix_similarity(const SimilarityMatrix& mk, const SimilarityMatrix& mgt);
// Both normalised, then compared; rows/cols are matched by name (throws on mismatch).
double matrix_score(const SimilarityMatrix& method, const SimilarityMatrix& ground_truth);

// CSV: header "pose,<description>,<description>...", then one row per pose.
// Fields may be double-quoted (descriptions with commas). Throws with file:line.
SimilarityMatrix read_matrix_csv(const std::string& path);
void write_matrix_csv(const std::string& path, const SimilarityMatrix& m);
// Ground truth from a rating CSV with columns rater,pose,description,similarity
// (0-1; the mean over raters per pair). Pairs nobody rated are an error.
SimilarityMatrix ground_truth_from_ratings(const std::string& path);

// CSV helpers shared by the evaluations.
std::vector<std::string> split_csv_line(const std::string& line);
std::string csv_field(const std::string& s);

}  // namespace grove::eval
