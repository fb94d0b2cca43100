// Strap-on booster groups (parallel staging), checked against closed-form answers: the mass
// properties of boosters placed around the core, and the vacuum rocket equation of a core
// and its boosters burning together, the boosters dropped at burnout, the core burning on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analytic_support.h"
#include "dynamics/dispersions.h"
#include "dynamics/mass_properties.h"
#include "dynamics/truth_simulation.h"
#include "dynamics/vehicle.h"

namespace rocketsim::dynamics {
namespace {

using test::Diag;

StageParams DryStage(const std::string& name, double m, const Vec3& cg, const Mat3& J) {
  StageParams s;
  s.name = name;
  s.dry.mass_kg = m;
  s.dry.cg_m = cg;
  s.dry.inertia_kg_m2 = J;
  return s;
}

BoosterGroup EquallySpaced(int n, double cant_rad = 0.0) {
  BoosterGroup g;
  for (int k = 0; k < n; ++k) g.roll_positions_rad.push_back(2.0 * kPi * k / n);
  g.cant_rad = cant_rad;
  return g;
}

// Core: 10 t at x = 10 m, J = diag(2e4, 3e5, 3e5). One booster: 2 t at (6, 0, 2) m with its
// own J = diag(1e3, 2e4, 2.2e4) (deliberately not axisymmetric, so the turning shows).
VehicleParams CoreAndBoosters(int n_boosters) {
  VehicleParams v;
  StageParams b = DryStage("boosters", 2000.0, Vec3(6.0, 0.0, 2.0), Diag(1e3, 2e4, 2.2e4));
  b.boosters = EquallySpaced(n_boosters);
  v.stages = {b, DryStage("core", 10000.0, Vec3(10.0, 0.0, 0.0), Diag(2e4, 3e5, 3e5))};
  return v;
}

TEST(Boosters, FourBoostersMassPropertiesMatchTheHandSum) {
  const VehicleParams v = CoreAndBoosters(4);
  const double prop[2] = {0.0, 0.0};
  const bool attached[2] = {true, true};
  const MassProperties mp = ComputeMassProperties(v, prop, attached);
  // Mass and CG: 10 t + 4 x 2 t; the boosters' CGs average onto the axis at x = 6.
  const double M = 18000.0, X = (10000.0 * 10.0 + 8000.0 * 6.0) / M;
  EXPECT_DOUBLE_EQ(mp.mass_kg, M);
  EXPECT_NEAR(mp.cg_m.x(), X, 1e-12);
  EXPECT_NEAR(mp.cg_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(mp.cg_m.z(), 0.0, 1e-12);
  // Inertia about the total CG, by hand. Own inertias: the boosters at 0, 90, 180, 270 deg
  // turn diag(a, b, c) into diag(a, b, c), diag(a, c, b), ...: the sum is diag(4a, 2(b+c),
  // 2(b+c)). Parallel axis: each booster sits 2 m off the axis (y^2 + z^2 = 4; over the four,
  // sum y^2 = sum z^2 = 8) and dx_b = 6 - X along the axis; the core dx_c = 10 - X.
  const double dxb = 6.0 - X, dxc = 10.0 - X;
  const double Ixx = 2e4 + 4 * 1e3 + 2000.0 * 4 * 4.0;
  const double Iyy = 3e5 + 10000.0 * dxc * dxc + 2 * (2e4 + 2.2e4) + 2000.0 * (4 * dxb * dxb + 8.0);
  EXPECT_NEAR(mp.inertia_kg_m2(0, 0), Ixx, 1e-9 * Ixx);
  EXPECT_NEAR(mp.inertia_kg_m2(1, 1), Iyy, 1e-9 * Iyy);
  EXPECT_NEAR(mp.inertia_kg_m2(2, 2), Iyy, 1e-9 * Iyy);  // four boosters: axisymmetric
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i != j) EXPECT_NEAR(mp.inertia_kg_m2(i, j), 0.0, 1e-9 * Iyy) << i << j;
    }
  }
}

