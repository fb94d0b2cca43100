// Scenario loader: every class of bad input is rejected with an InputError naming the file,
// the line, the full dotted key path and the rule broken (architecture.md "Errors"); the
// shipped scenarios load; --set overrides work.
//
// Two kinds of test documents:
//  - the shipped ascent_nominal text, edited with --set or a string replacement (so that the
//    tests follow the shipped file when it changes; lines are found by searching the text);
//  - a compact complete scenario written here, where exact line numbers are needed.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "input/yaml_reader.h"
#include "reject_support.h"
#include "scenarios/loader.h"

namespace rocketsim::scenarios {
using namespace rocketsim::input;
using namespace rocketsim::flight;
namespace {

constexpr const char* kFile = "test.yaml";
// Where a value or key created by --set is reported: --set itself (no line in any file).
const std::string kSetFile = "--set";

std::string Nominal() {
  const std::string t = EmbeddedScenarioText("ascent_nominal");
  EXPECT_FALSE(t.empty());
  return t;
}

// 1-based line of the first line of `text` containing `needle` (0 when absent).
int LineOf(const std::string& text, const std::string& needle, int from_line = 1) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n >= from_line && line.find(needle) != std::string::npos) return n;
  }
  return 0;
}

// Replaces the first occurrence of `from` (which must be present).
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "test document lacks '" << from << "'";
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

// A compact complete scenario with known line numbers. Keep the numbering comments right.
const std::vector<std::string>& CompactLines() {
  static const std::vector<std::string> lines = {
      "name: compact",                                          // 1
      "duration_s: 10",                                         // 2
      "initial:",                                               // 3
      "  lat_deg: 10",                                          // 4
      "  lon_deg: 20",                                          // 5
      "  alt_m: 100",                                           // 6
      "  euler_deg: {yaw: 0, pitch: 90, roll: 0}",              // 7
      "vehicle:",                                               // 8
      "  stages:",                                              // 9
      "    - name: s1",                                         // 10
      "      dry:",                                             // 11
      "        mass_kg: 100",                                   // 12
      "        cg_m: [1, 0, 0]",                                // 13
      "        inertia_kg_m2: {xx: 10, yy: 100, zz: 100}",      // 14
      "      propellant: {mass_kg: 50, cg_full_m: [1, 0, 0]}",  // 15
      "      engine:",                                          // 16
      "        thrust_vac_N: 5000",                             // 17
      "        isp_vac_s: 250",                                 // 18
      "        gimbal_point_m: [0, 0, 0]",                      // 19
      "        ignition: {time_s: 0}",                          // 20
      "      aero: {reference_area_m2: 0.1, CA: 0.3}",          // 21
  };
  return lines;
}

// The compact scenario with some lines replaced (1-based; "" deletes nothing: use
// kDelete) and extra lines appended.
const std::string kDelete = "\x01";
std::string Compact(const std::map<int, std::string>& replace = {},
                    const std::vector<std::string>& append = {}) {
  std::string out;
  const auto& lines = CompactLines();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto it = replace.find(static_cast<int>(i) + 1);
    if (it == replace.end()) {
      out += lines[i] + "\n";
    } else if (it->second != kDelete) {
      out += it->second + "\n";
    }
  }
  for (const auto& a : append) out += a + "\n";
  return out;
}

// Loads and expects an InputError; returns it (a default error when none was thrown).
InputError Reject(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return test::RejectScenario(text, kFile, overrides);
}

// Checks every field of an error; `rule_parts` must all appear in rule() and the whole
// message (what()) must name the key and the rule.
void ExpectError(const InputError& e, const std::string& file, int line, const std::string& key,
                 const std::vector<std::string>& rule_parts) {
  EXPECT_EQ(e.file(), file) << e.what();
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.key(), key) << e.what();
  for (const auto& p : rule_parts) {
    EXPECT_NE(e.rule().find(p), std::string::npos)
        << "rule '" << e.rule() << "' lacks '" << p << "'";
  }
  const std::string what = e.what();
  EXPECT_NE(what.find(e.rule()), std::string::npos) << what;
  if (!key.empty()) {
    EXPECT_NE(what.find("'" + key + "'"), std::string::npos) << what;
  }
  if (line > 0) {
    EXPECT_NE(what.find(file + ":" + std::to_string(line) + ":"), std::string::npos) << what;
  }
}

// ---------------------------------------------------------------------------------------
// Positive tests

TEST(ScenarioLoader, CompactDocumentLoads) {
  const Scenario s = LoadScenario(Compact(), kFile);
  EXPECT_EQ(s.name, "compact");
  EXPECT_EQ(s.source, kFile);
  EXPECT_DOUBLE_EQ(s.duration_s, 10.0);
  ASSERT_EQ(s.truth.vehicle.stages.size(), 1u);
  EXPECT_DOUBLE_EQ(s.truth.vehicle.stages[0].dry.mass_kg, 100.0);
  EXPECT_FALSE(s.guidance.enabled);
  EXPECT_FALSE(s.autopilot.enabled);
}

