// The scenario keys of the IMU errors beyond Eq. 1: values reach the model in SI, and bad
// values give an InputError naming the file, line, key and rule.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "input/yaml_reader.h"
#include "scenarios/loader.h"
#include "sensors/imu.h"

namespace {

using rocketsim::input::InputError;
using rocketsim::scenarios::LoadScenario;
using rocketsim::scenarios::LoadScenarioFile;
namespace sensors = rocketsim::sensors;

const char* const kHead =
    "name: t\n"
    "duration_s: 1\n"
    "initial: {lat_deg: 0, lon_deg: 0, alt_m: 1000}\n"
    "vehicle:\n"
    "  stages:\n"
    "    - dry: {mass_kg: 1, cg_m: [0, 0, 0], inertia_kg_m2: {xx: 1, yy: 1, zz: 1}}\n"
    "imu:\n";

InputError RejectText(const std::string& imu_lines) {
  try {
    LoadScenario(std::string(kHead) + imu_lines, "t.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << imu_lines;
  return InputError("", 0, "", "");
}

TEST(ImuExtrasInput, ValuesReachTheModelInSi) {
  const auto s = LoadScenarioFile(
      "paper_gyro_step",
      {"imu.gyro.g_sensitivity_1sigma_deg_h_per_g=2", "imu.gyro.scale_factor_asymmetry_ppm=50",
       "imu.gyro.scale_factor_nonlinearity_ppm_per_deg_s=100",
       "imu.gyro.bias_temperature_coeff_1sigma_deg_h_per_K=0.1", "imu.gyro.temperature_rise_K=20",
       "imu.gyro.warmup_time_constant_s=300", "imu.accel.scale_factor_nonlinearity_ppm_per_g=20",
       "imu.accel.bias_temperature_coeff_1sigma_g_per_K=1e-5"});
  ASSERT_TRUE(s.imu.has_value());
  const sensors::SensorErrorParams& g = s.imu->gyro;
  const sensors::SensorErrorParams& a = s.imu->accel;
  // 1 deg/h/g = (pi / 180 / 3600) rad/s per 9.80665 m/s^2.
  EXPECT_NEAR(g.g_sensitivity_sigma, 2 * 4.84813681109536e-6 / 9.80665, 1e-18);
  EXPECT_DOUBLE_EQ(g.scale_factor_asymmetry, 50e-6);
  EXPECT_NEAR(g.scale_factor_nonlinearity, 100e-6 * 180 / M_PI, 1e-15);  // per rad/s
  EXPECT_NEAR(g.bias_temperature_coeff_sigma, 0.1 * 4.84813681109536e-6, 1e-18);
  EXPECT_EQ(g.temperature_rise_K, 20.0);
  EXPECT_EQ(g.warmup_time_constant_s, 300.0);
  EXPECT_NEAR(a.scale_factor_nonlinearity, 20e-6 / 9.80665, 1e-18);
  EXPECT_NEAR(a.bias_temperature_coeff_sigma, 1e-5 * 9.80665, 1e-18);
  EXPECT_EQ(a.g_sensitivity_sigma, 0.0);
}

TEST(ImuExtrasInput, FixedValuesInsteadOfDraws) {
  const auto s = LoadScenarioFile(
      "paper_gyro_step",
      {"imu.gyro.fixed={g_sensitivity_deg_h_per_g: [[1, 0, 0], [0, 2, 0], [0, 0, 3], [1, 1, 1], "
       "[0, 0, 0], [-1, 0, 0.5]], bias_temperature_coeff_deg_h_per_K: [0.1, 0, 0, 0, 0, -0.2]}",
       "imu.accel.fixed={bias_temperature_coeff_g_per_K: [1e-5, 0, 0, 0, 0, 0]}"});
  ASSERT_TRUE(s.imu.has_value());
  const sensors::SensorErrorParams& g = s.imu->gyro;
  ASSERT_TRUE(g.fixed_g_sensitivity.has_value());
  const double per_g = 4.84813681109536e-6 / 9.80665;  // 1 deg/h/g in rad/s per m/s^2
  EXPECT_NEAR((*g.fixed_g_sensitivity)(1, 1), 2 * per_g, 1e-18);
  EXPECT_NEAR((*g.fixed_g_sensitivity)(5, 2), 0.5 * per_g, 1e-18);
  ASSERT_TRUE(g.fixed_bias_temperature_coeff.has_value());
  EXPECT_NEAR((*g.fixed_bias_temperature_coeff)(5), -0.2 * 4.84813681109536e-6, 1e-18);
  ASSERT_TRUE(s.imu->accel.fixed_bias_temperature_coeff.has_value());
  EXPECT_NEAR((*s.imu->accel.fixed_bias_temperature_coeff)(0), 1e-5 * 9.80665, 1e-18);
}

TEST(ImuExtrasInput, FixedGSensitivityRowOfTwo) {
  const auto e =
      RejectText("  gyro:\n    fixed:\n      g_sensitivity_deg_h_per_g:\n        - [1, 2]\n");
  EXPECT_EQ(e.line(), 11);
  EXPECT_EQ(e.key(), "imu.gyro.fixed.g_sensitivity_deg_h_per_g[0]");
  EXPECT_NE(e.rule().find("[x, y, z]"), std::string::npos) << e.rule();
}

TEST(ImuExtrasInput, OffByDefault) {
  const auto s = LoadScenarioFile("paper_gyro_step", {});
  ASSERT_TRUE(s.imu.has_value());
  for (const auto* p : {&s.imu->gyro, &s.imu->accel}) {
    EXPECT_EQ(p->g_sensitivity_sigma, 0.0);
    EXPECT_EQ(p->scale_factor_nonlinearity, 0.0);
    EXPECT_EQ(p->scale_factor_asymmetry, 0.0);
    EXPECT_EQ(p->bias_temperature_coeff_sigma, 0.0);
    EXPECT_EQ(p->temperature_rise_K, 0.0);
  }
}

TEST(ImuExtrasInput, WarmupNeedsATimeConstant) {
  const auto e = RejectText("  gyro:\n    temperature_rise_K: 10\n");
  EXPECT_EQ(e.file(), "t.yaml");
  EXPECT_EQ(e.line(), 9);
  EXPECT_EQ(e.key(), "imu.gyro.temperature_rise_K");
  EXPECT_NE(e.rule().find("warmup_time_constant_s must be > 0"), std::string::npos) << e.rule();
}

TEST(ImuExtrasInput, NegativeSigmaRejected) {
  const auto e =
      RejectText("  gyro:\n    model: ideal\n    g_sensitivity_1sigma_deg_h_per_g: -1\n");
  EXPECT_EQ(e.line(), 10);
  EXPECT_EQ(e.key(), "imu.gyro.g_sensitivity_1sigma_deg_h_per_g");
  EXPECT_NE(e.rule().find("must be in [0, 1000]"), std::string::npos) << e.rule();
}

TEST(ImuExtrasInput, AccelHasNoGSensitivityKey) {
  const auto e = RejectText("  accel:\n    g_sensitivity_1sigma_deg_h_per_g: 1\n");
  EXPECT_EQ(e.key(), "imu.accel.g_sensitivity_1sigma_deg_h_per_g");
  EXPECT_NE(e.rule().find("unknown key"), std::string::npos) << e.rule();
}

TEST(ImuExtrasInput, AsymmetryOutOfRange) {
  const auto e = RejectText("  accel:\n    scale_factor_asymmetry_ppm: 2e5\n");
  EXPECT_EQ(e.line(), 9);
  EXPECT_EQ(e.key(), "imu.accel.scale_factor_asymmetry_ppm");
  EXPECT_NE(e.rule().find("must be in [-100000, 100000]"), std::string::npos) << e.rule();
}

}  // namespace
