// Human rating sessions in the protocol of seed 000 C.3 / A.1.
//
// Each rater sees the clips in an order shuffled by (seed, rater), with
// `repeats` of them shown a second time later in the session (never right after
// the first showing) to measure consistency, and rates each on the three
// criteria of A.1, 0-10: task completion, motion naturalness, physics.
// The terminal session reads answers line by line from any istream (stdin, or a
// script in tests); the studio uses the same plan and records.
//
// Consistency of a rater: the mean absolute difference between the first and the
// repeated rating over all repeated items and criteria (0 = perfectly consistent),
// also reported as 1 - MAD / 10.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace grove::eval {

struct RatingItem {
  std::string clip;         // path of a video or image (or any id)
  std::string instruction;
  std::string method;       // which approach produced it (hidden from the rater)
};

struct PlannedItem {
  int item = 0;             // index into the item list
  bool repeat = false;      // the second showing of an item
};

struct RatingRecord {
  std::string rater;
  int order = 0;            // 1-based position in the session
  int item = 0;
  RatingItem what;
  bool repeat = false;
  int task = 0, naturalness = 0, physics = 0;
};

// Items from CSV "clip,instruction,method" (header line required).
std::vector<RatingItem> read_rating_items(const std::string& path);

std::vector<PlannedItem> plan_rating_session(size_t items, uint64_t seed, const std::string& rater, int repeats);

// Runs the session on in/out. Returns the records rated (a 'q' answer ends early).
// Invalid answers are asked again (up to 5 times, then the session stops).
std::vector<RatingRecord> run_terminal_session(const std::vector<RatingItem>& items,
                                               const std::vector<PlannedItem>& plan, const std::string& rater,
                                               std::istream& in, std::ostream& out);

// Appends to a CSV (writes the header when the file is new).
void append_ratings_csv(const std::string& path, const std::vector<RatingRecord>& records);
std::vector<RatingRecord> read_ratings_csv(const std::string& path);

struct CriterionStats {
  double mean = 0, sd = 0;
  int n = 0;
};
struct MethodSummary {
  std::string method;
  CriterionStats task, naturalness, physics;
};
struct RaterSummary {
  std::string rater;
  int rated = 0;
  int repeated_pairs = 0;
  double mean_abs_diff = 0;  // over repeated pairs and criteria
  double consistency = 1;    // 1 - mean_abs_diff / 10
};
struct RatingSummary {
  std::vector<MethodSummary> methods;  // first showings only
  std::vector<RaterSummary> raters;
};
RatingSummary summarize_ratings(const std::vector<RatingRecord>& records);
void write_rating_summary(std::ostream& out, const RatingSummary& s);

}  // namespace grove::eval
