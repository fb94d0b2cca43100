// Mass properties from tables and the variable-mass rotational equations
// (docs/vehicle_data.md). The expected values are independent of the code under test:
// closed-form mass properties worked by hand, central finite differences, and the
// angular-momentum balance of a body-fixed control volume integrated by quadrature.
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
using test::FreeSpace;

// Integrator tolerances 100x below the defaults, as in test_analytic.cpp: the errors of the
// invariants below then scale with the tolerance and sit orders below the effects checked.
void Tighten100(TruthParams* p) { test::TightenTolerances(p, 100.0); }

// A table stage: rows given full to empty; consumed = mass drop so far.
StageParams TableStage(const std::vector<double>& mass, const std::vector<Vec3>& cg,
                       const std::vector<Mat3>& J) {
  StageParams s;
  s.name = "table";
  MassTable& t = s.mass_table.emplace();
  for (std::size_t i = 0; i < mass.size(); ++i) t.consumed_kg.push_back(mass[0] - mass[i]);
  t.mass_kg = mass;
  t.cg_m = cg;
  t.inertia_cg_kg_m2 = J;
  s.propellant_mass_kg = mass.front() - mass.back();
  return s;
}

EngineParams Engine(double thrust_N, double isp_s) {
  EngineParams e;
  e.thrust_vac_N = thrust_N;
  e.isp_vac_s = isp_s;
  e.gimbal_point_m = Vec3::Zero();
  return e;
}

// The by-hand stage of test_analytic.cpp's MassPropertiesOfTwoStagesByHand: 1000 kg dry at
// x = 2 with diag(100, 400, 400); 3000 kg propellant, CG from x = 4 (full) to 0 (empty),
// diag(600, 1200, 1200) full.
StageParams HandStage() {
  StageParams s;
  s.name = "hand";
  s.dry.mass_kg = 1000.0;
  s.dry.cg_m = Vec3(2, 0, 0);
  s.dry.inertia_kg_m2 = Diag(100, 400, 400);
  s.propellant_mass_kg = 3000.0;
  s.propellant_cg_full_m = Vec3(4, 0, 0);
  s.propellant_cg_empty_m = Vec3(0, 0, 0);
  s.propellant_inertia_full_kg_m2 = Diag(600, 1200, 1200);
  return s;
}

MassProperties Alone(const StageParams& s, double remaining_kg) {
  VehicleParams v;
  v.stages = {s};
  const bool attached[1] = {true};
  return ComputeMassProperties(v, &remaining_kg, attached);
}

// --- Table versus the dry + propellant description -----------------------------------------
TEST(MassTable, TwoRowTableOfTheDrainingStageMatchesAtFullAndEmptyAndDiffersMidBurn) {
  const StageParams drain = HandStage();
  // Rows worked by hand. Full: m = 4000, x_cg = (2000 + 12000) / 4000 = 3.5, offsets -1.5
  // (dry) and 0.5 (propellant): Iyy = 400 + 1200 + 1000 (2.25) + 3000 (0.25) = 4600, Ixx = 700.
  // Empty: the dry element alone.
  const StageParams table = TableStage({4000.0, 1000.0}, {Vec3(3.5, 0, 0), Vec3(2, 0, 0)},
                                       {Diag(700, 4600, 4600), Diag(100, 400, 400)});
  for (double p : {3000.0, 0.0}) {
    const MassProperties a = Alone(drain, p), b = Alone(table, p);
    EXPECT_NEAR(a.mass_kg, b.mass_kg, 1e-12 * a.mass_kg) << p;
    EXPECT_LT((a.cg_m - b.cg_m).norm(), 1e-14) << p;
    EXPECT_LT((a.inertia_kg_m2 - b.inertia_kg_m2).norm(), 1e-11 * a.inertia_kg_m2.norm()) << p;
  }
  // Half burnt (1500 kg left). Draining tank: propellant at x = 2 with 0.5 of its inertia, on
  // the dry CG: x_cg = 2, Ixx = 100 + 300 = 400, Iyy = 400 + 600 = 1000. The table interpolates
  // the rows linearly in consumed mass: x_cg = 2.75, Iyy = 2500, Ixx = 400. The mass is linear
  // in both; the CG is not (first moment / mass, with the first moment quadratic in m here)
  // nor the transverse inertia (parallel-axis terms m (x - x_cg)^2): 0.75 m and 1500 kg m^2
  // (150 %) apart. The axial inertia (no parallel-axis term on the axis) agrees.
  const MassProperties a = Alone(drain, 1500.0), b = Alone(table, 1500.0);
  EXPECT_NEAR(a.mass_kg, 2500.0, 1e-9);
  EXPECT_NEAR(b.mass_kg, 2500.0, 1e-9);
  EXPECT_NEAR(a.cg_m.x(), 2.0, 1e-12);
  EXPECT_NEAR(b.cg_m.x(), 2.75, 1e-12);
  EXPECT_NEAR(a.inertia_kg_m2(1, 1), 1000.0, 1e-9);
  EXPECT_NEAR(b.inertia_kg_m2(1, 1), 2500.0, 1e-9);
  EXPECT_NEAR(a.inertia_kg_m2(0, 0), 400.0, 1e-9);
  EXPECT_NEAR(b.inertia_kg_m2(0, 0), 400.0, 1e-9);
}

