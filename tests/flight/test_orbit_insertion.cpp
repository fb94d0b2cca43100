// The shipped orbit_insertion scenario end to end (truth dynamics with J2, atmosphere, wind,
// staging; the upper stage in closed-loop guidance): the insertion errors against the
// target, the commanded cut-off and its tail-off, the propellant margin, and the reach of
// the orbit with the analysis_base dispersions.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dynamics/orbit_elements.h"
#include "flight/closed_loop.h"
#include "flight/orbit_report.h"
#include "input/yaml_reader.h"
#include "scenarios/loader.h"

namespace {

using rocketsim::dynamics::kRadToDeg;
using rocketsim::dynamics::SimEvent;
using rocketsim::flight::ClosedLoop;
using rocketsim::flight::Insertion;
using rocketsim::flight::OrbitReport;
using rocketsim::flight::Scenario;
using rocketsim::scenarios::LoadScenarioFile;

struct Flight {
  Insertion ins;
  std::vector<SimEvent> events;
  double target_inclination_deg = 0.0;
  bool cutoff_commanded = false;
};

Flight Fly(const std::vector<std::string>& sets) {
  const Scenario s = LoadScenarioFile("orbit_insertion", sets);
  ClosedLoop loop(s);
  OrbitReport report(s);
  Flight f;
  std::vector<SimEvent> events;
  while (!loop.finished()) {
    loop.Step(&events);
    report.AfterTick(loop, events);
    f.events.insert(f.events.end(), events.begin(), events.end());
    events.clear();
  }
  f.ins = report.insertion();
  if (const auto* g = loop.orbit_guidance()) {
    f.target_inclination_deg = g->status().target_inclination_rad * kRadToDeg;
    f.cutoff_commanded = g->status().cutoff_commanded;
  }
  return f;
}

double EventTime(const Flight& f, const std::string& type, const std::string& detail) {
  for (const auto& e : f.events) {
    if (e.type == type && e.detail == detail) return e.t_s;
  }
  return NAN;
}

// On the true state the guidance's own errors remain: the point-mass prediction in a J2
// field, the linearised gravity term, the frozen steering of the last 4 s and the energy
// cut-off's one-tick prediction. Criterion: |perigee|, |apogee| errors under 1 km and the
// inclination within 0.01 deg of the plane flown (measured 2026-12-19: -91 m, +236 m,
// 0.0002 deg; 212 kg of propellant left, 128.6 m/s).
TEST(OrbitInsertion, OnTruthReachesTheTargetOrbit) {
  const Flight f = Fly({"navigation.feedback=truth", "duration_s=420"});
  ASSERT_TRUE(f.ins.reached);
  EXPECT_EQ(f.ins.by, "guidance");
  EXPECT_TRUE(f.cutoff_commanded);
  EXPECT_LT(std::fabs(f.ins.perigee_err_m), 1000.0);
  EXPECT_LT(std::fabs(f.ins.apogee_err_m), 1000.0);
  EXPECT_LT(std::fabs(f.ins.inclination_err_rad * kRadToDeg), 0.01);
  // The plane flown is the launch site's and azimuth's: between the site's latitude and 90.
  EXPECT_GT(f.target_inclination_deg, 20.0);
  EXPECT_LT(f.target_inclination_deg, 90.0);
  // The engine was cut off before its propellant ran out, with a usable margin.
  EXPECT_GT(f.ins.propellant_left_kg, 50.0);
  EXPECT_GT(f.ins.margin_dv_m_s, 20.0);
  // The cut-off event, then the burnout at the end of the 0.5 s tail-off (the burnout is
  // a scheduled event: exact to the integrator's time tolerance).
  const double t_cut = EventTime(f, "cutoff", "stage2");
  const double t_bo = EventTime(f, "burnout", "stage2");
  ASSERT_TRUE(std::isfinite(t_cut));
  ASSERT_TRUE(std::isfinite(t_bo));
  EXPECT_NEAR(t_bo - t_cut, 0.5, 1e-6);
  // The insertion is taken at the end of the tick holding the burnout.
  EXPECT_GE(f.ins.t_s, t_bo - 1e-9);
  EXPECT_LT(f.ins.t_s, t_bo + 0.01 + 1e-9);
  // After insertion the vehicle coasts in orbit.
  for (const auto& e : f.events) EXPECT_NE(e.type, "impact");
}

// On navigation (Table 1 sensor errors, the paper FDI) the navigated state's errors at the
// cut-off add to the guidance's own. Criterion: the same orbit within 3 km and 0.01 deg for
// the scenario's seed (100-seed spread: docs/guidance.md), and what the flight software
// believed at insertion within 3 km of the truth.
TEST(OrbitInsertion, OnNavigationReachesTheTargetOrbit) {
  const Flight f = Fly({"duration_s=420"});
  ASSERT_TRUE(f.ins.reached);
  ASSERT_TRUE(f.ins.has_navigation);
  EXPECT_EQ(f.ins.by, "guidance");
  EXPECT_LT(std::fabs(f.ins.perigee_err_m), 3000.0);
  EXPECT_LT(std::fabs(f.ins.apogee_err_m), 3000.0);
  EXPECT_LT(std::fabs(f.ins.inclination_err_rad * kRadToDeg), 0.01);
  EXPECT_LT(std::fabs(f.ins.navigation.perigee_alt_m - f.ins.truth.perigee_alt_m), 3000.0);
  EXPECT_GT(f.ins.margin_dv_m_s, 20.0);
}

// analysis_base's dispersions (thrust +1.5 %, Isp -0.5 %, dry mass +2 %, CG offset,
// aerodynamics 5-10 %) and the same with the performance-reducing signs: the vehicle still
// reaches the orbit by a commanded cut-off; the margin absorbs the loss. The 1.4 cm lateral
// CG offset holds the engine trimmed and the autopilot at a standing attitude error: the
// guidance steers the measured thrust, not the body axis (with the body axis steered it
// costs about 2 km in perigee and apogee: docs/verification/orbit_insertion.md).
TEST(OrbitInsertion, DispersedVehiclesStillReachTheOrbit) {
  const std::vector<std::string> base = {
      "duration_s=420", "dispersions.cg_offset_m=[0.05,0.01,-0.01]",
      "dispersions.aero_axial_scale=0.05", "dispersions.aero_normal_scale=-0.08",
      "dispersions.aero_moment_scale=0.10"};
  for (const auto& perf : std::vector<std::vector<std::string>>{
           {"dispersions.thrust_scale=0.015", "dispersions.isp_scale=-0.005",
            "dispersions.dry_mass_scale=0.02"},
           {"dispersions.thrust_scale=-0.015", "dispersions.isp_scale=-0.005",
            "dispersions.dry_mass_scale=0.02"}}) {
    std::vector<std::string> sets = base;
    sets.insert(sets.end(), perf.begin(), perf.end());
    const Flight f = Fly(sets);
    SCOPED_TRACE(perf[0]);
    ASSERT_TRUE(f.ins.reached);
    EXPECT_EQ(f.ins.by, "guidance");
    EXPECT_LT(std::fabs(f.ins.perigee_err_m), 2000.0);
    EXPECT_LT(std::fabs(f.ins.apogee_err_m), 2000.0);
    EXPECT_LT(std::fabs(f.ins.inclination_err_rad * kRadToDeg), 0.01);
    EXPECT_GT(f.ins.propellant_left_kg, 50.0);
  }
}

}  // namespace

