#include "engine/robot/walker_library.h"

#include <cmath>
#include <cstdio>

#include "engine/robot/keyframe_clip.h"

namespace grove::robot {

std::vector<WalkerCommand> walker_grid() {
  std::vector<WalkerCommand> g;
  for (double vx : {-0.3, -0.15, 0.0, 0.15, 0.3, 0.45, 0.6, 0.75})
    for (double vy : {-0.3, 0.0, 0.3})
      for (double wz : {-0.6, -0.3, 0.0, 0.3, 0.6}) g.push_back({vx, vy, wz});
  return g;
}

std::string walk_slug(const WalkerCommand& c) {
  char b[96];
  std::snprintf(b, sizeof b, "vx%+.2f_vy%+.2f_wz%+.2f", c.vx, c.vy, c.wz);
  return b;
}

namespace {

// Paraphrase templates: a motion phrase, then optional turn / drift clauses.
const char* pick(const std::vector<const char*>& v, uint64_t k) { return v[k % v.size()]; }

}  // namespace

std::vector<std::string> describe_walk(const WalkerCommand& c, uint64_t seed) {
  const bool moving = std::fabs(c.vx) >= 0.05 || std::fabs(c.vy) >= 0.05;
  const bool turning = std::fabs(c.wz) >= 0.1;
  const char* side_turn = c.wz > 0 ? "left" : "right";
  const char* side_step = c.vy > 0 ? "left" : "right";
  std::vector<const char*> base;
  std::string speed;
  if (!moving && !turning) {
    base = {"stand still", "stay in place without moving", "remain standing on the spot", "hold still where you are",
            "keep standing quietly"};
  } else if (!moving) {
    std::string t[5];
    t[0] = std::string("turn ") + side_turn + " in place";
    t[1] = std::string("rotate to the ") + side_turn + " on the spot";
    t[2] = std::string("pivot ") + side_turn + " without walking away";
    t[3] = std::string("spin slowly toward your ") + side_turn;
    t[4] = std::string("face ") + side_turn + " by stepping around in place";
    std::vector<std::string> out;
    for (int i = 0; i < 4; ++i) out.push_back(t[(seed + i) % 5]);
    return out;
  } else if (std::fabs(c.vy) > std::fabs(c.vx)) {
    std::string t[5];
    t[0] = std::string("sidestep to the ") + side_step;
    t[1] = std::string("shuffle sideways to the ") + side_step;
    t[2] = std::string("step to your ") + side_step + " side";
    t[3] = std::string("move laterally toward the ") + side_step;
    t[4] = std::string("slide over to the ") + side_step + " with side steps";
    std::vector<std::string> out;
    for (int i = 0; i < 4; ++i) {
      std::string s = t[(seed + i) % 5];
      if (turning) s += (i % 2 ? std::string(" while turning ") : std::string(" and turn ")) + side_turn;
      out.push_back(s);
    }
    return out;
  } else {
    const double v = std::fabs(c.vx);
    const bool back = c.vx < 0;
    std::vector<const char*> slow_f = {"walk forward slowly", "stroll ahead at a gentle pace", "take slow steps forward",
                                       "amble forward"},
                             mid_f = {"walk forward", "walk ahead at a normal pace", "step forward steadily",
                                      "go forward at an easy walk"},
                             fast_f = {"walk forward briskly", "stride ahead quickly", "march forward at a fast pace",
                                       "hurry forward"},
                             slow_b = {"walk backward slowly", "step back carefully", "back up slowly",
                                       "retreat with small steps"},
                             fast_b = {"walk backward", "back up", "step backward steadily", "retreat backward"};
    base = back ? (v < 0.2 ? slow_b : fast_b) : (v < 0.3 ? slow_f : v < 0.55 ? mid_f : fast_f);
    std::vector<std::string> out;
    for (int i = 0; i < 4; ++i) {
      std::string s = pick(base, seed + i);
      if (turning)
        s += i % 2 ? std::string(" while turning ") + side_turn : std::string(", curving to the ") + side_turn;
      if (std::fabs(c.vy) >= 0.1) s += std::string(" and drift to the ") + side_step;
      out.push_back(s);
    }
    return out;
  }
  std::vector<std::string> out;
  for (int i = 0; i < 4; ++i) out.push_back(pick(base, seed + i));
  return out;
}

MotionClip record_walker_clip(RobotRig& rig, PolicyAdapter& adapter, TorchPolicy& policy, const WalkerCommand& cmd,
                              double seconds, double warmup, bool* fell) {
  const ResolvedRobot& r = rig.robot();
  MotionClip c;
  c.robot = rig.spec().name;
  c.source = "sim2sim_walker";
  c.fps = r.physics_hz / r.policy_every;
  c.command = {cmd.vx, cmd.vy, cmd.wz};
  c.joint_names = r.joints;
  c.keypoint_names.assign(kKeypointNames, kKeypointNames + 4);
  set_recorded_gains(c, r);
  rig.reset();
  adapter.reset();
  policy.reset();
  const std::vector<double> command{cmd.vx, cmd.vy, cmd.wz};
  const int64_t total = (int64_t)std::llround((warmup + seconds) * c.fps), skip = (int64_t)std::llround(warmup * c.fps);
  *fell = false;
  for (int64_t k = 0; k < total; ++k) {
    if (!rig.advance_policy_period()) {
      *fell = true;
      break;
    }
    // The state just reached came from the targets held over the period that ended now.
    const std::vector<double> held = rig.targets();
    rig.set_targets(adapter.targets(rig, policy.act(adapter.observe(rig, command))));
    const RootState root = rig.root();
    if (root.pos[2] < r.config.fall_height || -root.gravity_body[2] < 0.5) {
      *fell = true;
      break;
    }
    if (k < skip) continue;
    c.root_pos.push_back({root.pos[0], root.pos[1], root.pos[2]});
    c.root_quat.push_back({root.quat[0], root.quat[1], root.quat[2], root.quat[3]});
    c.q.push_back(rig.q());
    c.qd.push_back(rig.qd());
    c.q_target.push_back(held);
    c.keypoints.push_back(rig_keypoints(rig));
  }
  return c;
}

}  // namespace grove::robot