TEST(MassTable, FixedPropellantCgStillMakesTheTransverseInertiaNonLinear) {
  // Propellant CG fixed at x = 4 (full = empty), dry at x = 2 (d = 2 m apart). The two masses
  // give I_t(m) = 400 + 1200 m / P + mu(m) d^2 with the reduced mass mu = m_d m / (m_d + m):
  // mu(P) = 750, mu(P / 2) = 600. Half burnt: draining 400 + 600 + 2400 = 3400; the two-row
  // table (rows at full, 400 + 1200 + 3000 = 4600, and empty, 400) gives 2500, i.e.
  // d^2 (mu(P / 2) - mu(P) / 2) = 900 kg m^2 less. CG: (2000 + 6000) / 2500 = 3.2 against the
  // rows' mean (3.5 + 2) / 2 = 2.75.
  StageParams drain = HandStage();
  drain.propellant_cg_empty_m = drain.propellant_cg_full_m;
  const StageParams table = TableStage({4000.0, 1000.0}, {Vec3(3.5, 0, 0), Vec3(2, 0, 0)},
                                       {Diag(700, 4600, 4600), Diag(100, 400, 400)});
  EXPECT_LT((Alone(drain, 3000.0).inertia_kg_m2 - Diag(700, 4600, 4600)).norm(), 1e-9);
  const MassProperties a = Alone(drain, 1500.0), b = Alone(table, 1500.0);
  EXPECT_NEAR(a.inertia_kg_m2(1, 1), 3400.0, 1e-9);
  EXPECT_NEAR(a.inertia_kg_m2(1, 1) - b.inertia_kg_m2(1, 1), 900.0, 1e-9);
  EXPECT_NEAR(a.cg_m.x(), 3.2, 1e-12);
  EXPECT_NEAR(b.cg_m.x(), 2.75, 1e-12);
}

// --- Analytic derivatives against central differences --------------------------------------
// A table stage (3 segments, off-axis CG, products of inertia) under a draining stage.
VehicleParams TwoStageVehicle() {
  Mat3 J0, J1, J2, J3;
  J0 << 2000, -40, 15, -40, 9000, -25, 15, -25, 9400;
  J1 << 1600, -30, 10, -30, 7000, -20, 10, -20, 7300;
  J2 << 1000, -20, 8, -20, 4500, -12, 8, -12, 4700;
  J3 << 400, -10, 4, -10, 2500, -6, 4, -6, 2600;
  StageParams s1 = TableStage(
      {5000, 3800, 2200, 1000},
      {Vec3(3.0, 0.02, -0.01), Vec3(2.8, 0.03, -0.01), Vec3(2.4, 0.02, 0.0), Vec3(2.0, 0.01, 0.01)},
      {J0, J1, J2, J3});
  StageParams s2 = HandStage();
  s2.dry.cg_m = Vec3(8, 0.1, 0.05);
  s2.propellant_cg_full_m = Vec3(9, 0.05, 0);
  s2.propellant_cg_empty_m = Vec3(7, -0.05, 0.1);
  VehicleParams v;
  v.stages = {s1, s2};
  return v;
}

