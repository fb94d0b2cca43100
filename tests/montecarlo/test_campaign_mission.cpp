// The mission outcome of campaigns: validation of `mission` and `fly: each`, the success
// rule at its tolerances, and flights of orbit_insertion in which the outcome is known: a
// fault-free run leaves every configuration without a decision, so they fly the same vehicle
// to the same orbit; a stuck accelerometer in the upper-stage burn ends the mission without
// FDI and not with the compensated GLT that isolates it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "flight/orbit_report.h"
#include "input/yaml_reader.h"
#include "montecarlo/campaign.h"
#include "montecarlo/campaign_file.h"
#include "montecarlo/campaign_mission.h"
#include "montecarlo/campaign_run.h"
#include "montecarlo/campaign_summary.h"

namespace {

using rocketsim::flight::Insertion;
using rocketsim::input::InputError;
using rocketsim::montecarlo::Campaign;
using rocketsim::montecarlo::CampaignMission;
using rocketsim::montecarlo::ParseCampaign;

// A stuck accelerometer 3 at 250 s (in the upper-stage burn, which ends near 360 s) in every
// run; the compensated GLT and no FDI fly their own vehicles.
const std::string kCampaign = R"(name: mission_test
scenario: orbit_insertion
set: ["duration_s=380", "navigation.csv=false", "fdi.csv=false"]
runs: 2
seed: 5
faults:
  probability: 1.0
  channels: [accel]
  sensors: [3, 3]
  types: [stuck]
  onset_s: [250, 250]
configurations:
  - {name: ls, decide: compensated, regressor: ls}
  - {name: off, enabled: false}
fly: each
mission: {perigee_alt_km: 5, apogee_alt_km: 5, inclination_deg: 0.05}
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

// runs.csv rows of a run as maps column -> cell.
std::vector<std::map<std::string, std::string>> Rows(const Campaign& c, const std::string& rows) {
  const auto split = rocketsim::montecarlo::SplitCsvLine;
  const auto head = split(rocketsim::montecarlo::CampaignRunsHeader(c));
  std::vector<std::map<std::string, std::string>> out;
  std::istringstream in(rows);
  std::string line;
  while (std::getline(in, line)) {
    const auto v = split(line);
    EXPECT_EQ(v.size(), head.size()) << line;
    std::map<std::string, std::string> m;
    for (std::size_t i = 0; i < head.size() && i < v.size(); ++i) m[head[i]] = v[i];
    out.push_back(m);
  }
  return out;
}

TEST(CampaignMission, BadInputNamesKeyAndRule) {
  struct Case {
    std::string from, to, key, rule;
  };
  const std::vector<Case> cases = {
      {"perigee_alt_km: 5", "perigee_alt_km: 0", "mission.perigee_alt_km", "must be in (0, "},
      {"inclination_deg: 0.05", "inclination_deg: 0.05, argp_deg: 1", "mission.argp_deg",
       "unknown key"},
      {"  - {name: off, enabled: false}\nfly: each", "fly: raw", "fly",
       "must name one of the configurations or be 'each'"},
      {"fly: each", "fly: off", "configurations[1]",
       "only `fly: each` lets a configuration fly without FDI"},
      {"name: off,", "name: each,", "fly", "'each' is ambiguous"},
      {"scenario: orbit_insertion", "scenario: paper_no_fault", "mission",
       "no closed-loop orbit guidance"},
      {"types: [stuck]", "types: [stuck, wobble]", "faults.types[1]",
       "must be one of step, ramp, stuck"},
      {"inclination_deg: 0.05", "inclination_deg: 0.05, plane_angle_deg: 0",
       "mission.plane_angle_deg", "must be in (0, "},
      {"inclination_deg: 0.05", "inclination_deg: 0.05, plane_angle_deg: 181",
       "mission.plane_angle_deg", "must be in (0, "},
      {"inclination_deg: 0.05", "inclination_deg: 0.05, plane_angle_deg: wide",
       "mission.plane_angle_deg", "number"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.to);
    try {
      ParseCampaign(Replace(kCampaign, c.from, c.to), "mission_test.yaml");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "mission_test.yaml") << e.what();
      EXPECT_GT(e.line(), 0) << e.what();
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_NE(e.rule().find(c.rule), std::string::npos) << e.rule();
    }
  }
  const Campaign c = ParseCampaign(kCampaign, "mission_test.yaml");
  EXPECT_TRUE(c.fly_each);
  EXPECT_TRUE(c.Flies(0) && c.Flies(1));
  EXPECT_FALSE(c.configs[1].scenarios[0].fdi_gyro.enabled ||
               c.configs[1].scenarios[0].fdi_accel.enabled);
  EXPECT_DOUBLE_EQ(c.mission.perigee_alt_m, 5000.0);
  EXPECT_NEAR(c.mission.inclination_rad, 0.05 * M_PI / 180.0, 1e-15);
  EXPECT_FALSE(c.mission.plane_angle_rad.has_value());  // optional: not checked
  const Campaign with_plane = ParseCampaign(
      Replace(kCampaign, "inclination_deg: 0.05", "inclination_deg: 0.05, plane_angle_deg: 0.02"),
      "mission_test.yaml");
  ASSERT_TRUE(with_plane.mission.plane_angle_rad.has_value());
  EXPECT_NEAR(*with_plane.mission.plane_angle_rad, 0.02 * M_PI / 180.0, 1e-15);
  // A campaign without `mission` has no mission columns.
  const Campaign plain = ParseCampaign(
      Replace(kCampaign, "mission: {perigee_alt_km: 5, apogee_alt_km: 5, inclination_deg: 0.05}\n",
              ""),
      "mission_test.yaml");
  EXPECT_EQ(rocketsim::montecarlo::CampaignRunsHeader(plain).find("mission_success"),
            std::string::npos);
}

