// Loading of stage mass tables (docs/vehicle_data.md): the three table variables convert
// to the same table against consumed propellant, inertia about the reference point is moved
// to the CG, and every class of bad table is rejected with an InputError naming the file,
// the line, the full key path and the rule broken.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "dynamics/mass_properties.h"
#include "dynamics/vehicle.h"
#include "input/yaml_reader.h"
#include "reject_support.h"
#include "scenarios/loader.h"

namespace rocketsim::scenarios {
using namespace rocketsim::input;
using namespace rocketsim::flight;
namespace {

constexpr const char* kFile = "table.yaml";
const std::string kTable = "vehicle.stages[0].mass_table";

// A complete scenario whose single stage is described by a table against consumed mass.
// Engine: 5000 N at Isp 250 s, mdot = 2.0394 kg/s; the table's mass drop is 50 kg.
// Keep the numbering comments right.
std::vector<std::string> Lines() {
  return {
      "name: table",                                    // 1
      "duration_s: 10",                                 // 2
      "initial:",                                       // 3
      "  lat_deg: 10",                                  // 4
      "  lon_deg: 20",                                  // 5
      "  alt_m: 100",                                   // 6
      "  euler_deg: {yaw: 0, pitch: 90, roll: 0}",      // 7
      "vehicle:",                                       // 8
      "  stages:",                                      // 9
      "    - name: s1",                                 // 10
      "      mass_table:",                              // 11
      "        variable: consumed_propellant_kg",       // 12
      "        breakpoints: [0, 25, 50]",               // 13
      "        mass_kg: [150, 125, 100]",               // 14
      "        cg_x_m: [1.2, 1.1, 1.0]",                // 15
      "        Ixx_kg_m2: [14, 12, 10]",                // 16
      "        Iyy_kg_m2: [140, 120, 100]",             // 17
      "        Izz_kg_m2: [140, 120, 100]",             // 18
      "        inertia_about: cg",                      // 19
      "      engine:",                                  // 20
      "        thrust_vac_N: 5000",                     // 21
      "        isp_vac_s: 250",                         // 22
      "        gimbal_point_m: [0, 0, 0]",              // 23
      "        ignition: {time_s: 0}",                  // 24
      "      aero: {reference_area_m2: 0.1, CA: 0.3}",  // 25
  };
}

const std::string kDelete = "\x01";
// The document with lines replaced (1-based; a replacement may hold several lines).
std::string Doc(const std::map<int, std::string>& replace = {}) {
  std::string out;
  const auto lines = Lines();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto it = replace.find(static_cast<int>(i) + 1);
    if (it == replace.end()) {
      out += lines[i] + "\n";
    } else if (it->second != kDelete) {
      out += it->second + "\n";
    }
  }
  return out;
}

InputError Reject(const std::string& text) { return test::RejectScenario(text, kFile); }

void ExpectError(const InputError& e, int line, const std::string& key,
                 const std::vector<std::string>& parts) {
  EXPECT_EQ(e.file(), kFile) << e.what();
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.key(), key) << e.what();
  for (const auto& p : parts) {
    EXPECT_NE(e.rule().find(p), std::string::npos)
        << "rule '" << e.rule() << "' lacks '" << p << "'";
  }
  const std::string what = e.what();
  EXPECT_NE(what.find(std::string(kFile) + ":" + std::to_string(line) + ":"), std::string::npos)
      << what;
  EXPECT_NE(what.find("'" + key + "'"), std::string::npos) << what;
}

const dynamics::StageParams& Stage(const Scenario& s) { return s.truth.vehicle.stages.at(0); }

