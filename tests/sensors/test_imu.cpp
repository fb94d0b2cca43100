// Deterministic behaviour of the IMU model: Eq. 1, units, configuration checks,
// quantisation, saturation, determinism.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "sensors/imu.h"
#include "test_support.h"

namespace rocketsim::sensors {
namespace {

using testing::IdealConfig;
using testing::SomeRotation;
constexpr double kEps = 2.220446049250313e-16;

Eigen::Vector3d RandomVec(std::mt19937_64& g, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(g), u(g), u(g)};
}

TEST(ImuUnits, PaperTable1InSi) {
  const SensorErrorParams g = PaperTable1Gyro(), a = PaperTable1Accel();
  // Numbers from method.md "Units".
  EXPECT_NEAR(g.bias_sigma, 2.4241e-7, 1e-11);
  EXPECT_NEAR(g.noise_sigma, 4.8481e-8, 1e-12);
  EXPECT_NEAR(a.bias_sigma, 4.9033e-4, 1e-8);
  EXPECT_NEAR(a.noise_sigma, 4.9033e-5, 1e-9);
  // 3-sigma columns divided by 3.
  EXPECT_DOUBLE_EQ(g.scale_factor_sigma, 5e-5 / 3);
  EXPECT_DOUBLE_EQ(a.scale_factor_sigma, 5e-5 / 3);
  EXPECT_NEAR(g.misalignment_sigma_rad, 7.2722e-5 / 3, 1e-9);
  EXPECT_NEAR(a.misalignment_sigma_rad, 7.2722e-5 / 3, 1e-9);
  EXPECT_EQ(g.gm_sigma, 0.0);
  EXPECT_EQ(g.quantum, 0.0);
  EXPECT_TRUE(std::isinf(g.saturation));
}

TEST(ImuUnits, DensityConversions) {
  // 1 deg/sqrt(h) = (pi/180) rad / 60 sqrt(s) = 2.908882086657216e-4 rad/sqrt(s).
  EXPECT_NEAR(ArwDegPerSqrtHourToRadPerSqrtS(1.0), 2.908882086657216e-4, 1e-18);
  EXPECT_NEAR(VrwMPerSPerSqrtHourToMPerSPerSqrtS(0.6), 0.01, 1e-17);
  EXPECT_NEAR(NoiseSigmaFromDensity(2e-3, 100.0), 2e-2, 1e-17);
  EXPECT_NEAR(NoiseSigmaFromDensity(1e-3, 400.0), 2e-2, 1e-17);
  // The IMU uses the density with its own rate.
  ImuConfig c = IdealConfig();
  c.rate_hz = 400.0;
  c.gyro.noise_density_per_sqrt_s = 1e-3;
  const Imu imu(c, 1);
  EXPECT_NEAR(imu.gyro_errors().noise_sigma, 2e-2, 1e-17);
  EXPECT_EQ(imu.accel_errors().noise_sigma, 0.0);
}

TEST(ImuModel, AllErrorsZeroGivesHw) {
  std::mt19937_64 g(11);
  for (const bool rotated : {false, true}) {
    ImuConfig c = IdealConfig();
    if (rotated) c.R_BC = SomeRotation();
    // A non-default 8-axis accelerometer set as well.
    c.accel_axes.resize(8, 3);
    for (int i = 0; i < 8; ++i) c.accel_axes.row(i) = RandomVec(g, 1.0).normalized().transpose();
    Imu imu(c, 99);
    const MatN3 Hg = DodecahedronAxes() * c.R_BC.transpose();
    const MatN3 Ha = c.accel_axes * c.R_BC.transpose();
    EXPECT_LE((imu.gyro_axes_body() - Hg).cwiseAbs().maxCoeff(), 0.0);
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector3d w = RandomVec(g, 3.0), f = RandomVec(g, 50.0);
      const ImuSample s = imu.Sample(k, w, f);
      ASSERT_EQ(s.z_gyro.size(), 6);
      ASSERT_EQ(s.z_accel.size(), 8);
      EXPECT_LE((s.z_gyro - Hg * w).cwiseAbs().maxCoeff(), 8 * kEps * w.norm());
      EXPECT_LE((s.z_accel - Ha * f).cwiseAbs().maxCoeff(), 8 * kEps * f.norm());
      EXPECT_EQ(s.tick, k);
      EXPECT_EQ(s.t_s, k / 100.0);
    }
  }
}

