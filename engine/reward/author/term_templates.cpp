#include "engine/reward/author/term_templates.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/reward/author/body_targets.h"

#include "engine/reward/author/offline_vocabulary.h"
#include "engine/reward/author/posture_mode.h"

namespace grove::reward::offline {

namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  std::string s = b;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}
std::vector<std::string> hands(const std::string& side) {
  if (side == "left") return {"left"};
  if (side == "right") return {"right"};
  return {"left", "right"};
}
std::string other(const std::string& side) { return side == "left" ? "right" : "left"; }

class Builder {
 public:
  Builder(const RewardModelInfo& info, TermSet* out, int step) : info_(info), out_(out), step_(step) {}
  // A named target value; the same name with another value in the same step is an error
  // (two skills of one step that want different speeds cannot both be met).
  void constant(const std::string& c) {
    const std::string name = c.substr(0, c.find(' '));
    for (size_t i = 0; i < out_->constants.size(); ++i) {
      if (out_->constant_steps[i] != step_) continue;
      if (out_->constants[i] == c) return;
      if (out_->constants[i].substr(0, out_->constants[i].find(' ')) == name) {
        out_->error = "two skills in one step need different values of " + name + " (" + out_->constants[i] +
                      " and " + c + "); give them as a sequence with \"then\"";
        return;
      }
    }
    out_->constants.push_back(c);
    out_->constant_steps.push_back(step_);
  }
  // Adds a term when all its parts exist; records the missing ones otherwise.
  void term(const std::string& name, std::vector<std::string> parts, std::vector<std::string> setup,
            const std::string& error, const std::string& temp_name, double temp, const std::string& comment) {
    bool ok = true;
    for (const auto& p : parts)
      if (resolve_part(info_, p) < 0) {
        ok = false;
        if (std::find(out_->missing_parts.begin(), out_->missing_parts.end(), p) == out_->missing_parts.end())
          out_->missing_parts.push_back(p);
      }
    if (!ok) return;
    for (const auto& t : out_->terms)
      if (t.name == name && t.step == step_) return;  // the same component from two skills: once
    out_->terms.push_back({name, std::move(parts), std::move(setup), error, temp_name, temp, comment, step_});
  }
  double rest_z(const std::string& part) const {
    int i = resolve_part(info_, part);
    return i >= 0 ? info_.rest_pos[i][2] : 0.0;
  }
  void standing_height() { constant("standing_pelvis_height = " + num(rest_z("pelvis"))); }