TEST(Boosters, TwoBoostersInThePitchPlaneAreNotAxisymmetric) {
  // Boosters at 0 and 180 deg lie on the body z axis (z = +-2 m): their offsets add m z^2 to
  // Iyy (and Ixx) but nothing to Izz, and a half turn keeps their own diag(a, b, c), so
  // Iyy - Izz = 2 * 2000 kg * 4 m^2 + 2 (b - c).
  const VehicleParams v = CoreAndBoosters(2);
  const double prop[2] = {0.0, 0.0};
  const bool attached[2] = {true, true};
  const MassProperties mp = ComputeMassProperties(v, prop, attached);
  EXPECT_NEAR(mp.inertia_kg_m2(1, 1) - mp.inertia_kg_m2(2, 2), 2 * 2000.0 * 4.0 + 2 * (2e4 - 2.2e4),
              1e-6);
  // Without the boosters (separated) only the core is left, about its own CG.
  const bool core_only[2] = {false, true};
  const MassProperties c = ComputeMassProperties(v, prop, core_only);
  EXPECT_DOUBLE_EQ(c.mass_kg, 10000.0);
  EXPECT_NEAR((c.inertia_kg_m2 - Diag(2e4, 3e5, 3e5)).norm(), 0.0, 1e-9);
}

// --- Vacuum rocket equation with a booster group ---------------------------------------------
// Free space (no gravitation, no air, non-rotating Earth). Core: 2 t dry, 8 t propellant,
// 150 kN at Isp 320 s. Two boosters at +-z (2 m off the axis), each 500 kg dry, 3 t
// propellant, 100 kN at Isp 270 s, nozzles canted 5 deg toward the axis, dropped at burnout.
// Every mass centre is symmetric about the axis, so the thrust lines' moments cancel and the
// flight is a straight line. Expected: while all burn, the axial thrust is
// F_c + 2 F_b cos(cant) and the mass flow mdot_c + 2 mdot_b, both constant, so
// dv1 = (F_ax / mdot) ln(m0 / m1); after the boosters go, dv2 = Isp_c g0 ln(m2 / m_dry_core).
struct BoosterRocket {
  TruthParams p;
  double core_dry = 2000.0, core_prop = 8000.0, core_F = 1.5e5, core_isp = 320.0;
  double b_dry = 500.0, b_prop = 3000.0, b_F = 1e5, b_isp = 270.0, cant = 5.0 * kDegToRad;
};

BoosterRocket BoosterRocketCase() {
  BoosterRocket c;
  c.p = test::FreeSpace();
  c.p.initial.euler = {20.0 * kDegToRad, 35.0 * kDegToRad, -15.0 * kDegToRad};
  StageParams b = DryStage("boosters", c.b_dry, Vec3(4.0, 0, 2.0), Diag(200, 4000, 4000));
  b.propellant_mass_kg = c.b_prop;
  b.propellant_cg_full_m = b.propellant_cg_empty_m = Vec3(4.0, 0, 2.0);
  b.propellant_inertia_full_kg_m2 = Diag(300, 6000, 6000);
  EngineParams& be = b.engine.emplace();
  be.thrust_vac_N = c.b_F;
  be.isp_vac_s = c.b_isp;
  be.gimbal_point_m = Vec3(0.0, 0, 2.0);
  b.boosters = EquallySpaced(2, c.cant);
  b.separation = StageParams::Separation::AtBurnout;
  b.separation_time_s = 0.0;
  StageParams core = DryStage("core", c.core_dry, Vec3(6.0, 0, 0), Diag(1000, 30000, 30000));
  core.propellant_mass_kg = c.core_prop;
  core.propellant_cg_full_m = Vec3(5.0, 0, 0);
  core.propellant_cg_empty_m = Vec3(3.0, 0, 0);
  core.propellant_inertia_full_kg_m2 = Diag(2000, 20000, 20000);
  EngineParams& ce = core.engine.emplace();
  ce.thrust_vac_N = c.core_F;
  ce.isp_vac_s = c.core_isp;
  ce.gimbal_point_m = Vec3(0.0, 0, 0);
  c.p.vehicle.stages = {b, core};
  test::TightenTolerances(&c.p, 100.0);
  return c;
}