TEST(ScenarioLoader, EveryShippedScenarioLoads) {
  const auto names = EmbeddedScenarioNames();
  ASSERT_FALSE(names.empty());
  bool has_default = false;
  for (const auto& n : names) {
    SCOPED_TRACE(n);
    has_default = has_default || n == "ascent_nominal";
    const std::string text = EmbeddedScenarioText(n);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(EmbeddedScenarioText(n + ".yaml"), text);
    Scenario s;
    ASSERT_NO_THROW(s = LoadScenarioFile(n)) << n;
    EXPECT_EQ(s.name, n);
    EXPECT_EQ(s.source, "embedded:" + n + ".yaml");
    EXPECT_GT(s.duration_s, 0.0);
    EXPECT_FALSE(s.truth.vehicle.stages.empty());
    // The model accepts it too (what `rocketsim check` does).
    EXPECT_NO_THROW(dynamics::TruthSimulation probe(s.truth));
    // And so does the loader from the file on disk.
    const std::string path = std::string(ROCKETSIM_SOURCE_DIR) + "/scenarios/data/" + n + ".yaml";
    EXPECT_NO_THROW(LoadScenarioFile(path)) << path;
  }
  EXPECT_TRUE(has_default);
  EXPECT_TRUE(EmbeddedScenarioText("no_such_scenario").empty());
}

TEST(ScenarioLoader, ShippedFileOnDiskEqualsEmbedded) {
  for (const auto& n : EmbeddedScenarioNames()) {
    SCOPED_TRACE(n);
    const std::string path = std::string(ROCKETSIM_SOURCE_DIR) + "/scenarios/data/" + n + ".yaml";
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(ss.str(), EmbeddedScenarioText(n)) << "embedded copy is stale: re-run cmake";
  }
  const std::string path =
      std::string(ROCKETSIM_SOURCE_DIR) + "/scenarios/data/ascent_nominal.yaml";
  const Scenario a = LoadScenarioFile(path);
  const Scenario b = LoadScenarioFile("ascent_nominal");
  const Scenario c = LoadScenarioFile("ascent_nominal.yaml");
  EXPECT_EQ(a.source, path);
  EXPECT_EQ(b.source, "embedded:ascent_nominal.yaml");
  EXPECT_EQ(c.source, b.source);
  for (const Scenario* s : {&b, &c}) {
    EXPECT_EQ(a.name, s->name);
    EXPECT_EQ(a.description, s->description);
    EXPECT_EQ(a.seed, s->seed);
    EXPECT_EQ(a.duration_s, s->duration_s);
    EXPECT_EQ(a.tick_rate_hz, s->tick_rate_hz);
    EXPECT_EQ(a.output.trajectory_rate_hz, s->output.trajectory_rate_hz);
    EXPECT_EQ(a.output.kml, s->output.kml);
    EXPECT_EQ(a.truth.initial.lat_rad, s->truth.initial.lat_rad);
    EXPECT_EQ(a.truth.initial.lon_rad, s->truth.initial.lon_rad);
    EXPECT_EQ(a.truth.integration.rel_tol, s->truth.integration.rel_tol);
    ASSERT_EQ(a.truth.vehicle.stages.size(), s->truth.vehicle.stages.size());
    for (std::size_t i = 0; i < a.truth.vehicle.stages.size(); ++i) {
      const auto& x = a.truth.vehicle.stages[i];
      const auto& y = s->truth.vehicle.stages[i];
      EXPECT_EQ(x.name, y.name);
      EXPECT_EQ(x.dry.mass_kg, y.dry.mass_kg);
      EXPECT_EQ(x.dry.inertia_kg_m2, y.dry.inertia_kg_m2);
      EXPECT_EQ(x.propellant_mass_kg, y.propellant_mass_kg);
    }
    EXPECT_EQ(a.guidance.phases.size(), s->guidance.phases.size());
    EXPECT_EQ(a.guidance.weaves.size(), s->guidance.weaves.size());
  }
}

TEST(ScenarioLoader, SetOverridesChangeValues) {
  const std::string text = Nominal();
  const Scenario base = LoadScenario(text, kFile);
  const Scenario s =
      LoadScenario(text, kFile,
                   {"duration_s=5", "seed=42", "initial.euler_deg.pitch=80",
                    "vehicle.stages[0].dry.mass_kg=15000", "guidance.phases[1].angle_deg=2.5",
                    "environment.wind.east_m_s=[1, 2, 3, 4, 5, 6]",
                    "output={trajectory_rate_hz: 20, kml: false}"});
  EXPECT_DOUBLE_EQ(s.duration_s, 5.0);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_NEAR(s.truth.initial.euler.pitch_rad, 80.0 * dynamics::kDegToRad, 1e-15);
  EXPECT_DOUBLE_EQ(s.truth.vehicle.stages[0].dry.mass_kg, 15000.0);
  EXPECT_NE(s.guidance.phases[1].pitch_rate_rad_s, base.guidance.phases[1].pitch_rate_rad_s);
  ASSERT_EQ(s.truth.environment.wind.table_ned_m_s.size(), 6u);
  EXPECT_DOUBLE_EQ(s.truth.environment.wind.table_ned_m_s[5].y(), 6.0);
  EXPECT_DOUBLE_EQ(s.output.trajectory_rate_hz, 20.0);
  EXPECT_FALSE(s.output.kml);
  // Untouched values stay.
  EXPECT_EQ(s.name, base.name);
  EXPECT_EQ(s.truth.vehicle.stages[1].dry.mass_kg, base.truth.vehicle.stages[1].dry.mass_kg);
  // The last of two assignments to one key wins; LoadScenarioFile takes overrides too.
  EXPECT_DOUBLE_EQ(LoadScenario(text, kFile, {"duration_s=5", "duration_s=7"}).duration_s, 7.0);
  EXPECT_DOUBLE_EQ(LoadScenarioFile("ascent_nominal", {"duration_s=3"}).duration_s, 3.0);
  // An optional key that the file lacks can be added.
  EXPECT_DOUBLE_EQ(
      LoadScenario(text, kFile, {"integrator.max_step_s=0.5"}).truth.integration.max_step_s, 0.5);
}

// ---------------------------------------------------------------------------------------
// Unknown keys