// --- Accepted forms --------------------------------------------------------------------------
TEST(MassTableLoader, ConsumedMassTableLoadsAsGiven) {
  const Scenario s = LoadScenario(Doc(), kFile, {});
  const dynamics::StageParams& st = Stage(s);
  ASSERT_TRUE(st.mass_table.has_value());
  EXPECT_EQ(st.propellant_mass_kg, 50.0);
  EXPECT_EQ(st.mass_table->consumed_kg, (std::vector<double>{0, 25, 50}));
  EXPECT_EQ(st.mass_table->mass_kg, (std::vector<double>{150, 125, 100}));
  EXPECT_EQ(st.mass_table->cg_m[1], dynamics::Vec3(1.1, 0, 0));
  EXPECT_EQ(st.mass_table->inertia_cg_kg_m2[2],
            dynamics::Mat3(dynamics::Vec3(10, 100, 100).asDiagonal()));
  // Defaults: the nozzle exit is the gimbal point; the rotation is rigid.
  EXPECT_FALSE(st.engine->nozzle_exit_m.has_value());
  EXPECT_EQ(s.truth.vehicle.variable_mass_terms, dynamics::VehicleParams::RotationalTerms::Rigid);
}

TEST(MassTableLoader, FractionTableRunsEmptyToFullAndIsStoredFullToEmpty) {
  const Scenario s =
      LoadScenario(Doc({{12, "        variable: propellant_fraction"},
                        {13, "        breakpoints: [0, 0.5, 1]"},
                        {14, "        mass_kg: [100, 125, 150]"},
                        {15, "        cg_x_m: [1.0, 1.1, 1.2]\n        cg_z_m: [0.01, 0, 0]"},
                        {16, "        Ixx_kg_m2: [10, 12, 14]"},
                        {17, "        Iyy_kg_m2: [100, 120, 140]"},
                        {18, "        Izz_kg_m2: [100, 120, 140]\n        Ixy_kg_m2: [2, 0, 0]"}}),
                   kFile, {});
  const dynamics::MassTable& t = *Stage(s).mass_table;
  EXPECT_EQ(Stage(s).propellant_mass_kg, 50.0);
  EXPECT_EQ(t.consumed_kg, (std::vector<double>{0, 25, 50}));
  EXPECT_EQ(t.mass_kg, (std::vector<double>{150, 125, 100}));
  EXPECT_EQ(t.cg_m[2], dynamics::Vec3(1.0, 0, 0.01));
  // Positive-integral convention: the tensor holds -Ixy off the diagonal.
  EXPECT_EQ(t.inertia_cg_kg_m2[2](0, 1), -2.0);
  EXPECT_EQ(t.inertia_cg_kg_m2[2](1, 0), -2.0);
}

TEST(MassTableLoader, TimeTableIsConvertedThroughTheEngineMassFlow) {
  // mdot = 5000 / (250 g0) = 2.03943 kg/s: 50 kg last 24.5166 s. The table is given to 0.1 s
  // (49.966 kg by the engine, within 0.5 %): the consumed masses are the engine's use at
  // each time, scaled so the last row is the mass drop exactly.
  const double mdot = 5000.0 / (250.0 * dynamics::kG0);
  const Scenario s = LoadScenario(Doc({{12, "        variable: time_since_ignition_s"},
                                       {13, "        breakpoints: [0, 12.3, 24.5]"}}),
                                  kFile, {});
  const dynamics::MassTable& t = *Stage(s).mass_table;
  EXPECT_EQ(t.consumed_kg.front(), 0.0);
  EXPECT_EQ(t.consumed_kg.back(), 50.0);
  EXPECT_NEAR(t.consumed_kg[1], 12.3 * mdot * 50.0 / (24.5 * mdot), 1e-12);
  ASSERT_LT(std::fabs(24.5 * mdot - 50.0), 0.005 * 50.0);
}