  // Reusable pieces.
  void upright() {
    term("upright_reward", {"pelvis", "head"}, {}, "torch.relu(0.4 - (head_pos[:, 2] - pelvis_pos[:, 2]))",
         "upright_temp", 0.1, "keep the head well above the pelvis");
  }
  void velocity(const std::string& dir, double speed) {
    std::string comp = dir == "backward" ? "-pelvis_vel[:, 0]" : dir == "left" ? "pelvis_vel[:, 1]"
                       : dir == "right" ? "-pelvis_vel[:, 1]" : "pelvis_vel[:, 0]";
    constant("target_speed = " + num(speed));
    term(dir + "_velocity_reward", {"pelvis"}, {}, "torch.abs(" + comp + " - target_speed)", "velocity_temp",
         std::max(0.3, 0.5 * speed), "move " + dir + " at the target speed (m/s)");
  }
  void hand_height(const std::string& side, const std::string& rel) {
    for (const auto& h : hands(side)) {
      // "above the head" = above its top (the head body's origin is near the neck on most
      // models); a temperature of the scale of the reach keeps the term informative while
      // the hands are still low (0.1 m left a planner nothing to climb from the hips).
      std::string ref = rel == "shoulders" ? h + "_upper_arm_pos[:, 2] + 0.05" : "head_pos[:, 2] + 0.3";
      std::vector<std::string> parts{h + "_hand"};
      parts.push_back(rel == "shoulders" ? h + "_upper_arm" : "head");
      term(h + "_hand_height_reward", parts, {}, "torch.relu(" + ref + " - " + h + "_hand_pos[:, 2])",
           h + "_hand_height_temp", 0.3, "the " + h + " hand above the " + rel);
    }
  }
  void hands_forward(const std::string& side, double reach, const std::string& tag) {
    for (const auto& h : hands(side))
      term(h + "_hand_" + tag + "_reward", {h + "_hand", "torso", h + "_upper_arm"}, {},
           "torch.relu(" + num(reach) + " - (" + h + "_hand_pos[:, 0] - torso_pos[:, 0])) + torch.abs(" + h +
               "_hand_pos[:, 2] - " + h + "_upper_arm_pos[:, 2])",
           h + "_hand_" + tag + "_temp", 0.15, "the " + h + " hand in front at shoulder height");
  }
  void hands_wide(double width, const std::string& tag, bool at_shoulder) {
    for (const auto& h : hands("both"))
      term(h + "_hand_" + tag + "_reward", {h + "_hand", "torso", h + "_upper_arm"}, {},
           "torch.relu(" + num(width) + " - torch.abs(" + h + "_hand_pos[:, 1] - torso_pos[:, 1]))" +
               (at_shoulder ? " + torch.abs(" + h + "_hand_pos[:, 2] - " + h + "_upper_arm_pos[:, 2])" : ""),
           h + "_hand_" + tag + "_temp", 0.15, "the " + h + " hand out to the side");
  }
  void bend(const std::string& dir, double deg) {
    const char* axis = dir == "backward" ? "-spine[:, 0]" : dir == "left" ? "spine[:, 1]"
                       : dir == "right" ? "-spine[:, 1]" : "spine[:, 0]";
    const bool side = dir == "left" || dir == "right";
    constant("target_bend_angle = " + num(deg * 3.14159265358979 / 180.0) + "  # " + num(deg) + " degrees");
    term("bend_angle_reward", {"torso", "head"},
         {"spine = head_pos - torso_pos",
          "spine_len = torch.norm(spine, p=2, dim=1) + 1e-6",
          "spine_tilt = torch.acos(torch.clamp(spine[:, 2] / spine_len, -1.0, 1.0))",
          std::string("spine_direction = ") + axis + " / spine_len"},
         // A side bend also keeps the spine out of the forward plane: scored by its tilt alone
         // a lean forward scored as well as one to the side, and the planner wandered between
         // them, turning round and flinging the arms (gallery 2026-12-24).
         side ? "torch.abs(spine_tilt - target_bend_angle) + torch.relu(0.2 - spine_direction) + "
                "2.0 * torch.abs(spine[:, 0]) / spine_len"
              : "torch.abs(spine_tilt - target_bend_angle) + torch.relu(0.2 - spine_direction)",
         "bend_temp", side ? 0.4 : 0.6, "the spine tilted " + dir + " by the target angle");
    // ... and the body facing ahead: the lean's side is the world's (+y left), and turned by
    // 90 deg a forward lean was one "to the left" (the planner turned on its feet).
    if (side)
      term("facing_ahead_reward", {"pelvis"},
           {"pelvis_heading = torch.atan2(2.0 * (pelvis_rot[:, 3] * pelvis_rot[:, 2] + pelvis_rot[:, 0] * pelvis_rot[:, 1]), "
            "1.0 - 2.0 * (pelvis_rot[:, 1] * pelvis_rot[:, 1] + pelvis_rot[:, 2] * pelvis_rot[:, 2]))"},
           "torch.abs(pelvis_heading)", "facing_temp", 0.3, "the body facing ahead (+x), as it stood");
    standing_height();
    term("straight_legs_reward", {"pelvis"}, {}, "torch.abs(pelvis_pos[:, 2] - standing_pelvis_height)",
         "straight_legs_temp", 0.1, "the hips at standing height (bend at the waist, not the knees)");
  }
  void speed_of(const std::string& part, double target, const std::string& name, const std::string& comment) {
    term(name, {part}, {}, "torch.relu(" + num(target) + " - torch.norm(" + part + "_vel, p=2, dim=1))",
         name.substr(0, name.size() - 7) + "_temp", std::max(0.3, target * 0.5), comment);
  }
  void pelvis_height(double target, const std::string& name, double temp, const std::string& comment) {
    term(name, {"pelvis"}, {}, "torch.abs(pelvis_pos[:, 2] - " + num(target) + ")", name.substr(0, name.size() - 7) + "_temp",
         temp, comment);
  }
  void airborne(double rise, const std::string& name) {
    standing_height();
    term(name, {"pelvis"}, {}, "torch.relu(standing_pelvis_height + " + num(rise) + " - pelvis_pos[:, 2])",
         "jump_height_temp", 0.1, "the pelvis above standing height (off the ground)");
  }
  // Flexing a joint: the distal body closer to the proximal one than at rest.
  void flex(const std::string& side, const std::string& from, const std::string& to, double share,
            const std::string& joint) {
    for (const auto& h : hands(side)) {
      const std::string a = h + "_" + from, b = h + "_" + to;
      int ia = resolve_part(info_, a), ib = resolve_part(info_, b);
      double rest = 0;
      if (ia >= 0 && ib >= 0)
        for (int k = 0; k < 3; ++k) rest += std::pow(info_.rest_pos[ia][k] - info_.rest_pos[ib][k], 2);
      rest = std::sqrt(rest);
      term(h + "_" + joint + "_bend_reward", {a, b}, {},
           "torch.relu(torch.norm(" + a + "_pos - " + b + "_pos, p=2, dim=1) - " + num(share * rest) + ")",
           h + "_" + joint + "_bend_temp", 0.15,
           "the " + h + " " + joint + " bent (" + to + " nearer the " + from + " than at rest)");
    }
  }
  void part_target(const SkillCall& c);