TEST(ScenarioLoaderUnknownKey, TopLevelInFile) {
  ExpectError(Reject(Compact({}, {"duration: 5"})), kFile, 22, "duration", {"unknown key"});
  // The shipped text with a misspelt top-level key.
  const std::string t = Replace(Nominal(), "tick_rate_hz:", "tick_rate:");
  ExpectError(Reject(t), kFile, LineOf(t, "tick_rate:"), "tick_rate", {"unknown key"});
}

TEST(ScenarioLoaderUnknownKey, NestedInCompactDocument) {
  ExpectError(Reject(Compact({{12, "        mass_kg: 100\n        mass_lb: 220"}})), kFile, 13,
              "vehicle.stages[0].dry.mass_lb", {"unknown key"});
  ExpectError(Reject(Compact({{21, "      aero: {reference_area_m2: 0.1, CA: 0.3, CX: 1}"}})),
              kFile, 21, "vehicle.stages[0].aero.CX", {"unknown key"});
  ExpectError(Reject(Compact({{7, "  euler_deg: {yaw: 0, pitch: 90, roll: 0, tilt: 0}"}})), kFile,
              7, "initial.euler_deg.tilt", {"unknown key"});
  ExpectError(Reject(Compact({{10, "    - name: s1\n      colour: red"}})), kFile, 11,
              "vehicle.stages[0].colour", {"unknown key"});
}

TEST(ScenarioLoaderUnknownKey, InStage) {
  const std::string t =
      Replace(Nominal(), "    - name: stage2\n", "    - name: stage2\n      bogus_key: 1\n");
  ExpectError(Reject(t), kFile, LineOf(t, "bogus_key"), "vehicle.stages[1].bogus_key",
              {"unknown key"});
}

TEST(ScenarioLoaderUnknownKey, InAero) {
  const std::string t = Replace(Nominal(), "        angle_mode: total\n",
                                "        angle_mode: total\n        Cx: 0.3\n");
  ExpectError(Reject(t), kFile, LineOf(t, "Cx: 0.3"), "vehicle.stages[0].aero.Cx", {"unknown key"});
}

TEST(ScenarioLoaderUnknownKey, InGuidancePhase) {
  const std::string t =
      Replace(Nominal(), "{type: vertical, end_s: 8}", "{type: vertical, end_s: 8, angle: 3}");
  ExpectError(Reject(t), kFile, LineOf(t, "end_s: 8, angle: 3"), "guidance.phases[0].angle",
              {"unknown key"});
}

// An error in what --set changed names --set, not a line of the scenario or of its base:
// a base's list made a map, a required key taken back with null, a value out of range.
TEST(ScenarioLoaderSet, ErrorsInWhatSetChangedNameSet) {
  ExpectError(Reject("base: ascent_nominal\n", {"vehicle.stages.x=5"}), kSetFile, 0,
              "vehicle.stages", {"must be a list"});
  ExpectError(Reject(Nominal(), {"name=null"}), kSetFile, 0, "name", {"required key is missing"});
  ExpectError(Reject(Nominal(), {"fdi.gyro.pfa=5"}), kSetFile, 0, "fdi.gyro.pfa",
              {"must be in (0, 1)"});
  // A key of the file next to a --set key keeps the file's line.
  const InputError e = Reject(Nominal() + "\nbogus_key: 1\n", {"duration_s=5"});
  EXPECT_EQ(e.file(), kFile) << e.what();
  EXPECT_GT(e.line(), 0) << e.what();
}

TEST(ScenarioLoaderUnknownKey, CreatedBySet) {
  // A --set path that creates a key the schema does not know: rejected at validation, named
  // with its full path, reported as coming from --set (it has no line in the file).
  ExpectError(Reject(Nominal(), {"vehicle.stages[0].dry.bogus=1"}), kSetFile, 0,
              "vehicle.stages[0].dry.bogus", {"unknown key"});
  ExpectError(Reject(Nominal(), {"durationn_s=5"}), kSetFile, 0, "durationn_s", {"unknown key"});
  // Intermediate maps are created: the first unknown one is named.
  ExpectError(Reject(Nominal(), {"foo.bar=1"}), kSetFile, 0, "foo", {"unknown key"});
  ExpectError(Reject(Nominal(), {"guidance.phases[2].bogus=1"}), kSetFile, 0,
              "guidance.phases[2].bogus", {"unknown key"});
}

TEST(ScenarioLoaderUnknownKey, InMapValueGivenBySet) {
  // A whole map given by --set: the unknown key inside it has no line in the file either.
  // (Keys of a --set value carry the line of the --set text, not of the scenario file.)
  const InputError e =
      Reject(Nominal(), {"guidance.phases[0]={type: vertical, end_s: 8, bogus: 1}"});
  EXPECT_EQ(e.key(), "guidance.phases[0].bogus");
  EXPECT_EQ(e.file(), kSetFile) << e.what();
  EXPECT_EQ(e.line(), 0) << e.what();
}

// ---------------------------------------------------------------------------------------
// Wrong types

TEST(ScenarioLoaderWrongType, StringWhereNumberExpected) {
  ExpectError(Reject(Compact({{2, "duration_s: ten"}})), kFile, 2, "duration_s",
              {"must be a number", "'ten'"});
  ExpectError(Reject(Compact({{12, "        mass_kg: heavy"}})), kFile, 12,
              "vehicle.stages[0].dry.mass_kg", {"must be a number", "'heavy'"});
  ExpectError(Reject(Compact({{13, "        cg_m: [1, x, 0]"}})), kFile, 13,
              "vehicle.stages[0].dry.cg_m[1]", {"must be a number", "'x'"});
}

