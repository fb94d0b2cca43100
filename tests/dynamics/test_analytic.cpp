// Analytic verification of the truth dynamics: cases with closed-form answers, built directly
// as TruthParams (no YAML). Each bound is derived (noted per test) from the integrator
// tolerance or from the arithmetic, and is orders of magnitude below the effect checked.
//
// Rotations: R_AB maps B components to A components (dynamics/math.h); q_IB / R_IB map body
// to inertial.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "analytic_support.h"
#include "dynamics/truth_simulation.h"
#include "dynamics/vehicle.h"

namespace rocketsim::dynamics {
namespace {

constexpr double kGM = 3.986004418e14;
constexpr double kA = 6378137.0;  // WGS-84 equatorial radius

using test::Diag;
using test::FreeSpace;

// The rocket-equation, torque-free and Kepler checks run with every integrator tolerance 100x
// below the defaults (rel_tol 1e-10): the errors then scale with the tolerance (checked: 1x,
// 0.1x, 0.01x, 0.001x of the defaults give Kepler energy drifts 1.1e-6, 1.4e-9, 3.6e-10,
// 3.6e-11 and torque-free momentum drifts 2.2e-7, 5.4e-8, 7.6e-9, 4.7e-10), so the bounds
// below are integrator error with margin, and a physics error of 1e-8 relative would show.
void Tighten100(TruthParams* p) { test::TightenTolerances(p, 100.0); }

StageParams Dry(const std::string& name, double m, const Vec3& cg, const Mat3& J) {
  StageParams s;
  s.name = name;
  s.dry.mass_kg = m;
  s.dry.cg_m = cg;
  s.dry.inertia_kg_m2 = J;
  return s;
}

Vec3 Load3(const double* y) { return Vec3(y[0], y[1], y[2]); }

// --- Rocket equation in free space ---------------------------------------------------------
// One stage: 1000 kg dry, 4000 kg propellant, 100 kN vacuum thrust along body x through the
// CG (the gimbal point and every mass centre on the x axis: no moment), Isp 300 s. Expected:
// mdot = F / (Isp g0), burnout at m_p / mdot = 117.68 s, delta-v = Isp g0 ln(m0 / mf) =
// 4734.8 m/s along the (fixed) initial body x. The nozzle exit area must not matter in vacuum.
struct RocketCase {
  TruthParams p;
  double m_dry = 1000.0, m_prop = 4000.0, thrust = 1e5, isp = 300.0;
};

RocketCase RocketEquationCase() {
  RocketCase c;
  c.p = FreeSpace();
  c.p.initial.v_ned_m_s = Vec3(100.0, -50.0, 20.0);
  c.p.initial.euler = {30.0 * kDegToRad, 20.0 * kDegToRad, 10.0 * kDegToRad};
  StageParams s = Dry("stage", c.m_dry, Vec3(3.0, 0, 0), Diag(500, 8000, 8000));
  s.propellant_mass_kg = c.m_prop;
  s.propellant_cg_full_m = Vec3(2.0, 0, 0);
  s.propellant_cg_empty_m = Vec3(1.0, 0, 0);
  s.propellant_inertia_full_kg_m2 = Diag(1000, 6000, 6000);
  EngineParams& e = s.engine.emplace();
  e.thrust_vac_N = c.thrust;
  e.isp_vac_s = c.isp;
  e.nozzle_exit_area_m2 = 0.5;
  e.gimbal_point_m = Vec3(0.0, 0, 0);
  s.ignition_time_s = 0.0;
  c.p.vehicle.stages = {s};
  Tighten100(&c.p);
  return c;
}

TEST(DynamicsAnalytic, RocketEquationInFreeSpace) {
  const RocketCase c = RocketEquationCase();
  TruthSimulation sim(c.p);
  ModelOutputs o0;
  sim.Outputs(&o0);
  const Vec3 v0 = o0.v_IB_I;
  const Vec3 x_body0 = o0.q_IB * Vec3::UnitX();
  std::vector<SimEvent> events;
  for (int k = 1; k <= 1250; ++k) sim.Advance(0.1 * k, Command{}, &events);  // to 125 s

  const double mdot = c.thrust / (c.isp * kG0);
  const double t_burnout = c.m_prop / mdot;
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].type, "ignition");
  EXPECT_EQ(events[0].t_s, 0.0);
  EXPECT_EQ(events[1].type, "burnout");
  // The propellant state is linear in t (integrated exactly by any multistep method), so the
  // root is found to CVODE's root tolerance (~100 ulp of t, 1e-12 s); 1e-6 s leaves margin.
  EXPECT_NEAR(events[1].t_s, t_burnout, 1e-6);