TEST(Boosters, VacuumRocketEquationWithABoosterGroup) {
  const BoosterRocket c = BoosterRocketCase();
  TruthSimulation sim(c.p);
  ModelOutputs o0;
  sim.Outputs(&o0);
  const Vec3 v0 = o0.v_IB_I;
  const Vec3 x0 = o0.q_IB * Vec3::UnitX();
  const double mdot_b = c.b_F / (c.b_isp * kG0), mdot_c = c.core_F / (c.core_isp * kG0);
  const double m0 = c.core_dry + c.core_prop + 2 * (c.b_dry + c.b_prop);
  EXPECT_NEAR(o0.mass.mass_kg, m0, 1e-9);
  EXPECT_NEAR(o0.thrust.thrust_N, c.core_F + 2 * c.b_F, 1e-6);
  EXPECT_NEAR(o0.thrust.force_B_N.x(), c.core_F + 2 * c.b_F * std::cos(c.cant), 1e-6);
  EXPECT_NEAR(o0.thrust.force_B_N.tail<2>().norm(), 0.0, 1e-6);  // the cants cancel
  EXPECT_NEAR(o0.gimballed_thrust_N, c.core_F, 1e-9);            // boosters do not gimbal

  std::vector<SimEvent> events;
  const double t_b = c.b_prop / mdot_b, t_c = c.core_prop / mdot_c;
  for (int k = 1; k <= 2000; ++k) sim.Advance(0.1 * k, Command{}, &events);  // to 200 s
  ASSERT_EQ(events.size(), 5u);
  EXPECT_EQ(events[0].type + events[0].detail, "ignitionboosters");
  EXPECT_EQ(events[1].type + events[1].detail, "ignitioncore");
  EXPECT_EQ(events[2].type + events[2].detail, "burnoutboosters");
  EXPECT_NEAR(events[2].t_s, t_b, 1e-6);
  EXPECT_EQ(events[3].type + events[3].detail, "separationboosters");
  EXPECT_NEAR(events[3].t_s, t_b, 1e-6);
  EXPECT_EQ(events[4].type + events[4].detail, "burnoutcore");
  EXPECT_NEAR(events[4].t_s, t_c, 1e-6);

  ModelOutputs o;
  sim.Outputs(&o);
  EXPECT_NEAR(o.mass.mass_kg, c.core_dry, 1e-5);
  const double m1 = m0 - (mdot_c + 2 * mdot_b) * t_b;  // at booster burnout
  const double m2 = m1 - 2 * c.b_dry;                  // boosters dropped
  const double c1 = (c.core_F + 2 * c.b_F * std::cos(c.cant)) / (mdot_c + 2 * mdot_b);
  const double dv_exact = c1 * std::log(m0 / m1) + c.core_isp * kG0 * std::log(m2 / c.core_dry);
  const Vec3 dv = o.v_IB_I - v0;
  std::printf("  boosters: dv %.6f m/s (exact %.6f), rel err %.2e, transverse %.2e, |w| %.2e\n",
              dv.norm(), dv_exact, dv.norm() / dv_exact - 1.0, dv.normalized().cross(x0).norm(),
              o.omega_IB_B.norm());
  // Integrator error at rel_tol 1e-10 is ~1e-10 relative (the single-stage rocket-equation
  // test); 1e-8 leaves margin. Forgetting the cant would be 1.5e-3 too fast, keeping the
  // boosters' dry mass 4 % too slow.
  EXPECT_NEAR(dv.norm() / dv_exact - 1.0, 0.0, 1e-8);
  EXPECT_LT(dv.normalized().cross(x0).norm(), 1e-9);
  EXPECT_LT(o.omega_IB_B.norm(), 1e-12);
}

TEST(Boosters, AnUnbalancedGroupTurnsTheVehicle) {
  // Boosters at 0 and 120 deg push the CG off the axis and their thrust lines leave a net
  // moment, so the vehicle must pick up a rate (a check that each booster's own line is used).
  BoosterRocket c = BoosterRocketCase();
  c.p.vehicle.stages[0].boosters->roll_positions_rad = {0.0, 120.0 * kDegToRad};
  TruthSimulation sim(c.p);
  std::vector<SimEvent> events;
  sim.Advance(1.0, Command{}, &events);
  ModelOutputs o;
  sim.Outputs(&o);
  EXPECT_GT(o.omega_IB_B.norm(), 1e-4);
}

