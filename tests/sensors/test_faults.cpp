// Fault injection: each fault type starts and ends on the right tick, has its
// stated effect, touches only its sensor, and its transitions are reported.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <tuple>

#include "sensors/imu.h"
#include "test_support.h"

namespace rocketsim::sensors {
// Readable parameter values in gtest output.
void PrintTo(FaultType t, std::ostream* os) { *os << ToString(t); }
void PrintTo(SensorKind k, std::ostream* os) { *os << ToString(k); }

namespace {

using testing::IdealConfig;
using testing::SomeRotation;

Eigen::Vector3d Rate(int k) { return {0.2 * std::sin(0.05 * k), -0.1 + 0.002 * k, 0.3}; }
Eigen::Vector3d Force(int k) { return {15.0 + 0.1 * k, 2.0 * std::cos(0.07 * k), -9.0}; }

ImuConfig NoisyConfig() {
  ImuConfig c = IdealConfig();
  c.R_BC = SomeRotation();
  c.gyro.noise_sigma = 1e-3;
  c.accel.noise_sigma = 1e-2;
  return c;
}

using FaultCase = std::tuple<FaultType, SensorKind, int>;

class FaultEffect : public ::testing::TestWithParam<FaultCase> {};

double MagnitudeFor(FaultType t, SensorKind kind) {
  const double unit = kind == SensorKind::Gyro ? 1e-2 : 0.5;
  switch (t) {
    case FaultType::Step:
      return 3.0 * unit;
    case FaultType::Ramp:
      return 10.0 * unit;  // per second
    case FaultType::NoiseScale:
      return 7.0;
    case FaultType::ScaleFactor:
      return 0.02;
    default:
      return 0.0;
  }
}

TEST_P(FaultEffect, StartsEndsActsOnlyOnItsSensor) {
  const auto [type, kind, sensor] = GetParam();
  const double m = MagnitudeFor(type, kind);
  const ImuConfig clean = NoisyConfig();
  ImuConfig c = clean;
  // onset 0.305 s -> first tick 31 (t = 0.31); end 0.6 s -> tick 60 is healthy again.
  c.faults.push_back({kind, sensor, type, 0.305, 0.6, m});
  Imu twin(clean, 31337), faulty(c, 31337);
  const MatN3 H = faulty.axes_body(kind);
  const Eigen::Index s = sensor;
  double before_onset = std::nan("");
  for (int k = 0; k < 100; ++k) {
    const ImuSample a = twin.Sample(k, Rate(k), Force(k));
    const ImuSample b = faulty.Sample(k, Rate(k), Force(k));
    const bool active = k >= 31 && k < 60;
    // Transitions.
    if (k == 31 || k == 60) {
      ASSERT_EQ(b.num_transitions, 1) << "tick " << k;
      const FaultTransition& tr = b.transitions[0];
      EXPECT_EQ(tr.fault_index, 0);
      EXPECT_EQ(tr.started, k == 31);
      EXPECT_EQ(tr.kind, kind);
      EXPECT_EQ(tr.sensor_index, sensor);
      EXPECT_EQ(tr.type, type);
    } else {
      EXPECT_EQ(b.num_transitions, 0) << "tick " << k;
    }
    // Fault masks.
    const uint32_t expect_mask = active ? (1u << sensor) : 0u;
    EXPECT_EQ(kind == SensorKind::Gyro ? b.gyro_fault_mask : b.accel_fault_mask, expect_mask);
    EXPECT_EQ(kind == SensorKind::Gyro ? b.accel_fault_mask : b.gyro_fault_mask, 0u);
    // Every other sensor, of both types, is bit-identical to the healthy twin.
    const VecN& za = kind == SensorKind::Gyro ? a.z_gyro : a.z_accel;
    const VecN& zb = kind == SensorKind::Gyro ? b.z_gyro : b.z_accel;
    const VecN& oa = kind == SensorKind::Gyro ? a.z_accel : a.z_gyro;
    const VecN& ob = kind == SensorKind::Gyro ? b.z_accel : b.z_gyro;
    EXPECT_EQ(oa, ob) << "tick " << k;
    for (int i = 0; i < 6; ++i) {
      if (i != sensor) {
        EXPECT_EQ(za(i), zb(i)) << "sensor " << i << " tick " << k;
      }
    }
    if (k == 30) before_onset = zb(s);
    if (!active) {
      EXPECT_EQ(za(s), zb(s)) << "tick " << k;
      continue;
    }
    const Eigen::Vector3d x = kind == SensorKind::Gyro ? Rate(k) : Force(k);
    const double truth = H.row(s).dot(x);
    const double tol = 1e-13 * (1.0 + std::abs(za(s)));
    switch (type) {
      case FaultType::Step:
        EXPECT_NEAR(zb(s) - za(s), m, tol) << k;
        break;
      case FaultType::Ramp:
        EXPECT_NEAR(zb(s) - za(s), m * (k / 100.0 - 0.305), tol) << k;
        break;
      case FaultType::Stuck:
        EXPECT_EQ(zb(s), before_onset) << k;
        break;
      case FaultType::Zero:
        EXPECT_EQ(zb(s), 0.0) << k;
        break;
      case FaultType::NoiseScale:
        EXPECT_NEAR(zb(s) - truth, m * (za(s) - truth), tol * m) << k;
        EXPECT_NE(za(s), truth);
        break;
      case FaultType::ScaleFactor:
        EXPECT_NEAR(zb(s), (1.0 + m) * za(s), tol) << k;
        break;
    }
  }
}

std::string CaseName(const ::testing::TestParamInfo<FaultCase>& info) {
  return std::string(ToString(std::get<0>(info.param))) + "_" + ToString(std::get<1>(info.param)) +
         std::to_string(std::get<2>(info.param) + 1);
}

INSTANTIATE_TEST_SUITE_P(AllTypes, FaultEffect,
                         ::testing::Combine(::testing::Values(FaultType::Step, FaultType::Ramp,
                                                              FaultType::Stuck, FaultType::Zero,
                                                              FaultType::NoiseScale,
                                                              FaultType::ScaleFactor),
                                            ::testing::Values(SensorKind::Gyro, SensorKind::Accel),
                                            ::testing::Values(0, 5)),
                         CaseName);

TEST(Faults, StepAndScaleFactorActOutsideAndOnTheDrawnScaleFactor) {
  ImuConfig clean = IdealConfig();
  clean.accel.fixed_scale_factor = VecN::Constant(6, 0.1);
  clean.accel.fixed_bias = VecN::Constant(6, 0.5);
  ImuConfig c = clean;
  c.faults.push_back({SensorKind::Accel, 1, FaultType::Step, 0.0, 1.0, 2.0});
  c.faults.push_back({SensorKind::Accel, 2, FaultType::ScaleFactor, 0.0, 1.0, 0.05});
  c.faults.push_back({SensorKind::Accel, 3, FaultType::Step, 0.0, 1.0, 2.0});
  c.faults.push_back({SensorKind::Accel, 3, FaultType::ScaleFactor, 0.0, 1.0, 0.05});
  Imu twin(clean, 1), faulty(c, 1);
  const ImuSample a = twin.Sample(0, Eigen::Vector3d::Zero(), Force(0));
  const ImuSample b = faulty.Sample(0, Eigen::Vector3d::Zero(), Force(0));
  EXPECT_EQ(b.num_transitions, 4);
  EXPECT_EQ(b.accel_fault_mask, 0b1110u);
  // Step adds to the output (not multiplied by 1 + sf).
  EXPECT_NEAR(b.z_accel(1) - a.z_accel(1), 2.0, 1e-13);
  // Scale-factor fault adds to the diagonal of (I + H_sf).
  EXPECT_NEAR(b.z_accel(2), a.z_accel(2) * (1.15 / 1.1), 1e-13);
  // Both on one sensor: z = (1 + sf + dsf) y + step.
  EXPECT_NEAR(b.z_accel(3), a.z_accel(3) * (1.15 / 1.1) + 2.0, 1e-13);
}

TEST(Faults, SeveralFaultsPerRunAndOpenEnded) {
  ImuConfig c = NoisyConfig();
  c.faults = {{SensorKind::Gyro, 0, FaultType::Step, 0.1, 0.5, 1e-2},
              {SensorKind::Accel, 5, FaultType::Ramp, 0.2, 0.4, 1.0},
              {SensorKind::Gyro, 3, FaultType::Zero, 0.3},  // never ends
              {SensorKind::Accel, 0, FaultType::NoiseScale, 0.2, 0.3, 0.0},
              {SensorKind::Gyro, 0, FaultType::Stuck, 0.5, 0.7}};
  Imu imu(c, 5);
  const MatN3 Ha = imu.accel_axes_body();
  int starts = 0, ends = 0;
  for (int k = 0; k < 100; ++k) {
    const ImuSample s = imu.Sample(k, Rate(k), Force(k));
    for (int j = 0; j < s.num_transitions; ++j) {
      const FaultTransition& tr = s.transitions[j];
      const FaultSpec& f = c.faults[tr.fault_index];
      EXPECT_EQ(tr.kind, f.kind);
      EXPECT_EQ(tr.sensor_index, f.sensor_index);
      EXPECT_EQ(k,
                tr.started ? FirstTickAtOrAfter(f.onset_s, 100) : FirstTickAtOrAfter(f.end_s, 100));
      (tr.started ? starts : ends)++;
    }
    if (k == 20) {
      // Ends of one fault and starts of others on the same tick (20: ramp + noise start).
      EXPECT_EQ(s.num_transitions, 2);
      EXPECT_EQ(s.accel_fault_mask, 0b100001u);
      // Noise factor k = 0: the noise on accel 1 is removed exactly.
      EXPECT_NEAR(s.z_accel(0), Ha.row(0).dot(Force(k)), 1e-12);
    }
    if (k == 50) {
      EXPECT_EQ(s.num_transitions, 2);  // step ends and stuck starts on gyro 1
      EXPECT_EQ(s.gyro_fault_mask, 0b1001u);
    }
    if (k >= 30) {
      EXPECT_EQ(s.z_gyro(3), 0.0);
    }
    EXPECT_EQ((s.gyro_fault_mask >> 3) & 1u, k >= 30 ? 1u : 0u);
  }
  EXPECT_EQ(starts, 5);
  EXPECT_EQ(ends, 4);
}

TEST(Faults, StuckHoldsLastOutputBeforeOnset) {
  // With the step active on the previous tick, stuck holds the (faulty) last value.
  ImuConfig c = NoisyConfig();
  c.faults = {{SensorKind::Gyro, 2, FaultType::Step, 0.0, 0.5, 1.0},
              {SensorKind::Gyro, 2, FaultType::Stuck, 0.4}};
  Imu imu(c, 9);
  double held = 0;
  for (int k = 0; k < 80; ++k) {
    const ImuSample s = imu.Sample(k, Rate(k), Force(k));
    if (k == 39) held = s.z_gyro(2);
    if (k >= 40) {
      EXPECT_EQ(s.z_gyro(2), held) << k;
    }
  }
}

TEST(Faults, ActiveAtFirstSample) {
  // Sampling starts at tick 50 with a fault that began at 0.3 s: its start is
  // reported on the first call, and a stuck fault holds the first output.
  ImuConfig c = NoisyConfig();
  c.faults = {{SensorKind::Accel, 4, FaultType::Stuck, 0.3}};
  Imu imu(c, 9);
  const ImuSample first = imu.Sample(50, Rate(50), Force(50));
  ASSERT_EQ(first.num_transitions, 1);
  EXPECT_TRUE(first.transitions[0].started);
  EXPECT_EQ(first.accel_fault_mask, 1u << 4);
  for (int k = 51; k < 60; ++k) {
    const ImuSample s = imu.Sample(k, Rate(k), Force(k));
    EXPECT_EQ(s.num_transitions, 0);
    EXPECT_EQ(s.z_accel(4), first.z_accel(4));
  }
}

TEST(Faults, OnsetRobustToRoundOff) {
  // 0.07 * 100 = 7.000000000000001 and 0.29 * 100 = 28.999999999999996 in double.
  ImuConfig c = IdealConfig();
  c.faults = {{SensorKind::Gyro, 0, FaultType::Zero, 0.07, 0.29}};
  Imu imu(c, 1);
  for (int k = 0; k < 40; ++k) {
    const ImuSample s = imu.Sample(k, Eigen::Vector3d(1, 1, 1), Eigen::Vector3d::Zero());
    EXPECT_EQ(s.gyro_fault_mask & 1u, (k >= 7 && k < 29) ? 1u : 0u) << k;
  }
}

}  // namespace
}  // namespace rocketsim::sensors