  ModelOutputs o;
  sim.Outputs(&o);
  EXPECT_NEAR(o.mass.mass_kg, c.m_dry, 1e-6);
  EXPECT_EQ(o.thrust.thrust_N, 0.0);
  const Vec3 dv = o.v_IB_I - v0;
  const double dv_exact = c.isp * kG0 * std::log((c.m_dry + c.m_prop) / c.m_dry);
  std::printf("  rocket: burnout %.9f s (exact %.9f), dv rel err %.2e, transverse %.2e\n",
              events[1].t_s, t_burnout, dv.norm() / dv_exact - 1.0,
              dv.normalized().cross(x_body0).norm());
  // Integrator (rel_tol 1e-10): observed -2.0e-10 relative (-2.3e-7 at the default 1e-8).
  // Bound 1e-8 relative (47 um/s of 4.7 km/s); a wrong g0 in the mass flow (e.g. 9.81) is
  // 3.5e-4, a missed burnout step of 0.01 s ~ 1e-5.
  EXPECT_NEAR(dv.norm() / dv_exact - 1.0, 0.0, 1e-8) << "dv " << dv.norm() << " vs " << dv_exact;
  // No moment, no rate: the attitude stays put and dv is along the initial body x. The
  // transverse component is zero up to rounding (1e-12 relative).
  EXPECT_LT(dv.normalized().cross(x_body0).norm(), 1e-10);
  EXPECT_GT(dv.dot(x_body0), 0.0);
  EXPECT_LT(o.omega_IB_B.norm(), 1e-14);
  EXPECT_LT((o.q_IB * Vec3::UnitX() - x_body0).norm(), 1e-10);
  // Coasting after burnout: the velocity is constant.
  const Vec3 v_end = o.v_IB_I;
  sim.Advance(130.0, Command{}, &events);
  sim.Outputs(&o);
  EXPECT_LT((o.v_IB_I - v_end).norm(), 1e-9);
}

// --- Torque-free axisymmetric body --------------------------------------------------------
// J = diag(Ia, It, It). Euler's equations give omega_x = const and the transverse part
// (omega_y + i omega_z) rotating at lambda = (Ia - It) / It omega_x in the body frame:
//   omega_y(t) = wy0 cos(lambda t) - wz0 sin(lambda t),  omega_z(t) = wy0 sin + wz0 cos.
TEST(DynamicsAnalytic, TorqueFreeAxisymmetricPrecession) {
  const double Ia = 40.0, It = 100.0;
  const Vec3 w0(2.0, 0.3, -0.2);  // rad/s
  TruthParams p = FreeSpace();
  p.initial.euler = {0.3, -0.4, 1.1};
  p.initial.omega_IB_B_rad_s = w0;
  p.vehicle.stages = {Dry("body", 500.0, Vec3(1.0, 0, 0), Diag(Ia, It, It))};
  Tighten100(&p);
  TruthSimulation sim(p);
  ModelOutputs o;
  sim.Outputs(&o);
  const Mat3 J = o.mass.inertia_kg_m2;
  ASSERT_LT((J - Diag(Ia, It, It)).norm(), 1e-12);
  const double T0 = 0.5 * w0.dot(J * w0);
  const Vec3 H0 = o.q_IB * (J * w0);
  const double lambda = (Ia - It) / It * w0.x();  // -1.2 rad/s: 19 revolutions in 100 s
  double max_w_err = 0.0, max_T_drift = 0.0, max_H_drift = 0.0, max_qnorm_err = 0.0;
  std::vector<SimEvent> events;
  for (int k = 1; k <= 1000; ++k) {
    const double t = 0.1 * k;
    sim.Advance(t, Command{}, &events);
    sim.Outputs(&o);
    const double c = std::cos(lambda * t), s = std::sin(lambda * t);
    const Vec3 w_exact(w0.x(), w0.y() * c - w0.z() * s, w0.y() * s + w0.z() * c);
    max_w_err = std::max(max_w_err, (o.omega_IB_B - w_exact).norm());
    max_T_drift =
        std::max(max_T_drift, std::fabs(0.5 * o.omega_IB_B.dot(J * o.omega_IB_B) / T0 - 1.0));
    max_H_drift = std::max(max_H_drift, (o.q_IB * (J * o.omega_IB_B) - H0).norm() / H0.norm());
    const double* y = sim.state() + StateLayout::kQuat;
    const double qn = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2] + y[3] * y[3]);
    max_qnorm_err = std::max(max_qnorm_err, std::fabs(qn - 1.0));
  }
  EXPECT_TRUE(events.empty());
  std::printf(
      "  torque-free, 100 s: |w - w_exact| %.2e rad/s, T drift %.2e, |H| drift %.2e, "
      "| |q| - 1 | %.2e\n",
      max_w_err, max_T_drift, max_H_drift, max_qnorm_err);
  // Integrator (rel_tol 1e-10, abs 1e-11 rad/s): the phase error of the transverse rotation
  // accumulates over 19 revolutions: observed 9.6e-9 rad/s of 0.36 rad/s (5.5e-7 at the
  // default tolerances). Bound 1e-7 rad/s; a wrong sign of the gyroscopic term (-lambda) misses
  // by 0.7 rad/s, an inertia error of 1e-6 relative by 2e-5 rad/s after 100 s.
  EXPECT_LT(max_w_err, 1e-7);
  // omega_x is exactly constant for an axisymmetric body (its derivative is 0 identically).
  EXPECT_NEAR(o.omega_IB_B.x(), w0.x(), 1e-12);
  // Energy and inertial angular momentum: the Euler equations conserve them exactly, so
  // their drift is integrator error: observed 4.0e-9 and 7.6e-9 relative (1.7e-7 and 2.2e-7
  // at the default tolerances). Bound 5e-8 relative. (H_I also checks the attitude: it is
  // R_IB J omega, so an attitude error of 1e-7 rad shows.)
  EXPECT_LT(max_T_drift, 5e-8);
  EXPECT_LT(max_H_drift, 5e-8);
  // The quaternion is kept unit by the constraint-stabilisation term (time constant 0.5 s)
  // to about the abs_tol of its components (1e-11): observed 6e-10 (3.3e-8 at the defaults).
  // Bound 5e-9.
  EXPECT_LT(max_qnorm_err, 5e-9);
  // The translation is untouched (no force): the CG stays at rest.
  EXPECT_LT(o.v_IB_I.norm(), 1e-12);
}

