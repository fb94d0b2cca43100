// The key declarations (scenarios/schema.h): a read of a key that is not declared (or of a
// declared key as another type, or with a range other than the declared one) is a loader bug
// and throws std::logic_error naming the path; the tables are consistent (defaults within
// their ranges and choices, conditions and groups naming keys of the same map); the reference
// page lists the keys a scenario accepts with their real units and defaults; and the JSON
// Schema says what the declarations say.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "input/yaml_reader.h"
#include "scenarios/key_reference.h"
#include "scenarios/loader.h"
#include "scenarios/schema.h"
#include "scenarios/schema_json.h"

namespace rocketsim::scenarios {
using namespace rocketsim::input;
namespace {

// The message of the std::logic_error `f` throws ("" when it throws none).
template <typename F>
std::string LogicError(F f) {
  try {
    f();
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

TEST(Schema, ReadingAnUndeclaredKeyFailsLoudlyNamingItsPath) {
  const Node root = ParseDocument("name: x\nimu:\n  gyro: {colour: red}\n", "t.yaml");
  std::string what = LogicError([&] { root.Number("no_such_key"); });
  EXPECT_NE(what.find("'no_such_key'"), std::string::npos) << what;
  EXPECT_NE(what.find("not declared"), std::string::npos) << what;
  const Node gyro = root.Child("imu").Child("gyro");
  what = LogicError([&] { gyro.String("colour"); });
  EXPECT_NE(what.find("'imu.gyro.colour'"), std::string::npos) << what;
  // Has() and Child() too, and list elements by their declared path.
  EXPECT_NE(LogicError([&] { root.Has("colour"); }).find("'colour'"), std::string::npos);
  const Node fault = ParseDocument("{channel: gyro}", "f.yaml", Document::Scenario, "imu.faults[]");
  EXPECT_EQ(fault.Choice("channel"), "gyro");
  what = LogicError([&] { fault.Number("shade"); });
  EXPECT_NE(what.find("'imu.faults[].shade'"), std::string::npos) << what;
  // A key of another document is not declared in this one.
  const Node campaign = ParseDocument("runs: 3\n", "c.yaml", Document::Campaign);
  EXPECT_EQ(campaign.Integer("runs"), 3);
  EXPECT_NE(LogicError([&] { campaign.Number("duration_s"); }).find("'duration_s'"),
            std::string::npos);
}

TEST(Schema, ReadingAsAnotherTypeOrRangeOrDefaultFails) {
  const Node root = ParseDocument("duration_s: 5\nseed: 3\n", "t.yaml");
  EXPECT_NE(LogicError([&] { root.String("duration_s"); }).find("'duration_s'"), std::string::npos);
  EXPECT_NE(LogicError([&] { root.Number("duration_s", Range::Closed(0, 1)); }).find("range"),
            std::string::npos);
  EXPECT_NE(LogicError([&] { root.BoolOr("seed", true); }), "");
  EXPECT_NE(LogicError([&] { root.StringOr("description", "other"); }).find("'description'"),
            std::string::npos);
  // The declared range and default are the ones applied.
  EXPECT_EQ(root.Number("duration_s"), 5.0);
  EXPECT_EQ(root.Number("tick_rate_hz"), 100.0);
  EXPECT_EQ(root.Integer("seed"), 3);
  EXPECT_EQ(root.String("description"), "");
  try {
    ParseDocument("duration_s: 0\n", "t.yaml").Number("duration_s");
    ADD_FAILURE() << "duration_s 0 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.rule(), "must be in (0, 1000000), found 0") << e.what();
  }
}

// Every table: defaults within their ranges and choices, conditions naming a choice or boolean
// of the same map with values it can take, groups naming keys of their map.
TEST(Schema, DeclarationsAreConsistent) {
  for (const Document d : {Document::Scenario, Document::Campaign, Document::Replay}) {
    const Schema& s = DocumentSchema(d);
    EXPECT_GT(s.keys().size(), 10u);
    for (const KeyDecl& k : s.keys()) {
      SCOPED_TRACE(k.path);
      EXPECT_FALSE(k.description.empty());
      const auto dot = k.path.rfind('.');
      const std::string section = dot == std::string::npos ? "" : k.path.substr(0, dot);
      if (!section.empty() && section.back() == ']') {
        const KeyDecl* list = s.Find(section.substr(0, section.size() - 2));
        ASSERT_NE(list, nullptr);
        EXPECT_EQ(list->type, KeyType::SectionList);
      } else if (!section.empty()) {
        const KeyDecl* parent = s.Find(section);
        ASSERT_NE(parent, nullptr);
        EXPECT_EQ(parent->type, KeyType::Section);
      }
      if (k.presence == Presence::Default) {
        if (k.type == KeyType::Number || k.type == KeyType::Integer) {
          EXPECT_TRUE(k.range.Contains(k.default_number) || std::isinf(k.default_number));
        }
        if (k.type == KeyType::Choice) {
          EXPECT_NE(std::find(k.choices.begin(), k.choices.end(), k.default_text), k.choices.end());
        }
        if (k.type == KeyType::Boolean) {
          EXPECT_TRUE(k.default_text == "true" || k.default_text == "false");
        }
      }
      for (const Condition& c : k.conditions) {
        const KeyDecl* on = s.Find(section.empty() ? c.key : section + "." + c.key);
        ASSERT_NE(on, nullptr) << c.key;
        for (const auto& v : c.values) {
          if (on->type == KeyType::Choice) {
            EXPECT_NE(std::find(on->choices.begin(), on->choices.end(), v), on->choices.end());
          } else {
            EXPECT_EQ(on->type, KeyType::Boolean);
            EXPECT_TRUE(v == "true" || v == "false");
          }
        }
      }
    }
    for (const KeyGroup& g : s.groups()) {
      for (const auto& alt : g.alternatives) {
        for (const auto& key : alt) {
          EXPECT_NE(s.Find(g.section.empty() ? key : g.section + "." + key), nullptr)
              << g.section << " " << key;
        }
      }
    }
  }
}

// key -> {unit, default} as docs/scenario_reference.md lists them.
std::map<std::string, std::pair<std::string, std::string>> ReferenceRows() {
  std::ifstream in(std::string(ROCKETSIM_SOURCE_DIR) + "/docs/scenario_reference.md");
  std::map<std::string, std::pair<std::string, std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::size_t i = 1;
    while (i < line.size()) {
      const std::size_t j = line.find(" |", i);
      if (j == std::string::npos) break;
      cells.push_back(line.substr(i + 1, j - i - 1));
      i = j + 2;
    }
    if (cells.size() < 4) continue;
    rows[cells[0].substr(1, cells[0].size() - 2)] = {cells[2], cells[3]};
  }
  return rows;
}

TEST(Schema, ReferencePageListsEveryKeyWithItsUnit) {
  const auto rows = ReferenceRows();
  ASSERT_GT(rows.size(), 300u);
  // Keys the loader accepts, with the unit the page must give.
  const std::pair<const char*, const char*> keys[] = {
      {"navigation", ""},
      {"navigation.feedback", ""},
      {"navigation.alignment", ""},
      {"navigation.alignment.attitude_deg", "deg"},
      {"navigation.alignment.position_ned_m", "m"},
      {"navigation.alignment.velocity_ned_m_s", "m/s"},
      {"navigation.coning_correction", ""},
      {"navigation.sculling_correction", ""},
      {"navigation.csv", ""},
      {"imu.accel.noise_1sigma_g", "g (9.80665 m/s^2)"},
      {"imu.gyro.arw_deg_sqrt_h", "deg/sqrt(h)"},
      {"imu.accel.vrw_m_s_sqrt_h", "m/s/sqrt(h)"},
      {"fdi.gyro.exclude", ""},
      {"fdi.accel.exclude", ""},
      {"fdi.gyro.threshold", ""},
      {"fdi.accel.threshold", ""},
      {"fdi.accel.persistence.m", ""},
      {"fdi.accel.absorption_guard.threshold", ""},
      {"vehicle.stages[].engine.mass_flow_kg_s", "kg/s"},
      {"vehicle.stages[].engine.nozzle_exit_m", "m"},
      {"vehicle.stages[].engine.thrust_table", ""},
      {"vehicle.stages[].engine.thrust_table.time_s", "s"},
      {"vehicle.stages[].engine.thrust_table.thrust_vac_N", "N"},
      {"vehicle.stages[].aero.CL", ""},
      {"vehicle.stages[].aero.CC", ""},
      {"vehicle.stages[].aero.CY", ""},
      {"vehicle.stages[].aero.Cl", ""},
      {"vehicle.stages[].aero.Cm", ""},
      {"vehicle.stages[].aero.Cn", ""},
      {"vehicle.stages[].aero.beta_deg", "deg"},
      {"vehicle.stages[].aero.roll_angle_deg", "deg"},
      {"vehicle.stages[].aero.damping.Cmq_per_rad", "1/rad"},
      {"vehicle.stages[].aero_increment.CN", ""},
      {"vehicle.stages[].mass_table.cg_y_m", "m"},
      {"vehicle.stages[].mass_table.cg_z_m", "m"},
      {"vehicle.stages[].mass_table.Ixy_kg_m2", "kg m^2"},
      {"vehicle.stages[].mass_table.Ixz_kg_m2", "kg m^2"},
      {"vehicle.stages[].mass_table.Iyz_kg_m2", "kg m^2"},
      {"vehicle.stages[].boosters.count", ""},
      {"vehicle.stages[].boosters.roll_positions_deg", "deg"},
      {"imu.faults[].rate_m_s2_per_s", "m/s^2/s"},
      {"imu.faults[].rate_deg_h_per_s", "deg/h/s"},
      {"fdi.gyro.process_noise_b_rad2_s2", "rad^2/s^2"},
      {"fdi.accel.process_noise_b_m2_s4", "m^2/s^4"},
  };
  for (const auto& [key, unit] : keys) {
    const auto it = rows.find(key);
    ASSERT_NE(it, rows.end()) << key << " is not on the page";
    EXPECT_EQ(it->second.first, unit) << key;
  }
  // Defaults that depend on other keys say so; the sensor number's range is the layout's.
  for (const char* k : {"vehicle.stages[].aero_increment.reference_chord_m",
                        "vehicle.stages[].aero_increment.reference_span_m",
                        "vehicle.stages[].aero.reference_span_m"}) {
    EXPECT_EQ(rows.at(k).second, "derived: reference_length_m") << k;
  }
  EXPECT_EQ(rows.at("initial.ground_alt_m").second, "derived: min(0, alt_m)");
  EXPECT_EQ(rows.at("imu.rate_hz").second, "derived: tick_rate_hz");
  const std::string page = ScenarioKeyReference();
  EXPECT_NE(page.find("| `imu.faults[].sensor` | integer |  | required | must be in [1, n], n the "
                      "channel's sensors"),
            std::string::npos);
  EXPECT_EQ(page.find("[1, 6]"), std::string::npos);
  // Every declared scenario key is on the page.
  for (const KeyDecl& k : DocumentSchema(Document::Scenario).keys())
    EXPECT_EQ(rows.count(k.path), 1u) << k.path;
}

TEST(Schema, JsonSchemaFollowsTheDeclarations) {
  const nlohmann::json s = JsonSchema(Document::Scenario);
  EXPECT_EQ(s["$schema"], "https://json-schema.org/draft/2020-12/schema");
  const nlohmann::json& full = s["$defs"]["full"];
  EXPECT_EQ(full["additionalProperties"], false);
  EXPECT_NE(std::find(full["required"].begin(), full["required"].end(), "duration_s"),
            full["required"].end());
  const nlohmann::json& duration = full["properties"]["duration_s"];
  EXPECT_EQ(duration["type"], nlohmann::json::array({"number", "null"}));
  EXPECT_EQ(duration["exclusiveMinimum"], 0.0);
  EXPECT_EQ(duration["exclusiveMaximum"], 1e6);
  const nlohmann::json& mode =
      full["properties"]["environment"]["properties"]["wind"]["properties"]["mode"];
  EXPECT_EQ(mode["enum"], nlohmann::json::array({"none", "constant", "table", nullptr}));
  // With base: nothing is required.
  EXPECT_FALSE(s["$defs"]["partial"].contains("required"));
  const nlohmann::json c = JsonSchema(Document::Campaign);
  EXPECT_EQ(c["properties"]["runs"]["type"], nlohmann::json::array({"integer", "null"}));
  EXPECT_EQ(c["properties"]["runs"]["maximum"], 1e6);
  EXPECT_EQ(c["properties"]["configurations"]["items"]["additionalProperties"], true);
}

}  // namespace
}  // namespace rocketsim::scenarios