TEST(CampaignMission, SuccessIsEveryErrorWithinItsToleranceAfterTheThrustEnded) {
  CampaignMission m;
  m.enabled = true;
  m.perigee_alt_m = 5000.0;
  m.apogee_alt_m = 4000.0;
  m.inclination_rad = 1e-3;
  Insertion ins;
  ins.reached = true;
  ins.status = "reached";
  ins.perigee_err_m = -5000.0;  // at the tolerance: inside
  ins.apogee_err_m = 4000.0;
  ins.inclination_err_rad = -1e-3;
  ins.plane_angle_rad = 0.5;  // no plane tolerance: not checked
  EXPECT_TRUE(MissionSuccess(m, ins));
  Insertion out = ins;
  out.perigee_err_m = -5000.5;
  EXPECT_FALSE(MissionSuccess(m, out));
  out = ins;
  out.apogee_err_m = HUGE_VAL;  // unbound
  EXPECT_FALSE(MissionSuccess(m, out));
  out = ins;
  out.inclination_err_rad = 1.1e-3;
  EXPECT_FALSE(MissionSuccess(m, out));
  out = ins;
  out.reached = false;  // the thrust never ended within the flight
  EXPECT_FALSE(MissionSuccess(m, out));
  // A run whose guidance did not reach its target fails, whatever its errors.
  for (const char* status : {"propellant_exhausted", "target_unreachable", "not_inserted"}) {
    out = ins;
    out.status = status;
    EXPECT_FALSE(MissionSuccess(m, out)) << status;
  }
  // With a plane tolerance: the plane angle within it (at it: inside), whatever the
  // inclination error (a plane turned about the position at the northern-most point).
  m.plane_angle_rad = 2e-3;
  out = ins;
  out.plane_angle_rad = 2e-3;
  EXPECT_TRUE(MissionSuccess(m, out));
  out.plane_angle_rad = 2.1e-3;
  out.inclination_err_rad = 0.0;
  EXPECT_FALSE(MissionSuccess(m, out));
}

TEST(CampaignMission, FaultFreeConfigurationsFlyTheSameOrbit) {
  // No fault: neither configuration decides anything, so both fly the same flight.
  const Campaign c = ParseCampaign(Replace(kCampaign, "probability: 1.0", "probability: 0.0"),
                                   "mission_test.yaml");
  const auto rows = Rows(c, rocketsim::montecarlo::FlyCampaignRun(c, 0));
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& r : rows) {
    SCOPED_TRACE(r.at("config"));
    EXPECT_EQ(r.at("flown"), "1");
    EXPECT_EQ(r.at("status"), "ok");
    EXPECT_EQ(r.at("inserted"), "1");
    EXPECT_EQ(r.at("insertion_by"), "guidance");
    EXPECT_EQ(r.at("orbit_status"), "reached");
    EXPECT_EQ(r.at("mission_success"), "1");
    EXPECT_EQ(r.at("fa_samples"), "0");
  }
  for (const char* k : {"perigee_err_m", "apogee_err_m", "inclination_err_deg", "plane_angle_deg",
                        "raan_err_deg", "margin_dv_m_s", "nav_error_end_m"}) {
    EXPECT_EQ(rows[0].at(k), rows[1].at(k)) << k;
  }
  EXPECT_EQ(rows[1].at("samples"), "0");  // FDI off: no decision samples
}