// --- Point-mass Kepler orbit --------------------------------------------------------------
// Start at perigee r_p = a_WGS84 + 400 km over (0, 0), e = 0.1, inclination 30 deg (NED
// velocity north v_p sin i, east v_p cos i). Non-rotating Earth, so the
// Earth-relative radial velocity used by the apogee root equals the inertial one and apoapsis
// comes at exactly half the period T = 2 pi sqrt(a^3 / GM).
TEST(DynamicsAnalytic, KeplerOrbitPeriodApogeeAndInvariants) {
  const double e = 0.1, r_p = kA + 400e3;
  const double a = r_p / (1.0 - e);
  const double v_p = std::sqrt(kGM * (1.0 + e) / r_p);
  const double inc = 30.0 * kDegToRad;
  const double period = 2.0 * kPi * std::sqrt(a * a * a / kGM);  // 6504.6 s
  TruthParams p = FreeSpace();
  p.environment.gravity.model = GravityParams::Model::PointMass;
  p.environment.gravity.gm_m3_s2 = kGM;
  p.initial.alt_m = 400e3;
  p.initial.v_ned_m_s = Vec3(v_p * std::sin(inc), v_p * std::cos(inc), 0.0);
  p.vehicle.stages = {Dry("sat", 100.0, Vec3::Zero(), Diag(10, 10, 10))};
  Tighten100(&p);
  TruthSimulation sim(p);
  const Vec3 r0 = Load3(sim.state() + StateLayout::kPos);
  const Vec3 v0 = Load3(sim.state() + StateLayout::kVel);
  ASSERT_NEAR(r0.norm(), r_p, 1e-6);
  ASSERT_NEAR(r0.dot(v0), 0.0, 1e-3);  // starts at perigee
  const double E0 = 0.5 * v0.squaredNorm() - kGM / r0.norm();
  const Vec3 h0 = r0.cross(v0);
  ASSERT_NEAR(E0, -kGM / (2.0 * a), 1e-6 * std::fabs(E0));

  std::vector<SimEvent> events;
  double max_E_drift = 0.0, max_h_drift = 0.0;
  const int n = 650;  // 10 s ticks to 6500 s, then the last bit to the exact period
  for (int k = 1; k <= n + 1; ++k) {
    sim.Advance(k <= n ? 10.0 * k : period, Command{}, &events);
    const Vec3 r = Load3(sim.state() + StateLayout::kPos);
    const Vec3 v = Load3(sim.state() + StateLayout::kVel);
    max_E_drift =
        std::max(max_E_drift, std::fabs((0.5 * v.squaredNorm() - kGM / r.norm()) / E0 - 1.0));
    max_h_drift = std::max(max_h_drift, (r.cross(v) - h0).norm() / h0.norm());
  }
  ASSERT_DOUBLE_EQ(sim.t(), period);
  const Vec3 r = Load3(sim.state() + StateLayout::kPos);
  const Vec3 v = Load3(sim.state() + StateLayout::kVel);
  std::printf(
      "  Kepler, one period (%.3f s): |dr| %.3e m, |dv| %.3e m/s, energy drift %.2e, "
      "|h| drift %.2e\n",
      period, (r - r0).norm(), (v - v0).norm(), max_E_drift, max_h_drift);
  // Energy and angular momentum: conserved exactly by the equations; the drift is integrator
  // error: observed 3.6e-10 and 1.5e-10 relative (1.1e-6 and 5e-7 at the default tolerances:
  // over a 6500 s coast the defaults lose 44 m). Bound 3e-9 relative.
  EXPECT_LT(max_E_drift, 3e-9);
  EXPECT_LT(max_h_drift, 3e-9);
  // Return to the initial state after the analytic period: the along-track error is the
  // period error times v_p, and dT/T = 1.5 dE/E, so the energy bound gives 1.5 * 3e-9 * 6505 s
  // * 8.05 km/s = 0.24 m (observed 0.025 m, matching the observed energy drift the same way),
  // and the velocity error is that displacement times v_p / r_p = 1.2e-3 1/s -> 3e-4 m/s.
  // A GM error of 1e-8 relative alone moves the end point by ~0.8 m.
  EXPECT_LT((r - r0).norm(), 0.25);
  EXPECT_LT((v - v0).norm(), 3e-4);

  // Exactly one apogee event, at T / 2. The radial velocity falls through zero there at
  // dv_r/dt = v_a^2 / r_a - GM / r_a^2 = -0.53 m/s^2, so a state error of 1e-5 m/s shifts the
  // root by 2e-5 s, and the along-track error (< 0.02 m / 6.6 km/s) by 3e-6 s. Observed 1e-6 s
  // (4.7e-3 s at the default tolerances). Bound 1e-4 s.
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, "apogee");
  std::printf("  apogee at %.6f s, T/2 = %.6f s\n", events[0].t_s, 0.5 * period);
  EXPECT_NEAR(events[0].t_s, 0.5 * period, 1e-4);
}