TEST(ScenarioLoaderWrongType, BoolWhereNumberExpected) {
  ExpectError(Reject(Compact({{4, "  lat_deg: true"}})), kFile, 4, "initial.lat_deg",
              {"must be a number", "'true'"});
}

TEST(ScenarioLoaderWrongType, NumberOrStringWhereBoolExpected) {
  ExpectError(Reject(Compact({}, {"output: {kml: 1}"})), kFile, 22, "output.kml",
              {"must be true or false", "'1'"});
  ExpectError(Reject(Compact({}, {"output: {kml: yes}"})), kFile, 22, "output.kml",
              {"must be true or false", "'yes'"});
}

TEST(ScenarioLoaderWrongType, MapWhereListExpected) {
  ExpectError(Reject(Compact({{9, "  stages: {name: s1}"},
                              {10, kDelete},
                              {11, kDelete},
                              {12, kDelete},
                              {13, kDelete},
                              {14, kDelete},
                              {15, kDelete},
                              {16, kDelete},
                              {17, kDelete},
                              {18, kDelete},
                              {19, kDelete},
                              {20, kDelete},
                              {21, kDelete}})),
              kFile, 9, "vehicle.stages", {"must be a list"});
  ExpectError(Reject(Compact({{13, "        cg_m: {x: 1, y: 0, z: 0}"}})), kFile, 13,
              "vehicle.stages[0].dry.cg_m", {"must be a list of 3 numbers", "a map"});
  const std::string t = Nominal();
  const InputError e = Reject(t, {"environment.wind.alt_m={a: 1}"});
  EXPECT_EQ(e.key(), "environment.wind.alt_m");
  EXPECT_NE(e.rule().find("must be a list of numbers"), std::string::npos) << e.rule();
  EXPECT_NE(e.rule().find("a map"), std::string::npos) << e.rule();
}

TEST(ScenarioLoaderWrongType, ScalarOrListWhereMapExpected) {
  ExpectError(
      Reject(Compact({{11, "      dry: 100"}, {12, kDelete}, {13, kDelete}, {14, kDelete}})), kFile,
      11, "vehicle.stages[0].dry", {"must be a map", "'100'"});
  ExpectError(Reject(Compact({{7, "  euler_deg: [0, 90, 0]"}})), kFile, 7, "initial.euler_deg",
              {"must be a map", "a list"});
}

TEST(ScenarioLoaderWrongType, WrongVectorSizeAndChoice) {
  ExpectError(Reject(Compact({{13, "        cg_m: [1, 0]"}})), kFile, 13,
              "vehicle.stages[0].dry.cg_m", {"must be a list of 3 numbers"});
  ExpectError(Reject(Compact({}, {"integrator: {method: rk4}"})), kFile, 22, "integrator.method",
              {"must be one of", "adams", "bdf", "'rk4'"});
  ExpectError(Reject(Compact({}, {"integrator: {max_order: 2.5}"})), kFile, 22,
              "integrator.max_order", {"must be an integer", "2.5"});
}

// ---------------------------------------------------------------------------------------
// Missing required keys (reported at the line of the map that should hold them)

TEST(ScenarioLoaderMissingKey, TopLevel) {
  ExpectError(Reject(Compact({{2, kDelete}})), kFile, 1, "duration_s", {"required key is missing"});
  ExpectError(Reject(Compact({{1, kDelete}})), kFile, 1, "name", {"required key is missing"});
  // The shipped text without its duration: the root map starts at its first key.
  const std::string t = Replace(Nominal(), "duration_s: 380\n", "");
  ExpectError(Reject(t), kFile, LineOf(t, "name: ascent_nominal"), "duration_s",
              {"required key is missing"});
}

TEST(ScenarioLoaderMissingKey, Nested) {
  ExpectError(Reject(Compact({{12, kDelete}})), kFile, 12, "vehicle.stages[0].dry.mass_kg",
              {"required key is missing", "vehicle.stages[0].dry"});
  ExpectError(Reject(Compact({{4, kDelete}})), kFile, 4, "initial.lat_deg",
              {"required key is missing"});
  ExpectError(Reject(Compact({{19, kDelete}})), kFile, 17,
              "vehicle.stages[0].engine.gimbal_point_m", {"required key is missing"});
  ExpectError(Reject(Compact({{14, "        inertia_kg_m2: {xx: 10, zz: 100}"}})), kFile, 14,
              "vehicle.stages[0].dry.inertia_kg_m2.yy", {"required key is missing"});
}

TEST(ScenarioLoaderMissingKey, ExactlyOneOf) {
  ExpectError(Reject(Compact({{18, kDelete}})), kFile, 17, "vehicle.stages[0].engine",
              {"exactly one of isp_vac_s and mass_flow_kg_s"});
  ExpectError(Reject(Compact({{20, "        ignition: {}"}})), kFile, 20,
              "vehicle.stages[0].engine.ignition",
              {"exactly one of time_s and after_separation_s"});
}

// ---------------------------------------------------------------------------------------
// Out-of-range values

TEST(ScenarioLoaderRange, InFile) {
  ExpectError(Reject(Compact({{12, "        mass_kg: -5"}})), kFile, 12,
              "vehicle.stages[0].dry.mass_kg", {"must be in (0, 10000000]", "-5"});
  ExpectError(Reject(Compact({{7, "  euler_deg: {yaw: 0, pitch: 95, roll: 0}"}})), kFile, 7,
              "initial.euler_deg.pitch", {"must be in [-90, 90]", "95"});
  ExpectError(Reject(Compact({{4, "  lat_deg: -91"}})), kFile, 4, "initial.lat_deg",
              {"must be in [-90, 90]", "-91"});
  ExpectError(Reject(Compact({{2, "duration_s: 0"}})), kFile, 2, "duration_s",
              {"must be in (0, ", "0"});
  ExpectError(Reject(Compact({{17, "        thrust_vac_N: 0"}})), kFile, 17,
              "vehicle.stages[0].engine.thrust_vac_N", {"must be in (0, 1000000000]"});
}