namespace {

// The target as semi-major axis and eccentricity: the same perigee and apogee altitudes
// above the equatorial radius; mixing both forms, or a perigee below 80 km, is refused with
// the key.
TEST(OrbitInsertion, TargetAsSemiMajorAxisAndEccentricity) {
  const std::vector<std::string> ae = {
      "guidance.orbit.perigee_alt_km=null", "guidance.orbit.apogee_alt_km=null",
      "guidance.orbit.semi_major_axis_km=6728.137", "guidance.orbit.eccentricity=0.01"};
  const Scenario s = LoadScenarioFile("orbit_insertion", ae);
  const double a = 6728137.0, re = 6378137.0;
  EXPECT_NEAR(s.guidance.orbit->target.perigee_alt_m, a * 0.99 - re, 1e-6);
  EXPECT_NEAR(s.guidance.orbit->target.apogee_alt_m, a * 1.01 - re, 1e-6);
  struct Case {
    std::vector<std::string> sets;
    std::string key, rule;
  };
  const std::vector<Case> cases = {
      {{"guidance.orbit.apogee_alt_km=null", "guidance.orbit.semi_major_axis_km=6728.137",
        "guidance.orbit.eccentricity=0.01"},
       "guidance.orbit.perigee_alt_km",
       "give either"},
      {{ae[0], ae[1], ae[2], "guidance.orbit.eccentricity=0.05"},
       "guidance.orbit.eccentricity",
       "at least 80 km"},
      {{ae[0], ae[1], ae[2]}, "guidance.orbit.eccentricity", ""},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.key + " " + c.rule);
    try {
      LoadScenarioFile("orbit_insertion", c.sets);
      ADD_FAILURE() << "accepted";
    } catch (const rocketsim::input::InputError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_NE(e.rule().find(c.rule), std::string::npos) << e.rule();
    }
  }
}

}  // namespace
