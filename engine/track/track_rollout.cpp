#include "engine/track/track_rollout.h"

#include <algorithm>
#include <cmath>

#include "engine/learn/algorithm.h"
#include "engine/track/dataset_writer.h"

namespace grove::track {

ClipOutcome run_clip(TrackEnv& env, learn::Algorithm* policy, int clip, uint64_t seed, double success_keypoint_m,
                     RolloutTrace* trace, int record_every) {
  env.set_episode_limit(false);
  std::vector<float> obs = env.start_clip(clip, 0, seed);
  ClipOutcome o;
  o.name = env.reference().name;
  o.source = env.reference().source;
  o.clip_frames = (int)env.reference().frames.size();
  const int act = env.act_dim();
  std::vector<float> a(act, 0.0f);
  double sum_k = 0, sum_q = 0, sum_r = 0;
  int n = 0;
  if (trace) {
    trace->body_states.push_back(env.world().body_states());
    trace->frames.push_back(env.frame());
  }
  for (;;) {
    if (policy) a = policy->act(obs, 1, /*deterministic=*/true);
    env::StepResult r = env.step(a);
    const TrackErrors& e = env.errors();
    sum_k += e.keypoint_m, sum_q += e.dof_rms, sum_r += e.root_m, ++n;
    o.max_keypoint_m = std::max(o.max_keypoint_m, e.keypoint_m);
    o.max_root_m = std::max(o.max_root_m, e.root_m);
    if (trace) {
      trace->rows.push_back(dataset_row(env, a));
      if (n % std::max(1, record_every) == 0) {
        trace->body_states.push_back(env.world().body_states());
        trace->frames.push_back(env.frame());
      }
    }
    obs = std::move(r.obs);
    o.ended = e.ended;
    if (e.fell || r.info.diverged) {
      o.fell = true;
      break;
    }
    if (r.terminated || r.truncated) break;
  }
  o.frames = n;
  o.seconds = n * env.rig().robot().policy_every / env.rig().robot().physics_hz;
  if (n > 0) o.mean_keypoint_m = sum_k / n, o.mean_dof_rms = sum_q / n, o.mean_root_m = sum_r / n;
  // The whole clip: an episode ended early by a tracking error is no success.
  o.success = !o.fell && o.ended == "clip end" && o.mean_keypoint_m < success_keypoint_m;
  return o;
}

EvalSummary summarize(std::vector<ClipOutcome> clips) {
  EvalSummary s;
  s.clips = std::move(clips);
  double k = 0;
  for (const auto& c : s.clips) s.successes += c.success, k += c.mean_keypoint_m;
  if (!s.clips.empty()) s.success_rate = (double)s.successes / s.clips.size(), s.mean_keypoint_m = k / s.clips.size();
  return s;
}

}  // namespace grove::track