TEST(MassTable, InertiaRateMatchesCentralDifferenceOfTheMassProperties) {
  const VehicleParams v = TwoStageVehicle();
  const bool both[2] = {true, true};
  // Stage 1 inside its second segment (consumed 2000 of 4000), then stage 2 (1700 of 3000
  // left) alone burning, then both at once. The inertia about the total CG is smooth inside a
  // segment (a rational function of m); with h = 1 kg the central difference's truncation
  // error is h^2 |I'''| / 6 ~ 1e-7 kg m^2 (I''' ~ |I| / m^3 ~ 1e4 / 1e9) and its rounding
  // 1e-16 |I| / h ~ 1e-11, against rates of 1 to 10 kg m^2 per kg: bound 1e-6 relative.
  const double prop[2] = {2000.0, 1700.0};
  const double h = 1.0;
  const double rates[3][2] = {{1.0, 0.0}, {0.0, 1.0}, {-0.7, 2.0}};
  for (const auto& r : rates) {
    const MassProperties mp = ComputeMassProperties(v, prop, both);
    const Mat3 analytic = InertiaRate(v, prop, r, both, mp);
    const double plus[2] = {prop[0] + h * r[0], prop[1] + h * r[1]};
    const double minus[2] = {prop[0] - h * r[0], prop[1] - h * r[1]};
    const Mat3 fd = (ComputeMassProperties(v, plus, both).inertia_kg_m2 -
                     ComputeMassProperties(v, minus, both).inertia_kg_m2) /
                    (2.0 * h);
    std::printf("  J_dot rates (%g, %g): |analytic| %.4e, |analytic - central difference| %.2e\n",
                r[0], r[1], analytic.norm(), (analytic - fd).norm());
    ASSERT_GT(analytic.norm(), 1.0);
    EXPECT_LT((analytic - fd).norm(), 1e-6 * analytic.norm()) << analytic << "\n" << fd;
  }
  // The per-stage derivatives themselves (mass, CG, own inertia) for both forms.
  for (std::size_t i = 0; i < 2; ++i) {
    MassElement d;
    StageMass(v.stages[i], prop[i], &d);
    const MassElement ep = StageMass(v.stages[i], prop[i] + h),
                      em = StageMass(v.stages[i], prop[i] - h);
    EXPECT_NEAR(d.mass_kg, (ep.mass_kg - em.mass_kg) / (2 * h), 1e-9);
    EXPECT_LT((d.cg_m - (ep.cg_m - em.cg_m) / (2 * h)).norm(), 1e-9);
    EXPECT_LT((d.inertia_kg_m2 - (ep.inertia_kg_m2 - em.inertia_kg_m2) / (2 * h)).norm(),
              1e-6 * d.inertia_kg_m2.norm());
  }
  // A stage that is not burning contributes nothing, whatever its offset from the CG.
  const double none[2] = {0.0, 0.0};
  EXPECT_EQ(InertiaRate(v, prop, none, both, ComputeMassProperties(v, prop, both)), Mat3::Zero());
}