TEST(ScenarioLoaderRange, BySetOnShippedText) {
  const std::string t = Nominal();
  struct Case {
    std::string set, key, rule;
  };
  const std::vector<Case> cases = {
      {"vehicle.stages[0].dry.mass_kg=-14000", "vehicle.stages[0].dry.mass_kg",
       "must be in (0, 10000000]"},
      {"vehicle.stages[0].dry.mass_kg=20000000", "vehicle.stages[0].dry.mass_kg",
       "must be in (0, 10000000]"},
      {"vehicle.stages[1].propellant.mass_kg=-1", "vehicle.stages[1].propellant.mass_kg",
       "must be in [0, 10000000]"},
      {"initial.euler_deg.pitch=90.5", "initial.euler_deg.pitch", "must be in [-90, 90]"},
      {"initial.lon_deg=400", "initial.lon_deg", "must be in [-180, 360]"},
      {"integrator.rel_tol=0.5", "integrator.rel_tol", "must be in [1e-14, 0.01]"},
      {"integrator.rel_tol=1e-300", "integrator.rel_tol", "must be in [1e-14, 0.01]"},
      {"integrator.abs_tol_position_m=5000", "integrator.abs_tol_position_m",
       "must be in [1e-09, 1000]"},
      {"environment.gravity.reference_radius_m=1e+300", "environment.gravity.reference_radius_m",
       "must be in [100000, 100000000]"},
      {"environment.gravity.gm_m3_s2=1", "environment.gravity.gm_m3_s2",
       "must be in [1000000000, 1e+18]"},
      {"vehicle.tvc.max_gimbal_deg=45", "vehicle.tvc.max_gimbal_deg", "must be in [0, 30]"},
      {"guidance.phases[1].angle_deg=90", "guidance.phases[1].angle_deg", "must be in (0, 90)"},
      {"guidance.weaves[0].amplitude_deg=50", "guidance.weaves[0].amplitude_deg",
       "must be in [0, 45]"},
      {"seed=-1", "seed", "must be in [0, 2000000000]"},
      {"tick_rate_hz=0.5", "tick_rate_hz", "must be in [1, 10000]"},
      {"vehicle.stages[0].aero.reference_area_m2=0", "vehicle.stages[0].aero.reference_area_m2",
       "must be in (0, 1000]"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.set);
    const InputError e = Reject(t, {c.set});
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(e.rule().find(c.rule), std::string::npos) << e.rule();
    // The rule quotes the value found.
    const std::string value = c.set.substr(c.set.find('=') + 1);
    EXPECT_NE(e.rule().find("found " + value), std::string::npos) << e.rule();
  }
}

TEST(ScenarioLoaderRange, ValueGivenBySetIsNotBlamedOnAFileLine) {
  // The value came from the command line, not from line 1 of the file: the error must say
  // so (Node::Fail: "a node created by --set has no mark: say so instead of giving a line").
  const InputError e = Reject(Nominal(), {"duration_s=-5"});
  EXPECT_EQ(e.key(), "duration_s");
  EXPECT_EQ(e.file(), kSetFile) << e.what();
  EXPECT_EQ(e.line(), 0) << e.what();
}

TEST(ScenarioLoaderRange, CrossFieldRules) {
  const std::string t = Nominal();
  {
    const InputError e = Reject(t, {"output.trajectory_rate_hz=30"});
    EXPECT_EQ(e.key(), "output.trajectory_rate_hz");
    EXPECT_NE(e.rule().find("must divide tick_rate_hz"), std::string::npos) << e.rule();
  }
  {
    const InputError e = Reject(t, {"guidance.roll_program.end_s=1"});
    EXPECT_EQ(e.key(), "guidance.roll_program.end_s");
    EXPECT_NE(e.rule().find("must be > start_s"), std::string::npos) << e.rule();
  }
  ExpectError(Reject(Compact({}, {"guidance: {mode: none}", "autopilot: {enabled: true}"})), kFile,
              23, "autopilot", {"needs a guidance programme"});
  // With guidance off, the programme's keys are unknown (strict: nothing is silently ignored).
  ExpectError(Reject(t, {"guidance.mode=none"}), kFile, LineOf(t, "azimuth_deg:"),
              "guidance.azimuth_deg", {"unknown key"});
  ExpectError(Reject(Compact({{14, "        inertia_kg_m2: {xx: 10, yy: 10, zz: 100}"}})), kFile,
              14, "vehicle.stages[0].dry.inertia_kg_m2", {"triangle inequality"});
  ExpectError(Reject(Compact({{15, "      propellant: {mass_kg: 0, cg_full_m: [1, 0, 0]}"}})),
              kFile, 17, "vehicle.stages[0].engine", {"needs propellant"});
}

// ---------------------------------------------------------------------------------------
// Non-finite values

TEST(ScenarioLoaderNonFinite, NanAndInf) {
  ExpectError(Reject(Compact({{2, "duration_s: .nan"}})), kFile, 2, "duration_s",
              {"must be a finite number", "'.nan'"});
  ExpectError(Reject(Compact({{12, "        mass_kg: .inf"}})), kFile, 12,
              "vehicle.stages[0].dry.mass_kg", {"must be a finite number", "'.inf'"});
  ExpectError(Reject(Compact({{6, "  alt_m: -.inf"}})), kFile, 6, "initial.alt_m",
              {"must be a finite number", "'-.inf'"});
  ExpectError(Reject(Compact({{19, "        gimbal_point_m: [0, .NaN, 0]"}})), kFile, 19,
              "vehicle.stages[0].engine.gimbal_point_m[1]", {"must be a finite number"});
  ExpectError(Reject(Compact({{21, "      aero: {reference_area_m2: 0.1, CA: .nan}"}})), kFile, 21,
              "vehicle.stages[0].aero.CA", {"must be a finite number"});
}