TEST(MassTableLoader, InertiaAboutTheReferencePointIsMovedToTheCg) {
  // Row 0: 150 kg at x = 1.2: Iyy about the reference = 140 + 150 (1.44) = 356; Ixx unchanged.
  // Row 2: 100 kg at x = 1.0: Iyy = 100 + 100 = 200. Row 1: 125 kg at 1.1: 120 + 151.25.
  const Scenario s = LoadScenario(
      Doc({{17, "        Iyy_kg_m2: [356, 271.25, 200]"},
           {18, "        Izz_kg_m2: [356, 271.25, 200]"},
           {19, "        inertia_about: reference"},
           {23, "        gimbal_point_m: [0, 0, 0]\n        nozzle_exit_m: [-0.3, 0, 0]"}}),
      kFile, {"vehicle.variable_mass_terms=full"});
  const dynamics::MassTable& t = *Stage(s).mass_table;
  const double expected[3] = {140, 120, 100};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t.inertia_cg_kg_m2[i](1, 1), expected[i], 1e-12);
    EXPECT_NEAR(t.inertia_cg_kg_m2[i](2, 2), expected[i], 1e-12);
  }
  EXPECT_EQ(t.inertia_cg_kg_m2[0](0, 0), 14.0);
  EXPECT_EQ(*Stage(s).engine->nozzle_exit_m, dynamics::Vec3(-0.3, 0, 0));
  EXPECT_EQ(s.truth.vehicle.variable_mass_terms, dynamics::VehicleParams::RotationalTerms::Full);
}

// The examples of docs/vehicle_data.md in place of ascent_nominal's stage 1 dry +
// propellant: they load, and at their rows reproduce the shipped stage's mass properties (the
// documented values are rounded to 5 significant digits).
TEST(MassTableLoader, DocumentedExamplesReproduceTheShippedStage) {
  const std::string nominal = EmbeddedScenarioText("ascent_nominal");
  const std::string from = "      dry:\n        mass_kg: 14000";
  const std::string to = "inertia_full_kg_m2: {xx: 123750, yy: 3730000, zz: 3730000}\n";
  const auto a = nominal.find(from), b = nominal.find(to);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  const std::string rows =
      "        Ixx_kg_m2: [31500, 93375, 155250]\n"
      "        Iyy_kg_m2: [745000, 2710435, 4487419]\n"
      "        Izz_kg_m2: [745000, 2710435, 4487419]\n"
      "        inertia_about: cg\n";
  const std::vector<std::string> tables = {
      "      mass_table:\n        variable: propellant_fraction\n        breakpoints: [0, 0.5, 1]\n"
      "        mass_kg: [14000, 69000, 124000]\n        cg_x_m: [10.0, 7.6087, 10.8871]\n" +
          rows,
      "      mass_table:\n        variable: consumed_propellant_kg\n        breakpoints: [0, "
      "55000, 110000]\n"
      "        mass_kg: [124000, 69000, 14000]\n        cg_x_m: [10.8871, 7.6087, 10.0]\n"
      "        Ixx_kg_m2: [155250, 93375, 31500]\n        Iyy_kg_m2: [4487419, 2710435, 745000]\n"
      "        Izz_kg_m2: [4487419, 2710435, 745000]\n        inertia_about: cg\n",
      "      mass_table:\n        variable: time_since_ignition_s\n        breakpoints: [0, 73.55, "
      "147.1]\n"
      "        mass_kg: [124000, 69000, 14000]\n        cg_x_m: [10.8871, 7.6087, 10.0]\n"
      "        Ixx_kg_m2: [155250, 93375, 31500]\n        Iyy_kg_m2: [4487419, 2710435, 745000]\n"
      "        Izz_kg_m2: [4487419, 2710435, 745000]\n        inertia_about: cg\n",
      "      mass_table:\n        variable: propellant_fraction\n        breakpoints: [0, 1]\n"
      "        mass_kg: [14000, 124000]\n        cg_x_m: [10.0, 10.8871]\n        Ixx_kg_m2: "
      "[31500, 155250]\n"
      "        Iyy_kg_m2: [2145000, 19185000]\n        Izz_kg_m2: [2145000, 19185000]\n"
      "        inertia_about: reference\n"};
  const Scenario shipped = LoadScenario(nominal, kFile, {});
  const bool attached[2] = {true, false};
  for (const std::string& table : tables) {
    SCOPED_TRACE(table);
    const std::string text = nominal.substr(0, a) + table + nominal.substr(b + to.size());
    const Scenario s = LoadScenario(text, kFile, {});
    ASSERT_TRUE(Stage(s).mass_table.has_value());
    EXPECT_EQ(Stage(s).propellant_mass_kg, 110000.0);
    const std::vector<double> remaining = table.find("[0, 1]") != std::string::npos
                                              ? std::vector<double>{110000.0, 0.0}
                                              : std::vector<double>{110000.0, 55000.0, 0.0};
    for (double p : remaining) {
      const double prop[2] = {p, 0.0};
      const auto want = dynamics::ComputeMassProperties(shipped.truth.vehicle, prop, attached);
      const auto got = dynamics::ComputeMassProperties(s.truth.vehicle, prop, attached);
      EXPECT_NEAR(got.mass_kg, want.mass_kg, 1e-6) << p;
      EXPECT_NEAR(got.cg_m.x(), want.cg_m.x(), 1e-4) << p;
      // The CG rounded to 0.1 mm moves m c^2 by up to 2 m c dc ~ 8 kg m^2 (1.3e-6 relative).
      EXPECT_LT((got.inertia_kg_m2 - want.inertia_kg_m2).norm(), 1e-5 * want.inertia_kg_m2.norm())
          << p;
    }
  }
}

