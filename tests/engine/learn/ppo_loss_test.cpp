// ppo_loss: its gradients w.r.t. the policy means, log stds and values match central finite
// differences of its own loss (clipped and unclipped ratios, both value-loss branches), and
// its loss terms and KL match the formulas written directly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/learn/ppo_loss.h"

using namespace grove::learn;

namespace {

struct Batch {
  int64_t rows = 12;
  int act = 3;
  std::vector<float> mu, log_std, action, old_logp, old_mu, adv, value, old_value, ret;
  PpoLossInputs inputs() const {
    PpoLossInputs in;
    in.rows = rows;
    in.act_dim = act;
    in.mu = mu.data();
    in.log_std = log_std.data();
    in.action = action.data();
    in.old_logp = old_logp.data();
    in.old_mu = old_mu.data();
    in.advantage = adv.data();
    in.value = value.data();
    in.old_value = old_value.data();
    in.ret = ret.data();
    return in;
  }
};

// Ratios spread over [0.5, 1.6] so that both sides of the clip range occur; values both
// inside and outside old_v +- clip.
Batch make_batch(uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> n(0.f, 1.f);
  Batch b;
  b.log_std = {-0.5f, -0.2f, 0.1f};
  for (int64_t i = 0; i < b.rows; ++i) {
    double lp = 0;
    for (int j = 0; j < b.act; ++j) {
      const float m = 0.3f * n(rng), a = m + std::exp(b.log_std[j]) * n(rng);
      b.mu.push_back(m);
      b.old_mu.push_back(m + 0.05f * n(rng));
      b.action.push_back(a);
      const double z = (a - m) / std::exp(b.log_std[j]);
      lp += -0.5 * z * z - b.log_std[j] - 0.5 * std::log(2 * M_PI);
    }
    const double target_ratio = 0.5 + 1.1 * (i + 0.5) / b.rows;
    b.old_logp.push_back(static_cast<float>(lp - std::log(target_ratio)));
    b.adv.push_back(n(rng));
    b.old_value.push_back(n(rng));
    b.value.push_back(b.old_value.back() + 0.6f * n(rng));
    b.ret.push_back(n(rng));
  }
  return b;
}

double loss_of(const Batch& b, const PpoLossSettings& s) {
  std::vector<float> dm(b.rows * b.act), dl(b.act), dv(b.rows);
  PpoLossTerms t = ppo_loss(b.inputs(), s, dm.data(), dl.data(), dv.data());
  return t.policy_loss + s.value_coef * t.value_loss - s.entropy_coef * t.entropy;
}

void check_gradients(const PpoLossSettings& s, uint64_t seed) {
  Batch b = make_batch(seed);
  std::vector<float> dm(b.rows * b.act), dl(b.act), dv(b.rows);
  PpoLossTerms t = ppo_loss(b.inputs(), s, dm.data(), dl.data(), dv.data());
  EXPECT_GT(t.clip_fraction, 0.2);  // the batch exercises the clip
  EXPECT_LT(t.clip_fraction, 0.8);
  // Central differences in float inputs. A row within a step of a kink of the loss (a clip
  // boundary, a tie of the value loss's max) shows as unequal one-sided differences: such
  // rows are skipped, and only a few may be.
  const float h = 2e-3f;
  int kinks = 0;
  auto expect_slope = [&](std::vector<float>& x, size_t k, double analytic, const char* what) {
    const float x0 = x[k];
    const double mid = loss_of(b, s);
    x[k] = x0 + h;
    const double up = loss_of(b, s);
    x[k] = x0 - h;
    const double down = loss_of(b, s);
    x[k] = x0;
    if (std::abs((up - mid) - (mid - down)) > 1e-5) {
      ++kinks;
      return;
    }
    EXPECT_NEAR(analytic, (up - down) / (2.0 * h), 2e-4) << what << " " << k;
  };
  for (size_t k = 0; k < b.mu.size(); ++k) expect_slope(b.mu, k, dm[k], "d mu");
  for (size_t k = 0; k < b.log_std.size(); ++k) expect_slope(b.log_std, k, dl[k], "d log_std");
  for (size_t k = 0; k < b.value.size(); ++k) expect_slope(b.value, k, dv[k], "d value");
  EXPECT_LE(kinks, 3);
}

}  // namespace

TEST(PpoLoss, GradientsMatchFiniteDifferences) {
  PpoLossSettings s;
  s.entropy_coef = 0.01;
  check_gradients(s, 1);
  s.clip_value = false;
  s.normalize_advantages = false;
  check_gradients(s, 2);
}

TEST(PpoLoss, TermsMatchTheFormulas) {
  Batch b = make_batch(3);
  PpoLossSettings s;
  s.normalize_advantages = false;
  std::vector<float> dm(b.rows * b.act), dl(b.act), dv(b.rows);
  PpoLossTerms t = ppo_loss(b.inputs(), s, dm.data(), dl.data(), dv.data());
  double pg = 0, vl = 0, clipped = 0;
  std::vector<double> msq(b.act, 0.0);
  for (int64_t i = 0; i < b.rows; ++i) {
    double lp = 0;
    for (int j = 0; j < b.act; ++j) {
      const double sd = std::exp(b.log_std[j]), z = (b.action[i * b.act + j] - b.mu[i * b.act + j]) / sd;
      lp += -0.5 * z * z - b.log_std[j] - 0.5 * std::log(2 * M_PI);
      msq[j] += std::pow(b.old_mu[i * b.act + j] - b.mu[i * b.act + j], 2) / b.rows;
    }
    const double r = std::exp(lp - b.old_logp[i]);
    pg -= std::min(r * b.adv[i], std::clamp(r, 0.8, 1.2) * b.adv[i]) / b.rows;
    clipped += std::abs(r - 1) > 0.2;
    const double vc = b.old_value[i] + std::clamp<double>(b.value[i] - b.old_value[i], -0.2, 0.2);
    vl += std::max(std::pow(b.value[i] - b.ret[i], 2), std::pow(vc - b.ret[i], 2)) / b.rows;
  }
  EXPECT_NEAR(t.policy_loss, pg, 1e-6);
  EXPECT_NEAR(t.value_loss, vl, 1e-6);
  EXPECT_DOUBLE_EQ(t.clip_fraction, clipped / b.rows);
  EXPECT_NEAR(t.entropy, (-0.5 - 0.2 + 0.1) + 3 * 0.5 * std::log(2 * M_PI * M_E), 1e-6);
  for (int j = 0; j < b.act; ++j) EXPECT_NEAR(t.mean_sq_mu_change[j], msq[j], 1e-7);
  // KL of identical policies is 0; a pure change of the means gives sum msq / (2 var).
  EXPECT_NEAR(ppo_kl(b.log_std.data(), b.log_std.data(), std::vector<double>(b.act, 0.0)), 0.0, 1e-12);
  double expect = 0;
  for (int j = 0; j < b.act; ++j) expect += msq[j] / (2 * std::exp(2.0 * b.log_std[j]));
  EXPECT_NEAR(ppo_kl(b.log_std.data(), b.log_std.data(), t.mean_sq_mu_change), expect, 1e-7);
}