// --- A constant table flies exactly as the equivalent rigid body -------------------------
// Dry 1000 kg at x = 3 with J, 4000 kg of propellant as a point mass at the same CG: mass
// properties (m_d + m, x = 3, J) for every m, which a table with constant CG and inertia
// gives too. Vehicle A (dry + propellant) is flown with thrust, gimbal and roll commands
// through burnout into a coast; at every 0.1 s the right-hand side of vehicle B (the table)
// at A's state must equal A's to rounding (the table interpolates the mass instead of adding
// it: a few ulp), 1e-12 relative. (Comparing two separate flights would compare integration
// errors instead: the tumbling vehicle amplifies 1 ulp in the first step to the 1e-8
// tolerance level.) B flown on its own burns out at the same instant.
void ExpectSameFlight(VehicleParams::RotationalTerms terms) {
  const Mat3 J = (Mat3() << 500, -20, 10, -20, 8000, 5, 10, 5, 8200).finished();
  TruthParams a = FreeSpace();
  a.initial.omega_IB_B_rad_s = Vec3(0.3, -0.05, 0.02);
  a.vehicle.variable_mass_terms = terms;
  a.vehicle.tvc.max_roll_torque_Nm = 2000.0;
  StageParams s;
  s.name = "rigid";
  s.dry.mass_kg = 1000.0;
  s.dry.cg_m = Vec3(3, 0, 0);
  s.dry.inertia_kg_m2 = J;
  s.propellant_mass_kg = 4000.0;
  s.propellant_cg_full_m = s.propellant_cg_empty_m = Vec3(3, 0, 0);
  s.engine = Engine(4e5, 300.0);  // mdot 136 kg/s: burnout at 29.42 s
  s.engine->nozzle_exit_m = Vec3(-0.5, 0, 0);
  a.vehicle.stages = {s};
  TruthParams b = a;
  StageParams t =
      TableStage({5000, 3000, 1000}, {Vec3(3, 0, 0), Vec3(3, 0, 0), Vec3(3, 0, 0)}, {J, J, J});
  t.engine = s.engine;
  b.vehicle.stages = {t};
  TruthSimulation sa(a), sb(b);
  const RocketModel model_b(b.environment, b.vehicle);
  const int n = sa.model().state_size();
  std::vector<double> ya(static_cast<std::size_t>(n)), yb(static_cast<std::size_t>(n));
  std::vector<SimEvent> ea, eb;
  double worst = 0.0, largest_rate = 0.0;
  // Gimbal and roll commands reversed every 5 s, to 35 s: burnout, then a coast.
  for (int k = 1; k <= 350; ++k) {
    const double sign = (k / 50) % 2 ? -1.0 : 1.0;
    const Command cmd{0.004 * sign, -0.002 * sign, 200.0 * sign};
    sa.Advance(0.1 * k, cmd, &ea);
    sb.Advance(0.1 * k, cmd, &eb);
    sa.model().Derivatives(sa.t(), sa.state(), sa.discrete(), ya.data());
    model_b.Derivatives(sa.t(), sa.state(), sa.discrete(), yb.data());
    for (int i = 0; i < n; ++i) {
      worst = std::max(worst, std::fabs(ya[i] - yb[i]) / std::max(std::fabs(ya[i]), 1.0));
    }
    largest_rate = std::max(largest_rate, Vec3(ya[StateLayout::kTheta], ya[StateLayout::kTheta + 1],
                                               ya[StateLayout::kTheta + 2])
                                              .norm());
  }
  auto burnout = [](const std::vector<SimEvent>& ev) {
    for (const SimEvent& e : ev) {
      if (e.type == "burnout") return e.t_s;
    }
    return -1.0;
  };
  std::printf(
      "  constant table vs rigid body (%s): worst relative RHS difference %.2e (rates up to %.2f "
      "rad/s)\n",
      terms == VehicleParams::RotationalTerms::Full ? "full" : "rigid", worst, largest_rate);
  ASSERT_NEAR(burnout(ea), 4000.0 / (4e5 / (300.0 * kG0)), 1e-6);
  EXPECT_NEAR(burnout(ea), burnout(eb), 1e-9);
  ASSERT_GT(largest_rate, 0.3);
  EXPECT_LT(worst, 1e-12);
}

TEST(MassTable, ConstantCgAndInertiaTableFliesAsTheRigidBody) {
  ExpectSameFlight(VehicleParams::RotationalTerms::Rigid);
  ExpectSameFlight(VehicleParams::RotationalTerms::Full);
}

