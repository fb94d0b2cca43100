// Bad input in the imu section of a scenario: each rule gives an InputError naming the key
// path and the rule (the line is checked where the test controls the document).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "input/yaml_reader.h"
#include "scenarios/loader.h"

namespace {

using rocketsim::input::InputError;
using rocketsim::scenarios::LoadScenarioFile;

// Loads ascent_nominal with overrides; returns the error (fails the test if none).
InputError Reject(const std::vector<std::string>& sets) {
  try {
    LoadScenarioFile("ascent_nominal", sets);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << (sets.empty() ? "" : sets.back());
  return InputError("", 0, "", "");
}

TEST(ImuInput, UnknownKeyInErrorModel) {
  const auto e = Reject({"imu.gyro.bias_deg_hr=0.1"});
  EXPECT_EQ(e.key(), "imu.gyro.bias_deg_hr");
  EXPECT_NE(e.rule().find("unknown key"), std::string::npos);
}

TEST(ImuInput, NegativeSigma) {
  const auto e = Reject({"imu.accel.bias_1sigma_g=-1e-5"});
  EXPECT_EQ(e.key(), "imu.accel.bias_1sigma_g");
  EXPECT_NE(e.rule().find("must be in [0, 1]"), std::string::npos) << e.rule();
}

TEST(ImuInput, NoiseGivenTwice) {
  const auto e = Reject({"imu.gyro.noise_1sigma_deg_h=0.01", "imu.gyro.arw_deg_sqrt_h=0.001"});
  EXPECT_NE(e.rule().find("at most one"), std::string::npos);
}

TEST(ImuInput, FaultSensorOutOfRange) {
  const auto e =
      Reject({"imu.faults=[{channel: accel, sensor: 7, type: step, onset_s: 1, bias_mg: 1}]"});
  EXPECT_EQ(e.key(), "imu.faults[0].sensor");
  EXPECT_NE(e.rule().find("[1, 6]"), std::string::npos) << e.rule();
}

TEST(ImuInput, FaultWithoutMagnitude) {
  const auto e = Reject({"imu.faults=[{channel: gyro, sensor: 2, type: ramp, onset_s: 1}]"});
  EXPECT_EQ(e.key(), "imu.faults[0]");
  EXPECT_NE(e.rule().find("rate_deg_h_per_s"), std::string::npos) << e.rule();
}

TEST(ImuInput, FaultEndsBeforeOnset) {
  const auto e =
      Reject({"imu.faults=[{channel: gyro, sensor: 2, type: zero, onset_s: 5, end_s: 4}]"});
  EXPECT_EQ(e.key(), "imu.faults[0].end_s");
}

TEST(ImuInput, AxesNotUnitOrRankDeficient) {
  auto e = Reject({"imu.gyro_axes=[[1,0,0],[0,1,0],[0,0,1],[0.9,0,0]]"});
  EXPECT_EQ(e.key(), "imu.gyro_axes");
  EXPECT_NE(e.rule().find("4"), std::string::npos) << e.rule();  // names the bad axis
  e = Reject({"imu.accel_axes=[[1,0,0],[0,1,0],[1,0,0],[0,1,0]]"});
  EXPECT_EQ(e.key(), "imu.accel_axes");
  EXPECT_NE(e.rule().find("rank"), std::string::npos) << e.rule();
  e = Reject({"imu.accel_axes=[[1,0,0],[0,1,0],[0,0,1]]"});
  EXPECT_EQ(e.key(), "imu.accel_axes");
}

TEST(ImuInput, RateMustEqualTick) {
  const auto e = Reject({"imu.rate_hz=50"});
  EXPECT_EQ(e.key(), "imu.rate_hz");
  EXPECT_NE(e.rule().find("tick_rate_hz"), std::string::npos);
}

TEST(ImuInput, LineOfTheOffendingKey) {
  // A complete minimal scenario so that the line number is known exactly.
  const std::string text =
      "name: t\n"
      "duration_s: 1\n"
      "initial: {lat_deg: 0, lon_deg: 0, alt_m: 1000}\n"
      "vehicle:\n"
      "  stages:\n"
      "    - dry: {mass_kg: 1, cg_m: [0, 0, 0], inertia_kg_m2: {xx: 1, yy: 1, zz: 1}}\n"
      "imu:\n"
      "  accel:\n"
      "    scale_factor_3sigma: .nan\n";
  try {
    rocketsim::scenarios::LoadScenario(text, "t.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "t.yaml");
    EXPECT_EQ(e.line(), 9);
    EXPECT_EQ(e.key(), "imu.accel.scale_factor_3sigma");
    EXPECT_NE(e.rule().find("finite"), std::string::npos);
  }
}

TEST(ImuInput, ValidFaultListAccepted) {
  const auto s = LoadScenarioFile(
      "ascent_nominal",
      {"imu.faults=[{channel: accel, sensor: 1, type: step, onset_s: 30, bias_mg: 0.5},"
       " {channel: gyro, sensor: 6, type: noise, onset_s: 2, end_s: 3, factor: 10},"
       " {channel: gyro, sensor: 1, type: scale_factor, onset_s: 2, delta_ppm: 500}]"});
  ASSERT_TRUE(s.imu.has_value());
  ASSERT_EQ(s.imu->faults.size(), 3u);
  EXPECT_EQ(s.imu->faults[0].sensor_index, 0);
  EXPECT_NEAR(s.imu->faults[0].magnitude, 0.5e-3 * 9.80665, 1e-15);
  EXPECT_NEAR(s.imu->faults[2].magnitude, 5e-4, 1e-18);
  EXPECT_EQ(s.imu->faults[1].end_s, 3.0);
}

}  // namespace
