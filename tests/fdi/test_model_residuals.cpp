// The model-residual test of the analytic redundancy (fdi/model_residuals.h) against
// hand-computed values: the windowed mean and its normalisation, the chi^2(1) threshold, the
// false-alarm rate on i.i.d. Gaussian residuals (exact interval), the separation rule, and
// the channel's external isolation down to 2 sensors.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/channel.h"
#include "fdi/model_residuals.h"
#include "stats.h"
#include "synthetic.h"

namespace rocketsim::fdi {
namespace {

using testing::Dodecahedron;

ModelResidualConfig Config(double sigma_m, int window, double pfa) {
  ModelResidualConfig c;
  c.mode = ModelResidualConfig::Mode::Isolate;
  c.model_sigma = sigma_m;
  c.window_ticks = window;
  c.pfa = pfa;
  return c;
}

constexpr uint32_t kAll6 = 0x3F;

TEST(ModelResiduals, WindowedMeanNormalisedByNoiseAndModelSigma) {
  const MatN3 H = Dodecahedron();
  const double sn = 0.3, sm = 0.4;
  const int N = 4;
  ModelResiduals mr(H, sn, Config(sm, N, 1e-3));
  const Eigen::Vector3d x(0.1, -0.2, 0.3);
  VecN z = H * x;
  z(1) += 2.0;  // sensor 2 reads 2 above the model for the first tick only
  mr.Update(z, x);
  // n_k = 1: s = sqrt(0.09 + 0.16) = 0.5, nu_2 = 2 / 0.5 = 4.
  EXPECT_NEAR(mr.residual()(1), 2.0, 1e-12);
  EXPECT_NEAR(mr.normalised()(1), 4.0, 1e-12);
  EXPECT_NEAR(mr.statistic()(1), 16.0, 1e-11);
  EXPECT_NEAR(mr.normalised()(0), 0.0, 1e-12);
  z(1) -= 2.0;
  for (int k = 0; k < 3; ++k) mr.Update(z, x);
  // n_k = 4: mean 0.5, s = sqrt(0.09 / 4 + 0.16) = 0.427200...
  EXPECT_NEAR(mr.normalised()(1), 0.5 / std::sqrt(0.0225 + 0.16), 1e-12);
  mr.Update(z, x);  // the 2 has left the window
  EXPECT_NEAR(mr.normalised()(1), 0.0, 1e-12);
}

TEST(ModelResiduals, ThresholdIsTheChiSquareOneQuantile) {
  const double pfa = 2.0 * (1.0 - 0.9986501019683699);  // P(|N(0,1)| > 3)
  ModelResiduals mr(Dodecahedron(), 1.0, Config(1.0, 1, pfa));
  EXPECT_NEAR(mr.threshold(), 9.0, 1e-6);
  EXPECT_NEAR(mr.hold_threshold(), 6.634896601, 1e-6);  // chi^2(1), 1 - 1e-2
}

TEST(ModelResiduals, FalseAlarmRateOnWhiteGaussianResiduals) {
  // N = 1: independent samples, r ~ N(0, sn^2 + sm^2) -> T ~ chi^2(1), P(T > lambda) = pfa.
  const double sn = 0.6, sm = 0.8, pfa = 0.01;
  const MatN3 H = Dodecahedron();
  ModelResiduals mr(H, sn, Config(sm, 1, pfa));
  testing::Rng rng(7);
  const Eigen::Vector3d x(0.0, 0.0, 0.0);
  long k = 0, n = 0;
  double sum = 0, sum2 = 0;
  for (int t = 0; t < 20000; ++t) {
    VecN z(6);
    for (int j = 0; j < 6; ++j) z(j) = sn * testing::Normal(rng) + sm * testing::Normal(rng);
    mr.Update(z, x);
    for (int j = 0; j < 6; ++j) {
      k += mr.statistic()(j) > mr.threshold();
      sum += mr.normalised()(j);
      sum2 += mr.normalised()(j) * mr.normalised()(j);
      ++n;
    }
  }
  const auto [lo, hi] = testing::ClopperPearson(k, n);
  EXPECT_LE(lo, pfa);
  EXPECT_GE(hi, pfa);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, testing::ZTwoSided() / std::sqrt(n));
  EXPECT_NEAR(sd, 1.0, testing::ZTwoSided() / std::sqrt(2.0 * n));
}

TEST(ModelResiduals, SeparationRuleIsolatesOnlyTheOneThatStandsOut) {
  const MatN3 H = Dodecahedron();
  ModelResiduals mr(H, 0.1, Config(0.1, 1, 1e-3));  // s = 0.1414, lambda = 10.83
  const Eigen::Vector3d x = Eigen::Vector3d::Zero();
  VecN z = VecN::Zero(6);
  bool undecided = true;
  mr.Update(z, x);
  EXPECT_EQ(mr.Decide(kAll6, &undecided), -1);
  EXPECT_FALSE(undecided);  // nothing above the threshold: nothing to decide
  z(3) = 1.0;               // T_4 = 50
  mr.Update(z, x);
  EXPECT_EQ(mr.Decide(kAll6, &undecided), 3);
  EXPECT_FALSE(undecided);
  z(0) = 0.6;  // T_1 = 18 > lambda as well: two disagree with the model
  mr.Update(z, x);
  EXPECT_EQ(mr.Decide(kAll6, &undecided), -1);
  EXPECT_TRUE(undecided);
  // Sensor 1 no longer trusted: only sensor 4 stands out among the trusted ones.
  EXPECT_EQ(mr.Decide(kAll6 & ~1u, &undecided), 3);
  EXPECT_FALSE(undecided);
  EXPECT_NEAR(mr.MaxStatistic(kAll6 & ~8u), 18.0, 1e-9);
}

TEST(ModelResiduals, ValidateNamesTheBrokenField) {
  EXPECT_EQ(Config(1.0, 1, 0.5).Validate(), "");
  EXPECT_NE(Config(0.0, 1, 0.5).Validate().find("model_sigma"), std::string::npos);
  EXPECT_NE(Config(1.0, 0, 0.5).Validate().find("window_ticks"), std::string::npos);
  EXPECT_NE(Config(1.0, 1, 1.0).Validate().find("pfa"), std::string::npos);
  ModelResidualConfig off;  // off: nothing to validate
  EXPECT_EQ(off.Validate(), "");
}

TEST(ChannelIsolateExternal, DropsToThreeThenTwoWithoutEstimate) {
  ChannelConfig c;
  c.H = Dodecahedron();
  c.noise_sigma = 1e-3;
  c.excluded_at_start = {0, 1};  // 4 trusted: detect only
  Channel ch(c);
  const Eigen::Vector3d w(0.2, 0.1, -0.3);
  VecN z = c.H * w;
  z(2) += 5.0;  // sensor 3 faulty
  ch.Update(z);
  ch.IsolateExternal(2, z);
  const ChannelOutput& o = ch.output();
  EXPECT_EQ(o.isolated_sensor, 2);
  EXPECT_TRUE(o.reconfigured);
  EXPECT_EQ(o.n_trusted, 3);
  EXPECT_EQ(o.state, ChannelState::NoRedundancy);
  EXPECT_LT((o.w_ls - w).norm(), 1e-12);  // the three good sensors fit exactly
  ch.IsolateExternal(3, z);
  EXPECT_EQ(ch.output().n_trusted, 2);
  EXPECT_FALSE(ch.output().w_ls.allFinite());  // no 3-axis estimate from 2 sensors
  EXPECT_THROW(ch.IsolateExternal(4, z), std::invalid_argument);  // fewer than 3 trusted
  EXPECT_THROW(ch.IsolateExternal(0, z), std::invalid_argument);  // not trusted
}

}  // namespace
}  // namespace rocketsim::fdi
