// Statistical tests of the IMU's random parts. Fixed seeds, so each test is
// deterministic; each states its confidence. Where a test makes m checks, each
// check uses alpha / m (Bonferroni), so a correct model passes the whole test with
// probability >= 1 - alpha for a random seed. alpha = 1e-3 (99.9 %) throughout.
#include <gtest/gtest.h>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <vector>

#include "sensors/imu.h"
#include "test_support.h"

namespace rocketsim::sensors {
namespace {

using testing::IdealConfig;
using testing::SomeRotation;
constexpr double kAlpha = 1e-3;

double NormalQuantile2Sided(double alpha) {
  return boost::math::quantile(boost::math::normal(), 1.0 - alpha / 2.0);
}

// Checks that (dof * s2 / sigma2) lies in the two-sided chi-square(dof) interval.
void ExpectVarianceInInterval(double s2, double sigma2, double dof, double alpha,
                              const std::string& what) {
  const boost::math::chi_squared chi(dof);
  const double lo = boost::math::quantile(chi, alpha / 2.0) / dof;
  const double hi = boost::math::quantile(chi, 1.0 - alpha / 2.0) / dof;
  const double ratio = s2 / sigma2;
  EXPECT_GE(ratio, lo) << what;
  EXPECT_LE(ratio, hi) << what;
}

struct Moments {
  double mean = 0, var = 0, lag1 = 0;  // sample mean, sample variance, lag-1 autocorrelation
};

Moments ComputeMoments(const std::vector<double>& x) {
  const double n = static_cast<double>(x.size());
  Moments m;
  for (double v : x) m.mean += v;
  m.mean /= n;
  double ss = 0, s1 = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    const double d = x[k] - m.mean;
    ss += d * d;
    if (k + 1 < x.size()) s1 += d * (x[k + 1] - m.mean);
  }
  m.var = ss / (n - 1);
  m.lag1 = s1 / ss;
  return m;
}

double Correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const Moments mx = ComputeMoments(x), my = ComputeMoments(y);
  double sxy = 0;
  for (size_t k = 0; k < x.size(); ++k) sxy += (x[k] - mx.mean) * (y[k] - my.mean);
  return sxy / ((x.size() - 1) * std::sqrt(mx.var * my.var));
}

TEST(ImuStats, WhiteNoiseMeanVarianceWhiteness) {
  ImuConfig c = IdealConfig();
  c.R_BC = SomeRotation();
  const double sg = 2e-3, sa = 5e-2;
  c.gyro.noise_sigma = sg;
  c.accel.noise_sigma = sa;
  Imu imu(c, 20240601);
  const MatN3 Hg = imu.gyro_axes_body(), Ha = imu.accel_axes_body();
  const int N = 100000;
  std::vector<std::vector<double>> r(12, std::vector<double>(N));
  const Eigen::Vector3d w(0.1, -0.3, 0.2), f(12.0, -3.0, 9.0);
  for (int k = 0; k < N; ++k) {
    const ImuSample s = imu.Sample(k, w, f);
    const VecN eg = s.z_gyro - Hg * w, ea = s.z_accel - Ha * f;
    for (int i = 0; i < 6; ++i) {
      r[i][k] = eg(i);
      r[6 + i][k] = ea(i);
    }
  }
  const int checks = 12 * 3 + 66;  // mean, variance, lag-1 per sensor; all pair correlations
  const double a = kAlpha / checks, z = NormalQuantile2Sided(a);
  for (int i = 0; i < 12; ++i) {
    const double sigma = i < 6 ? sg : sa;
    const Moments m = ComputeMoments(r[i]);
    const std::string what = "sensor " + std::to_string(i);
    EXPECT_LE(std::abs(m.mean), z * sigma / std::sqrt(N)) << what;
    ExpectVarianceInInterval(m.var, sigma * sigma, N - 1, a, what);
    EXPECT_LE(std::abs(m.lag1), z / std::sqrt(N)) << what;  // r1 ~ N(0, 1/N) if white
    for (int j = i + 1; j < 12; ++j)
      EXPECT_LE(std::abs(Correlation(r[i], r[j])), z / std::sqrt(N)) << what << " vs " << j;
  }
}

