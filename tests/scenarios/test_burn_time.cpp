// One burn time for the loaders and the warnings (dynamics::BurnDuration, PropellantUsed): a
// burn lasts until its propellant is used or its thrust table ends, whichever is first, and
// the two functions invert each other; the staging check and the burn warning use it.
#include <gtest/gtest.h>

#include <string>

#include "dynamics/vehicle.h"
#include "scenarios/loader.h"
#include "scenarios/warnings.h"

namespace rocketsim {
namespace {

dynamics::EngineParams TableEngine(double isp_s, double mass_flow_kg_s) {
  dynamics::EngineParams e;
  e.mode = dynamics::EngineParams::ThrustMode::Table;
  e.thrust_vac_table.emplace(std::vector<double>{0.0, 10.0, 20.0},
                             std::vector<double>{1000.0, 3000.0, 2000.0});
  e.isp_vac_s = isp_s;
  e.mass_flow_kg_s = mass_flow_kg_s;
  return e;
}

TEST(BurnTime, ConstantFlowRunsUntilThePropellantIsUsed) {
  dynamics::EngineParams e;
  e.thrust_vac_N = 2000.0;
  e.isp_vac_s = 200.0;
  const double mdot = 2000.0 / (200.0 * dynamics::kG0);
  EXPECT_DOUBLE_EQ(dynamics::BurnDuration(e, 50.0), 50.0 / mdot);
  EXPECT_DOUBLE_EQ(dynamics::PropellantUsed(e, 50.0 / mdot), 50.0);
  EXPECT_EQ(dynamics::BurnDuration(e, 0.0), 0.0);
  // A constant mass flow with a thrust table: the table's end ends the burn.
  const dynamics::EngineParams t = TableEngine(0.0, 2.0);
  EXPECT_DOUBLE_EQ(dynamics::BurnDuration(t, 30.0), 15.0);
  EXPECT_DOUBLE_EQ(dynamics::BurnDuration(t, 100.0), 20.0);
}

TEST(BurnTime, TableWithIspInvertsThePropellantUse) {
  const dynamics::EngineParams e = TableEngine(250.0, 0.0);
  const double total = dynamics::PropellantUsed(e, 20.0);
  // Exact trapezoids: 10 s at (1000 + 3000) / 2 N and 10 s at 2500 N, over Isp g0.
  EXPECT_NEAR(total, (20000.0 + 25000.0) / (250.0 * dynamics::kG0), 1e-12);
  for (const double f : {0.01, 0.2, 0.5, 0.7, 0.999}) {
    const double t = dynamics::BurnDuration(e, f * total);
    EXPECT_GT(t, 0.0);
    EXPECT_LT(t, 20.0);
    EXPECT_NEAR(dynamics::PropellantUsed(e, t), f * total, 1e-9 * total) << f;
  }
  EXPECT_DOUBLE_EQ(dynamics::BurnDuration(e, 2.0 * total), 20.0);
}

TEST(BurnTime, TheWarningStopsAtTheThrustTablesEnd) {
  // 1000 kg of propellant, of which the table's 20 s use about 18 kg: the burn (and the
  // warning's burnout) ends with the table, at 20 s.
  const std::string doc =
      "name: t\nduration_s: 5\ninitial: {lat_deg: 0, lon_deg: 0, alt_m: 0}\n"
      "vehicle:\n  stages:\n    - dry: {mass_kg: 100, cg_m: [0, 0, 0], inertia_kg_m2: {xx: 10, "
      "yy: 100, zz: 100}}\n      propellant: {mass_kg: 1000, cg_full_m: [0, 0, 0]}\n"
      "      engine:\n        thrust_table: {time_s: [0, 10, 20], thrust_vac_N: [30000, 30000, "
      "30000]}\n        isp_vac_s: 250\n        gimbal_point_m: [0, 0, 0]\n"
      "        ignition: {time_s: 0}\n";
  const flight::Scenario s = scenarios::LoadScenario(doc, "t.yaml");
  bool found = false;
  for (const auto& w : scenarios::ScenarioWarnings(s)) {
    if (w.key != "vehicle.stages[0]") continue;
    found = true;
    EXPECT_NE(w.message.find("burns until about 20.0 s"), std::string::npos) << w.message;
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace rocketsim