// --- Dispersions ----------------------------------------------------------------------------
TEST(MassTable, DryMassScaleAndCgOffsetDisperseATableAsTheDryAndPropellantStage) {
  // The by-hand table of the draining stage (full and empty rows) and the stage itself: the
  // dispersed table's rows must be the dispersed stage's mass properties at full and empty.
  const StageParams drain = HandStage();
  const StageParams table = TableStage({4000.0, 1000.0}, {Vec3(3.5, 0, 0), Vec3(2, 0, 0)},
                                       {Diag(700, 4600, 4600), Diag(100, 400, 400)});
  Dispersions d;
  d.dry_mass_scale = 0.08;
  d.cg_offset_m = Vec3(0.1, -0.02, 0.03);
  VehicleParams va, vb;
  va.stages = {drain};
  vb.stages = {table};
  const VehicleParams da = ApplyDispersions(va, d), db = ApplyDispersions(vb, d);
  EXPECT_EQ(db.stages[0].propellant_mass_kg, 3000.0);  // the engine burns the same propellant
  for (double p : {3000.0, 0.0}) {
    const MassProperties a = Alone(da.stages[0], p), b = Alone(db.stages[0], p);
    EXPECT_NEAR(a.mass_kg, b.mass_kg, 1e-9) << p;
    EXPECT_LT((a.cg_m - b.cg_m).norm(), 1e-12) << p;
    EXPECT_LT((a.inertia_kg_m2 - b.inertia_kg_m2).norm(), 1e-9) << p;
  }
  // The dispersion is real: 80 kg more at burnout.
  EXPECT_NEAR(Alone(db.stages[0], 0.0).mass_kg, 1080.0, 1e-9);
}

// --- Variable-mass rotation ------------------------------------------------------------------
// One table stage burning 4000 kg in 40.8 s (mdot 98.1 kg/s); every CG on the x axis and the
// thrust along x through the gimbal point (0, 0, 0): no external moment. The inertia shrinks
// strongly (Ixx 2000 -> 400).
StageParams BurningTable(const Mat3& J0, const Mat3& J1, const Mat3& J2) {
  StageParams s = TableStage({5000, 3000, 1000},
                             {Vec3(3.0, 0, 0), Vec3(2.6, 0, 0), Vec3(2.0, 0, 0)}, {J0, J1, J2});
  s.engine = Engine(1e5 * 3.0, 311.9);  // 300 kN: mdot = 98.08 kg/s
  return s;
}

TEST(VariableMass, PureRollSpinConservesIxxTimesRollRate) {
  // Axisymmetric rows, spin about x, nozzle on the axis: w x r_e = 0 (no jet damping) and
  // d(Ixx p)/dt = 0 under the full equations, so p(t) = p0 Ixx(0) / Ixx(t). The rigid form
  // keeps p constant instead, so Ixx p falls with Ixx: 1 - 400 / 2000 = 80 % by burnout.
  for (auto terms : {VehicleParams::RotationalTerms::Full, VehicleParams::RotationalTerms::Rigid}) {
    TruthParams p = FreeSpace();
    p.initial.omega_IB_B_rad_s = Vec3(2.0, 0, 0);
    p.vehicle.variable_mass_terms = terms;
    p.vehicle.stages = {
        BurningTable(Diag(2000, 9000, 9000), Diag(1200, 6000, 6000), Diag(400, 2500, 2500))};
    Tighten100(&p);
    TruthSimulation sim(p);
    std::vector<SimEvent> events;
    ModelOutputs o;
    sim.Outputs(&o);
    const double h0 = o.mass.inertia_kg_m2(0, 0) * o.omega_IB_B.x();
    double worst = 0.0;
    for (int k = 1; k <= 400; ++k) {  // to 40 s, just before burnout
      sim.Advance(0.1 * k, Command{}, &events);
      sim.Outputs(&o);
      worst = std::max(worst, std::fabs(o.mass.inertia_kg_m2(0, 0) * o.omega_IB_B.x() / h0 - 1.0));
    }
    const double ixx_end = o.mass.inertia_kg_m2(0, 0);
    std::printf("  roll spin (%s): Ixx %.1f -> %.1f, worst |Ixx p / (Ixx p)_0 - 1| %.2e\n",
                terms == VehicleParams::RotationalTerms::Full ? "full" : "rigid", 2000.0, ixx_end,
                worst);
    EXPECT_LT(o.omega_IB_B.tail<2>().norm(), 1e-12);
    if (terms == VehicleParams::RotationalTerms::Full) {
      // Integrator error (rel_tol 1e-10) on a rate growing fourfold: bound 1e-8.
      EXPECT_LT(worst, 1e-8);
      EXPECT_NEAR(o.omega_IB_B.x(), 2.0 * 2000.0 / ixx_end, 1e-8 * o.omega_IB_B.x());
    } else {
      EXPECT_NEAR(o.omega_IB_B.x(), 2.0, 1e-12);
      EXPECT_NEAR(worst, 1.0 - ixx_end / 2000.0, 1e-9);
      EXPECT_GT(worst, 0.5);
    }
  }
}