// Density -> sigma: integrating the rate noise over T gives a random walk with
// variance N^2 T (the definition of ARW / VRW), independently of the rate.
TEST(ImuStats, DensityGivesRandomWalkOfStatedSize) {
  ImuConfig c = IdealConfig();
  c.rate_hz = 200.0;
  const double arw = ArwDegPerSqrtHourToRadPerSqrtS(0.5);       // 0.5 deg/sqrt(h)
  const double vrw = VrwMPerSPerSqrtHourToMPerSPerSqrtS(0.03);  // 0.03 m/s/sqrt(h)
  c.gyro.noise_density_per_sqrt_s = arw;
  c.accel.noise_density_per_sqrt_s = vrw;
  Imu imu(c, 42);
  const int per_window = 100, windows = 1000;  // T = 0.5 s
  const double dt = 1.0 / c.rate_hz, T = per_window * dt;
  double ss_g = 0, ss_a = 0;
  int64_t tick = 0;
  for (int m = 0; m < windows; ++m) {
    VecN ang = VecN::Zero(6), vel = VecN::Zero(6);
    for (int k = 0; k < per_window; ++k) {
      const ImuSample s = imu.Sample(tick++, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
      ang += s.z_gyro * dt;
      vel += s.z_accel * dt;
    }
    ss_g += ang.squaredNorm();
    ss_a += vel.squaredNorm();
  }
  const double dof = 6.0 * windows;  // known mean 0: sum of squares ~ sigma^2 chi2(dof)
  ExpectVarianceInInterval(ss_g / dof, arw * arw * T, dof, kAlpha / 2, "angle random walk");
  ExpectVarianceInInterval(ss_a / dof, vrw * vrw * T, dof, kAlpha / 2, "velocity random walk");
}

// Per-run draws over many seeds match the Table 1 sigmas (bias 1-sigma; scale
// factor and misalignment 3-sigma, i.e. sigma = value / 3).
TEST(ImuStats, DrawnErrorsMatchTable1) {
  const ImuConfig c;  // Table 1 defaults
  const double g_bias = 0.05 * kDegPerHourToRadPerS, a_bias = 5e-5 * 9.80665;
  const double sf = 5e-5 / 3.0, ma = 15.0 / 3600.0 * M_PI / 180.0 / 3.0;
  const int runs = 3000;
  std::vector<std::vector<double>> x(6);  // gyro b, sf, ma; accel b, sf, ma
  for (int r = 0; r < runs; ++r) {
    const Imu imu(c, DeriveSeed(99, r));
    const DrawnErrors& g = imu.gyro_errors();
    const DrawnErrors& a = imu.accel_errors();
    for (int i = 0; i < 6; ++i) {
      x[0].push_back(g.bias(i) / g_bias);
      x[1].push_back(g.scale_factor(i) / sf);
      x[2].push_back(g.misalignment_rad(i, 0) / ma);
      x[2].push_back(g.misalignment_rad(i, 1) / ma);
      x[3].push_back(a.bias(i) / a_bias);
      x[4].push_back(a.scale_factor(i) / sf);
      x[5].push_back(a.misalignment_rad(i, 0) / ma);
      x[5].push_back(a.misalignment_rad(i, 1) / ma);
    }
  }
  const char* names[] = {"gyro bias", "gyro sf", "gyro ma", "accel bias", "accel sf", "accel ma"};
  const double a = kAlpha / 12, z = NormalQuantile2Sided(a);
  for (int p = 0; p < 6; ++p) {
    const Moments m = ComputeMoments(x[p]);
    const double n = static_cast<double>(x[p].size());
    EXPECT_LE(std::abs(m.mean), z / std::sqrt(n)) << names[p];
    ExpectVarianceInInterval(m.var, 1.0, n - 1, a, names[p]);
  }
  // The two misalignment angles of one axis are uncorrelated.
  std::vector<double> d1, d2;
  for (size_t k = 0; k < x[5].size(); k += 2) {
    d1.push_back(x[5][k]);
    d2.push_back(x[5][k + 1]);
  }
  EXPECT_LE(std::abs(Correlation(d1, d2)), NormalQuantile2Sided(kAlpha) / std::sqrt(d1.size()));
}

TEST(ImuStats, GaussMarkovDrift) {
  const double sigma = 1e-3, tau = 0.25, rate = 100.0;
  const double phi = std::exp(-1.0 / (rate * tau));
  ImuConfig c = IdealConfig();
  c.rate_hz = rate;
  c.gyro.gm_sigma = sigma;
  c.gyro.gm_tau_s = tau;
  const int checks = 3 + 2;
  const double a = kAlpha / checks, z = NormalQuantile2Sided(a);

  // (1) One long run: the innovations g_k - phi g_{k-1} are white with variance
  // sigma^2 (1 - phi^2).
  {
    Imu imu(c, 555);
    const int N = 100000;
    std::vector<double> innov;
    innov.reserve(N);
    double prev = 0;
    for (int k = 0; k < N; ++k) {
      const ImuSample s = imu.Sample(k, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
      if (k == 0) {
        EXPECT_EQ(s.z_gyro(2), imu.gyro_errors().gm_initial(2));
      }
      if (k > 0) innov.push_back(s.z_gyro(2) - phi * prev);
      prev = s.z_gyro(2);
    }
    const Moments m = ComputeMoments(innov);
    const double q = sigma * std::sqrt(1 - phi * phi);
    EXPECT_LE(std::abs(m.mean), z * q / std::sqrt(innov.size()));
    ExpectVarianceInInterval(m.var, q * q, innov.size() - 1.0, a, "GM innovation");
    EXPECT_LE(std::abs(m.lag1), z / std::sqrt(innov.size()));
  }
  // (2) Across seeds: g_0 is stationary N(0, sigma^2); after a gap of 10 ticks,
  // g_10 - phi^10 g_0 has variance sigma^2 (1 - phi^20).
  {
    const int runs = 4000;
    double ss0 = 0, ss10 = 0;
    const double phi10 = std::pow(phi, 10);
    for (int r = 0; r < runs; ++r) {
      Imu imu(c, DeriveSeed(7, r));
      const double g0 = imu.Sample(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).z_gyro(0);
      const double g10 = imu.Sample(10, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).z_gyro(0);
      ss0 += g0 * g0;
      ss10 += (g10 - phi10 * g0) * (g10 - phi10 * g0);
    }
    ExpectVarianceInInterval(ss0 / runs, sigma * sigma, runs, a, "GM stationary start");
    ExpectVarianceInInterval(ss10 / runs, sigma * sigma * (1 - phi10 * phi10), runs, a,
                             "GM 10-tick gap");
  }
  // (3) The accelerometers are untouched (drift off there).
  {
    Imu imu(c, 555);
    EXPECT_EQ(imu.accel_errors().gm_initial.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(imu.Sample(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero())
                  .z_accel.cwiseAbs()
                  .maxCoeff(),
              0.0);
  }
}

}  // namespace
}  // namespace rocketsim::sensors