TEST(ScenarioLoaderNonFinite, BySet) {
  const InputError e =
      Reject(Nominal(), {"environment.wind.alt_m=[0, 2000, .inf, 12000, 18000, 30000]"});
  EXPECT_EQ(e.key(), "environment.wind.alt_m[2]");
  EXPECT_NE(e.rule().find("must be a finite number"), std::string::npos) << e.rule();
  const InputError f = Reject(Nominal(), {"vehicle.stages[0].dry.cg_m=[.nan, 0, 0]"});
  EXPECT_EQ(f.key(), "vehicle.stages[0].dry.cg_m[0]");
  EXPECT_NE(f.rule().find("must be a finite number"), std::string::npos) << f.rule();
}

// ---------------------------------------------------------------------------------------
// Non-increasing table breakpoints

TEST(ScenarioLoaderBreakpoints, AeroMach) {
  const std::string t =
      Replace(Nominal(), "mach:      [0.0, 0.6, 0.9,", "mach:      [0.0, 0.6, 0.6,");
  ExpectError(Reject(t), kFile, LineOf(t, "[0.0, 0.6, 0.6,"), "vehicle.stages[0].aero.mach[2]",
              {"strictly increasing", "0.6"});
  ExpectError(
      Reject(Compact(
          {{21, "      aero: {reference_area_m2: 0.1, mach: [0, 2, 1], CA: [0.3, 0.3, 0.3]}"}})),
      kFile, 21, "vehicle.stages[0].aero.mach[2]", {"strictly increasing"});
}

TEST(ScenarioLoaderBreakpoints, AeroAngle) {
  const std::string t =
      Replace(Nominal(), "angle_deg: [0, 4, 10, 20]", "angle_deg: [0, 4, 10, 10]");
  ExpectError(Reject(t), kFile, LineOf(t, "angle_deg: [0, 4, 10, 10]"),
              "vehicle.stages[0].aero.angle_deg[3]", {"strictly increasing"});
}

TEST(ScenarioLoaderBreakpoints, WindAltitude) {
  const InputError e =
      Reject(Nominal(), {"environment.wind.alt_m=[0, 2000, 1000, 12000, 18000, 30000]"});
  EXPECT_EQ(e.key(), "environment.wind.alt_m[2]");
  EXPECT_NE(e.rule().find("strictly increasing"), std::string::npos) << e.rule();
  const std::string t =
      Replace(Nominal(), "alt_m:     [0, 2000, 6000,", "alt_m:     [0, 2000, 2000,");
  ExpectError(Reject(t), kFile, LineOf(t, "[0, 2000, 2000,"), "environment.wind.alt_m[2]",
              {"strictly increasing"});
}

TEST(ScenarioLoaderBreakpoints, ThrustTableTime) {
  const std::string table =
      "thrust_table: {time_s: [0, 100, 100], thrust_vac_N: [306000, 306000, 306000]}";
  const std::string t = Replace(Nominal(), "thrust_vac_N: 306000", table);
  ExpectError(Reject(t), kFile, LineOf(t, "thrust_table:"),
              "vehicle.stages[1].engine.thrust_table.time_s[2]", {"strictly increasing"});
  // The same document with a good table loads.
  const std::string good =
      Replace(Nominal(), "thrust_vac_N: 306000",
              "thrust_table: {time_s: [0, 100, 200], thrust_vac_N: [306000, 306000, 300000]}");
  EXPECT_NO_THROW(LoadScenario(good, kFile));
}

TEST(ScenarioLoaderBreakpoints, GuidancePhaseEnd) {
  const InputError e = Reject(Nominal(), {"guidance.phases[2].end_s=10"});
  EXPECT_EQ(e.key(), "guidance.phases[2].end_s");
  EXPECT_NE(e.rule().find("strictly increasing"), std::string::npos) << e.rule();
  const std::string t = Replace(Nominal(), "{type: kick, end_s: 14,", "{type: kick, end_s: 8,");
  ExpectError(Reject(t), kFile, LineOf(t, "{type: kick, end_s: 8,"), "guidance.phases[1].end_s",
              {"strictly increasing"});
}

TEST(ScenarioLoaderBreakpoints, GuidanceTablePhaseTime) {
  const InputError e = Reject(Nominal(), {"guidance.phases[3]={type: table, end_s: 400, time_s: "
                                          "[150, 300, 200], pitch_deg: [40, 20, 10]}"});
  EXPECT_EQ(e.key(), "guidance.phases[3].time_s[2]");
  EXPECT_NE(e.rule().find("strictly increasing"), std::string::npos) << e.rule();
}

// ---------------------------------------------------------------------------------------
// Wrong table sizes

TEST(ScenarioLoaderTableSize, WindComponents) {
  const std::string t =
      Replace(Nominal(), "north_m_s: [0, 2, 5, 8, 3, 0]", "north_m_s: [0, 2, 5, 8, 3]");
  ExpectError(Reject(t), kFile, LineOf(t, "north_m_s:"), "environment.wind.north_m_s",
              {"as many entries as alt_m (6)"});
}