TEST(CampaignMission, StuckAccelerometerEndsTheMissionWithoutFdiNotWithIt) {
  const Campaign c = ParseCampaign(kCampaign, "mission_test.yaml");
  const auto rows = Rows(c, rocketsim::montecarlo::FlyCampaignRun(c, 0));
  ASSERT_EQ(rows.size(), 2u);
  const auto& ls = rows[0];
  const auto& off = rows[1];
  ASSERT_EQ(ls.at("config"), "ls");
  EXPECT_EQ(ls.at("fault_type"), "stuck");
  EXPECT_EQ(ls.at("fault_size"), "");
  EXPECT_EQ(ls.at("detected"), "1");
  EXPECT_EQ(ls.at("isolation_correct"), "1");
  EXPECT_LT(std::stod(ls.at("delay_s")), 0.1);
  EXPECT_EQ(ls.at("mission_success"), "1");
  EXPECT_LT(std::fabs(std::stod(ls.at("perigee_err_m"))), 5000.0);
  EXPECT_EQ(off.at("detected"), "0");
  EXPECT_EQ(off.at("mission_success"), "0");
  // The navigation without FDI carries the stuck output's error: far larger than with it.
  EXPECT_GT(std::stod(off.at("nav_error_end_m")), 10.0 * std::stod(ls.at("nav_error_end_m")));
}

// fly: NAME with mission: the flown row carries the insertion, a monitor's row empty cells;
// the summary's mission figures are the flown configuration's, counted from runs.csv.
TEST(CampaignMission, OneFlyingConfigurationIsScoredAndItsMonitorsAreNot) {
  const std::string text =
      Replace(Replace(Replace(kCampaign, "  - {name: off, enabled: false}\nfly: each",
                              "  - {name: raw, decide: raw}\nfly: ls"),
                      "probability: 1.0", "probability: 0.0"),
              "inclination_deg: 0.05", "inclination_deg: 0.05, plane_angle_deg: 0.05");
  const Campaign c = ParseCampaign(text, "mission_test.yaml", 1);
  const std::string rows = rocketsim::montecarlo::FlyCampaignRun(c, 0);
  const auto r = Rows(c, rows);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].at("flown"), "1");
  EXPECT_EQ(r[0].at("mission_success"), "1");
  EXPECT_EQ(r[1].at("flown"), "0");
  EXPECT_EQ(r[0].at("orbit_status"), "reached");
  for (const char* k : {"inserted", "insertion_by", "orbit_status", "perigee_err_m",
                        "plane_angle_deg", "raan_err_deg", "mission_success"})
    EXPECT_EQ(r[1].at(k), "") << k;
  const std::string path =
      (std::filesystem::path(::testing::TempDir()) / "mission_runs.csv").string();
  std::ofstream(path) << rocketsim::montecarlo::CampaignRunsHeader(c) << "\n" << rows;
  const auto report = rocketsim::montecarlo::SummarizeCampaign(c, path);
  const nlohmann::json sum = rocketsim::montecarlo::ReportJson(report);
  EXPECT_EQ(sum["fly"], "ls");
  EXPECT_DOUBLE_EQ(sum["mission_tolerances"]["perigee_alt_m"].get<double>(), 5000.0);
  const auto& ls = sum["configurations"][0];
  EXPECT_EQ(ls["mission"]["success"]["k"], 1);
  EXPECT_EQ(ls["mission"]["success_fault_free_runs"]["n"], 1);
  EXPECT_EQ(ls["mission"]["insertion_errors"]["perigee_alt_m"]["n"], 1);
  EXPECT_NEAR(ls["mission"]["insertion_errors"]["perigee_alt_m"]["max_abs"].get<double>(),
              std::fabs(std::stod(r[0].at("perigee_err_m"))), 1e-9);
  EXPECT_DOUBLE_EQ(sum["mission_tolerances"]["plane_angle_deg"].get<double>(), 0.05);
  EXPECT_EQ(ls["mission"]["orbit_status"], (nlohmann::json{{"reached", 1},
                                                           {"propellant_exhausted", 0},
                                                           {"target_unreachable", 0},
                                                           {"not_inserted", 0}}));
  EXPECT_NEAR(ls["mission"]["insertion_errors"]["plane_angle_deg"]["max_abs"].get<double>(),
              std::stod(r[0].at("plane_angle_deg")), 1e-12);
  EXPECT_TRUE(sum["configurations"][1]["mission"].is_null());
  const std::string table = rocketsim::montecarlo::CampaignTable(report);
  EXPECT_NE(table.find("mission outcome"), std::string::npos) << table;
  // summary.json reads back to the same report.
  const auto again = rocketsim::montecarlo::ReportFromJson(nlohmann::json::parse(sum.dump()));
  EXPECT_EQ(rocketsim::montecarlo::ReportJson(again), sum);
  EXPECT_EQ(rocketsim::montecarlo::CampaignTable(again), table);
  std::filesystem::remove(path);
}

}  // namespace