// --- Mass properties (parallel-axis theorem, by hand) -------------------------------------
TEST(DynamicsAnalytic, MassPropertiesOfTwoStagesByHand) {
  VehicleParams v;
  StageParams s1 = Dry("s1", 1000.0, Vec3(2, 0, 0), Diag(100, 400, 400));
  s1.propellant_mass_kg = 3000.0;
  s1.propellant_cg_full_m = Vec3(4, 0, 0);
  s1.propellant_cg_empty_m = Vec3(0, 0, 0);
  s1.propellant_inertia_full_kg_m2 = Diag(600, 1200, 1200);
  StageParams s2 = Dry("s2", 500.0, Vec3(8, 0.6, 0), Diag(50, 80, 80));
  v.stages = {s1, s2};
  // Stage 1 half full: 1500 kg of propellant at x = 2 (halfway from full to empty), inertia
  // about its own CG scaled by the fraction, 0.5 diag(600, 1200, 1200).
  const double prop[2] = {1500.0, 0.0};
  const bool both[2] = {true, true};
  const MassProperties mp = ComputeMassProperties(v, prop, both);
  // m = 1000 + 1500 + 500 = 3000; first moment x: 2000 + 3000 + 4000 = 9000, y: 300, so
  // cg = (3, 0.1, 0). Offsets from the CG: dry 1 and propellant (-1, -0.1, 0) (|d|^2 = 1.01),
  // stage 2 (5, 0.5, 0) (|d|^2 = 25.25). Parallel-axis m (|d|^2 E - d d^T):
  //   dry 1:  xx 1000 (0.01) = 10,  yy 1000 (1.00) = 1000,   zz 1010,  xy -1000 (0.1) = -100
  //   prop 1: xx 15,  yy 1500,  zz 1515,  xy -150
  //   dry 2:  xx 500 (0.25) = 125,  yy 500 (25) = 12500,  zz 12625,  xy -500 (2.5) = -1250
  // Own inertias: xx 100 + 300 + 50 = 450, yy = zz = 400 + 600 + 80 = 1080.
  // Total: xx 600, yy 16080, zz 16230, xy = yx = -1500, xz = yz = 0.
  EXPECT_NEAR(mp.mass_kg, 3000.0, 1e-9);
  EXPECT_NEAR((mp.cg_m - Vec3(3.0, 0.1, 0.0)).norm(), 0.0, 1e-12);
  Mat3 J;
  J << 600, -1500, 0, -1500, 16080, 0, 0, 0, 16230;
  EXPECT_LT((mp.inertia_kg_m2 - J).norm(), 1e-9) << mp.inertia_kg_m2;

  // Stage 1 separated: stage 2 alone about its own CG.
  const bool upper[2] = {false, true};
  const MassProperties m2 = ComputeMassProperties(v, prop, upper);
  EXPECT_NEAR(m2.mass_kg, 500.0, 1e-12);
  EXPECT_LT((m2.cg_m - Vec3(8, 0.6, 0)).norm(), 1e-12);
  EXPECT_LT((m2.inertia_kg_m2 - Diag(50, 80, 80)).norm(), 1e-10);

  // Stage 1 full, stage 2 off: propellant at x = 4 with its full inertia. m = 4000, cg x =
  // (2000 + 12000) / 4000 = 3.5; offsets -1.5 and 0.5: yy = 400 + 1200 + 1000 (2.25) +
  // 3000 (0.25) = 4600, xx = 700.
  const double full[2] = {3000.0, 0.0};
  const bool lower[2] = {true, false};
  const MassProperties m1 = ComputeMassProperties(v, full, lower);
  EXPECT_NEAR(m1.mass_kg, 4000.0, 1e-9);
  EXPECT_NEAR(m1.cg_m.x(), 3.5, 1e-12);
  EXPECT_LT((m1.inertia_kg_m2 - Diag(700, 4600, 4600)).norm(), 1e-9) << m1.inertia_kg_m2;
}

