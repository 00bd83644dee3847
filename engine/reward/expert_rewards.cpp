#include "engine/reward/expert_rewards.h"

#include <cmath>
#include <stdexcept>

#include "engine/model/body_state.h"

namespace grove::reward {

namespace {
class AntForward : public env::BatchReward {
 public:
  explicit AntForward(int axis) : axis_(axis) {}
  env::RewardTerms evaluate(const env::StepBatch& b) override {
    env::RewardTerms t;
    t.total.resize(b.n);
    for (int i = 0; i < b.n; ++i) t.total[i] = b.body_states[model::frame_offset(i, b.bodies) + model::body_state::kLinVel + axis_];
    t.names = {"forward_velocity"};
    t.values = {t.total};
    return t;
  }
  std::vector<std::string> component_names() const override { return {"forward_velocity"}; }

 private:
  int axis_;
};

struct BowBodies {
  int pelvis = -1, torso = -1, head = -1, lthigh = -1, lshin = -1, rthigh = -1, rshin = -1;
};
int find_like(const RewardModelInfo& info, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    int i = info.body_index(n);
    if (i >= 0) return i;
  }
  return -1;
}
BowBodies bow_bodies(const RewardModelInfo& info) {
  BowBodies k;
  k.pelvis = find_like(info, {"pelvis", "torso_root", "root", "base"});
  if (k.pelvis < 0 && !info.body_names.empty()) k.pelvis = 0;
  k.head = find_like(info, {"head", "neck", "torso", "chest"});
  k.torso = find_like(info, {"torso", "chest", "spine"});
  k.lthigh = find_like(info, {"left_thigh", "left_hip", "thigh_left", "L_Hip"});
  k.lshin = find_like(info, {"left_shin", "left_knee", "shin_left", "L_Knee"});
  k.rthigh = find_like(info, {"right_thigh", "right_hip", "thigh_right", "R_Hip"});
  k.rshin = find_like(info, {"right_shin", "right_knee", "shin_right", "R_Knee"});
  if (k.head < 0 || k.lthigh < 0 || k.lshin < 0 || k.rthigh < 0 || k.rshin < 0)
    throw std::invalid_argument("model " + info.name + " has no head/thigh/shin bodies for the bow expert reward");
  return k;
}
double angle_deg(const env::StepBatch& b, int row, const BowBodies& k) {
  auto p = [&](int body, int c) { return static_cast<double>(b.body_states[(static_cast<size_t>(row) * b.bodies + body) * model::kBodyStateWidth + c]); };
  // The spine from the torso (chest) body when there is one, else from the pelvis.
  const int base = k.torso >= 0 && k.torso != k.head ? k.torso : k.pelvis;
  double sx = p(k.head, 0) - p(base, 0), sy = p(k.head, 1) - p(base, 1), sz = p(k.head, 2) - p(base, 2);
  double tx = 0.5 * (p(k.lshin, 0) - p(k.lthigh, 0) + p(k.rshin, 0) - p(k.rthigh, 0));
  double ty = 0.5 * (p(k.lshin, 1) - p(k.lthigh, 1) + p(k.rshin, 1) - p(k.rthigh, 1));
  double tz = 0.5 * (p(k.lshin, 2) - p(k.lthigh, 2) + p(k.rshin, 2) - p(k.rthigh, 2));
  double ns = std::sqrt(sx * sx + sy * sy + sz * sz), nt = std::sqrt(tx * tx + ty * ty + tz * tz);
  if (ns < 1e-9 || nt < 1e-9) return 180.0;
  double c = (sx * tx + sy * ty + sz * tz) / (ns * nt);
  return std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / M_PI;
}
class HumanoidBow : public env::BatchReward {
 public:
  explicit HumanoidBow(const RewardModelInfo& info) : k_(bow_bodies(info)) {}
  env::RewardTerms evaluate(const env::StepBatch& b) override {
    env::RewardTerms t;
    t.total.resize(b.n);
    std::vector<float> ang(b.n);
    for (int i = 0; i < b.n; ++i) {
      double a = angle_deg(b, i, k_);
      ang[i] = static_cast<float>(a);
      double d = (a - 90.0) / 30.0;
      t.total[i] = static_cast<float>(std::exp(-d * d));
    }
    t.names = {"bow_angle_score", "torso_thigh_angle_deg"};
    t.values = {t.total, ang};
    return t;
  }
  std::vector<std::string> component_names() const override { return {"bow_angle_score", "torso_thigh_angle_deg"}; }

 private:
  BowBodies k_;
};
}  // namespace

std::unique_ptr<env::BatchReward> make_ant_forward_expert(int axis) { return std::make_unique<AntForward>(axis); }
std::unique_ptr<env::BatchReward> make_humanoid_bow_expert(const RewardModelInfo& info) {
  return std::make_unique<HumanoidBow>(info);
}
std::unique_ptr<env::BatchReward> make_expert_reward(const std::string& task, const RewardModelInfo& info) {
  if (task == "ant_forward") return make_ant_forward_expert();
  if (task == "humanoid_bow") return make_humanoid_bow_expert(info);
  return nullptr;
}
double torso_thigh_angle_deg(const RewardModelInfo& info, const env::StepBatch& b, int row) {
  return angle_deg(b, row, bow_bodies(info));
}

}  // namespace grove::reward
