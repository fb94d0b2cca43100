// The `aero` section's new forms: 3-level coefficient tables on a third angle axis
// (beta_deg or roll_angle_deg), wind-axis CL and CC, per-axis reference lengths, and the
// damping rate choice. Good input loads into the values written; every class of bad input is
// rejected with an InputError naming the file, the line, the key path and the rule broken.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "input/yaml_reader.h"
#include "reject_support.h"
#include "scenarios/loader.h"

namespace rocketsim::scenarios {
using namespace rocketsim::input;
using namespace rocketsim::flight;
namespace {

using dynamics::AeroParams;
using dynamics::kDegToRad;

constexpr const char* kFile = "aero.yaml";
const std::string kAero = "vehicle.stages[0].aero";
constexpr int kFirstAeroLine = 22;  // line of aero_lines[0] in Doc()

// A complete one-stage scenario; the `aero:` key is on line 21 and aero_lines[i] (indented
// under it) on line 22 + i.
std::string Doc(const std::vector<std::string>& aero_lines) {
  std::string t =
      "name: aero\n"                                             // 1
      "duration_s: 10\n"                                         // 2
      "initial:\n"                                               // 3
      "  lat_deg: 10\n"                                          // 4
      "  lon_deg: 20\n"                                          // 5
      "  alt_m: 100\n"                                           // 6
      "  euler_deg: {yaw: 0, pitch: 90, roll: 0}\n"              // 7
      "vehicle:\n"                                               // 8
      "  stages:\n"                                              // 9
      "    - name: s1\n"                                         // 10
      "      dry:\n"                                             // 11
      "        mass_kg: 100\n"                                   // 12
      "        cg_m: [1, 0, 0]\n"                                // 13
      "        inertia_kg_m2: {xx: 10, yy: 100, zz: 100}\n"      // 14
      "      propellant: {mass_kg: 50, cg_full_m: [1, 0, 0]}\n"  // 15
      "      engine:\n"                                          // 16
      "        thrust_vac_N: 5000\n"                             // 17
      "        isp_vac_s: 250\n"                                 // 18
      "        gimbal_point_m: [0, 0, 0]\n"                      // 19
      "        ignition: {time_s: 0}\n"                          // 20
      "      aero:\n";                                           // 21
  for (const auto& l : aero_lines) t += "        " + l + "\n";
  return t;
}

AeroParams Load(const std::vector<std::string>& aero_lines) {
  const Scenario s = LoadScenario(Doc(aero_lines), kFile);
  EXPECT_TRUE(s.truth.vehicle.stages.at(0).aero.has_value());
  return *s.truth.vehicle.stages.at(0).aero;
}

InputError Reject(const std::vector<std::string>& aero_lines) {
  return test::RejectScenario(Doc(aero_lines), kFile);
}

// `line` is the index into aero_lines; `key` is relative to the aero map.
void ExpectError(const InputError& e, int line, const std::string& key,
                 const std::vector<std::string>& rule_parts) {
  const int file_line = kFirstAeroLine + line;
  const std::string full_key = kAero + "." + key;
  EXPECT_EQ(e.file(), kFile) << e.what();
  EXPECT_EQ(e.line(), file_line) << e.what();
  EXPECT_EQ(e.key(), full_key) << e.what();
  for (const auto& p : rule_parts) {
    EXPECT_NE(e.rule().find(p), std::string::npos)
        << "rule '" << e.rule() << "' lacks '" << p << "'";
  }
  const std::string what = e.what();
  EXPECT_NE(what.find(e.rule()), std::string::npos) << what;
  EXPECT_NE(what.find("'" + full_key + "'"), std::string::npos) << what;
  EXPECT_NE(what.find(std::string(kFile) + ":" + std::to_string(file_line) + ":"),
            std::string::npos)
      << what;
}

// Mach [0, 2] x alpha [-10, 0, 10] deg x beta [-5, 5] deg.
const std::vector<std::string> kGrid = {"angle_mode: alpha_beta", "reference_area_m2: 0.5",
                                        "mach: [0, 2]", "angle_deg: [-10, 0, 10]",
                                        "beta_deg: [-5, 5]"};

std::vector<std::string> With(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

// --- good input -------------------------------------------------------------------------

TEST(AeroLoader, ThreeLevelTableIsMachAlphaBetaInOrder) {
  const AeroParams a =
      Load(With(kGrid, {"CY: [[[1, 2], [3, 4], [5, 6]],", "     [[7, 8], [9, 10], [11, 12]]]",
                        "CN: [[0, 0.1, 0.2], [0, 0.2, 0.4]]"}));
  ASSERT_TRUE(a.tables_3d.CY.has_value());
  EXPECT_FALSE(a.CY.has_value());
  const dynamics::Table3D& t = *a.tables_3d.CY;
  EXPECT_EQ(t.x(), (std::vector<double>{0.0, 2.0}));
  ASSERT_EQ(t.y().size(), 3u);
  EXPECT_DOUBLE_EQ(t.y()[2], 10.0 * kDegToRad);
  ASSERT_EQ(t.z().size(), 2u);
  EXPECT_DOUBLE_EQ(t.z()[0], -5.0 * kDegToRad);
  EXPECT_EQ(t.at(0, 0, 1), 2.0);   // Mach 0, alpha -10, beta +5
  EXPECT_EQ(t.at(1, 2, 0), 11.0);  // Mach 2, alpha +10, beta -5
  EXPECT_EQ(t(2.0, 0.0, 5.0 * kDegToRad), 10.0);
  // A 2-level coefficient keeps its 2-D table.
  ASSERT_TRUE(a.CN.has_value());
  EXPECT_FALSE(a.tables_3d.CN.has_value());
  EXPECT_EQ((*a.CN)(2.0, 10.0 * kDegToRad), 0.4);
}

TEST(AeroLoader, WindAxisCoefficientsReferenceLengthsAndDampingRates) {
  AeroParams a =
      Load({"angle_mode: alpha_beta", "reference_area_m2: 0.5", "reference_length_m: 2",
            "reference_span_m: 3", "reference_chord_m: 0.4", "mach: [0, 2]", "CL: [0.3, 0.4]",
            "CC: 0.05", "CD: 0.2", "damping: {Cmq_per_rad: -5, rates: inertial}"});
  ASSERT_TRUE(a.CL && a.CC && a.CD);
  EXPECT_EQ((*a.CL)(2.0, 0.0), 0.4);
  EXPECT_EQ((*a.CC)(1.0, 0.0), 0.05);
  EXPECT_EQ(a.reference_length_m, 2.0);
  EXPECT_EQ(a.reference_span_m, 3.0);
  EXPECT_EQ(a.reference_chord_m, 0.4);
  EXPECT_EQ(a.damping_rates, AeroParams::DampingRates::Inertial);
  // Defaults: span and chord are reference_length_m; damping acts on air-relative rates.
  a = Load(
      {"reference_area_m2: 0.5", "reference_length_m: 2", "CL: 0.3", "damping: {Cmq_per_rad: -5}"});
  EXPECT_EQ(a.reference_span_m, 2.0);
  EXPECT_EQ(a.reference_chord_m, 2.0);
  EXPECT_EQ(a.damping_rates, AeroParams::DampingRates::Air);
  EXPECT_EQ(Load({"reference_area_m2: 0.5"}).damping_rates, AeroParams::DampingRates::Air);
}

TEST(AeroLoader, TotalModeThirdAxisIsRollAngle) {
  const AeroParams a =
      Load({"reference_area_m2: 0.5", "angle_deg: [0, 10]", "roll_angle_deg: [0, 45]",
            "CN: [[[0, 0], [0.5, 0.7]]]", "CL: [[0, 0.4]]"});
  ASSERT_TRUE(a.tables_3d.CN.has_value());
  EXPECT_EQ((*a.tables_3d.CN)(0.0, 10.0 * kDegToRad, 45.0 * kDegToRad), 0.7);
  ASSERT_TRUE(a.CL.has_value());
}

// --- bad input --------------------------------------------------------------------------

TEST(AeroLoader, RejectsThreeLevelTablesOfTheWrongSize) {
  // Innermost list too short (beta_deg has 2 breakpoints).
  ExpectError(
      Reject(With(kGrid, {"CY: [[[1, 2], [3, 4], [5, 6]],", "     [[7, 8], [9], [11, 12]]]"})), 6,
      "CY[1][1]", {"3-level", "one entry per beta_deg breakpoint (2)"});
  // A row with the wrong number of angle entries.
  ExpectError(Reject(With(kGrid, {"CY: [[[1, 2], [3, 4], [5, 6]],", "     [[7, 8], [9, 10]]]"})), 6,
              "CY[1]", {"3-level", "one entry per angle_deg breakpoint (3)"});
  // Mixed depth: a number where a 3-level table needs a list.
  ExpectError(
      Reject(With(kGrid, {"Cm: [[[1, 2], 3, [5, 6]],", "     [[7, 8], [9, 10], [11, 12]]]"})), 5,
      "Cm[0][1]", {"one entry per beta_deg breakpoint (2)"});
  // Wrong number of Mach entries.
  ExpectError(Reject(With(kGrid, {"CN: [[[1, 2], [3, 4], [5, 6]]]"})), 5, "CN",
              {"one entry per mach breakpoint (2)"});
  // A non-finite entry deep inside.
  ExpectError(Reject(With(kGrid, {"CL: [[[1, 2], [3, 4], [5, 6]],",
                                  "     [[7, 8], [9, .inf], [11, 12]]]"})),
              6, "CL[1][1][1]", {"finite"});
}

TEST(AeroLoader, RejectsNonIncreasingOrOutOfRangeThirdAxis) {
  ExpectError(Reject({"angle_mode: alpha_beta", "reference_area_m2: 0.5", "beta_deg: [-5, 5, 5]"}),
              2, "beta_deg[2]", {"strictly increasing"});
  ExpectError(Reject({"angle_mode: alpha_beta", "reference_area_m2: 0.5", "beta_deg: [0, 95]"}), 2,
              "beta_deg[1]", {"must be in [-90, 90]"});
  ExpectError(Reject({"reference_area_m2: 0.5", "roll_angle_deg: [0, 45, 30]"}), 1,
              "roll_angle_deg[2]", {"strictly increasing"});
  ExpectError(Reject({"reference_area_m2: 0.5", "roll_angle_deg: [0, 190]"}), 1,
              "roll_angle_deg[1]", {"must be in [-180, 180]"});
}

TEST(AeroLoader, RejectsThirdAxisOfTheOtherAngleMode) {
  ExpectError(Reject({"reference_area_m2: 0.5", "beta_deg: [0, 5]"}), 1, "beta_deg",
              {"must be absent with angle_mode total", "roll_angle_deg"});
  ExpectError(
      Reject({"angle_mode: alpha_beta", "reference_area_m2: 0.5", "roll_angle_deg: [0, 45]"}), 2,
      "roll_angle_deg", {"must be absent with angle_mode alpha_beta", "beta_deg"});
}

TEST(AeroLoader, RejectsSideForceCoefficientInTotalMode) {
  ExpectError(Reject({"reference_area_m2: 0.5", "CL: 0.2", "CC: 0.1"}), 2, "CC",
              {"must be absent with angle_mode total", "total-angle plane"});
}

TEST(AeroLoader, RejectsBadReferenceLengths) {
  ExpectError(Reject({"reference_area_m2: 0.5", "reference_span_m: 0"}), 1, "reference_span_m",
              {"must be in (0, 1000]"});
  ExpectError(Reject({"reference_area_m2: 0.5", "reference_chord_m: -0.3"}), 1, "reference_chord_m",
              {"must be in (0, 1000]"});
  ExpectError(Reject({"reference_area_m2: 0.5", "reference_chord_m: 5000"}), 1, "reference_chord_m",
              {"must be in (0, 1000]"});
  ExpectError(Reject({"reference_area_m2: 0.5", "reference_chord_m: [1]"}), 1, "reference_chord_m",
              {"number"});
}

TEST(AeroLoader, RejectsUnknownDampingRates) {
  ExpectError(Reject({"reference_area_m2: 0.5", "damping: {Cmq_per_rad: -5, rates: body}"}), 1,
              "damping.rates", {"must be one of: air, inertial", "body"});
  ExpectError(Reject({"reference_area_m2: 0.5", "damping: {Cmq_per_rad: -5, rate: air}"}), 1,
              "damping.rate", {"unknown key"});
}

}  // namespace
}  // namespace rocketsim::scenarios
