// A table-driven vehicle against today's dry + propellant description, in flight: ascent_nominal's
// two stages given as two-row mass tables (their full and empty rows) fly through the same
// states where the two descriptions coincide (ignition, burnout) and differ where they must
// (mid-burn, the tank's inertia is not linear in the propellant used).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "dynamics/mass_properties.h"
#include "dynamics/truth_simulation.h"
#include "scenarios/loader.h"

namespace rocketsim::dynamics {
namespace {

MassTable FullAndEmpty(const StageParams& s) {
  MassTable t;
  for (const double used : {0.0, s.propellant_mass_kg}) {
    const MassElement e = StageMass(s, s.propellant_mass_kg - used);
    t.consumed_kg.push_back(used);
    t.mass_kg.push_back(e.mass_kg);
    t.cg_m.push_back(e.cg_m);
    t.inertia_cg_kg_m2.push_back(e.inertia_kg_m2);
  }
  return t;
}

struct Sample {
  double t_s;
  MassProperties mp;
};

// Flies the truth to 160 s (past the first burnout) and keeps the mass
// properties at 0, 75 s (mid-burn) and 148 s (stage 1 burnt out, still attached; stage 2
// not yet lit), and the events.
std::vector<Sample> Fly(const TruthParams& p, std::vector<SimEvent>* events) {
  TruthSimulation sim(p);
  std::vector<Sample> out;
  ModelOutputs o;
  for (int k = 0; k <= 1600; ++k) {
    if (k > 0) sim.Advance(0.1 * k, Command{}, events);
    if (k == 0 || k == 750 || k == 1480) {
      sim.Outputs(&o);
      out.push_back({o.t_s, o.mass});
    }
  }
  return out;
}

TEST(TableFlight, TwoRowTablesMatchAtIgnitionAndBurnoutAndDifferMidBurn) {
  // The vehicle and its staging, flown uncontrolled in free space (no air, no gravitation,
  // 500 km up) so that nothing but the propulsion and the mass properties acts.
  const auto s = scenarios::LoadScenarioFile("ascent_nominal");
  TruthParams point = s.truth;
  point.environment.atmosphere = false;
  point.environment.gravity.model = GravityParams::Model::None;
  point.initial.alt_m = 500e3;
  TruthParams table = point;
  for (auto& st : table.vehicle.stages) st.mass_table = FullAndEmpty(st);
  std::vector<SimEvent> ev_point, ev_table;
  const auto a = Fly(point, &ev_point), b = Fly(table, &ev_table);

  // Same events at the same times: the propellant, and so the burnout, follow the engine
  // alone (mass flow = thrust / (Isp g0)), whatever describes the mass properties.
  ASSERT_EQ(ev_point.size(), ev_table.size());
  for (std::size_t i = 0; i < ev_point.size(); ++i) {
    EXPECT_EQ(ev_point[i].type, ev_table[i].type);
    EXPECT_NEAR(ev_point[i].t_s, ev_table[i].t_s, 1e-9) << ev_point[i].type;
  }
  // Ignition (t = 0, full) and after burnout (148 s: empty stage 1, full stage 2): the rows
  // are the dry + propellant values there, so the mass properties agree to rounding.
  for (const std::size_t k : {std::size_t{0}, std::size_t{2}}) {
    EXPECT_NEAR(a[k].mp.mass_kg, b[k].mp.mass_kg, 1e-9 * a[k].mp.mass_kg) << a[k].t_s;
    EXPECT_NEAR((a[k].mp.cg_m - b[k].mp.cg_m).norm(), 0.0, 1e-9) << a[k].t_s;
    EXPECT_LT((a[k].mp.inertia_kg_m2 - b[k].mp.inertia_kg_m2).norm(),
              1e-9 * a[k].mp.inertia_kg_m2.norm())
        << a[k].t_s;
  }
  // Mid-burn (75 s, about half the stage-1 propellant used): the mass is linear in the
  // propellant used in both, so it agrees; the CG of the draining tank is not linear in it
  // (first moment over mass), nor is the inertia (parallel-axis terms), so a two-row table
  // must differ there. Criterion: |dIyy| / Iyy > 1 % and |dcg| > 0.1 m (observed -19 % and
  // +2.1 m: the point-mass tank's CG runs from 11 m to 3 m, the straight line cannot follow).
  const double dI = b[1].mp.inertia_kg_m2(1, 1) / a[1].mp.inertia_kg_m2(1, 1) - 1.0;
  const double dcg = b[1].mp.cg_m.x() - a[1].mp.cg_m.x();
  std::printf("  mid-burn (t = %.1f s, mass %.0f kg): Iyy table/point - 1 = %+.4f, cg_x %+.3f m\n",
              a[1].t_s, a[1].mp.mass_kg, dI, dcg);
  EXPECT_NEAR(a[1].mp.mass_kg, b[1].mp.mass_kg, 1e-6 * a[1].mp.mass_kg);
  EXPECT_GT(std::fabs(dI), 0.01);
  EXPECT_GT(std::fabs(dcg), 0.1);
}

}  // namespace
}  // namespace rocketsim::dynamics
