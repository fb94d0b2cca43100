// The IMU errors beyond the paper's Eq. 1 (sensors/imu.h steps 1' and 2'), each against
// its closed form on scripted inputs: gyro g-sensitivity (bias k . f), scale-factor
// nonlinearity k2 |u| u and asymmetry (a / 2) |u|, warm-up bias drift
// c dT (1 - exp(-t / tau)); with every extra off the outputs are those of Eq. 1 bit for
// bit, and the draws of the Eq. 1 streams do not move when the extras are on.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "sensors/imu.h"
#include "test_support.h"

namespace rocketsim::sensors {
namespace {

using testing::IdealConfig;
using testing::SomeRotation;

// Hand-computed: the extras' outputs are a few operations on exact inputs.
constexpr double kTol = 1e-15;

TEST(ImuGSensitivity, BiasIsKDotSpecificForceInCaseAxes) {
  ImuConfig c = IdealConfig();
  c.R_BC = SomeRotation();
  MatN3 k(6, 3);
  for (int i = 0; i < 6; ++i) k.row(i) << 1e-6 * (i + 1), -2e-6, 3e-6 * (i % 2);
  c.gyro.fixed_g_sensitivity = k;
  Imu imu(c, 1);
  const Eigen::Vector3d w(0.01, -0.02, 0.005), f(3.0, -9.0, 25.0);
  const ImuSample s = imu.Sample(0, w, f);
  const Eigen::Vector3d w_C = c.R_BC.transpose() * w, f_C = c.R_BC.transpose() * f;
  const MatN3 H = DodecahedronAxes();
  for (int i = 0; i < 6; ++i) {
    const double expected = H.row(i).dot(w_C) + k.row(i).dot(f_C);
    EXPECT_NEAR(s.z_gyro(i), expected, kTol) << "gyro " << i + 1;
  }
  // Opposite specific force: the bias changes sign; the accelerometers see no extra.
  const ImuSample m = imu.Sample(1, w, -f);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(m.z_gyro(i), H.row(i).dot(w_C) - k.row(i).dot(f_C), kTol);
    EXPECT_NEAR(m.z_accel(i), -H.row(i).dot(f_C), 1e-14);
  }
}

TEST(ImuGSensitivity, DrawnFromItsOwnStream) {
  ImuConfig c = IdealConfig();
  c.gyro.g_sensitivity_sigma = 1.0 * kDegPerHourToRadPerS / kG0;  // 1 deg/h/g
  const Imu a(c, 7), b(c, 8);
  EXPECT_TRUE(a.gyro_errors().g_sensitivity.allFinite());
  EXPECT_GT(a.gyro_errors().g_sensitivity.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NE(a.gyro_errors().g_sensitivity(0, 0), b.gyro_errors().g_sensitivity(0, 0));
  EXPECT_TRUE(a.accel_errors().g_sensitivity.isZero(0.0));
  // Sample variance of 36 N(0, sigma^2) deviates within a loose chi-square band.
  const double var = a.gyro_errors().g_sensitivity.squaredNorm() / 36.0;
  const double s2 = c.gyro.g_sensitivity_sigma * c.gyro.g_sensitivity_sigma;
  EXPECT_GT(var, 0.3 * s2);
  EXPECT_LT(var, 2.2 * s2);
}

TEST(ImuScaleNonlinearity, QuadraticAndAsymmetricOnPositiveAndNegativeRates) {
  ImuConfig c = IdealConfig();
  const double k2 = 100e-6 / kDegToRad;  // 100 ppm per deg/s
  const double a = 200e-6;               // 200 ppm asymmetry
  const double sf = 3e-5;
  c.gyro.scale_factor_nonlinearity = k2;
  c.gyro.scale_factor_asymmetry = a;
  c.gyro.fixed_scale_factor = VecN::Constant(6, sf);
  c.accel.scale_factor_nonlinearity = 50e-6 / kG0;  // 50 ppm/g
  Imu imu(c, 1);
  const MatN3 H = DodecahedronAxes();
  int64_t tick = 0;
  for (const double rate : {0.5, -0.5, 2.0, -2.0}) {
    const Eigen::Vector3d w(rate, 0.3 * rate, -0.1 * rate), f(0.0, 0.0, 40.0);
    const ImuSample s = imu.Sample(tick++, w, f);
    for (int i = 0; i < 6; ++i) {
      const double u = H.row(i).dot(w);
      // Positive input sees 1 + sf + a/2 + k2 u, negative 1 + sf - a/2 + k2 |u|.
      const double scale = u > 0 ? 1 + sf + a / 2 + k2 * u : 1 + sf - a / 2 - k2 * u;
      EXPECT_NEAR(s.z_gyro(i), scale * u, 1e-13) << "rate " << rate << " gyro " << i + 1;
      const double fa = H.row(i).dot(f);
      EXPECT_NEAR(s.z_accel(i), fa + 50e-6 / kG0 * std::abs(fa) * fa, 1e-13);
    }
  }
  // Zero input: no output from either term (sgn(0) = 0).
  ImuConfig z = IdealConfig();
  z.gyro.scale_factor_asymmetry = 0.01;
  Imu imu0(z, 1);
  EXPECT_EQ(imu0.Sample(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).z_gyro.norm(), 0.0);
}

TEST(ImuTemperatureDrift, WarmupProfileGivesFirstOrderBias) {
  ImuConfig c = IdealConfig();
  const double tau = 120.0, rise = 20.0;
  const VecN coeff =
      (VecN(6) << 0.1, -0.2, 0.3, 0.05, 0.0, -0.4).finished() * kDegPerHourToRadPerS;  // deg/h/K
  for (SensorErrorParams* p : {&c.gyro, &c.accel}) {
    p->fixed_bias_temperature_coeff = coeff;
    p->temperature_rise_K = rise;
    p->warmup_time_constant_s = tau;
  }
  EXPECT_EQ(WarmupTemperatureRiseK(c.gyro, 0.0), 0.0);
  EXPECT_NEAR(WarmupTemperatureRiseK(c.gyro, tau), rise * (1 - std::exp(-1.0)), 1e-13);
  EXPECT_NEAR(WarmupTemperatureRiseK(c.gyro, 1e6), rise, 1e-12);
  Imu imu(c, 1);
  for (const int64_t tick : {0, 100, 12000, 36000, 200000}) {
    const double t = tick / 100.0;
    const ImuSample s = imu.Sample(tick, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    for (int i = 0; i < 6; ++i) {
      const double expected = coeff(i) * rise * (1.0 - std::exp(-t / tau));
      EXPECT_NEAR(s.z_gyro(i), expected, 1e-17) << "t " << t << " gyro " << i + 1;
      EXPECT_NEAR(s.z_accel(i), expected, 1e-17);
    }
  }
}

ImuConfig Table1WithFaultAndExtras(bool extras) {
  ImuConfig c;  // Table 1 for both types
  c.gyro.gm_sigma = 0.01 * kDegPerHourToRadPerS;
  c.gyro.gm_tau_s = 100.0;
  c.faults.push_back(FaultSpec{SensorKind::Gyro, 2, FaultType::Ramp, 0.5, 1e9, 1e-7});
  if (extras) {
    c.gyro.g_sensitivity_sigma = 1e-7;
    c.gyro.scale_factor_nonlinearity = 1e-3;
    c.gyro.bias_temperature_coeff_sigma = 1e-7;
    c.gyro.temperature_rise_K = 10.0;
    c.gyro.warmup_time_constant_s = 60.0;
    c.accel.scale_factor_asymmetry = 1e-4;
  }
  return c;
}

TEST(ImuExtrasOff, EveryOutputBitIdenticalToEq1) {
  // Explicit zeros (the loader's defaults) select the Eq. 1 arithmetic: the same bits as
  // a configuration that never mentions the extras.
  ImuConfig plain = Table1WithFaultAndExtras(false);
  ImuConfig zeros = plain;
  zeros.gyro.g_sensitivity_sigma = 0.0;
  zeros.gyro.fixed_g_sensitivity = MatN3::Zero(6, 3);
  zeros.gyro.temperature_rise_K = 15.0;  // no coefficient: no drift
  zeros.gyro.warmup_time_constant_s = 30.0;
  zeros.accel.bias_temperature_coeff_sigma = 0.0;
  Imu a(plain, 42), b(zeros, 42);
  for (int64_t k = 0; k < 300; ++k) {
    const Eigen::Vector3d w(0.1 * std::sin(0.01 * k), -0.02, 0.3), f(1.0, 2.0, 30.0 - 0.01 * k);
    const ImuSample sa = a.Sample(k, w, f), sb = b.Sample(k, w, f);
    for (int i = 0; i < 6; ++i) {
      ASSERT_EQ(sa.z_gyro(i), sb.z_gyro(i)) << "tick " << k;
      ASSERT_EQ(sa.z_accel(i), sb.z_accel(i)) << "tick " << k;
    }
  }
  // And the hand-written Eq. 1 on the drawn errors (no noise, no fault, no drift).
  ImuConfig eq1;
  eq1.gyro.noise_sigma = eq1.accel.noise_sigma = 0.0;
  Imu e(eq1, 5);
  const Eigen::Vector3d w(0.2, -0.1, 0.05), f(2.0, -1.0, 12.0);
  const ImuSample s = e.Sample(0, w, f);
  const DrawnErrors& d = e.gyro_errors();
  const VecN y = (DodecahedronAxes() + d.H_ma) * w + d.bias;
  for (int i = 0; i < 6; ++i) EXPECT_EQ(s.z_gyro(i), (1.0 + d.scale_factor(i)) * y(i));
}

TEST(ImuExtrasOn, Eq1StreamsUnchanged) {
  const Imu a(Table1WithFaultAndExtras(false), 42), b(Table1WithFaultAndExtras(true), 42);
  for (const SensorKind kind : {SensorKind::Gyro, SensorKind::Accel}) {
    EXPECT_EQ(a.errors(kind).bias, b.errors(kind).bias);
    EXPECT_EQ(a.errors(kind).scale_factor, b.errors(kind).scale_factor);
    EXPECT_EQ(a.errors(kind).misalignment_rad, b.errors(kind).misalignment_rad);
    EXPECT_EQ(a.errors(kind).gm_initial, b.errors(kind).gm_initial);
  }
  // The noise and drift sequences too: the difference of the outputs is the closed form
  // of the extras alone (noise and Gauss-Markov cancel to round-off).
  Imu x(Table1WithFaultAndExtras(false), 42), y(Table1WithFaultAndExtras(true), 42);
  const ImuConfig& cy = y.config();
  const DrawnErrors& d = y.gyro_errors();
  const MatN3 H_eff = DodecahedronAxes() + d.H_ma;
  for (int64_t k = 0; k < 200; k += 1) {
    const Eigen::Vector3d w(0.05, -0.3, 0.1), f(0.5, 0.2, 20.0);
    const ImuSample sx = x.Sample(k, w, f), sy = y.Sample(k, w, f);
    const double dT = WarmupTemperatureRiseK(cy.gyro, k / 100.0);
    for (int i = 0; i < 6; ++i) {
      const double u = H_eff.row(i).dot(w);
      const double extra = (1 + d.scale_factor(i)) *
                               (d.g_sensitivity.row(i).dot(f) + d.bias_temperature_coeff(i) * dT) +
                           cy.gyro.scale_factor_nonlinearity * std::abs(u) * u;
      EXPECT_NEAR(sy.z_gyro(i) - sx.z_gyro(i), extra, 1e-15) << "tick " << k;
    }
  }
}

TEST(ImuExtrasValidate, RulesNameTheField) {
  ImuConfig c = IdealConfig();
  c.accel.g_sensitivity_sigma = 1e-6;
  EXPECT_NE(c.Validate().find("accel.g_sensitivity_sigma: only gyros"), std::string::npos);
  c = IdealConfig();
  c.gyro.temperature_rise_K = 5.0;
  EXPECT_NE(c.Validate().find("gyro.warmup_time_constant_s: must be > 0"), std::string::npos);
  c = IdealConfig();
  c.gyro.scale_factor_asymmetry = 1.0;
  EXPECT_NE(c.Validate().find("gyro.scale_factor_asymmetry"), std::string::npos);
  c = IdealConfig();
  c.gyro.fixed_bias_temperature_coeff = VecN::Zero(5);
  EXPECT_NE(c.Validate().find("one per sensor (6)"), std::string::npos);
  c = IdealConfig();
  c.gyro.bias_temperature_coeff_sigma = -1.0;
  EXPECT_NE(c.Validate().find("bias_temperature_coeff_sigma"), std::string::npos);
}

}  // namespace
}  // namespace rocketsim::sensors