// --- Thrust: back-pressure, gimbal direction, mass flow -----------------------------------
TEST(DynamicsAnalytic, ThrustBackPressureAndGimbalConvention) {
  EngineParams e;
  e.thrust_vac_N = 2.2e6;
  e.isp_vac_s = 300.0;
  e.nozzle_exit_area_m2 = 1.5;
  const double p0 = 101325.0;
  const ThrustOutput sl = ComputeThrust(e, 10.0, p0, 0.0, 0.0);
  EXPECT_NEAR(sl.thrust_N, 2.2e6 - p0 * 1.5, 1e-6);  // 2 048 012.5 N
  EXPECT_NEAR((sl.force_B_N - Vec3(sl.thrust_N, 0, 0)).norm(), 0.0, 1e-6);
  // Mass flow is the vacuum one, independent of the ambient pressure.
  EXPECT_NEAR(sl.mass_flow_kg_s, 2.2e6 / (300.0 * kG0), 1e-9);
  EXPECT_EQ(ComputeThrust(e, 10.0, 0.0, 0.0, 0.0).thrust_N, 2.2e6);
  // A back-pressure larger than the vacuum thrust gives 0, not a negative thrust.
  EXPECT_EQ(ComputeThrust(e, 10.0, 2e6, 0.0, 0.0).thrust_N, 0.0);
  // Gimbal: |F| unchanged; direction (cos dp cos dy, -sin dy, sin dp cos dy); for an engine
  // behind the CG a positive pitch angle gives a positive pitching moment, a positive yaw
  // angle a positive yawing moment (vehicle.h).
  const double dp = 0.05, dy = -0.02;
  const ThrustOutput g = ComputeThrust(e, 10.0, p0, dp, dy);
  EXPECT_NEAR(g.force_B_N.norm(), sl.thrust_N, 1e-6);
  const Vec3 d(std::cos(dp) * std::cos(dy), -std::sin(dy), std::sin(dp) * std::cos(dy));
  EXPECT_LT((g.force_B_N - sl.thrust_N * d).norm(), 1e-6);
  const Vec3 r_behind(-10.0, 0.0, 0.0);  // gimbal point - CG
  EXPECT_GT(r_behind.cross(ComputeThrust(e, 0, 0, +0.01, 0).force_B_N).y(), 0.0);
  EXPECT_GT(r_behind.cross(ComputeThrust(e, 0, 0, 0, +0.01).force_B_N).z(), 0.0);
  // Constant mass flow overrides Isp.
  e.mass_flow_kg_s = 700.0;
  EXPECT_EQ(ComputeThrust(e, 10.0, p0, 0, 0).mass_flow_kg_s, 700.0);
}