// Tumbling: general rates, products of inertia, nozzle exit 0.4 m behind the gimbal point.
// Angular momentum of the control volume about its CG, inertial axes H = R_IB J w, obeys
// dH/dt = -R_IB mdot r_e x (w x r_e) (no external moment). The right side is integrated by
// Simpson's rule on 0.01 s samples (error ~ T h^4 max|f''''| / 180 ~ 1e-9 of |H| for rates
// varying on a 1 s scale) and compared with H(t) - H(0): the full equations satisfy the
// balance to the integrator's tolerance; the rigid ones conserve R_IB J w about a shrinking
// inertia wrongly and miss it by tens of percent.
double TumblingBalanceError(VehicleParams::RotationalTerms terms, double* jet_part) {
  Mat3 J0, J1, J2;
  J0 << 2000, -60, 30, -60, 9000, -40, 30, -40, 9600;
  J1 << 1200, -40, 20, -40, 6000, -25, 20, -25, 6300;
  J2 << 400, -15, 8, -15, 2500, -10, 8, -10, 2700;
  TruthParams p = FreeSpace();
  p.initial.euler = {0.3, -0.2, 0.5};
  p.initial.omega_IB_B_rad_s = Vec3(1.0, 0.4, -0.3);
  p.vehicle.variable_mass_terms = terms;
  StageParams s = BurningTable(J0, J1, J2);
  s.engine->nozzle_exit_m = Vec3(-0.4, 0, 0);
  p.vehicle.stages = {s};
  Tighten100(&p);
  TruthSimulation sim(p);
  std::vector<SimEvent> events;
  const double mdot = s.engine->thrust_vac_N / (s.engine->isp_vac_s * kG0);
  auto sample = [&](Vec3* H, Vec3* jet) {
    ModelOutputs o;
    sim.Outputs(&o);
    const Vec3 w = o.omega_IB_B;
    *H = o.q_IB * (o.mass.inertia_kg_m2 * w);
    const Vec3 r_e = *s.engine->nozzle_exit_m - o.mass.cg_m;
    *jet = -(o.q_IB * (mdot * r_e.cross(w.cross(r_e))));
  };
  const double hs = 0.01;
  const int N = 4000;  // 40 s, just before burnout (40.78 s)
  Vec3 H0, f0;
  sample(&H0, &f0);
  Vec3 integral = f0 * (hs / 3.0), H = H0, f = f0;
  for (int i = 1; i <= N; ++i) {
    sim.Advance(hs * i, Command{}, &events);
    sample(&H, &f);
    integral += f * (hs / 3.0) * (i == N ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  for (const SimEvent& e : events) EXPECT_NE(e.type, "burnout");  // burning throughout
  *jet_part = integral.norm() / H0.norm();
  return ((H - H0) - integral).norm() / H0.norm();
}

TEST(VariableMass, TumblingAngularMomentumBalanceWithJetDamping) {
  double jet_full = 0.0, jet_rigid = 0.0;
  const double full = TumblingBalanceError(VehicleParams::RotationalTerms::Full, &jet_full);
  const double rigid = TumblingBalanceError(VehicleParams::RotationalTerms::Rigid, &jet_rigid);
  std::printf(
      "  tumbling, 40 s burn: jet-damping impulse %.3f |H0|; balance error full %.2e, rigid %.2e\n",
      jet_full, full, rigid);
  // The jet damping is a large part of the balance (what is being checked).
  ASSERT_GT(jet_full, 0.1);
  // Integrator (rel_tol 1e-10) and quadrature errors: bound 1e-7 of |H0|.
  EXPECT_LT(full, 1e-7);
  EXPECT_GT(rigid, 0.1);
}

}  // namespace
}  // namespace rocketsim::dynamics
