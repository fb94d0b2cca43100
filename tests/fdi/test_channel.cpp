#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/non_central_chi_squared.hpp>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "fdi/channel.h"
#include "fdi/glt.h"
#include "fdi/parity.h"
#include "stats.h"
#include "synthetic.h"

namespace rocketsim::fdi {
namespace {

using testing::AccelErrors;
using testing::ClopperPearson;
using testing::Rng;
using Decide = ChannelConfig::Decide;

ChannelConfig UnitNoiseConfig(const MatN3& H) {
  ChannelConfig c;
  c.H = H;
  c.noise_sigma = 1.0;
  c.pfa = 1e-3;
  c.decide = Decide::Raw;
  return c;
}

ChannelConfig AccelConfig() {
  ChannelConfig c;
  c.H = testing::Dodecahedron();
  c.noise_sigma = AccelErrors::noise;
  c.error_bias_sigma = AccelErrors::bias;
  c.error_scale_factor_sigma = AccelErrors::sf;
  c.error_misalignment_sigma_rad = AccelErrors::ma;
  c.pfa = 1e-6;
  c.decide = Decide::Compensated;
  c.settle_ticks = 200;
  return c;
}

VecN Step(int n, int j, double f) {
  VecN v = VecN::Zero(n);
  v(j) = f;
  return v;
}

TEST(FdiChannel, ValidateNamesFieldAndRule) {
  ChannelConfig c = UnitNoiseConfig(testing::Dodecahedron());
  EXPECT_EQ(c.Validate(), "");
  auto expect_field = [](ChannelConfig bad, const char* field) {
    const std::string msg = bad.Validate();
    EXPECT_NE(msg.find(std::string("ChannelConfig.") + field), std::string::npos) << msg;
    EXPECT_THROW(Channel{bad}, std::invalid_argument);
  };
  ChannelConfig b = c;
  b.noise_sigma = 0;
  expect_field(b, "noise_sigma");
  b = c;
  b.H = testing::Dodecahedron().topRows(3);
  expect_field(b, "H");
  b = c;
  b.H(2, 0) = 0.9;  // not a unit row
  expect_field(b, "H");
  b = c;
  b.pfa = 1.5;
  expect_field(b, "pfa");
  b = c;
  b.persistence_m = 3;
  b.persistence_n = 2;
  expect_field(b, "persistence_m");
  b = c;
  b.persistence_n = 65;
  expect_field(b, "persistence_n");
  b = c;
  b.error_bias_sigma = -1;
  expect_field(b, "error_bias_sigma");
  b = c;
  b.threshold = -2.0;
  expect_field(b, "threshold");
  b = c;
  b.settle_ticks = -1;
  expect_field(b, "settle_ticks");
  b = c;
  b.decide = Decide::Compensated;
  b.compensate = false;  // compensated decisions need the filter
  expect_field(b, "compensate");
}

// Noise only: per-sample alarm rate = pfa (99.9 % Clopper-Pearson), mean FD = n - 3
// (99.9 % normal interval, sd = sqrt(2 (n-3) / N)).
void NoiseOnly(const MatN3& H, double pfa, int N, uint64_t seed) {
  const int n = static_cast<int>(H.rows());
  ChannelConfig cfg = UnitNoiseConfig(H);
  cfg.pfa = pfa;
  cfg.isolation_enabled = false;
  Channel ch(cfg);
  Rng rng(seed);
  const testing::SensorErrors none{VecN::Zero(n), VecN::Zero(n), MatN3::Zero(n, 3)};
  long alarms = 0;
  double sum_fd = 0;
  for (int k = 0; k < N; ++k) {
    const VecN z = testing::Measure(H, none, testing::ManoeuvreRate(1e-3 * k), 1.0, rng);
    const auto& o = ch.Update(z);
    alarms += o.alarm;
    sum_fd += o.fd;
  }
  const auto [lo, hi] = ClopperPearson(alarms, N);
  EXPECT_LE(lo, cfg.pfa) << "alarms " << alarms << " of " << N;
  EXPECT_GE(hi, cfg.pfa) << "alarms " << alarms << " of " << N;
  const double m = n - 3;
  EXPECT_NEAR(sum_fd / N, m, testing::ZTwoSided() * std::sqrt(2 * m / N));
  std::printf("n=%d: %ld alarms / %d (pfa %.0e, CI [%.3g, %.3g]); mean FD %.4f (n-3 = %g)\n", n,
              alarms, N, cfg.pfa, lo, hi, sum_fd / N, m);
}

TEST(FdiChannel, NoiseOnlyFalseAlarmRateAndMeanFdDodecahedron) {
  NoiseOnly(testing::Dodecahedron(), 2e-3, 50000, 1);
}

TEST(FdiChannel, NoiseOnlyFalseAlarmRateAndMeanFdEightRandomAxes) {
  Rng rng(77);
  NoiseOnly(testing::RandomAxes(8, rng), 1e-2, 20000, 2);
}

// Bias f on sensor j, one sample per fresh channel: P(detect) = 1 - F_ncx2(T; m, lambda),
// lambda = f^2 v_j^T v_j / sigma^2 (analytic); P(detect and isolate j) against a separate
// 5e5-draw Monte Carlo of the GLT formula in parity space (x ~ N(V e_j f/sigma, I_m)).
TEST(FdiChannel, BiasDetectionAndIsolationProbabilities) {
  const MatN3 H = testing::Dodecahedron();
  const MatPN V = ParityMatrix(H);
  const ChannelConfig cfg = UnitNoiseConfig(H);
  const Channel proto(cfg);
  const int j = 2;
  const double f = 6.0;
  const double lambda = f * f * V.col(j).squaredNorm();
  const double T = ChiSquareThreshold(3, cfg.pfa);
  const double pd_analytic =
      boost::math::cdf(boost::math::complement(boost::math::non_central_chi_squared(3, lambda), T));

  // Formula Monte Carlo (independent of Channel: raw parity-space draws).
  Rng rng_f(999);
  const long NF = 500000;
  long iso_f = 0;
  for (long k = 0; k < NF; ++k) {
    VecN x = V.col(j) * f;
    for (int i = 0; i < 3; ++i) x(i) += testing::Normal(rng_f);
    if (x.squaredNorm() <= T) continue;
    int best = 0;
    double bv = -1;
    for (int c = 0; c < 6; ++c) {
      const double v = std::pow(V.col(c).dot(x), 2) / V.col(c).squaredNorm();
      if (v > bv) bv = v, best = c;
    }
    iso_f += best == j;
  }
  const double pi_formula = double(iso_f) / NF;

  Rng rng(4242);
  const int N = 10000;
  const testing::SensorErrors none{VecN::Zero(6), VecN::Zero(6), MatN3::Zero(6, 3)};
  const VecN fault = Step(6, j, f);
  long det = 0, iso = 0;
  for (int k = 0; k < N; ++k) {
    Channel ch = proto;
    const VecN z = testing::Measure(H, none, testing::ManoeuvreRate(0.01 * k), 1.0, rng, &fault);
    const auto& o = ch.Update(z);
    det += o.alarm;
    iso += o.isolated_sensor == j;
    if (o.alarm) {
      EXPECT_TRUE(o.reconfigured);
      EXPECT_EQ(o.n_trusted, 5);
    }
  }
  const auto [dlo, dhi] = ClopperPearson(det, N);
  EXPECT_LE(dlo, pd_analytic);
  EXPECT_GE(dhi, pd_analytic);
  const double pi = double(iso) / N;
  const double sd = std::sqrt(pi_formula * (1 - pi_formula) * (1.0 / N + 1.0 / NF));
  EXPECT_NEAR(pi, pi_formula, testing::ZTwoSided() * sd);
  std::printf(
      "lambda %.1f: P_D %.4f (analytic %.4f, CI [%.4f, %.4f]); P_DI %.4f (formula MC %.4f)\n",
      lambda, double(det) / N, pd_analytic, dlo, dhi, pi, pi_formula);
}

TEST(FdiChannel, PersistenceMofN) {
  const MatN3 H = testing::Dodecahedron();
  ChannelConfig cfg = UnitNoiseConfig(H);
  cfg.isolation_enabled = false;
  cfg.threshold = 10.0;
  cfg.persistence_m = 2;
  cfg.persistence_n = 3;
  Channel ch(cfg);
  const Eigen::Vector3d w(0.1, 0.2, 0.3);
  const VecN clean = H * w;
  const VecN faulty = clean + Step(6, 0, 100.0);
  // Pattern of exceedances and the expected 2-of-3 decision.
  const bool pattern[] = {1, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1};
  const bool expect[] = {0, 0, 0, 0, 0, 1, 1, 1, 0, 0, 0, 1};
  for (int k = 0; k < 12; ++k) {
    const auto& o = ch.Update(pattern[k] ? faulty : clean);
    EXPECT_EQ(o.alarm_raw, pattern[k]) << k;
    EXPECT_EQ(o.alarm, expect[k]) << k;
  }
}

// Two sequential faults on different sensors are both isolated, a third is detected at
// 4 sensors; paper accelerometer errors, manoeuvres, compensated decisions, 1 kHz.
void SequentialFaults(bool reset) {
  Rng rng(31337);
  ChannelConfig cfg = AccelConfig();
  cfg.reset_on_reconfiguration = reset;
  Channel ch(cfg);
  const MatN3 H = cfg.H;
  const auto err = testing::DrawErrors(H, AccelErrors::bias, AccelErrors::sf, AccelErrors::ma, rng);
  const double f = 5e-4 * testing::kG0;  // 0.5 mg steps
  const int k1 = 2000, k2 = 3000, k3 = 4000;
  std::vector<int> isolated;
  int first_alarm_4 = -1, raw_alarms_before = 0;
  for (int k = 0; k < 5000; ++k) {
    VecN fault = VecN::Zero(6);
    if (k >= k1) fault(1) += f;
    if (k >= k2) fault(4) -= f;
    if (k >= k3) fault(2) += f;
    const Eigen::Vector3d sf = testing::ManoeuvreForce(1e-3 * k);
    const VecN z = testing::Measure(H, err, sf, AccelErrors::noise, rng, &fault);
    const auto& o = ch.Update(z);
    if (k < k1) raw_alarms_before += o.alarm_raw;
    if (k < k1) {
      ASSERT_FALSE(o.alarm) << "false alarm at tick " << k;
    }
    if (o.isolated_sensor >= 0) {
      isolated.push_back(o.isolated_sensor);
      EXPECT_TRUE(k == k1 || k == k2) << "isolation at tick " << k;
      // The fault-tolerant LS estimate excludes the isolated sensor at once.
      EXPECT_LT((o.w_ls - sf).norm(), 2e-3) << k;
    }
    if (o.n_trusted == 4 && o.alarm && o.isolated_sensor < 0 && first_alarm_4 < 0) {
      first_alarm_4 = k;
    }
    if (k >= k2 + 1) {
      EXPECT_EQ(o.state, ChannelState::DetectOnly);
      EXPECT_EQ(o.isolated_sensor, -1);
      EXPECT_TRUE(std::isnan(o.fi(1)) && std::isnan(o.fi(4)));
    }
  }
  ASSERT_EQ(isolated.size(), 2u);
  EXPECT_EQ(isolated[0], 1);
  EXPECT_EQ(isolated[1], 4);
  EXPECT_EQ(first_alarm_4, k3);
  EXPECT_EQ(ch.trusted_mask(), 0b101101u);
  // Uncompensated, the no-fault manoeuvres alone drive FD over the threshold (paper Fig. 4).
  EXPECT_GT(raw_alarms_before, 1000);
}

// A plain GLT without its (unused) filter decides, isolates and reconfigures exactly as one
// that runs the filter alongside; only the compensated outputs are missing.
TEST(FdiChannel, RawDecisionsDoNotDependOnTheFilter) {
  Rng rng(4242);
  ChannelConfig cfg = AccelConfig();
  cfg.decide = Decide::Raw;
  cfg.persistence_m = 3;
  cfg.persistence_n = 5;
  ChannelConfig bare = cfg;
  bare.compensate = false;
  Channel with(cfg), without(bare);
  const auto err =
      testing::DrawErrors(cfg.H, AccelErrors::bias, AccelErrors::sf, AccelErrors::ma, rng);
  int isolations = 0;
  for (int k = 0; k < 4000; ++k) {
    VecN fault = VecN::Zero(6);
    if (k >= 1500) fault(2) += 2e-2 * testing::kG0;  // 20 mg
    const Eigen::Vector3d sf = testing::ManoeuvreForce(1e-3 * k);
    const VecN z = testing::Measure(cfg.H, err, sf, AccelErrors::noise, rng, &fault);
    const ChannelOutput a = with.Update(z);
    const ChannelOutput& b = without.Update(z);
    ASSERT_EQ(a.fd, b.fd) << k;
    ASSERT_EQ(a.alarm, b.alarm) << k;
    ASSERT_EQ(a.isolated_sensor, b.isolated_sensor) << k;
    ASSERT_EQ(a.trusted_mask, b.trusted_mask) << k;
    ASSERT_EQ((a.w_ls - b.w_ls).norm(), 0.0) << k;
    ASSERT_TRUE(std::isnan(b.fd_star) && std::isnan(b.e_hat_norm) && !b.alarm_comp) << k;
    ASSERT_FALSE(b.filter_updated);
    if (b.isolated_sensor >= 0) ++isolations;
  }
  // The reconfiguration path was exercised (the raw GLT also isolates healthy sensors here:
  // the manoeuvre errors alone exceed its threshold).
  EXPECT_GE(isolations, 1);
}

TEST(FdiChannel, SequentialFaultsResetFilter) { SequentialFaults(true); }
TEST(FdiChannel, SequentialFaultsTransformFilter) { SequentialFaults(false); }

// After an isolation with the transform option the filter state is still the true
// [V' H_e'; V' b'] of the reduced set, without re-convergence.
TEST(FdiChannel, TransformKeepsFilterConsistentAfterIsolation) {
  Rng rng(8);
  ChannelConfig cfg = AccelConfig();
  cfg.reset_on_reconfiguration = false;
  Channel ch(cfg);
  const MatN3 H = cfg.H;
  const auto err = testing::DrawErrors(H, AccelErrors::bias, AccelErrors::sf, AccelErrors::ma, rng);
  const int kf = 10000;
  for (int k = 0; k <= kf; ++k) {
    const VecN fault = Step(6, 3, k == kf ? 1e-2 : 0.0);
    const VecN z = testing::Measure(H, err, testing::ManoeuvreForce(1e-3 * k), AccelErrors::noise,
                                    rng, &fault);
    ch.Update(z);
  }
  ASSERT_EQ(ch.output().isolated_sensor, 3);
  ASSERT_EQ(ch.n_trusted(), 5);
  const MatPN V = ch.V();
  MatN3 He = SelectRows(err.He(H), ch.trusted(), 5);
  VecN b(5);
  for (int i = 0; i < 5; ++i) b(i) = err.bias(ch.trusted()[i]);
  const MatP3 A = V * He;
  VecS et(8);
  for (int r = 0; r < 2; ++r) et.segment<3>(3 * r) = A.row(r).transpose();
  et.tail(2) = V * b;
  const Eigen::VectorXd de = ch.compensator().e_hat() - et;
  const double nees = de.dot(Eigen::MatrixXd(ch.compensator().P()).ldlt().solve(de));
  EXPECT_LT(nees, boost::math::quantile(boost::math::chi_squared_distribution<double>(8), 0.999));
  EXPECT_LT(de.tail(2).norm(), 0.02 * et.tail(2).norm());
}

// Paper result 3: a 0.5 mg step is absorbed by the bias states (FD* decays) unless the
// absorption guard freezes the update.
TEST(FdiChannel, AbsorptionGuardPreventsFaultAbsorption) {
  for (bool guard : {false, true}) {
    Rng rng(123);
    ChannelConfig cfg = AccelConfig();
    cfg.isolation_enabled = false;
    cfg.absorption_guard = guard;
    Channel ch(cfg);
    const auto err =
        testing::DrawErrors(cfg.H, AccelErrors::bias, AccelErrors::sf, AccelErrors::ma, rng);
    const int kf = 5000, kend = 8000;
    const VecN fault = Step(6, 0, 5e-4 * testing::kG0);
    double fd_jump = 0, fd_end = 0;
    int frozen = 0;
    for (int k = 0; k < kend; ++k) {
      const VecN z = testing::Measure(cfg.H, err, testing::ManoeuvreForce(1e-3 * k),
                                      AccelErrors::noise, rng, k >= kf ? &fault : nullptr);
      const auto& o = ch.Update(z);
      if (k == kf) fd_jump = o.fd_star;
      if (k == kend - 1) fd_end = o.fd_star;
      if (k >= kf) frozen += !o.filter_updated;
      if (k > 1000 && k < kf) {
        ASSERT_FALSE(o.alarm) << k;
      }
    }
    std::printf("guard %d: FD* at fault %.3g, 3 s later %.3g, threshold %.3g, frozen %d\n", guard,
                fd_jump, fd_end, ch.threshold(), frozen);
    EXPECT_GT(fd_jump, 100 * 3.0);  // two orders of magnitude above the no-fault mean (3)
    if (guard) {
      EXPECT_EQ(frozen, kend - kf);
      EXPECT_GT(fd_end, 0.5 * fd_jump);
    } else {
      EXPECT_EQ(frozen, 0);
      // Without the guard the bias states absorb the step (FD* decays like the paper's Fig. 7).
      EXPECT_LT(fd_end, 0.1 * fd_jump);
    }
  }
}

// Compensated FD* returns to chi^2(3) under manoeuvres: after convergence its alarm rate
// matches pfa, while the raw FD rate does not.
TEST(FdiChannel, CompensatedFalseAlarmRateUnderManoeuvres) {
  Rng rng(2718);
  ChannelConfig cfg = AccelConfig();
  cfg.pfa = 1e-2;
  cfg.isolation_enabled = false;
  Channel ch(cfg);
  const auto err =
      testing::DrawErrors(cfg.H, AccelErrors::bias, AccelErrors::sf, AccelErrors::ma, rng);
  const int k0 = 3000, N = 30000;
  long comp = 0, raw = 0;
  double sum = 0;
  for (int k = 0; k < k0 + N; ++k) {
    const VecN z =
        testing::Measure(cfg.H, err, testing::ManoeuvreForce(1e-3 * k), AccelErrors::noise, rng);
    const auto& o = ch.Update(z);
    if (k < k0) continue;
    comp += o.alarm_comp;
    raw += o.alarm_raw;
    sum += o.fd_star;
  }
  const auto [lo, hi] = ClopperPearson(comp, N);
  std::printf("FD* alarm rate %.4g (CI [%.4g, %.4g]), FD alarm rate %.4g, mean FD* %.4f\n",
              double(comp) / N, lo, hi, double(raw) / N, sum / N);
  EXPECT_LE(lo, cfg.pfa);
  EXPECT_GE(hi, cfg.pfa);
  EXPECT_GT(double(raw) / N, 0.5);
}

TEST(FdiChannel, ExternalRegressorRequiredAndUsed) {
  ChannelConfig cfg = AccelConfig();
  cfg.regressor = ChannelConfig::RegressorSource::Truth;
  Channel ch(cfg);
  const Eigen::Vector3d f(1, 2, 3);
  const VecN z = cfg.H * f;
  EXPECT_THROW(ch.Update(z), std::invalid_argument);
  const Eigen::Vector3d ext(4, 5, 6);
  EXPECT_EQ(ch.Update(z, &ext).w_regressor, ext);
  EXPECT_LT((ch.output().w_ls - f).norm(), 1e-12);
  EXPECT_THROW(ch.Update(VecN::Zero(5), &ext), std::invalid_argument);
}

TEST(FdiChannel, NoRedundancyBelowFourSensors) {
  ChannelConfig cfg = UnitNoiseConfig(testing::Dodecahedron());
  Channel ch(cfg);
  const Eigen::Vector3d w(0.3, -0.2, 0.1);
  const VecN z = cfg.H * w + Step(6, 0, 50.0);  // sensor 0 bad, excluded externally
  ch.ExcludeSensor(0);
  ch.ExcludeSensor(3);
  EXPECT_EQ(ch.state(), ChannelState::DetectOnly);
  ch.ExcludeSensor(5);
  EXPECT_EQ(ch.state(), ChannelState::NoRedundancy);
  const auto& o = ch.Update(z);
  EXPECT_EQ(o.n_trusted, 3);
  EXPECT_EQ(o.trusted_mask, 0b010110u);
  EXPECT_TRUE(std::isnan(o.fd) && std::isnan(o.fd_star) && std::isnan(o.threshold));
  EXPECT_EQ(o.p.size(), 0);
  EXPECT_FALSE(o.alarm);
  EXPECT_LT((o.w_ls - w).norm(), 1e-12);
  ch.ExcludeSensor(1);
  EXPECT_TRUE(ch.Update(z).w_ls.array().isNaN().all());
}

TEST(FdiChannel, DetectOnlyAtFourSensorsFromStart) {
  ChannelConfig cfg = UnitNoiseConfig(testing::Dodecahedron().topRows(4));
  Channel ch(cfg);
  EXPECT_EQ(ch.state(), ChannelState::DetectOnly);
  const VecN z = cfg.H * Eigen::Vector3d(1, 2, 3) + Step(4, 1, 20.0);
  const auto& o = ch.Update(z);
  EXPECT_TRUE(o.alarm);
  EXPECT_EQ(o.isolated_sensor, -1);
  EXPECT_EQ(o.n_trusted, 4);
  EXPECT_NEAR(o.fd, 400.0 * ch.V().col(1).squaredNorm(), 1e-9);
}

}  // namespace
}  // namespace rocketsim::fdi