// --- Rejections ------------------------------------------------------------------------------
TEST(MassTableLoaderReject, BreakpointsNotIncreasing) {
  ExpectError(Reject(Doc({{13, "        breakpoints: [0, 25, 25]"}})), 13,
              kTable + ".breakpoints[2]", {"strictly increasing"});
  ExpectError(Reject(Doc({{13, "        breakpoints: [5, 25, 50]"}})), 13,
              kTable + ".breakpoints[0]", {"must start at 0", "full stage"});
}

TEST(MassTableLoaderReject, ColumnLengthMismatch) {
  ExpectError(Reject(Doc({{15, "        cg_x_m: [1.2, 1.1]"}})), 15, kTable + ".cg_x_m",
              {"as many entries as breakpoints (3)", "found 2"});
  ExpectError(
      Reject(Doc({{18, "        Izz_kg_m2: [140, 120, 100]\n        Iyz_kg_m2: [0, 0, 0, 0]"}})),
      19, kTable + ".Iyz_kg_m2", {"as many entries as breakpoints (3)"});
}

TEST(MassTableLoaderReject, NonPositiveMass) {
  ExpectError(Reject(Doc({{14, "        mass_kg: [150, 125, 0]"}})), 14, kTable + ".mass_kg[2]",
              {"must be in (0, 10000000]"});
}

TEST(MassTableLoaderReject, MassIncreasingAsPropellantIsConsumed) {
  ExpectError(Reject(Doc({{14, "        mass_kg: [150, 155, 100]"}})), 14, kTable + ".mass_kg[1]",
              {"must not increase as propellant is consumed"});
  // In a fraction table the mass must rise with the fraction remaining.
  ExpectError(Reject(Doc({{12, "        variable: propellant_fraction"},
                          {13, "        breakpoints: [0, 0.5, 1]"},
                          {14, "        mass_kg: [100, 160, 150]"}})),
              14, kTable + ".mass_kg[1]", {"must not increase as propellant is consumed"});
  // Equal full and empty masses: no propellant to burn.
  ExpectError(Reject(Doc({{12, "        variable: propellant_fraction"},
                          {13, "        breakpoints: [0, 0.5, 1]"},
                          {14, "        mass_kg: [150, 150, 150]"}})),
              14, kTable + ".mass_kg", {"must fall from full to empty"});
}

TEST(MassTableLoaderReject, MassMustFallByThePropellantConsumed) {
  ExpectError(Reject(Doc({{14, "        mass_kg: [150, 110, 100]"}})), 14, kTable + ".mass_kg[1]",
              {"must fall by the propellant consumed", "0.5 %"});
}