TEST(ScenarioLoaderTableSize, AeroCoefficients) {
  // One value per Mach breakpoint (stage 2 has 4).
  const std::string t =
      Replace(Nominal(), "CA: [0.25, 0.45, 0.30, 0.20]", "CA: [0.25, 0.45, 0.30]");
  ExpectError(Reject(t), kFile, LineOf(t, "CA: [0.25, 0.45, 0.30]"), "vehicle.stages[1].aero.CA",
              {"one entry per mach breakpoint (4)"});
  // Rows of one value per angle breakpoint (stage 1 has 4 angles).
  const std::string r = Replace(Nominal(), "CN: [[0, 0.21, 0.55, 1.40],", "CN: [[0, 0.21, 0.55],");
  ExpectError(Reject(r), kFile, LineOf(r, "CN: [[0, 0.21, 0.55],"), "vehicle.stages[0].aero.CN[0]",
              {"one entry per angle breakpoint (4)"});
}

TEST(ScenarioLoaderTableSize, ThrustTableAndGuidanceTable) {
  const std::string t =
      Replace(Nominal(), "thrust_vac_N: 306000",
              "thrust_table: {time_s: [0, 100, 200], thrust_vac_N: [306000, 306000]}");
  ExpectError(Reject(t), kFile, LineOf(t, "thrust_table:"),
              "vehicle.stages[1].engine.thrust_table.thrust_vac_N",
              {"as many entries as time_s (3)"});
  const InputError e = Reject(Nominal(), {"guidance.phases[3]={type: table, end_s: 400, time_s: "
                                          "[150, 300], pitch_deg: [40, 20, 10]}"});
  EXPECT_EQ(e.key(), "guidance.phases[3].pitch_deg");
  EXPECT_NE(e.rule().find("as many entries as time_s (2)"), std::string::npos) << e.rule();
}

TEST(ScenarioLoaderTableSize, StageCount) {
  const InputError e = Reject(Nominal(), {"vehicle.stages=[]"});
  EXPECT_EQ(e.key(), "vehicle.stages");
  EXPECT_NE(e.rule().find("must be a list of 1 to"), std::string::npos) << e.rule();
}

// ---------------------------------------------------------------------------------------
// YAML syntax and document shape

TEST(ScenarioLoaderSyntax, SyntaxErrorNamesTheLine) {
  // A badly indented key inside a block map.
  ExpectError(Reject(Compact({{6, "   alt_m: 100"}})), kFile, 6, "", {"YAML syntax error"});
  // A mapping value where none may be.
  ExpectError(Reject(Compact({{13, "        cg_m: a: b"}})), kFile, 13, "", {"YAML syntax error"});
  // An unclosed flow list: yaml-cpp notices at the next line at the latest.
  const InputError e = Reject(Compact({{13, "        cg_m: [1, 0, 0"}}));
  EXPECT_EQ(e.file(), kFile);
  EXPECT_GE(e.line(), 13);
  EXPECT_LE(e.line(), 14);
  EXPECT_NE(e.rule().find("YAML syntax error"), std::string::npos) << e.rule();
  // The message names the file and the line.
  EXPECT_NE(std::string(e.what()).find(std::string(kFile) + ":" + std::to_string(e.line())),
            std::string::npos)
      << e.what();
}

TEST(ScenarioLoaderSyntax, DocumentMustBeAMap) {
  ExpectError(Reject("- 1\n- 2\n"), kFile, 1, "", {"must be a map of keys"});
  ExpectError(Reject(""), kFile, 1, "", {"must be a map of keys"});
  ExpectError(Reject("just a string\n"), kFile, 1, "", {"must be a map of keys"});
}

TEST(ScenarioLoaderSyntax, DuplicateKeyIsRejected) {
  // yaml-cpp keeps both entries and lookups see only the first: the second value would be
  // silently ignored. A strict loader must reject the duplicate.
  const InputError e = Reject(Compact({{6, "  alt_m: 100\n  alt_m: 200"}}));
  EXPECT_EQ(e.file(), kFile);
  EXPECT_EQ(e.line(), 7) << e.what();
  EXPECT_EQ(e.key(), "initial.alt_m") << e.what();
  EXPECT_NE(e.rule().find("duplicate"), std::string::npos) << e.rule();
}

// ---------------------------------------------------------------------------------------
// Bad --set assignments

TEST(ScenarioLoaderSet, Malformed) {
  const std::string t = Nominal();
  ExpectError(Reject(t, {"duration_s"}), "--set", 0, "duration_s",
              {"must have the form key.path=value"});
  ExpectError(Reject(t, {"=5"}), "--set", 0, "=5", {"must have the form key.path=value"});
  ExpectError(Reject(t, {"duration_s=[1, 2"}), "--set", 0, "duration_s",
              {"value is not valid YAML"});
  ExpectError(Reject(t, {"guidance.phases[1.end_s=3"}), "--set", 0, "guidance.phases[1.end_s",
              {"unclosed '['"});
  ExpectError(Reject(t, {"guidance.phases[x].end_s=3"}), "--set", 0, "guidance.phases[x].end_s",
              {"must be a non-negative integer"});
  ExpectError(Reject(t, {"guidance.phases[-1].end_s=3"}), "--set", 0, "guidance.phases[-1].end_s",
              {"must be a non-negative integer"});
  ExpectError(Reject(t, {"...=3"}), "--set", 0, "...", {"empty key path"});
}

TEST(ScenarioLoaderSet, PathThroughAScalar) {
  const std::string t = Nominal();
  ExpectError(Reject(t, {"duration_s.x=1"}), "--set", 0, "duration_s.x", {"runs through a scalar"});
  ExpectError(Reject(t, {"initial.lat_deg.value.deep=1"}), "--set", 0, "initial.lat_deg.value.deep",
              {"runs through a scalar"});
}