// Independent statement of the documented basis (geometry.h), used to build H_ma.
Eigen::RowVector3d TestU(const Eigen::RowVector3d& h) {
  int j = 0;
  if (std::abs(h(1)) < std::abs(h(j))) j = 1;
  if (std::abs(h(2)) < std::abs(h(j))) j = 2;
  Eigen::RowVector3d e = Eigen::RowVector3d::Zero();
  e(j) = 1.0;
  return (e - h.dot(e) * h).normalized();
}

TEST(ImuModel, DeterministicErrorsMatchEq1) {
  std::mt19937_64 g(5);
  std::normal_distribution<double> nd;
  ImuConfig c = IdealConfig();
  c.R_BC = SomeRotation();
  for (SensorErrorParams* p : {&c.gyro, &c.accel}) {
    VecN b(6), sf(6);
    MatN2 ma(6, 2);
    for (int i = 0; i < 6; ++i) {
      b(i) = 1e-3 * nd(g);
      sf(i) = 1e-3 * nd(g);
      ma(i, 0) = 1e-3 * nd(g);
      ma(i, 1) = 1e-3 * nd(g);
    }
    p->fixed_bias = b;
    p->fixed_scale_factor = sf;
    p->fixed_misalignment_rad = ma;
    p->bias_sigma = 1.0;  // ignored: fixed values given
  }
  Imu imu(c, 3);
  for (const SensorKind kind : {SensorKind::Gyro, SensorKind::Accel}) {
    const SensorErrorParams& p = kind == SensorKind::Gyro ? c.gyro : c.accel;
    const DrawnErrors& e = imu.errors(kind);
    EXPECT_EQ(e.bias, *p.fixed_bias);
    EXPECT_EQ(e.scale_factor, *p.fixed_scale_factor);
    EXPECT_EQ(e.misalignment_rad, *p.fixed_misalignment_rad);
  }
  // Eq. 1 built in the test: Z = (I + H_sf)[(H + H_ma) R_BC^T w_B + b].
  auto expected = [&](const SensorErrorParams& p, const Eigen::Vector3d& w_B) {
    const Eigen::MatrixXd H = DodecahedronAxes();
    Eigen::MatrixXd Hma(6, 3);
    for (int i = 0; i < 6; ++i) {
      const Eigen::RowVector3d h = H.row(i), u = TestU(h);
      const Eigen::RowVector3d w = h.cross(u);
      Hma.row(i) = (*p.fixed_misalignment_rad)(i, 0) * u + (*p.fixed_misalignment_rad)(i, 1) * w;
    }
    const Eigen::MatrixXd Hsf = Eigen::VectorXd(*p.fixed_scale_factor).asDiagonal();
    const Eigen::VectorXd b = *p.fixed_bias;
    const Eigen::Vector3d w_C = c.R_BC.transpose() * w_B;
    return Eigen::VectorXd((Eigen::MatrixXd::Identity(6, 6) + Hsf) * ((H + Hma) * w_C + b));
  };
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d w = RandomVec(g, 2.0), f = RandomVec(g, 40.0);
    const ImuSample s = imu.Sample(k, w, f);
    const Eigen::VectorXd zg = expected(c.gyro, w), za = expected(c.accel, f);
    EXPECT_LE((s.z_gyro - zg).cwiseAbs().maxCoeff(), 16 * kEps * (w.norm() + 1e-2));
    EXPECT_LE((s.z_accel - za).cwiseAbs().maxCoeff(), 16 * kEps * (f.norm() + 1e-2));
  }
  // H_e = H_ma + H_sf H (first order) in body axes.
  const MatN3 He = imu.error_matrix_body(SensorKind::Accel);
  const Eigen::MatrixXd H = DodecahedronAxes();
  for (int i = 0; i < 6; ++i) {
    const Eigen::RowVector3d h = H.row(i), u = TestU(h), w = h.cross(u);
    const MatN2& ma = *c.accel.fixed_misalignment_rad;
    const Eigen::RowVector3d row =
        (ma(i, 0) * u + ma(i, 1) * w + (*c.accel.fixed_scale_factor)(i)*h) * c.R_BC.transpose();
    EXPECT_LE((He.row(i) - row).norm(), 1e-18);
  }
}