TEST(Boosters, InertiaRateOfABurningGroupMatchesACentralDifference) {
  // Core and three boosters (not axisymmetric in the products), both burning: the analytic
  // rate of the total inertia about the moving CG against a central difference of
  // ComputeMassProperties along the same propellant rates (per booster for the group).
  BoosterRocket c = BoosterRocketCase();
  VehicleParams& v = c.p.vehicle;
  v.stages[0].boosters->roll_positions_rad = {0.0, 100.0 * kDegToRad, 230.0 * kDegToRad};
  // A booster whose propellant CG drifts sideways and whose grain is not axisymmetric, so
  // that turning each booster's derivatives to its place matters.
  v.stages[0].propellant_cg_empty_m = Vec3(5.0, 0.4, 2.5);
  v.stages[0].propellant_inertia_full_kg_m2 = Diag(300, 6000, 9000);
  const bool attached[2] = {true, true};
  const double prop[2] = {1800.0, 5000.0};
  const double rate[2] = {-37.0, -48.0};
  const MassProperties mp = ComputeMassProperties(v, prop, attached);
  const Mat3 analytic = InertiaRate(v, prop, rate, attached, mp);
  const double h = 1e-2;  // s: the state moves by < 0.5 kg
  const double plus[2] = {prop[0] + h * rate[0], prop[1] + h * rate[1]};
  const double minus[2] = {prop[0] - h * rate[0], prop[1] - h * rate[1]};
  const Mat3 numeric = (ComputeMassProperties(v, plus, attached).inertia_kg_m2 -
                        ComputeMassProperties(v, minus, attached).inertia_kg_m2) /
                       (2 * h);
  // The mass properties are quadratic-over-linear in the propellant: the central difference's
  // error is O(h^2) ~ 1e-7 of the rate; 1e-6 of the largest entry leaves margin, and a booster
  // element left unturned would be off by tens of percent.
  EXPECT_LT((analytic - numeric).norm(), 1e-6 * numeric.cwiseAbs().maxCoeff())
      << "analytic\n"
      << analytic << "\nnumeric\n"
      << numeric;
  EXPECT_GT(std::fabs(numeric(1, 2)), 1.0);  // the products do change: the test has teeth
}

TEST(Boosters, DispersionsMoveAGroupAlongTheAxisAndScaleEveryAeroForm) {
  VehicleParams v = CoreAndBoosters(2);
  AeroParams inc;
  inc.CL = Table2D({0.0}, {0.0}, Eigen::MatrixXd::Constant(1, 1, 0.5));
  inc.tables_3d.CA = Table3D({0.0, 1.0}, {0.0}, {0.0}, {0.2, 0.4});
  v.stages[0].aero_increment = inc;
  Dispersions d;
  d.cg_offset_m = Vec3(0.1, 0.2, -0.3);
  d.aero_axial_scale = 0.1;
  d.aero_normal_scale = -0.2;
  const VehicleParams w = ApplyDispersions(v, d);
  // The core moves by the whole offset; the group's data (one booster, turned to each
  // booster's place) along the axis only, so both boosters move alike.
  EXPECT_NEAR((w.stages[1].dry.cg_m - v.stages[1].dry.cg_m - d.cg_offset_m).norm(), 0.0, 1e-15);
  EXPECT_NEAR((w.stages[0].dry.cg_m - v.stages[0].dry.cg_m - Vec3(0.1, 0, 0)).norm(), 0.0, 1e-15);
  const AeroParams& a = *w.stages[0].aero_increment;
  EXPECT_NEAR((*a.CL)(0.0, 0.0), 0.5 * 0.8, 1e-15);
  EXPECT_NEAR((*a.tables_3d.CA)(1.0, 0.0, 0.0), 0.4 * 1.1, 1e-15);
}

}  // namespace
}  // namespace rocketsim::dynamics
