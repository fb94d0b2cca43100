// Closed-loop orbit guidance in vacuum about a point mass, from analytic initial states: the
// insertion it flies (two-body elements at the end of thrust) against its target. The
// vehicle is a point mass whose thrust points where the guidance commands (perfect attitude
// control), integrated by classical Runge-Kutta at 1 ms; the guidance runs at 100 Hz as in
// the closed loop. Tolerances: 1 km in perigee and apogee altitude, 0.01 deg in inclination.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/orbit_elements.h"
#include "gnc/orbit_guidance.h"

namespace rocketsim::gnc {
namespace {

constexpr double kMu = 3.986004418e14;
constexpr double kRe = 6378137.0;
constexpr double kDeg = dynamics::kDegToRad;

struct Vehicle {
  double thrust_N = 306000.0;
  double ve_m_s = 340.0 * 9.80665;
  double mass_kg = 20000.0;
  double prop_kg = 16000.0;
  double tail_off_s = 0.0;
  // The thrust direction in body axes (an engine trimmed off the axis); off the x axis the
  // body follows the commanded attitude exactly and the thrust is R_IN R_NB thrust_B.
  Vec3 thrust_B = Vec3::UnitX();
  double trim_time_constant_s = 2.0;  // OrbitGuidanceParams::thrust_trim_time_constant_s
};

struct Flight {
  dynamics::OrbitalElements insertion{};
  OrbitGuidanceStatus status;
  double prop_left_kg = 0.0;
  double cutoff_s = -1.0;
};

// State at t = 0: altitude, speed, flight-path angle and the plane (inclination, the position's
// argument of latitude); the Earth does not rotate (its frame is inertial).
void InitialState(double alt_m, double speed_m_s, double gamma_rad, double incl_rad, double u_rad,
                  Vec3* r, Vec3* v) {
  const double rr = kRe + alt_m;
  const Vec3 rhat(std::cos(u_rad), std::sin(u_rad) * std::cos(incl_rad),
                  std::sin(u_rad) * std::sin(incl_rad));
  const Vec3 that(-std::sin(u_rad), std::cos(u_rad) * std::cos(incl_rad),
                  std::cos(u_rad) * std::sin(incl_rad));
  *r = rr * rhat;
  *v = speed_m_s * (std::sin(gamma_rad) * rhat + std::cos(gamma_rad) * that);
}

Flight Fly(const OrbitTarget& target, Vehicle veh, Vec3 r, Vec3 v, double dt_guid = 0.01) {
  dynamics::EarthParams earth;
  earth.rotation_rate_rad_s = 0.0;
  OrbitGuidanceParams p;
  p.enabled = true;
  p.target = target;
  p.exhaust_velocity_m_s = veh.ve_m_s;
  p.tail_off_s = veh.tail_off_s;
  p.thrust_trim_time_constant_s = veh.trim_time_constant_s;
  p.mu_m3_s2 = kMu;
  p.reference_radius_m = kRe;
  OrbitGuidance g(p, earth);
  const dynamics::Earth frame(earth);
  const bool off_axis = veh.thrust_B != Vec3::UnitX();
  g.Arm(0.0);
  const double mdot = veh.thrust_N / veh.ve_m_s;
  Vec3 u = v.normalized();       // thrust along the velocity before the first command
  Mat3 R_NB = Mat3::Identity();  // the body's attitude: the last command (perfect tracking)
  double t = 0.0, cutoff = -1.0;
  Flight f;
  const int sub = 10;
  // Thrust factor at time t (1 until the cut-off, then the tail-off's linear decay).
  auto factor = [&](double tt) {
    if (cutoff < 0.0 || tt <= cutoff) return 1.0;
    return veh.tail_off_s > 0.0 ? std::max(0.0, 1.0 - (tt - cutoff) / veh.tail_off_s) : 0.0;
  };
  for (int k = 0; k < 200000; ++k) {
    if (veh.prop_kg <= 0.0 || (cutoff >= 0.0 && t >= cutoff + veh.tail_off_s)) break;
    FlightState s;
    s.t_s = t;
    s.p_IB_I = r;
    s.v_IB_I = v;
    s.R_NB = R_NB;
    const double accel = factor(t) * veh.thrust_N / veh.mass_kg;
    const OrbitGuidanceCommand c =
        g.Update(s, accel, veh.prop_kg / mdot, dt_guid, accel * veh.thrust_B);
    u = c.thrust_dir_I;
    R_NB = dynamics::RotationFromEuler321(c.attitude);
    if (off_axis) {
      const Mat3 R_IE = frame.R_IE(t);
      const dynamics::Geodetic gd = frame.EcefToGeodetic(R_IE.transpose() * r);
      const Mat3 R_IN = R_IE * dynamics::Earth::R_EN(gd.lat_rad, gd.lon_rad);
      u = R_IN * dynamics::RotationFromEuler321(c.attitude) * veh.thrust_B;
    }
    if (c.cutoff_at_s && cutoff < 0.0) cutoff = *c.cutoff_at_s;
    const double h = dt_guid / sub;
    for (int i = 0; i < sub; ++i) {
      // RK4 on (r, v, m) with the thrust factor evaluated at each stage's time.
      auto deriv = [&](double tt, const Vec3& rr, const Vec3& vv, double m, Vec3* dr, Vec3* dv,
                       double* dm) {
        const double fk = veh.prop_kg > 0.0 ? factor(tt) : 0.0;
        *dr = vv;
        *dv = -kMu * rr / std::pow(rr.norm(), 3) + fk * veh.thrust_N / m * u;
        *dm = -fk * mdot;
      };
      Vec3 k1r, k1v, k2r, k2v, k3r, k3v, k4r, k4v;
      double k1m, k2m, k3m, k4m;
      const double m = veh.mass_kg;
      deriv(t, r, v, m, &k1r, &k1v, &k1m);
      deriv(t + h / 2, r + h / 2 * k1r, v + h / 2 * k1v, m + h / 2 * k1m, &k2r, &k2v, &k2m);
      deriv(t + h / 2, r + h / 2 * k2r, v + h / 2 * k2v, m + h / 2 * k2m, &k3r, &k3v, &k3m);
      deriv(t + h, r + h * k3r, v + h * k3v, m + h * k3m, &k4r, &k4v, &k4m);
      r += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      const double dm = h / 6 * (k1m + 2 * k2m + 2 * k3m + k4m);
      veh.mass_kg += dm;
      veh.prop_kg += dm;
      t += h;
    }
  }
  f.insertion = dynamics::ElementsFromState(r, v, kMu, kRe);
  f.status = g.status();
  f.prop_left_kg = veh.prop_kg;
  f.cutoff_s = cutoff;
  return f;
}

void ExpectInsertion(const Flight& f, const OrbitTarget& target, double incl_rad) {
  EXPECT_TRUE(f.status.cutoff_commanded);
  EXPECT_GT(f.prop_left_kg, 0.0);
  EXPECT_NEAR(f.insertion.perigee_alt_m, target.perigee_alt_m, 1000.0);
  EXPECT_NEAR(f.insertion.apogee_alt_m, target.apogee_alt_m, 1000.0);
  EXPECT_NEAR(f.insertion.i_rad / kDeg, incl_rad / kDeg, 0.01);
}

TEST(OrbitGuidance, CircularTargetFromASuborbitalStateInItsPlane) {
  Vec3 r, v;
  InitialState(120e3, 3500.0, 8.0 * kDeg, 28.5 * kDeg, 0.3, &r, &v);
  OrbitTarget t;
  t.perigee_alt_m = t.apogee_alt_m = 200e3;
  const Flight f = Fly(t, Vehicle{}, r, v);
  ExpectInsertion(f, t, 28.5 * kDeg);
  EXPECT_TRUE(f.status.converged);
  // Insertion is at perigee: the flight-path angle at cut-off is nulled.
  EXPECT_LT(f.insertion.e, 2e-4);
}

TEST(OrbitGuidance, EllipticTargetWithPlaneChangeAndTailOff) {
  Vec3 r, v;
  InitialState(130e3, 3000.0, 10.0 * kDeg, 28.0 * kDeg, -0.2, &r, &v);
  OrbitTarget t;
  t.perigee_alt_m = 200e3;
  t.apogee_alt_m = 400e3;
  t.inclination_rad = 28.3 * kDeg;
  Vehicle veh;
  veh.tail_off_s = 0.5;
  const Flight f = Fly(t, veh, r, v);
  ExpectInsertion(f, t, 28.3 * kDeg);
  // Insertion at perigee: the true anomaly at the end of thrust is near 0.
  const double nu = std::remainder(f.insertion.nu_rad, 2.0 * dynamics::kPi);
  EXPECT_LT(std::fabs(nu), 2.0 * kDeg);
}

TEST(OrbitGuidance, PolarTarget) {
  Vec3 r, v;
  InitialState(110e3, 3500.0, 10.0 * kDeg, 90.0 * kDeg, 0.5, &r, &v);
  OrbitTarget t;
  t.perigee_alt_m = t.apogee_alt_m = 250e3;
  t.inclination_rad = 90.0 * kDeg;
  const Flight f = Fly(t, Vehicle{}, r, v);
  ExpectInsertion(f, t, 90.0 * kDeg);
}

// An engine thrusting 0.3 deg off the body axis (pitch and yaw): steering the measured
// thrust direction reaches the target as with an aligned engine; steering the body axis
// leaves the angle as a bias that the terminal phase, with its steering held, cannot correct.
TEST(OrbitGuidance, OffAxisThrustIsSteeredNotTheBodyAxis) {
  Vec3 r, v;
  InitialState(120e3, 3500.0, 8.0 * kDeg, 28.5 * kDeg, 0.3, &r, &v);
  OrbitTarget t;
  t.perigee_alt_m = t.apogee_alt_m = 200e3;
  Vehicle veh;
  veh.thrust_B = Vec3(1.0, 0.0037, -0.0037).normalized();  // 0.3 deg off the axis
  const Flight f = Fly(t, veh, r, v);
  ExpectInsertion(f, t, 28.5 * kDeg);
  EXPECT_NEAR(f.status.thrust_trim_rad, 0.3 * kDeg, 0.001 * kDeg);
  veh.trim_time_constant_s = 0.0;
  const Flight body = Fly(t, veh, r, v);
  const double err = std::max(std::fabs(body.insertion.perigee_alt_m - 200e3),
                              std::fabs(body.insertion.apogee_alt_m - 200e3));
  const double err_trim = std::max(std::fabs(f.insertion.perigee_alt_m - 200e3),
                                   std::fabs(f.insertion.apogee_alt_m - 200e3));
  EXPECT_GT(err, 3.0 * err_trim) << "body axis " << err << " m, thrust " << err_trim << " m";
}

TEST(OrbitGuidance, ReportsInsufficientPropellantAndDoesNotCutOff) {
  Vec3 r, v;
  InitialState(120e3, 3500.0, 8.0 * kDeg, 28.5 * kDeg, 0.3, &r, &v);
  OrbitTarget t;
  t.perigee_alt_m = t.apogee_alt_m = 200e3;
  Vehicle veh;
  veh.prop_kg = 4000.0;  // about 1.0 km/s of the ~5 km/s needed
  const Flight f = Fly(t, veh, r, v);
  EXPECT_TRUE(f.status.insufficient);
  EXPECT_FALSE(f.status.cutoff_commanded);
  EXPECT_LE(f.prop_left_kg, 0.0);
}

}  // namespace
}  // namespace rocketsim::gnc