TEST(ImuModel, DrawnErrorsAreTheOnesApplied) {
  ImuConfig c;  // Table 1
  c.gyro.noise_sigma = 0;
  c.accel.noise_sigma = 0;
  Imu imu(c, 2024);
  const DrawnErrors& e = imu.accel_errors();
  EXPECT_GT(e.bias.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(e.scale_factor.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(e.misalignment_rad.cwiseAbs().maxCoeff(), 0.0);
  const Eigen::Vector3d f(30.0, -2.0, 5.0);
  const ImuSample s = imu.Sample(0, Eigen::Vector3d::Zero(), f);
  const VecN expect =
      (VecN::Ones(6) + e.scale_factor).asDiagonal() * ((DodecahedronAxes() + e.H_ma) * f + e.bias);
  EXPECT_LE((s.z_accel - expect).cwiseAbs().maxCoeff(), 1e-13);
  const VecN zg_expect =
      (VecN::Ones(6) + imu.gyro_errors().scale_factor).asDiagonal() * imu.gyro_errors().bias;
  EXPECT_LE((s.z_gyro - zg_expect).cwiseAbs().maxCoeff(), 1e-20);
}

TEST(ImuModel, StreamsAreIndependent) {
  ImuConfig c;  // Table 1, noise on
  Imu base(c, 77);
  ImuConfig fixed = c;
  fixed.accel.fixed_bias = VecN::Constant(6, 1e-3);
  fixed.gyro.fixed_misalignment_rad = MatN2::Zero(6, 2);
  fixed.faults.push_back({SensorKind::Accel, 2, FaultType::NoiseScale, 0.0, 1e9, 5.0});
  Imu other(fixed, 77);
  // Fixing one parameter does not change the draws of the others.
  EXPECT_EQ(base.accel_errors().scale_factor, other.accel_errors().scale_factor);
  EXPECT_EQ(base.accel_errors().misalignment_rad, other.accel_errors().misalignment_rad);
  EXPECT_EQ(base.gyro_errors().bias, other.gyro_errors().bias);
  EXPECT_EQ(base.gyro_errors().scale_factor, other.gyro_errors().scale_factor);
  // Gyro and accelerometer draws differ (separate streams).
  EXPECT_NE(base.gyro_errors().scale_factor, base.accel_errors().scale_factor);
  // A fault on accel 3 does not change the accel noise of the other sensors.
  ImuConfig nofix = c;
  nofix.faults = fixed.faults;
  Imu faulty(nofix, 77);
  Imu twin(c, 77);
  for (int k = 0; k < 50; ++k) {
    const ImuSample a = twin.Sample(k, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(1, 2, 3));
    const ImuSample b = faulty.Sample(k, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(1, 2, 3));
    for (int i = 0; i < 6; ++i) {
      EXPECT_EQ(a.z_gyro(i), b.z_gyro(i));
      if (i != 2) {
        EXPECT_EQ(a.z_accel(i), b.z_accel(i));
      }
    }
    EXPECT_NE(a.z_accel(2), b.z_accel(2));
  }
}

TEST(ImuModel, SameSeedSameOutputOtherSeedDiffers) {
  ImuConfig c;
  c.gyro.gm_sigma = 1e-6;
  c.gyro.gm_tau_s = 10;
  c.faults.push_back({SensorKind::Gyro, 0, FaultType::Ramp, 0.5, 2.0, 1e-5});
  Imu a(c, 1234), b(c, 1234), d(c, 1235);
  int differ = 0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d w(0.01 * k, -0.2, 0.05), f(9.8, 0.1 * std::sin(k * 0.1), -1.0);
    const ImuSample sa = a.Sample(k, w, f), sb = b.Sample(k, w, f), sd = d.Sample(k, w, f);
    EXPECT_EQ(sa.z_gyro, sb.z_gyro);
    EXPECT_EQ(sa.z_accel, sb.z_accel);
    differ += (sa.z_gyro - sd.z_gyro).cwiseAbs().minCoeff() > 0.0;
    differ += (sa.z_accel - sd.z_accel).cwiseAbs().minCoeff() > 0.0;
  }
  EXPECT_EQ(differ, 600);  // every sensor differs on every tick
  EXPECT_NE(a.gyro_errors().bias, d.gyro_errors().bias);
}

TEST(ImuModel, QuantisationCarriesResidual) {
  ImuConfig c = IdealConfig();
  const double q = 1e-4;  // rad per pulse
  c.gyro.quantum = q;
  Imu imu(c, 1);
  const MatN3 H = DodecahedronAxes();
  const double dt = 0.01;
  VecN sum_z = VecN::Zero(6), sum_true = VecN::Zero(6);
  for (int k = 0; k < 5000; ++k) {
    const Eigen::Vector3d w(0.3 * std::sin(0.01 * k), 0.0123, -0.2 + 1e-4 * k);
    const ImuSample s = imu.Sample(k, w, Eigen::Vector3d::Zero());
    sum_z += s.z_gyro * dt;
    sum_true += H * w * dt;
    for (int i = 0; i < 6; ++i) {
      const double pulses = s.z_gyro(i) * dt / q;
      EXPECT_NEAR(pulses, std::round(pulses), 1e-9);  // whole pulses only
    }
    EXPECT_LE((sum_z - sum_true).cwiseAbs().maxCoeff(), 0.5 * q + 1e-12) << k;
  }
}

TEST(ImuModel, Saturation) {
  ImuConfig c = IdealConfig();
  c.accel.saturation = 100.0;
  Imu imu(c, 1);
  const MatN3 H = DodecahedronAxes();
  const Eigen::Vector3d small(10, -20, 30), big(500, 0, -300);
  const ImuSample s0 = imu.Sample(0, Eigen::Vector3d::Zero(), small);
  EXPECT_LE((s0.z_accel - H * small).cwiseAbs().maxCoeff(), 1e-13);
  const ImuSample s1 = imu.Sample(1, Eigen::Vector3d::Zero(), big);
  const VecN truth = H * big;
  for (int i = 0; i < 6; ++i) {
    if (std::abs(truth(i)) > 100.0)
      EXPECT_EQ(s1.z_accel(i), std::copysign(100.0, truth(i)));
    else
      EXPECT_NEAR(s1.z_accel(i), truth(i), 1e-12);
  }
}

TEST(ImuModel, TicksMustIncrease) {
  Imu imu(ImuConfig{}, 1);
  imu.Sample(5, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_THROW(imu.Sample(5, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
               std::invalid_argument);
  EXPECT_THROW(imu.Sample(4, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
               std::invalid_argument);
  EXPECT_NO_THROW(imu.Sample(7, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
}

TEST(ImuTicks, FirstTickAtOrAfter) {
  EXPECT_EQ(FirstTickAtOrAfter(0.0, 100.0), 0);
  EXPECT_EQ(FirstTickAtOrAfter(0.07, 100.0), 7);   // 0.07 * 100 = 7.000000000000001
  EXPECT_EQ(FirstTickAtOrAfter(0.29, 100.0), 29);  // 0.29 * 100 = 28.999999999999996
  EXPECT_EQ(FirstTickAtOrAfter(30.0, 100.0), 3000);
  EXPECT_EQ(FirstTickAtOrAfter(0.305, 100.0), 31);
  EXPECT_EQ(FirstTickAtOrAfter(0.3051, 100.0), 31);
  EXPECT_EQ(FirstTickAtOrAfter(1.0 / 3.0, 300.0), 100);
  EXPECT_EQ(FirstTickAtOrAfter(std::numeric_limits<double>::infinity(), 100.0),
            std::numeric_limits<int64_t>::max());
}

void ExpectInvalid(const ImuConfig& c, const std::string& needle) {
  const std::string m = c.Validate();
  EXPECT_NE(m.find(needle), std::string::npos) << "message: '" << m << "', wanted: " << needle;
  EXPECT_THROW(Imu(c, 1), std::invalid_argument);
}

TEST(ImuConfigValidate, DefaultIsValid) {
  EXPECT_EQ(ImuConfig{}.Validate(), "");
  EXPECT_EQ(IdealConfig().Validate(), "");
}

TEST(ImuConfigValidate, NamesFieldAndRule) {
  ImuConfig c;
  c.rate_hz = 0;
  ExpectInvalid(c, "rate_hz");
  c = ImuConfig{};
  c.accel_axes.row(1) *= 2.0;
  ExpectInvalid(c, "accel_axes: axis 2 has length");
  c = ImuConfig{};
  c.gyro_axes = c.gyro_axes.topRows(3).eval();
  ExpectInvalid(c, "gyro_axes: axis set has 3 axes");
  c = ImuConfig{};
  c.R_BC = -Eigen::Matrix3d::Identity();
  ExpectInvalid(c, "R_BC");
  c = ImuConfig{};
  c.R_BC(0, 1) = 0.1;
  ExpectInvalid(c, "R_BC");
  c = ImuConfig{};
  c.position_B_m.x() = std::nan("");
  ExpectInvalid(c, "position_B_m");
  c = ImuConfig{};
  c.gyro.bias_sigma = -1;
  ExpectInvalid(c, "gyro.bias_sigma");
  c = ImuConfig{};
  c.accel.fixed_bias = VecN::Zero(5);
  ExpectInvalid(c, "accel.fixed_bias: has 5 values");
  c = ImuConfig{};
  c.accel.fixed_scale_factor = VecN::Constant(6, -1.0);
  ExpectInvalid(c, "accel.fixed_scale_factor");
  c = ImuConfig{};
  c.gyro.fixed_misalignment_rad = MatN2::Zero(7, 2);
  ExpectInvalid(c, "gyro.fixed_misalignment_rad");
  c = ImuConfig{};
  c.gyro.noise_density_per_sqrt_s = 1e-6;  // noise_sigma from Table 1 also set
  ExpectInvalid(c, "not both");
  c = ImuConfig{};
  c.accel.gm_sigma = 1e-5;
  ExpectInvalid(c, "accel.gm_tau_s");
  c = ImuConfig{};
  c.gyro.quantum = -1;
  ExpectInvalid(c, "gyro.quantum");
  c = ImuConfig{};
  c.gyro.saturation = 0;
  ExpectInvalid(c, "gyro.saturation");
}

TEST(ImuConfigValidate, Faults) {
  ImuConfig c;
  c.faults = {{SensorKind::Accel, 6, FaultType::Step, 1.0, 2.0, 1e-3}};
  ExpectInvalid(c, "faults[0].sensor_index: 6 out of range for 6 accel sensors");
  c.faults = {{SensorKind::Gyro, 0, FaultType::Step, 1.0}, {SensorKind::Gyro, -1, FaultType::Step}};
  ExpectInvalid(c, "faults[1].sensor_index");
  c.faults = {{SensorKind::Gyro, 0, FaultType::Step, -0.5}};
  ExpectInvalid(c, "faults[0].onset_s");
  c.faults = {{SensorKind::Gyro, 0, FaultType::Step, 1.0, 1.0}};
  ExpectInvalid(c, "faults[0].end_s");
  c.faults = {{SensorKind::Gyro, 0, FaultType::Step, 1.001, 1.005}};  // both tick 101 at 100 Hz
  ExpectInvalid(c, "faults[0].end_s: ends on the onset tick");
  c.faults = {{SensorKind::Gyro, 0, FaultType::NoiseScale, 1.0, 2.0, -2.0}};
  ExpectInvalid(c, "faults[0].magnitude");
  c.faults = {{SensorKind::Gyro, 0, FaultType::ScaleFactor, 1.0, 2.0, -1.0}};
  ExpectInvalid(c, "faults[0].magnitude");
  c.faults = {{SensorKind::Gyro, 0, FaultType::Step, 1.0, 2.0, std::nan("")}};
  ExpectInvalid(c, "faults[0].magnitude");
  c.faults.clear();
  for (int j = 0; j < kMaxTransitionsPerTick + 1; ++j)
    c.faults.push_back({SensorKind::Gyro, j % 6, FaultType::Step, 1.0, 2.0 + j, 1e-3});
  ExpectInvalid(c, "faults: 33 fault starts/ends on tick 100");
  c.faults.pop_back();
  EXPECT_EQ(c.Validate(), "");
}

}  // namespace
}  // namespace rocketsim::sensors
