#include "engine/learn/ppo_loss.h"

#include <algorithm>
#include <cmath>

namespace grove::learn {

PpoLossTerms ppo_loss(const PpoLossInputs& in, const PpoLossSettings& s, float* d_mu, float* d_log_std,
                      float* d_value) {
  const int64_t B = in.rows;
  const int A = in.act_dim;
  PpoLossTerms t;
  t.mean_sq_mu_change.assign(A, 0.0);
  if (B <= 0) return t;

  // Advantages, normalised over the minibatch (unbiased std, as torch's std()).
  std::vector<double> adv(in.advantage, in.advantage + B);
  if (s.normalize_advantages && B > 1) {
    double mean = 0;
    for (double a : adv) mean += a;
    mean /= B;
    double ss = 0;
    for (double a : adv) ss += (a - mean) * (a - mean);
    const double sd = std::sqrt(ss / (B - 1));
    for (double& a : adv) a = (a - mean) / (sd + 1e-8);
  }

  std::vector<double> inv_std(A), dls(A, 0.0);
  double sum_log_std = 0;
  for (int j = 0; j < A; ++j) {
    inv_std[j] = std::exp(-static_cast<double>(in.log_std[j]));
    sum_log_std += in.log_std[j];
  }
  const double half_log_2pi = 0.5 * std::log(2.0 * M_PI);
  const double lo = 1.0 - s.clip, hi = 1.0 + s.clip;
  double pg = 0, vl = 0, clipped = 0;
  std::vector<double> z(A);
  for (int64_t i = 0; i < B; ++i) {
    const float* mu = in.mu + i * A;
    const float* act = in.action + i * A;
    const float* omu = in.old_mu + i * A;
    double lp = 0;
    for (int j = 0; j < A; ++j) {
      z[j] = (static_cast<double>(act[j]) - mu[j]) * inv_std[j];
      lp += -0.5 * z[j] * z[j];
      const double dm = static_cast<double>(omu[j]) - mu[j];
      t.mean_sq_mu_change[j] += dm * dm;
    }
    lp -= sum_log_std + A * half_log_2pi;
    const double ratio = std::exp(lp - in.old_logp[i]);
    const double a = adv[i];
    const double rc = std::clamp(ratio, lo, hi);
    const double s1 = ratio * a, s2 = rc * a;
    pg -= std::min(s1, s2);
    if (std::abs(ratio - 1.0) > s.clip) clipped += 1;
    // d(-min(s1, s2)) / d ratio: through s1 when it is the smaller, through s2 (times the
    // clamp's pass-through) when that is; halves on a tie.
    const bool inside = ratio >= lo && ratio <= hi;
    double g1 = s1 < s2 ? 1.0 : (s1 > s2 ? 0.0 : 0.5);
    double g2 = (1.0 - g1) * (inside ? 1.0 : 0.0);
    const double d_ratio = -(g1 + g2) * a / B;
    const double d_lp = d_ratio * ratio;
    float* dmu = d_mu + i * A;
    for (int j = 0; j < A; ++j) {
      dmu[j] = static_cast<float>(d_lp * z[j] * inv_std[j]);  // d lp / d mu = z / std
      dls[j] += d_lp * (z[j] * z[j] - 1.0);                    // d lp / d log_std = z^2 - 1
    }

    const double v = in.value[i], r = in.ret[i];
    double dv;
    if (s.clip_value) {
      const double ov = in.old_value[i];
      const double dvc = std::clamp(v - ov, -s.clip, s.clip);
      const double vc = ov + dvc;
      const double e1 = (v - r) * (v - r), e2 = (vc - r) * (vc - r);
      vl += std::max(e1, e2);
      const double d1 = 2.0 * (v - r);
      const double d2 = (v - ov >= -s.clip && v - ov <= s.clip) ? 2.0 * (vc - r) : 0.0;
      dv = e1 > e2 ? d1 : (e1 < e2 ? d2 : 0.5 * (d1 + d2));
    } else {
      vl += (v - r) * (v - r);
      dv = 2.0 * (v - r);
    }
    d_value[i] = static_cast<float>(s.value_coef * dv / B);
  }
  t.policy_loss = pg / B;
  t.value_loss = vl / B;
  t.clip_fraction = clipped / B;
  t.entropy = sum_log_std + A * 0.5 * std::log(2.0 * M_PI * M_E);
  for (int j = 0; j < A; ++j) {
    d_log_std[j] = static_cast<float>(dls[j] - s.entropy_coef);
    t.mean_sq_mu_change[j] /= B;
  }
  return t;
}

double ppo_kl(const float* old_log_std, const float* new_log_std, const std::vector<double>& msq) {
  double kl = 0;
  for (size_t j = 0; j < msq.size(); ++j) {
    const double o = old_log_std[j], n = new_log_std[j];
    kl += (n - o) + (std::exp(2.0 * o) + msq[j]) / (2.0 * std::exp(2.0 * n)) - 0.5;
  }
  return kl;
}

}  // namespace grove::learn