  const RewardModelInfo& info_;
  TermSet* out_;
  int step_;
};
}  // namespace

const std::vector<std::string>& known_skills() {
  static const std::vector<std::string> s = {
      "raise_arms", "lower_arms", "arms_forward", "t_pose", "bend", "squat", "kneel", "sit", "lie", "jump", "hop",
      "locomotion", "turn", "wave", "clap", "kick", "box", "one_leg", "lift_leg", "letter", "instrument",
      "conduct", "model_walk", "hurdle", "jump_rope", "sip", "swim", "throw", "stand_still", "bend_knee",
      "bend_elbow", "part_target", "part_target_low"};
  return s;
}

// The body-part family: each (part, target) pair of the call, by its spatial relation.
void Builder::part_target(const SkillCall& c) {
  auto word = [](const std::string& canonical) {
    std::string s = canonical;
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
             {"thigh", "hip"}, {"upper_arm", "shoulder"}, {"shin", "knee"}, {"lower_arm", "elbow"}, {"torso", "chest"},
             {"pelvis", "belly"}})
      if (s.size() >= from.size() && s.compare(s.size() - from.size(), from.size(), from) == 0)
        s = s.substr(0, s.size() - from.size()) + to;
    return s;
  };
  for (const auto& [part, target] : target_pairs(c)) {
    if (part == target) {
      out_->error = "a body part cannot touch itself (" + word(part) + ")";
      return;
    }
    const std::string p = part + "_pos";
    std::string rel = c.spatial.empty() ? "on" : c.spatial;
    if (target == "ground") {
      term(part + "_on_ground_reward", {part}, {}, "torch.relu(" + p + "[:, 2] - 0.08)", part + "_ground_temp", 0.1,
           "the " + word(part) + " on the ground");
      continue;
    }
    // The point on the target the part goes to: the top of the head, the front of the
    // chest, the outside of the hip, the front of the knee, the toes.
    double ox = 0, oy = 0, oz = 0;
    std::string base = target;  // the target without its side: "thigh", "head"
    if (base.rfind("left_", 0) == 0) base = base.substr(5);
    else if (base.rfind("right_", 0) == 0) base = base.substr(6);
    const double out_y = target.rfind("left_", 0) == 0 ? 1.0 : -1.0;
    if (base == "head") oz = rel == "on" ? 0.12 : 0.0;
    else if (base == "upper_arm") oz = 0.05;
    else if (base == "torso" && c.part == "shin") { ox = 0.25; oz = -0.15; }  // a knee reaches the lower chest
    else if (base == "torso") { ox = rel == "behind" ? -0.15 : 0.12; oz = 0.1; }
    else if (base == "pelvis") { ox = 0.12; oz = 0.05; }
    else if (base == "thigh") { oy = 0.08 * out_y; oz = 0.1; }  // the waist above the hip joint
    else if (base == "shin") ox = 0.06;
    else if (base == "foot") ox = 0.1;
    if (rel == "in_front" || rel == "behind") ox = 0;
    const std::string tgt = part + "_" + rel + "_" + word(target);
    const std::string point = tgt + "_point";
    std::vector<std::string> setup = {point + " = " + target + "_pos + torch.tensor([" + num(ox) + ", " + num(oy) +
                                      ", " + num(oz) + "], device=body_pos.device)"};
    std::vector<std::string> parts = {part, target};
    const double tol = c.part == "hand" ? 0.06 : 0.12;  // a knee or a foot is bigger than a hand
    std::string err, what;
    if (rel == "above") {
      err = "torch.relu(" + point + "[:, 2] + 0.1 - " + p + "[:, 2]) + 0.5 * torch.relu(torch.norm(" + p +
            "[:, :2] - " + point + "[:, :2], p=2, dim=1) - 0.15)";
      what = "above";
    } else if (rel == "below") {
      err = "torch.relu(" + p + "[:, 2] - (" + point + "[:, 2] - 0.1)) + 0.5 * torch.relu(torch.norm(" + p +
            "[:, :2] - " + point + "[:, :2], p=2, dim=1) - 0.25)";
      what = "below";
    } else if (rel == "in_front") {
      err = "torch.relu(" + point + "[:, 0] + 0.2 - " + p + "[:, 0]) + 0.5 * torch.abs(" + p + "[:, 2] - " + point +
            "[:, 2]) + 0.5 * torch.relu(torch.abs(" + p + "[:, 1] - " + point + "[:, 1]) - 0.15)";
      what = "in front of";
    } else if (rel == "behind") {
      err = "torch.relu(" + p + "[:, 0] - (" + point + "[:, 0] - 0.1)) + 0.5 * torch.abs(" + p + "[:, 2] - " + point +
            "[:, 2])";
      what = "behind";
    } else {
      err = "torch.relu(torch.norm(" + p + " - " + point + ", p=2, dim=1) - " + num(tol) + ")";
      what = "on";
      // Hands on the hips: akimbo, the elbows out to the sides (hanging hands are near the hips too).
      if (base == "thigh" && c.part == "hand") {
        const std::string elbow = part.substr(0, part.find('_')) + "_lower_arm";
        err += " + 0.5 * torch.relu(0.3 - torch.abs(" + elbow + "_pos[:, 1] - pelvis_pos[:, 1]))";
        parts.push_back(elbow);
        parts.push_back("pelvis");
      }
    }
    term(tgt + "_reward", parts, setup, err, tgt + "_temp", 0.25,
         "the " + word(part) + " " + what + " the " + word(target));
  }
}

