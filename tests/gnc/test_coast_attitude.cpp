// After the guided stage's thrust: the orbit guidance holds the attitude last commanded in
// inertial axes and its thrust-trim estimate stops learning; the autopilot's coast roll error
// is the twist about the body x axis and its pitch and yaw moments go to the reaction
// control, whose torque the vehicle model clamps, lags and applies. And the target plane
// rule on its two sides (within and beyond the inclination's reach). All against hand-built
// states and rotations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dynamics/earth.h"
#include "dynamics/rocket_model.h"
#include "dynamics/truth_simulation.h"
#include "gnc/autopilot.h"
#include "gnc/orbit_guidance.h"

namespace rocketsim::gnc {
namespace {

constexpr double kDeg = dynamics::kDegToRad;
constexpr double kMu = 3.986004418e14;
constexpr double kRe = 6378137.0;

// A rotation of `swing` about the body y axis after a twist of `twist` about x: the twist is
// recovered, and the swing's cosine.
TEST(CoastAttitude, TwistAboutXSeparatesTwistFromSwing) {
  for (const double twist : {-170.0, -20.0, 0.0, 20.0, 135.0}) {
    for (const double swing : {0.0, 30.0, 89.0, 120.0}) {
      SCOPED_TRACE(std::to_string(twist) + " " + std::to_string(swing));
      const Mat3 R = Mat3(Eigen::AngleAxisd(swing * kDeg, Vec3::UnitY())) *
                     Mat3(Eigen::AngleAxisd(twist * kDeg, Vec3::UnitX()));
      double swing_cos = 0.0;
      const double a = TwistAboutX(Eigen::AngleAxisd(R), &swing_cos);
      EXPECT_NEAR(a / kDeg, twist, 1e-9);
      EXPECT_NEAR(swing_cos, std::cos(swing * kDeg), 1e-12);
    }
  }
}

// Without thrust the autopilot commands a roll torque from the twist alone: a pure pitch
// error (no twist) gives no roll torque, where the rotation vector's x component of a
// combined pitch-and-yaw error would.
TEST(CoastAttitude, CoastingRollIgnoresPitchAndYawErrors) {
  AutopilotParams p;
  p.rate_feedforward = false;
  Autopilot ap(p);
  FlightState s;  // body = NED, at rest
  VehicleKnowledge k;
  k.inertia_kg_m2 = Vec3(8000.0, 70000.0, 70000.0).asDiagonal();
  k.thrust_N = 0.0;
  // Commanded: 60 deg of pitch then 60 deg of yaw (R = Rz Ry): the rotation vector has an x
  // component that is not the twist about body x.
  const Mat3 R_cmd = Mat3(Eigen::AngleAxisd(60.0 * kDeg, Vec3::UnitZ())) *
                     Mat3(Eigen::AngleAxisd(60.0 * kDeg, Vec3::UnitY()));
  double swing_cos = 0.0;
  const double twist = TwistAboutX(Eigen::AngleAxisd(R_cmd), &swing_cos);
  const dynamics::Command c = ap.Update(s, k, R_cmd, 0.01);
  const double wn = p.roll.natural_frequency_rad_s;
  EXPECT_NEAR(c.roll_torque_Nm, 8000.0 * wn * wn * std::max(0.0, swing_cos) * twist, 1e-6);
  EXPECT_NE(ap.attitude_error_rad().x() * 8000.0 * wn * wn, c.roll_torque_Nm);
  // A pure pitch error: no twist, no roll torque.
  Autopilot ap2(p);
  const dynamics::Command c2 =
      ap2.Update(s, k, Mat3(Eigen::AngleAxisd(80.0 * kDeg, Vec3::UnitY())), 0.01);
  EXPECT_NEAR(c2.roll_torque_Nm, 0.0, 1e-9);
  // Beyond 90 deg of swing the roll channel only damps the roll rate.
  Autopilot ap3(p);
  FlightState spinning = s;
  spinning.omega_IB_B = Vec3(0.1, 0.0, 0.0);
  const Mat3 far = Mat3(Eigen::AngleAxisd(150.0 * kDeg, Vec3::UnitY())) *
                   Mat3(Eigen::AngleAxisd(40.0 * kDeg, Vec3::UnitX()));
  const dynamics::Command c3 = ap3.Update(spinning, k, far, 0.01);
  EXPECT_NEAR(c3.roll_torque_Nm, 8000.0 * 2.0 * p.roll.damping_ratio * wn * (-0.1), 1e-6);
}

// A free dry body (no gravitation, air or Earth rotation) with a reaction control of 200 N m:
// the autopilot's pitch and yaw moments are clamped to it, lag with the roll actuator's time
// constant (tau = 0.05 s: after 1 s at exp(-20) of the command) and turn the body as
// omega_dot = J^-1 M; without thrust no gimbal is commanded.
TEST(CoastAttitude, ReactionControlTorqueActsWithoutThrust) {
  dynamics::TruthParams p;
  p.environment.earth.rotation_rate_rad_s = 0.0;
  p.environment.gravity.model = dynamics::GravityParams::Model::None;
  p.environment.atmosphere = false;
  p.initial.alt_m = 500e3;
  dynamics::StageParams st;
  st.name = "s";
  st.dry.mass_kg = 5000.0;
  st.dry.inertia_kg_m2 = Vec3(8000.0, 70000.0, 70000.0).asDiagonal();
  p.vehicle.stages = {st};
  p.vehicle.tvc.max_rcs_torque_Nm = 200.0;
  Autopilot ap(AutopilotParams{});
  FlightState s;
  VehicleKnowledge k;
  k.inertia_kg_m2 = st.dry.inertia_kg_m2;
  const dynamics::Command c = ap.Update(s, k, Mat3(Eigen::AngleAxisd(0.1, Vec3::UnitY())), 0.01);
  EXPECT_GT(c.rcs_pitch_Nm, 200.0);  // 70000 x 1.5^2 x 0.1 = 15750 N m asked
  EXPECT_NEAR(c.rcs_yaw_Nm, 0.0, 1e-9);
  EXPECT_EQ(c.gimbal_pitch_rad, 0.0);
  const dynamics::RocketModel model(p.environment, p.vehicle);
  const dynamics::ActuatorSegment a = model.NextSegment(dynamics::ActuatorSegment{}, 0.0, c);
  EXPECT_EQ(a.rcs_cmd_Nm[0], 200.0);
  double g[2], roll, rcs[2];
  model.Actuators(a, 1.0, g, &roll, rcs);
  EXPECT_NEAR(rcs[0], 200.0 * (1.0 - std::exp(-20.0)), 1e-9);
  dynamics::TruthSimulation sim(p);
  std::vector<dynamics::SimEvent> events;
  for (int i = 1; i <= 100; ++i) sim.Advance(0.01 * i, c, &events);
  dynamics::ModelOutputs o;
  sim.Outputs(&o);
  EXPECT_NEAR(o.omega_dot_B.y(), rcs[0] / 70000.0, 1e-9);
  // The rate gained: the lagged torque's integral over 1 s, (1 - tau (1 - e^-20)) 200 / Iyy.
  EXPECT_NEAR(o.omega_IB_B.y(), (1.0 - 0.05 * (1.0 - std::exp(-20.0))) * 200.0 / 70000.0, 1e-8);
  // A vehicle without reaction control (limit 0) gets none of the command.
  p.vehicle.tvc.max_rcs_torque_Nm = 0.0;
  const dynamics::RocketModel none(p.environment, p.vehicle);
  EXPECT_EQ(none.NextSegment(dynamics::ActuatorSegment{}, 0.0, c).rcs_cmd_Nm[0], 0.0);
}

// A circular orbit of inclination i at argument of latitude u (non-rotating Earth).
void Circular(double i, double u, Vec3* r, Vec3* v) {
  const double rr = kRe + 200e3;
  const Vec3 rhat(std::cos(u), std::sin(u) * std::cos(i), std::sin(u) * std::sin(i));
  const Vec3 that(-std::sin(u), std::cos(u) * std::cos(i), std::cos(u) * std::sin(i));
  *r = rr * rhat;
  *v = std::sqrt(kMu / rr) * that;
}

// Thrust for 3 s through an engine 1 deg off the body axis (the trim learns it), then the
// thrust acceleration drops to the accelerometers' noise (a depletion): from then on the
// commanded attitude is fixed in inertial axes and the trim keeps its value.
TEST(CoastAttitude, AttitudeHeldInInertialAxesAndTrimFrozenAfterThrust) {
  dynamics::EarthParams earth;
  earth.rotation_rate_rad_s = 0.0;
  const dynamics::Earth frame(earth);
  OrbitGuidanceParams p;
  p.enabled = true;
  p.target.perigee_alt_m = p.target.apogee_alt_m = 400e3;  // far from the cut-off
  p.exhaust_velocity_m_s = 3334.0;
  p.mu_m3_s2 = kMu;
  p.reference_radius_m = kRe;
  OrbitGuidance g(p, earth);
  g.Arm(0.0);
  const Vec3 thrust_B(std::cos(1.0 * kDeg), std::sin(1.0 * kDeg), 0.0);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.02);  // m/s^2
  const double dt = 0.01;
  const double u0 = 0.3, n = std::sqrt(kMu / std::pow(kRe + 200e3, 3));
  double trim_at_end = -1.0;
  Mat3 held_IB = Mat3::Zero();
  Mat3 R_NB = Mat3::Identity();
  for (int k = 0; k < 2000; ++k) {
    const double t = k * dt;
    FlightState s;
    s.t_s = t;
    Circular(28.5 * kDeg, u0 + n * t, &s.p_IB_I, &s.v_IB_I);
    s.R_NB = R_NB;
    const bool thrusting = t < 3.0;
    const double accel = thrusting ? 12.0 : 0.05;
    const Vec3 f_B =
        thrusting ? Vec3(accel * thrust_B) : Vec3(noise(rng), noise(rng), noise(rng) + 0.05);
    const OrbitGuidanceCommand c = g.Update(s, accel, 100.0, dt, f_B);
    R_NB = c.R_NB;  // perfect tracking
    const dynamics::Geodetic gd = frame.EcefToGeodetic(s.p_IB_I);
    const Mat3 R_IN = dynamics::Earth::R_EN(gd.lat_rad, gd.lon_rad);
    // The rotation and the Euler angles of the command agree.
    EXPECT_LT((dynamics::RotationFromEuler321(c.attitude) - c.R_NB).norm(), 1e-9);
    if (thrusting) {
      EXPECT_FALSE(g.status().thrust_ended);
      trim_at_end = g.status().thrust_trim_rad;
      continue;
    }
    ASSERT_TRUE(g.status().thrust_ended) << t;
    EXPECT_NEAR(g.status().thrust_ended_s, 3.0, dt + 1e-9);
    if (held_IB.isZero()) held_IB = R_IN * c.R_NB;
    EXPECT_LT((R_IN * c.R_NB - held_IB).norm(), 1e-9) << t;
    EXPECT_EQ(g.status().thrust_trim_rad, trim_at_end) << t;
  }
  // The trim had learnt the engine's 1 deg (2 s filter over 3 s: most of it).
  EXPECT_GT(trim_at_end / kDeg, 0.6);
  EXPECT_LT(trim_at_end / kDeg, 1.0 + 1e-9);
  EXPECT_FALSE(g.status().cutoff_commanded);
}

// The plane of inclination i through a position at geocentric latitude 28.5 deg: within reach
// (i = 30) it contains the position and has inclination i, on the branch nearer `prefer`;
// beyond it (i = 26) it is the closest plane, i = 28.5, and says so.
TEST(CoastAttitude, TargetPlaneWithinAndBeyondReach) {
  const double lat = 28.5 * kDeg;
  const Vec3 r = (kRe + 150e3) *
                 Vec3(std::cos(lat) * std::cos(0.4), std::cos(lat) * std::sin(0.4), std::sin(lat));
  const Vec3 east(-std::sin(0.4), std::cos(0.4), 0.0);
  const Vec3 v = 7000.0 * east;
  const Vec3 h = r.cross(v).normalized();
  const TargetPlane in = TargetPlaneThrough(r, v, 30.0 * kDeg, h);
  EXPECT_TRUE(in.reachable);
  EXPECT_NEAR(in.normal_I.dot(r.normalized()), 0.0, 1e-12);
  EXPECT_NEAR(std::acos(in.normal_I.z()) / kDeg, 30.0, 1e-9);
  // Preferring away from that plane picks the other branch (the other pass).
  const TargetPlane other = TargetPlaneThrough(r, v, 30.0 * kDeg, -in.normal_I);
  EXPECT_GT((other.normal_I - in.normal_I).norm(), 1e-3);
  EXPECT_NEAR(std::acos(other.normal_I.z()) / kDeg, 30.0, 1e-9);
  const TargetPlane out = TargetPlaneThrough(r, v, 26.0 * kDeg, h);
  EXPECT_FALSE(out.reachable);
  EXPECT_NEAR(out.normal_I.dot(r.normalized()), 0.0, 1e-12);
  EXPECT_NEAR(std::acos(out.normal_I.z()) / kDeg, 28.5, 1e-6);
  // Without an inclination: the plane of r and v.
  const TargetPlane own = TargetPlaneThrough(r, v, std::nullopt, Vec3::UnitZ());
  EXPECT_TRUE(own.reachable);
  EXPECT_LT((own.normal_I - h).norm(), 1e-15);
}

}  // namespace
}  // namespace rocketsim::gnc
