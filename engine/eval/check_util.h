// Helpers shared by the skill checks (pose_checks.cpp, motion_checks.cpp): holds over
// up frames, oscillation counts, number formatting. Internal to engine/eval.
#pragma once

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "engine/eval/check_model.h"
#include "engine/eval/skill_checks.h"
#include "engine/reward/author/instruction_parser.h"

namespace grove::eval::detail {

constexpr double kPi = 3.14159265358979;

struct Ctx {
  const SkillCheckModel& m;
  FrameReader r;
  const std::vector<char>& up;
  Ctx(const SkillCheckModel& m_, const TrajectoryView& t, const std::vector<char>& up_) : m(m_), r(m_, t), up(up_) {}
  bool is_up(int f) const { return f >= 0 && f < static_cast<int>(up.size()) && up[size_t(f)]; }
  int up_count() const {
    int n = 0;
    for (char u : up) n += u ? 1 : 0;
    return n;
  }
};

// Longest run (consecutive frames) and total of up frames where `pred` holds.
struct Hold {
  int longest = 0, total = 0, first = -1;
};
Hold hold(const Ctx& c, const std::function<bool(int)>& pred);

// printf into a std::string.
std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));

// " while up (x.xx of y.yy s)" — how many frames counted.
std::string up_note(const Ctx& c);

// A check that passes when a pose is held for `need_s` seconds over up frames.
SkillCheck held(const Ctx& c, const std::string& name, const std::string& criterion, double need_s,
                const std::function<bool(int)>& pred);

// Seconds a pose must be held: the call's duration ("for 5 seconds") when given, else `fallback`.
inline double need_s(const reward::offline::SkillCall& call, double fallback) {
  return call.duration > 0 ? call.duration : fallback;
}
// Repetitions asked for ("three times"), at least `fallback`.
inline int need_count(const reward::offline::SkillCall& call, int fallback) { return call.count > 0 ? call.count : fallback; }

// A check that fails because the model lacks a part.
SkillCheck missing(const std::string& name, const std::string& parts);

// Sides named by a call: "left" -> {0}, "right" -> {1}, else {0, 1}.
std::vector<int> sides_of(const std::string& side);
std::string side_word(const std::string& side);  // "both hands" style prefix: "both", "left", "right"

// Direction changes of a sequence with swings of at least `amplitude`.
int reversals(const std::vector<double>& x, double amplitude);

// Mean velocity of body b over consecutive up-frame pairs in [from, to), heading frame of
// frame `heading_frame` (x forward, y left). Returns false when no pair is up.
bool mean_velocity(const Ctx& c, int b, int from, int to, int heading_frame, double* vx, double* vy, double* secs);

inline double dist(const V3& a, const V3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace grove::eval::detail

namespace grove::eval {
// Implemented in pose_checks.cpp / motion_checks.cpp; each returns false when `call.skill`
// is not one of theirs.
bool pose_check(const reward::offline::SkillCall& call, const detail::Ctx& c, SkillCheck* out);
bool motion_check(const reward::offline::SkillCall& call, const detail::Ctx& c, SkillCheck* out);
bool part_check(const reward::offline::SkillCall& call, const detail::Ctx& c, SkillCheck* out);
}  // namespace grove::eval