void terms_for(const SkillCall& c, const RewardModelInfo& info, TermSet* out) {
  Builder b(info, out, c.step);
  const std::string& s = c.skill;
  const double pelvis_rest = b.rest_z("pelvis");
  if (s == "raise_arms") {
    b.hand_height(c.side, c.relation.empty() ? "head" : c.relation);
  } else if (s == "lower_arms") {
    for (const auto& h : hands(c.side))
      b.term(h + "_hand_low_reward", {h + "_hand", "pelvis"}, {},
             "torch.relu(" + h + "_hand_pos[:, 2] - (pelvis_pos[:, 2] + 0.05))", h + "_hand_low_temp", 0.1,
             "the " + h + " hand down by the hips");
  } else if (s == "arms_forward") {
    b.hands_forward(c.side, 0.45, "forward");
  } else if (s == "t_pose") {
    b.hands_wide(0.6, "side", true);
  } else if (s == "bend") {
    b.bend(c.direction.empty() ? "forward" : c.direction, c.degrees > 0 ? c.degrees : 60.0);
  } else if (s == "squat") {
    b.pelvis_height(pelvis_rest * 0.6, "squat_depth_reward", 0.2, "the hips low, as in a squat");
    b.upright();
    for (const auto& h : hands("both"))
      b.term(h + "_foot_grounded_reward", {h + "_foot"}, {}, "torch.relu(" + h + "_foot_pos[:, 2] - 0.12)",
             h + "_foot_grounded_temp", 0.05, "the " + h + " foot on the ground");
  } else if (s == "kneel") {
    if (c.side == "left" || c.side == "right")
      b.term("knee_on_ground_reward", {c.side + "_shin"}, {}, "torch.relu(" + c.side + "_shin_pos[:, 2] - 0.12)",
             "knee_ground_temp", 0.1, "the " + c.side + " knee on the ground");
    else
      b.term("knee_on_ground_reward", {"left_shin", "right_shin"}, {},
             "torch.relu(torch.minimum(left_shin_pos[:, 2], right_shin_pos[:, 2]) - 0.12)", "knee_ground_temp", 0.1,
             "a knee on the ground");
    b.pelvis_height(pelvis_rest * 0.55, "kneel_height_reward", 0.15, "the hips at kneeling height");
    b.upright();
  } else if (s == "sit") {
    b.pelvis_height(pelvis_rest * 0.5, "sit_height_reward", 0.1, "the hips at sitting height");
    b.term("thighs_horizontal_reward", {"left_thigh", "left_shin", "right_thigh", "right_shin"},
           {"left_thigh_dir = left_shin_pos - left_thigh_pos", "right_thigh_dir = right_shin_pos - right_thigh_pos"},
           "0.5 * (torch.abs(left_thigh_dir[:, 2]) / (torch.norm(left_thigh_dir, p=2, dim=1) + 1e-6) + "
           "torch.abs(right_thigh_dir[:, 2]) / (torch.norm(right_thigh_dir, p=2, dim=1) + 1e-6))",
           "thigh_temp", 0.2, "the thighs horizontal");
    b.upright();
  } else if (s == "lie") {
    b.term("lie_down_reward", {"pelvis", "head"}, {}, "torch.relu(pelvis_pos[:, 2] - 0.2) + torch.relu(head_pos[:, 2] - 0.25)",
           "lie_temp", 0.1, "the pelvis and head near the ground");
    if (c.direction == "back" || c.direction == "front") {
      // The chest's forward axis (body x) in world z: +1 facing up (on the back), -1 facing down.
      const bool back = c.direction == "back";
      b.term(std::string("lie_on_") + (back ? "back" : "front") + "_reward", {"torso"},
             {"chest_facing_up = 2.0 * (torso_rot[:, 0] * torso_rot[:, 2] - torso_rot[:, 3] * torso_rot[:, 1])"},
             back ? "1.0 - chest_facing_up" : "1.0 + chest_facing_up", "lie_facing_temp", 0.3,
             back ? "the chest facing up (lying on the back)" : "the chest facing down (lying on the front)");
    }
  } else if (s == "stand_still") {
    b.term("stand_still_reward", {"pelvis"}, {}, "torch.norm(pelvis_vel, p=2, dim=1)", "stand_still_temp", 0.2,
           "the hips not moving (standing still)");
  } else if (s == "bend_knee") {
    b.flex(c.side, "thigh", "foot", 0.8, "knee");
  } else if (s == "bend_elbow") {
    b.flex(c.side, "upper_arm", "hand", 0.75, "elbow");
  } else if (s == "part_target" || s == "part_target_low") {
    b.part_target(c);
  } else if (s == "jump") {
    b.airborne(0.15, "jump_height_reward");
    b.term("jump_velocity_reward", {"pelvis"}, {}, "torch.relu(1.0 - torch.abs(pelvis_vel[:, 2]))",
           "jump_velocity_temp", 0.5, "fast vertical motion of the pelvis");
    if (c.direction == "forward" || c.direction == "backward") b.velocity(c.direction, 1.5);
    else
      b.term("stay_in_place_reward", {"pelvis"}, {}, "torch.norm(pelvis_vel[:, :2], p=2, dim=1)", "in_place_temp",
             0.5, "little horizontal motion (in place)");
  } else if (s == "hop") {
    std::string lifted = other(c.side);
    b.term(lifted + "_foot_lifted_reward", {lifted + "_foot"}, {}, "torch.relu(0.3 - " + lifted + "_foot_pos[:, 2])",
           lifted + "_foot_lifted_temp", 0.1, "the " + lifted + " foot held off the ground");
    b.airborne(0.1, "hop_height_reward");
  } else if (s == "locomotion") {
    double v = c.speed > 0 ? c.speed : 1.0;
    b.velocity(c.direction.empty() ? "forward" : c.direction, v);
    b.upright();
  } else if (s == "turn") {
    // A turn is a change of heading that ends (its check: the heading turned by the target,
    // 90 deg or "around" 180 or the degrees given), not a spin: a constant 2 rad/s target kept
    // the planner spinning until it fell (1.3 s in the gallery). The pelvis heading (yaw of
    // its forward axis; the defined pose faces +x) toward the target, wrapped to (-pi, pi].
    const double deg = turn_target_degrees(c);
    b.constant("target_heading = " + num((c.direction == "right" ? -1.0 : 1.0) * deg * 3.14159265358979 / 180.0));
    b.term("turn_heading_reward", {"pelvis"},
           {"pelvis_heading = torch.atan2(2.0 * (pelvis_rot[:, 3] * pelvis_rot[:, 2] + pelvis_rot[:, 0] * pelvis_rot[:, 1]), "
            "1.0 - 2.0 * (pelvis_rot[:, 1] * pelvis_rot[:, 1] + pelvis_rot[:, 2] * pelvis_rot[:, 2]))"},
           "torch.abs(torch.atan2(torch.sin(pelvis_heading - target_heading), torch.cos(pelvis_heading - target_heading)))",
           "turn_temp", 1.0, "the pelvis heading turned to the target (rad)");
    b.upright();
  } else if (s == "wave") {
    for (const auto& h : hands(c.side)) {
      b.hand_height(h, "shoulders");
      b.term(h + "_hand_wave_reward", {h + "_hand", "torso"}, {},
             "torch.relu(0.8 - torch.norm(" + h + "_hand_vel[:, :2] - torso_vel[:, :2], p=2, dim=1))",
             h + "_hand_wave_temp", 0.4, "the " + h + " hand moving side to side");
    }
  } else if (s == "clap") {
    b.term("hands_together_reward", {"left_hand", "right_hand"}, {},
           "torch.norm(left_hand_pos - right_hand_pos, p=2, dim=1)", "hands_together_temp", 0.1, "the hands together");
    b.hands_forward("both", 0.25, "front");
  } else if (s == "kick") {
    std::string f = c.side == "both" ? "right" : c.side;
    b.term(f + "_foot_kick_reward", {f + "_foot", "pelvis"}, {},
           "torch.relu(0.4 - (" + f + "_foot_pos[:, 0] - pelvis_pos[:, 0])) + torch.relu(0.5 - " + f + "_foot_pos[:, 2])",
           f + "_foot_kick_temp", 0.4, "the " + f + " foot forward and high");
  } else if (s == "box") {
    b.hands_forward("both", 0.3, "guard");
    if (c.side == "left" || c.side == "right")
      b.term(c.side + "_punch_speed_reward", {c.side + "_hand"}, {},
             "torch.relu(1.5 - " + c.side + "_hand_vel[:, 0])", "punch_speed_temp", 0.5,
             "a fast forward punch with the " + c.side + " hand");
    else
      b.term("punch_speed_reward", {"left_hand", "right_hand"}, {},
             "torch.relu(1.5 - torch.maximum(left_hand_vel[:, 0], right_hand_vel[:, 0]))", "punch_speed_temp", 0.5,
             "a fast forward punch with either hand");
  } else if (s == "one_leg") {
    std::string lifted = other(c.side);
    b.term(lifted + "_foot_lifted_reward", {lifted + "_foot"}, {}, "torch.relu(0.3 - " + lifted + "_foot_pos[:, 2])",
           lifted + "_foot_lifted_temp", 0.1, "the " + lifted + " foot held off the ground");
    b.term(c.side + "_foot_support_reward", {c.side + "_foot"}, {}, "torch.relu(" + c.side + "_foot_pos[:, 2] - 0.12)",
           c.side + "_foot_support_temp", 0.05, "the " + c.side + " foot on the ground");
    b.upright();
  } else if (s == "lift_leg") {
    std::string k = c.side == "both" ? "right" : c.side;
    b.term(k + "_knee_lift_reward", {k + "_shin", "pelvis"}, {},
           "torch.relu(pelvis_pos[:, 2] - 0.2 - " + k + "_shin_pos[:, 2])", k + "_knee_lift_temp", 0.25,
           "the " + k + " knee raised towards hip height");
  } else if (s == "letter") {
    switch (c.letter) {
      case 'C':
        b.bend("forward", 60.0);
        for (const auto& h : hands("both"))
          b.term(h + "_hand_curl_reward", {h + "_hand", "head"}, {},
                 "torch.relu(0.15 - (" + h + "_hand_pos[:, 0] - head_pos[:, 0])) + torch.relu(" + h +
                     "_hand_pos[:, 2] - head_pos[:, 2])",
                 h + "_hand_curl_temp", 0.15, "the " + h + " hand reaching ahead of the head, below it (closing the C)");
        break;
      case 'I':
        b.hand_height("both", "head");
        // Close together *overhead*: without the height in the same term, hands brought
        // together in front of the chest were a nearer optimum than raising them (the planner
        // settled there and never made the I).
        // The hands' horizontal distance, not their world y: with y alone, turning the body a
        // quarter turn put spread hands at one y, and the planner turned and crossed the arms
        // (gallery of 2026-12-25).
        b.term("hands_close_reward", {"left_hand", "right_hand", "head"}, {},
               "torch.norm(left_hand_pos[:, 0:2] - right_hand_pos[:, 0:2], p=2, dim=1) + torch.relu(head_pos[:, 2] + 0.3 - "
               "torch.minimum(left_hand_pos[:, 2], right_hand_pos[:, 2]))",
               "hands_close_temp", 0.3, "the hands close together overhead");
        break;
      case 'T':
        b.hands_wide(0.6, "side", true);
        break;
      case 'Y':
      case 'X':
        b.hand_height("both", "head");
        b.hands_wide(0.35, "wide", false);
        if (c.letter == 'X')
          b.term("feet_apart_reward", {"left_foot", "right_foot"}, {},
                 "torch.relu(" + num(kLetterXFeetApart) + " - torch.abs(left_foot_pos[:, 1] - right_foot_pos[:, 1]))", "feet_apart_temp", 0.1,
                 "the feet wide apart");
        break;
      default:
        out->error = std::string("the letter '") + c.letter + "' is not supported (supported: C, I, T, X, Y)";
    }
  } else if (s == "instrument") {
    // Each hand at its own point in front of the mouth, a hand's width apart: with one
    // target for both (2026-12-24) the arms crossed and pushed each other away, and no hand
    // stayed within the check's 0.2 m for a second.
    for (const auto& h : hands("both")) {
      const std::string side = h == "left" ? "0.06" : "-0.06";
      b.term(h + "_hand_at_mouth_reward", {h + "_hand", "head"}, {},
             "torch.norm(" + h + "_hand_pos - (head_pos + torch.tensor([0.17, " + side +
                 ", -0.07], device=head_pos.device)), p=2, dim=1)",
             h + "_hand_mouth_temp", 0.25, "the " + h + " hand holding the instrument in front of the mouth");
    }
  } else if (s == "conduct") {
    b.hands_forward("both", 0.25, "baton");
    b.speed_of("right_hand", 0.8, "baton_motion_reward", "the right hand beating time");
  } else if (s == "model_walk") {
    b.velocity("forward", 1.0);
    b.term("cross_step_reward", {"left_foot", "right_foot", "pelvis"}, {},
           "torch.abs(left_foot_pos[:, 1] - pelvis_pos[:, 1]) + torch.abs(right_foot_pos[:, 1] - pelvis_pos[:, 1])",
           "cross_step_temp", 0.1, "the feet placed on the centre line (cross-stepping)");
    b.upright();
  } else if (s == "hurdle") {
    b.term("knee_lift_reward", {"left_foot", "right_foot"}, {},
           "torch.relu(0.35 - torch.maximum(left_foot_pos[:, 2], right_foot_pos[:, 2]))", "knee_lift_temp", 0.1,
           "a foot lifted high (clearing the hurdle)");
  } else if (s == "jump_rope") {
    b.airborne(0.08, "rope_jump_height_reward");
    b.term("stay_in_place_reward", {"pelvis"}, {}, "torch.norm(pelvis_vel[:, :2], p=2, dim=1)", "in_place_temp", 0.5,
           "jumping in place");
    for (const auto& h : hands("both"))
      b.term(h + "_hand_rope_reward", {h + "_hand", "pelvis"}, {},
             "torch.abs(" + h + "_hand_pos[:, 2] - (pelvis_pos[:, 2] + 0.05)) + torch.relu(0.25 - torch.abs(" + h +
                 "_hand_pos[:, 1] - pelvis_pos[:, 1]))",
             h + "_hand_rope_temp", 0.15, "the " + h + " hand at hip height, out to the side, turning the rope");
  } else if (s == "sip") {
    // The head body's origin is at the base of the neck: the mouth (the front of the head
    // sphere) is 0.11 m ahead of it and 0.12 m up; the cup 5 cm in front of it. (Until
    // 2026-12-25 the point was 0.1 m below the origin, at the chest, and the check, which
    // measures to the mouth, never passed.)
    b.term("right_hand_at_mouth_reward", {"right_hand", "head"}, {},
           "torch.relu(torch.norm(right_hand_pos - (head_pos + torch.tensor([0.16, 0.0, 0.12], device=head_pos.device)), "
           "p=2, dim=1) - 0.03)",
           "sip_temp", 0.2, "the right hand (the cup) at the mouth");
  } else if (s == "swim") {
    b.term("stroke_speed_reward", {"left_hand", "right_hand"}, {},
           "torch.relu(1.5 - 0.5 * (torch.norm(left_hand_vel, p=2, dim=1) + torch.norm(right_hand_vel, p=2, dim=1)))",
           "stroke_speed_temp", 0.5, "both arms stroking fast");
    b.term("stroke_reach_reward", {"left_hand", "right_hand", "head"}, {},
           "torch.relu(head_pos[:, 2] - torch.maximum(left_hand_pos[:, 2], right_hand_pos[:, 2]))", "stroke_reach_temp",
           0.15, "one hand reaching above the head at a time");
  } else if (s == "throw") {
    const std::string h = c.side == "left" ? "left" : "right";  // the throwing hand
    b.term("throw_speed_reward", {h + "_hand"}, {}, "torch.relu(2.0 - " + h + "_hand_vel[:, 0])", "throw_speed_temp",
           0.5, "the " + h + " hand moving forward fast (release)");
    b.term("throw_height_reward", {h + "_hand", h + "_upper_arm"}, {},
           "torch.relu(" + h + "_upper_arm_pos[:, 2] - " + h + "_hand_pos[:, 2])", "throw_height_temp", 0.1,
           "the throwing hand at or above the shoulder");
  } else {
    out->error = "skill " + s + " has no reward template";
  }
}

}  // namespace grove::reward::offline