TEST(ScenarioLoaderSet, IndexOutOfRange) {
  const std::string t = Nominal();
  ExpectError(Reject(t, {"guidance.phases[9].end_s=1"}), "--set", 0, "guidance.phases[9].end_s",
              {"no list element [9]"});
  ExpectError(Reject(t, {"vehicle.stages[2]={name: s3}"}), "--set", 0, "vehicle.stages[2]",
              {"no list element [2]"});
  // An index into a map is no list element either.
  ExpectError(Reject(t, {"initial[0]=1"}), "--set", 0, "initial[0]", {"no list element [0]"});
}

TEST(ScenarioLoaderSet, ErrorsBeforeAnyValidation) {
  // A bad --set is reported even when the document has its own error further on: the
  // assignment is applied before validation.
  const std::string bad_doc = Compact({{12, "        mass_kg: -5"}});
  ExpectError(Reject(bad_doc, {"duration_s"}), "--set", 0, "duration_s", {"must have the form"});
}

// ---------------------------------------------------------------------------------------
// Files

TEST(ScenarioLoaderFile, MissingFileOrName) {
  try {
    LoadScenarioFile("/nonexistent/dir/none.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/none.yaml");
    EXPECT_NE(e.rule().find("no such file"), std::string::npos) << e.rule();
    EXPECT_NE(e.rule().find("ascent_nominal"), std::string::npos)
        << "lists the shipped names: " << e.rule();
  }
}

TEST(ScenarioLoaderFile, ErrorNamesThePath) {
  const std::string path = ::testing::TempDir() + "rocketsim_loader_bad.yaml";
  {
    std::ofstream out(path);
    out << Compact({{12, "        mass_kg: -5"}});
  }
  try {
    LoadScenarioFile(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    ExpectError(e, path, 12, "vehicle.stages[0].dry.mass_kg", {"must be in (0, 10000000]", "-5"});
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace rocketsim::scenarios

namespace rocketsim::scenarios {
namespace {

// Closed-loop keys: navigation, onboard model, dispersions, FDI master switch, the model
// regressor.
TEST(ScenarioLoaderClosedLoop, DefaultsAndValues) {
  const Scenario s = LoadScenario(Nominal(), kFile);
  EXPECT_EQ(s.feedback, Scenario::Feedback::Navigation);  // an imu section: fly on navigation
  EXPECT_FALSE(s.dispersions.any());
  EXPECT_DOUBLE_EQ(s.onboard_model.time_constant_s, 2.0);
  const Scenario c = LoadScenario(Compact({}), kFile);
  EXPECT_EQ(c.feedback, Scenario::Feedback::Truth);  // no imu: truth is the only source
  const Scenario d = LoadScenario(
      Nominal(), kFile,
      {"navigation.feedback=truth", "navigation.alignment.attitude_deg=[0.1, -0.2, 0.3]",
       "dispersions.thrust_scale=0.02", "dispersions.cg_offset_m=[0.1, 0, 0]",
       "onboard_model.time_constant_s=5"});
  EXPECT_EQ(d.feedback, Scenario::Feedback::Truth);
  EXPECT_NEAR(d.alignment.attitude_rad.y(), -0.2 * dynamics::kDegToRad, 1e-15);
  EXPECT_DOUBLE_EQ(d.onboard_model.time_constant_s, 5.0);
  // The truth is dispersed, the onboard model's nominal vehicle is not.
  EXPECT_DOUBLE_EQ(d.truth.vehicle.stages[0].engine->thrust_vac_N,
                   1.02 * d.nominal_vehicle.stages[0].engine->thrust_vac_N);
  EXPECT_DOUBLE_EQ(d.truth.vehicle.stages[1].dry.cg_m.x(),
                   d.nominal_vehicle.stages[1].dry.cg_m.x() + 0.1);
  const Scenario m = LoadScenarioFile("paper_no_fault", {"fdi.gyro.regressor=model"});
  EXPECT_EQ(m.fdi_gyro.config.regressor, fdi::ChannelConfig::RegressorSource::Model);
  const Scenario off = LoadScenarioFile("paper_no_fault", {"fdi.enabled=false"});
  EXPECT_FALSE(off.fdi_gyro.enabled);
  EXPECT_FALSE(off.fdi_accel.enabled);
}

TEST(ScenarioLoaderClosedLoop, BadInputNamesKeyAndRule) {
  struct Case {
    std::string set, key, rule;
  };
  const std::vector<Case> cases = {
      {"navigation.feedback=estimates", "navigation.feedback", "must be one of"},
      {"navigation.alignment.attitude_deg=[20, 0, 0]", "navigation.alignment.attitude_deg",
       "at most 10 deg"},
      {"navigation.alignment.heading=1", "navigation.alignment.heading", "unknown key"},
      {"dispersions.thrust_scale=-1", "dispersions.thrust_scale", "must be in (-1, 10)"},
      {"dispersions.cg_offset_m=[0, 0]", "dispersions.cg_offset_m", ""},
      {"dispersions.mass_scale=0.1", "dispersions.mass_scale", "unknown key"},
      {"onboard_model.time_constant_s=0", "onboard_model.time_constant_s", "must be in [0.02, "},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.set);
    const InputError e = Reject(Nominal(), {c.set});
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(e.rule().find(c.rule), std::string::npos) << e.rule();
  }
  // Without an imu there is nothing to navigate with.
  const InputError e = Reject(Compact({}), {"navigation.feedback=navigation"});
  EXPECT_EQ(e.key(), "navigation") << e.what();
  EXPECT_NE(e.rule().find("needs an imu section"), std::string::npos) << e.rule();
}

}  // namespace
}  // namespace rocketsim::scenarios