TEST(MassTableLoaderReject, InertiaNotPositiveDefinite) {
  // Row 1: Ixx 12, Iyy 120, Ixy 200: the xy block has determinant 1440 - 40000 < 0.
  ExpectError(
      Reject(Doc({{18, "        Izz_kg_m2: [140, 120, 100]\n        Ixy_kg_m2: [0, 200, 0]"}})), 16,
      kTable + ".Ixx_kg_m2[1]", {"row 1", "positive definite"});
  // About the reference point: Iyy 140 < m x^2 = 216 leaves a negative moment about the CG.
  ExpectError(Reject(Doc({{19, "        inertia_about: reference"}})), 16, kTable + ".Ixx_kg_m2[0]",
              {"row 0", "positive definite", "about the reference point"});
}

TEST(MassTableLoaderReject, InertiaViolatesTheTriangleInequality) {
  ExpectError(Reject(Doc({{18, "        Izz_kg_m2: [300, 120, 100]"}})), 16,
              kTable + ".Ixx_kg_m2[0]", {"row 0", "triangle inequality"});
}

TEST(MassTableLoaderReject, FractionNotSpanningZeroToOne) {
  ExpectError(Reject(Doc({{12, "        variable: propellant_fraction"},
                          {13, "        breakpoints: [0, 0.5, 0.9]"},
                          {14, "        mass_kg: [100, 125, 150]"}})),
              13, kTable + ".breakpoints", {"must span [0, 1]", "0 = empty, 1 = full"});
  ExpectError(Reject(Doc({{12, "        variable: propellant_fraction"},
                          {13, "        breakpoints: [0, 0.5, 1.2]"}})),
              13, kTable + ".breakpoints[2]", {"must be in [0, 1]"});
}

TEST(MassTableLoaderReject, InconsistentWithTheEngine) {
  ExpectError(Reject(Doc({{13, "        breakpoints: [0, 25, 45]"}})), 13,
              kTable + ".breakpoints[2]", {"must equal the table's mass drop", "(50 kg)", "0.5 %"});
  // 20 s of 2.0394 kg/s is 40.79 kg, not 50.
  ExpectError(Reject(Doc({{12, "        variable: time_since_ignition_s"},
                          {13, "        breakpoints: [0, 10, 20]"}})),
              13, kTable + ".breakpoints[2]",
              {"engine's nominal propellant use", "40.78", "0.5 %"});
  // A time table needs an engine to be converted.
  ExpectError(Reject(Doc({{12, "        variable: time_since_ignition_s"},
                          {20, kDelete},
                          {21, kDelete},
                          {22, kDelete},
                          {23, kDelete},
                          {24, kDelete}})),
              12, kTable + ".variable", {"needs an engine"});
}

TEST(MassTableLoaderReject, ExactlyOneFormOfMassProperties) {
  ExpectError(Reject(Doc({{10,
                           "    - name: s1\n      dry: {mass_kg: 100, cg_m: [1, 0, 0], "
                           "inertia_kg_m2: {xx: 10, yy: 100, zz: 100}}"}})),
              10, "vehicle.stages[0]",
              {"exactly one form of mass properties", "dry", "mass_table"});
  ExpectError(
      Reject(Doc({{10, "    - name: s1\n      propellant: {mass_kg: 50, cg_full_m: [1, 0, 0]}"}})),
      10, "vehicle.stages[0]", {"exactly one form of mass properties"});
  std::map<int, std::string> none;
  for (int l = 11; l <= 19; ++l) none[l] = kDelete;
  ExpectError(Reject(Doc(none)), 10, "vehicle.stages[0]", {"exactly one form of mass properties"});
}

TEST(MassTableLoaderReject, UnknownKeysAndChoices) {
  ExpectError(Reject(Doc({{19, "        inertia_about: nose"}})), 19, kTable + ".inertia_about",
              {"must be one of", "cg", "reference"});
  ExpectError(Reject(Doc({{12, "        variable: mass_kg"}})), 12, kTable + ".variable",
              {"must be one of", "propellant_fraction"});
  ExpectError(Reject(Doc({{19, "        inertia_about: cg\n        Ixx_kg_m2_ref: [1, 2, 3]"}})),
              20, kTable + ".Ixx_kg_m2_ref", {"unknown key"});
}

}  // namespace
}  // namespace rocketsim::scenarios