// --- Rate-limited first-order actuator ----------------------------------------------------
// Reference: classical RK4 of x' = clamp((c - x) / tau, -r, r) with h = 1e-5 s. The RHS is
// smooth except for a kink where the rate limit stops binding; RK4's error there is O(h^2)
// per crossing: h^2 |d f/dx| |x'| = 1e-10 * 20 * 0.35 ~ 1e-10. Bound 1e-9 (rad).
double Rk4Actuator(double x0, double c, double tau, double r, double s_end) {
  auto f = [&](double x) { return std::clamp((c - x) / tau, -r, r); };
  const double h = 1e-5;
  const long n = std::lround(s_end / h);
  double x = x0;
  for (long i = 0; i < n; ++i) {
    const double k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

TEST(DynamicsAnalytic, RateLimitedLagMatchesNumericalIntegration) {
  const double tau = 0.05, r = 20.0 * kDegToRad;  // band r tau = 0.0175 rad
  struct Case {
    double x0, c;
  };
  const Case cases[] = {{0.0, 0.01},             // inside the band: pure exponential
                        {0.0, 5.0 * kDegToRad},  // ramp, then exponential
                        {0.05, -0.08},           // downward ramp
                        {0.02, 0.02},            // at the command
                        {0.0, r * tau}};         // exactly at the band edge
  for (const Case& k : cases) {
    for (double s : {0.0, 0.01, 0.03, 0.1, 0.2, 0.5}) {
      EXPECT_NEAR(RateLimitedLagResponse(k.x0, k.c, tau, r, s), Rk4Actuator(k.x0, k.c, tau, r, s),
                  1e-9)
          << "x0 " << k.x0 << " c " << k.c << " s " << s;
    }
  }
  // Continuity at the end of the ramp (s1 = (|e0| - r tau) / r) in value and slope (the slope is
  // r on both sides), and in x0 across the band edge (ramp branch -> exponential branch).
  const double x0 = 0.0, c = 0.1;
  const double s1 = (c - x0 - r * tau) / r;
  const double eps = 1e-9;
  const double before = RateLimitedLagResponse(x0, c, tau, r, s1 - eps);
  const double after = RateLimitedLagResponse(x0, c, tau, r, s1 + eps);
  EXPECT_NEAR(after - before, 2 * eps * r, 1e-14);
  const double slope_after = (RateLimitedLagResponse(x0, c, tau, r, s1 + 2e-6) -
                              RateLimitedLagResponse(x0, c, tau, r, s1 + 1e-6)) /
                             1e-6;
  EXPECT_NEAR(slope_after, r, 1e-4 * r);
  for (double s : {0.0, 0.02, 0.1}) {
    EXPECT_NEAR(RateLimitedLagResponse(0.0, r * tau * (1 + 1e-12), tau, r, s),
                RateLimitedLagResponse(0.0, r * tau * (1 - 1e-12), tau, r, s), 1e-12);
  }
  // Infinite rate: the plain first-order lag.
  EXPECT_NEAR(RateLimitedLagResponse(1.0, 3.0, 0.1, std::numeric_limits<double>::infinity(), 0.2),
              3.0 - 2.0 * std::exp(-2.0), 1e-15);
}

TEST(DynamicsAnalytic, ActuatorPositionIsContinuousAcrossCommandChanges) {
  TruthParams p = FreeSpace();
  p.vehicle.stages = {Dry("v", 100.0, Vec3::Zero(), Diag(1, 1, 1))};
  p.vehicle.tvc.max_roll_torque_Nm = 100.0;
  const RocketModel model(p.environment, p.vehicle);
  ActuatorSegment a = model.NextSegment(ActuatorSegment{}, 0.0, {0.08, -0.03, 50.0});
  double g_prev[2], roll_prev;
  model.Actuators(a, 0.013, g_prev, &roll_prev);
  // New (clamped) command at t = 0.013: the positions start from where they were.
  const ActuatorSegment b = model.NextSegment(a, 0.013, {-1.0, 0.02, -500.0});
  EXPECT_EQ(b.gimbal_cmd_rad[0], -p.vehicle.tvc.max_gimbal_rad);
  EXPECT_EQ(b.roll_torque_cmd_Nm, -100.0);
  double g_new[2], roll_new;
  model.Actuators(b, 0.013, g_new, &roll_new);
  EXPECT_NEAR(g_new[0], g_prev[0], 1e-15);
  EXPECT_NEAR(g_new[1], g_prev[1], 1e-15);
  EXPECT_NEAR(roll_new, roll_prev, 1e-12);
}

// --- Lever arm and IMU increments ---------------------------------------------------------
// A vehicle with thrust, a gimballed engine and a roll torque (omega and omega_dot both non-zero
// and not parallel), IMU 3 m ahead of and 0.4 m / -0.25 m off the axis.
TruthParams LeverArmCase() {
  TruthParams p = FreeSpace();
  p.initial.euler = {0.2, 0.7, -0.3};
  p.initial.omega_IB_B_rad_s = Vec3(0.4, -0.1, 0.15);
  StageParams s = Dry("s", 2000.0, Vec3(5.0, 0, 0), Diag(800, 12000, 12500));
  s.propellant_mass_kg = 3000.0;
  s.propellant_cg_full_m = Vec3(4.0, 0, 0);
  s.propellant_cg_empty_m = Vec3(2.0, 0, 0);
  s.propellant_inertia_full_kg_m2 = Diag(900, 9000, 9000);
  EngineParams& e = s.engine.emplace();
  e.thrust_vac_N = 150e3;
  e.isp_vac_s = 310.0;
  e.gimbal_point_m = Vec3(0.0, 0, 0);
  p.vehicle.stages = {s};
  p.vehicle.imu_position_m = Vec3(7.5, 0.4, -0.25);
  p.vehicle.tvc.max_roll_torque_Nm = 4000.0;
  // Tight integration so the finite-difference check below is limited by its own truncation.
  p.integration.rel_tol = 1e-12;
  p.integration.abs_tol_position_m = 1e-9;
  p.integration.abs_tol_velocity_m_s = 1e-12;
  p.integration.abs_tol_attitude = 1e-14;
  p.integration.abs_tol_rate_rad_s = 1e-14;
  p.integration.abs_tol_mass_kg = 1e-9;
  return p;
}

const Command kLeverCmd{0.03, -0.02, 3000.0};

TEST(DynamicsAnalytic, LeverArmSpecificForceAtImu) {
  const TruthParams p = LeverArmCase();
  TruthSimulation sim(p);
  std::vector<SimEvent> events;
  for (int k = 1; k <= 50; ++k) sim.Advance(0.01 * k, kLeverCmd, &events);  // 0.5 s
  ModelOutputs o;
  sim.Outputs(&o);
  const Vec3 w = o.omega_IB_B, wd = o.omega_dot_B;
  ASSERT_GT(wd.norm(), 0.05);
  ASSERT_GT(w.cross(wd).norm(), 0.01);  // not parallel: every term of the formula matters

  // Independent recomputation of every term from the model's primitive outputs.
  const Vec3 F = o.thrust.force_B_N;  // vacuum, no aero
  const Vec3 f_cg = F / o.mass.mass_kg;
  EXPECT_LT((o.specific_force_cg_B - f_cg).norm(), 1e-12 * f_cg.norm());
  const Mat3& J = o.mass.inertia_kg_m2;
  const Vec3 M = (p.vehicle.stages[0].engine->gimbal_point_m - o.mass.cg_m).cross(F) +
                 Vec3(o.roll_torque_Nm, 0, 0);
  const Vec3 wd_exact = J.inverse() * (M - w.cross(J * w));
  EXPECT_LT((wd - wd_exact).norm(), 1e-12 * wd_exact.norm());
  const Vec3 r = p.vehicle.imu_position_m - o.mass.cg_m;
  const Vec3 f_imu = f_cg + wd.cross(r) + w.cross(w.cross(r));
  EXPECT_LT((o.specific_force_imu_B - f_imu).norm(), 1e-12 * f_imu.norm());
  // The lever-arm terms are a sizable part of it (they are what the check is about).
  ASSERT_GT((f_imu - f_cg).norm(), 0.05 * f_cg.norm());

  // Kinematic check, independent of the formula: the point at the fixed body offset r from the
  // CG (the model's rigid-body lever arm about the current CG) has inertial velocity
  // v_cg + R_IB (w x r); its central difference over +-h, in body axes, is the specific force
  // (gravity off). Truncation h^2 |jerk| / 6 with h = 1e-3 s: |jerk| ~ |w|^2 |a| ~ 10
  // m/s^4 -> 2e-6 m/s^2; integration error (rel 1e-12) / h ~ 1e-9. Bound 1e-4 m/s^2, vs
  // lever-arm terms of ~1 m/s^2 (a sign error in either term changes it by > 0.1 m/s^2).
  const double h = 1e-3, t = sim.t();
  auto v_imu = [&](const ModelOutputs& x) {
    return Vec3(x.v_IB_I + x.q_IB * x.omega_IB_B.cross(r));
  };
  TruthSimulation fd(p);
  ModelOutputs om, op;
  for (int k = 1; k <= 49; ++k) fd.Advance(0.01 * k, kLeverCmd, &events);
  fd.Advance(t - h, kLeverCmd, &events);
  fd.Outputs(&om);
  fd.Advance(t + h, kLeverCmd, &events);
  fd.Outputs(&op);
  const Vec3 a_I = (v_imu(op) - v_imu(om)) / (2 * h);
  const Vec3 f_fd_B = o.q_IB.conjugate() * a_I;
  std::printf("  lever arm: |f_imu - f_cg| %.3f m/s^2, finite-difference error %.2e m/s^2\n",
              (f_imu - f_cg).norm(), (f_fd_B - o.specific_force_imu_B).norm());
  EXPECT_LT((f_fd_B - o.specific_force_imu_B).norm(), 1e-4);
}

TEST(DynamicsAnalytic, TakeIncrementsIntegrateImuSpecificForceAndRate) {
  const TruthParams p = LeverArmCase();
  TruthSimulation sim(p);
  std::vector<SimEvent> events;
  Vec3 dtheta, dv;
  for (int k = 1; k <= 30; ++k) sim.Advance(0.01 * k, kLeverCmd, &events);
  sim.TakeIncrements(&dtheta, &dv);  // discard everything up to t = 0.3 s
  // One 0.01 s tick, sampled at N = 100 sub-steps; a new command at the tick start (the
  // actuators move: f varies on the 0.05 s actuator time scale).
  const Command cmd{-0.04, 0.03, -2000.0};
  const int N = 100;
  const double t0 = sim.t(), T = 0.01, hs = T / N;
  std::vector<Vec3> f(N + 1), w(N + 1);
  ModelOutputs o;
  sim.Outputs(&o);
  f[0] = o.specific_force_imu_B;
  w[0] = o.omega_IB_B;
  // The command takes effect at t0 and is then held: re-issuing it at each sub-step starts a
  // new actuator segment from the current position with the same command, which continues
  // the same closed-form response.
  for (int i = 1; i <= N; ++i) {
    sim.Advance(t0 + i * hs, cmd, &events);
    sim.Outputs(&o);
    f[i] = o.specific_force_imu_B;
    w[i] = o.omega_IB_B;
  }
  sim.TakeIncrements(&dtheta, &dv);
  Vec3 trap_f = Vec3::Zero(), trap_w = Vec3::Zero(), simp_f = Vec3::Zero(), simp_w = Vec3::Zero();
  double f2 = 0.0, w2 = 0.0;  // max |second derivative| from second differences
  for (int i = 0; i <= N; ++i) {
    const double wt = (i == 0 || i == N) ? 0.5 : 1.0;
    const double ws = (i == 0 || i == N) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    trap_f += wt * hs * f[i];
    trap_w += wt * hs * w[i];
    simp_f += ws * hs / 3.0 * f[i];
    simp_w += ws * hs / 3.0 * w[i];
    if (i > 0 && i < N) {
      f2 = std::max(f2, (f[i + 1] - 2.0 * f[i] + f[i - 1]).norm() / (hs * hs));
      w2 = std::max(w2, (w[i + 1] - 2.0 * w[i] + w[i - 1]).norm() / (hs * hs));
    }
  }
  // Trapezoid error bound T hs^2 max|x''| / 12. Here x'' is large: the roll torque steps by
  // 5000 N m through its 0.05 s lag, so omega_x'' = 5000 / (0.05 I_xx) ~ 59 rad/s^3 and, through
  // the lever arm, |f''| ~ 0.4 m * 59 / 0.05 ~ 5e2 m/s^4: bounds ~5e-10 rad and ~4e-9 m/s,
  // taken from the sampled second differences (x 1.5 for the sampling of the maximum) plus
  // the integrator error of the quadrature states (rel_tol 1e-12: 1e-12 m/s, 1e-14 rad).
  const double bound_trap_f = 1.5 * T * hs * hs * f2 / 12.0 + 1e-11;
  const double bound_trap_w = 1.5 * T * hs * hs * w2 / 12.0 + 1e-13;
  std::printf(
      "  increments: |dv| %.3f m/s: |dv - trapz| %.2e (bound %.2e), |dv - simpson| %.2e;"
      " |dtheta| %.2e rad: |dtheta - trapz| %.2e (bound %.2e), |dtheta - simpson| %.2e\n",
      dv.norm(), (dv - trap_f).norm(), bound_trap_f, (dv - simp_f).norm(), dtheta.norm(),
      (dtheta - trap_w).norm(), bound_trap_w, (dtheta - simp_w).norm());
  ASSERT_GT(dv.norm(), 0.1);
  EXPECT_LT((dv - trap_f).norm(), bound_trap_f);
  EXPECT_LT((dtheta - trap_w).norm(), bound_trap_w);
  // Simpson's rule (error T hs^4 |x''''| / 180 ~ 1e-15) leaves only the integrator error of the
  // quadrature and of the sampled outputs: bounds 1e-10 m/s and 1e-12 rad (1e-10 relative).
  EXPECT_LT((dv - simp_f).norm(), 1e-10);
  EXPECT_LT((dtheta - simp_w).norm(), 1e-12);
  // The increments restart from zero after each call.
  sim.TakeIncrements(&dtheta, &dv);
  EXPECT_EQ(dv.norm(), 0.0);
  EXPECT_EQ(dtheta.norm(), 0.0);
}

}  // namespace
}  // namespace rocketsim::dynamics
