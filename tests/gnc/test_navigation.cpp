// Strapdown navigation (gnc/navigation.h) against analytic truth. Every case feeds exact
// increments (closed form or 5-point Gauss-Legendre quadrature far below the errors checked)
// and compares with the analytic motion; each bound is derived in the comment above it and
// the measured error is printed.
//
// Rotations: R_AB maps B components to A components; q_IB / R_IB map body to inertial.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

#include "alloc_counter.h"  // tests/support: Update must not allocate
#include "dynamics/rocket_model.h"
#include "dynamics/truth_simulation.h"
#include "gnc/navigation.h"

namespace rocketsim::gnc {
namespace {

using dynamics::Earth;
using dynamics::EarthParams;
using dynamics::Gravity;
using dynamics::GravityParams;
using dynamics::kPi;
using dynamics::Skew;

constexpr double kDt = 0.01;  // 100 Hz

Quat AxisAngle(double angle, const Vec3& axis) {
  return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

// Rotation vector of q (|result| <= pi).
Vec3 RotVec(const Quat& q_in) {
  const Quat q = q_in.w() < 0.0 ? Quat(-q_in.coeffs()) : q_in;
  const double s = q.vec().norm();
  if (s < 1e-300) return Vec3::Zero();
  return 2.0 * std::atan2(s, q.w()) * q.vec() / s;
}
// Rotation vector of the navigated attitude w.r.t. the true one, in body axes.
Vec3 AttError(const Quat& q_true, const Quat& q_nav) { return RotVec(q_true.conjugate() * q_nav); }

// Integral of f over [a, b]: m sub-intervals of 5-point Gauss-Legendre (exact to degree 9).
Vec3 Integrate(const std::function<Vec3(double)>& f, double a, double b, int m = 2) {
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                              0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                              0.4786286704993665, 0.2369268850561891};
  Vec3 sum = Vec3::Zero();
  const double h = (b - a) / m;
  for (int j = 0; j < m; ++j) {
    const double c = a + (j + 0.5) * h;
    for (int i = 0; i < 5; ++i) sum += w[i] * f(c + 0.5 * h * x[i]);
  }
  return 0.5 * h * sum;
}

Gravity NoGravity() {
  GravityParams g;
  g.model = GravityParams::Model::None;
  return Gravity(g);
}

const Quat kQ0 = AxisAngle(0.7, Vec3(1.0, -2.0, 0.5)) * AxisAngle(-0.4, Vec3(0.3, 0.1, 1.0));

// --- 1. Pure rotation at a constant rate --------------------------------------------------------
// dtheta = w dt each interval (exact); the coning term dtheta_{k-1} x dtheta_k vanishes, so the
// attitude is the product of N exact exp(w dt): only round-off (~1e-16 per product and
// normalisation, 1e4 steps -> at most ~1e-12 even if it adds up coherently). Bound 1e-11 rad,
// vs the one-interval rotation 1e-2 rad that a missing or doubled step would give.
TEST(Navigation, PureRotationAtConstantRateIsExact) {
  const Earth earth;
  const Gravity gravity = NoGravity();
  NavState x0;
  x0.p_IB_I = Vec3(6.4e6, 1e3, -2e3);
  x0.v_IB_I = Vec3(10.0, -20.0, 30.0);
  x0.q_IB = kQ0;
  StrapdownNavigator nav(earth, gravity, x0);
  const Vec3 w(0.3, -0.5, 0.8);  // rad/s
  const int n = 10000;           // 100 s
  for (int k = 0; k < n; ++k) nav.Update(w * kDt, Vec3::Zero(), kDt, Vec3::Zero());
  const double t = n * kDt;
  const Quat q_exact = kQ0 * AxisAngle(w.norm() * t, w);
  const double err = AttError(q_exact, nav.state().q_IB).norm();
  std::printf("  pure rotation: attitude error after %.0f s: %.2e rad\n", t, err);
  EXPECT_LT(err, 1e-11);
  EXPECT_NEAR(nav.state().t_s, t, 1e-9);
  EXPECT_NEAR(nav.state().q_IB.norm(), 1.0, 1e-15);
  // No specific force, no gravitation: uniform motion (round-off: half an ulp of 6.4e6 m,
  // 4.7e-10 m, per step, 1e4 steps, 3 components: <= 1e-5 m even if coherent).
  EXPECT_LT((nav.state().v_IB_I - x0.v_IB_I).norm(), 1e-12);
  EXPECT_LT((nav.state().p_IB_I - (x0.p_IB_I + x0.v_IB_I * t)).norm(), 1e-5);
}

// --- 2. Classical coning
// -------------------------------------------------------------------------- q_IB(t) = [cos(a/2),
// sin(a/2) (0, cos Wt, sin Wt)] (the body axis cones at half-angle a, rate W). Then omega_IB_B =
// (-2 W sin^2(a/2), -W sin a sin Wt, W sin a cos Wt), integrated in closed form. The attitude
// drifts about x. Uncorrected (phi = dtheta): drift rate 2 W sin^2(a/2) (1 - sin(W dt)/(W dt)) ~ W
// a^2 (W dt)^2 / 12 (Savage). Corrected: residual drift W a^2 (W dt)^4 / 60 (Ignagni's two-sample W
// a^2 (W h)^4 / 960 with h = 2 dt; the W^5 scaling was checked at 0.5, 1 and 2 Hz), plus a one-off
// error of one uncorrected interval at the first interval, where the contract sets the coning term
// to 0. For a = 0.1 rad, W = 2 pi rad/s, dt = 0.01 s: 2.07e-5 rad/s, 1.63e-8 rad/s, 2.07e-7 rad.
// Checked over 10 s: uncorrected error within 10% of theory; corrected drift rate (from the errors
// at 1 s and 10 s) within 10% of theory; corrected final error < 1.2 x (one-off + drift); drift
// ratio > 1000 (theory 5 / (W dt)^2 = 1267), final-error ratio > 300.
TEST(Navigation, ConingCorrectionRemovesConingDrift) {
  const Earth earth;
  const Gravity gravity = NoGravity();
  const double a = 0.1, W = 2.0 * kPi, T = 10.0;
  const int n = static_cast<int>(std::lround(T / kDt)), n1 = n / 10;
  auto q_true = [&](double t) {
    const double s = std::sin(0.5 * a);
    return Quat(std::cos(0.5 * a), 0.0, s * std::cos(W * t), s * std::sin(W * t));
  };
  auto dtheta = [&](double t0, double t1) {
    const double s2 = std::sin(0.5 * a) * std::sin(0.5 * a);
    return Vec3(-2.0 * W * s2 * (t1 - t0), std::sin(a) * (std::cos(W * t1) - std::cos(W * t0)),
                std::sin(a) * (std::sin(W * t1) - std::sin(W * t0)));
  };
  // The closed-form increments are the integral of the analytic rate.
  {
    const double s = std::sin(a);
    const Vec3 num = Integrate(
        [&](double t) {
          return Vec3(-2.0 * W * std::pow(std::sin(0.5 * a), 2), -W * s * std::sin(W * t),
                      W * s * std::cos(W * t));
        },
        0.37, 0.37 + kDt);
    ASSERT_LT((num - dtheta(0.37, 0.37 + kDt)).norm(), 1e-15);
  }
  double err[2], err1[2];  // [with, without correction] at T and at T / 10
  for (int c = 0; c < 2; ++c) {
    NavState x0;
    x0.p_IB_I = Vec3(7e6, 0.0, 0.0);
    x0.q_IB = q_true(0.0);
    NavigationOptions opt;
    opt.coning_correction = (c == 0);
    StrapdownNavigator nav(earth, gravity, x0, opt);
    for (int k = 0; k < n; ++k) {
      nav.Update(dtheta(k * kDt, (k + 1) * kDt), Vec3::Zero(), kDt, Vec3::Zero());
      if (k + 1 == n1) err1[c] = AttError(q_true(n1 * kDt), nav.state().q_IB).norm();
    }
    err[c] = AttError(q_true(n * kDt), nav.state().q_IB).norm();
  }
  const double x = W * kDt;
  const double rate_uncorrected =
      2.0 * W * std::pow(std::sin(0.5 * a), 2) * (1.0 - std::sin(x) / x);
  const double rate_corrected = W * a * a * std::pow(x, 4) / 60.0;
  const double drift_corrected = (err[0] - err1[0]) / (T - n1 * kDt);
  const double bound_corrected = rate_uncorrected * kDt + rate_corrected * T;
  std::printf(
      "  coning 10 s: with correction %.3e rad (bound %.3e), drift %.3e rad/s (theory %.3e); "
      "without %.3e rad (theory %.3e)\n",
      err[0], 1.2 * bound_corrected, drift_corrected, rate_corrected, err[1], rate_uncorrected * T);
  EXPECT_NEAR(err[1], rate_uncorrected * T, 0.1 * rate_uncorrected * T);
  EXPECT_NEAR(drift_corrected, rate_corrected, 0.1 * rate_corrected);
  EXPECT_LT(err[0], 1.2 * bound_corrected);
  EXPECT_GT((err[1] - err1[1]) / (T - n1 * kDt), 1e3 * drift_corrected);
  EXPECT_GT(err[1], 300.0 * err[0]);
}

// --- 3. Constant inertial specific force, spinning body, no gravitation -----------------------
// R_IB(t) = R0 exp(t [w x]) (w constant, body axes), f_B = R_BI a with a fixed in I; exact
// dv_k = (integral of exp(-t [w x]) dt) R0^T a in closed form (Rodrigues). Truth: v0 + a t,
// p0 + v0 t + a t^2 / 2. The second-order rotation + sculling algorithm leaves, per interval,
// + dt^3 |w|^2 a_perp / 6 (a_perp: the part of a normal to the spin axis; derivation: the
// exact integral of R f is dt f0, the algorithm gives dt (1 - [w x]^2 dt^2 / 6) f0): a velocity
// error (dt^2 / 6) |w|^2 a_perp t and a position error of half that times t. Checked: the error
// vectors equal these predictions within 2% (plus round-off 1e-9 m/s, 1e-7 m), and |dv| <
// 1e-5 of |v|. Without the rotation correction the error would be ~ |w x a| dt t / 2 = 0.7 m/s.
TEST(Navigation, ConstantInertialForceOnSpinningBody) {
  const Earth earth;
  const Gravity gravity = NoGravity();
  const Vec3 w(0.4, -0.3, 0.5);   // rad/s, body axes
  const Vec3 a(2.0, -3.0, 20.0);  // m/s^2, inertial
  const Vec3 p0(1e3, 2e3, -5e2), v0(100.0, 50.0, -20.0);
  const double T = 10.0;
  const int n = static_cast<int>(std::lround(T / kDt));
  const Mat3 Wx = Skew(w);
  const double wn = w.norm();
  const Mat3 R0 = kQ0.toRotationMatrix();
  const Vec3 a_B0 = R0.transpose() * a;
  auto dv = [&](double t0, double t1) {  // integral of exp(-t Wx) R0^T a
    const Mat3 M =
        (t1 - t0) * Mat3::Identity() - (std::cos(wn * t0) - std::cos(wn * t1)) / (wn * wn) * Wx +
        ((t1 - t0) / (wn * wn) - (std::sin(wn * t1) - std::sin(wn * t0)) / (wn * wn * wn)) * Wx *
            Wx;
    return Vec3(M * a_B0);
  };
  ASSERT_LT(
      (dv(3.21, 3.21 + kDt) -
       Integrate([&](double t) { return Vec3(AxisAngle(-wn * t, w) * a_B0); }, 3.21, 3.21 + kDt))
          .norm(),
      1e-14);
  NavState x0;
  x0.p_IB_I = p0;
  x0.v_IB_I = v0;
  x0.q_IB = kQ0;
  StrapdownNavigator nav(earth, gravity, x0);
  for (int k = 0; k < n; ++k) nav.Update(w * kDt, dv(k * kDt, (k + 1) * kDt), kDt, Vec3::Zero());
  const Vec3 w_I = R0 * w;
  const Vec3 a_perp = a - w_I.dot(a) / (wn * wn) * w_I;
  const Vec3 dv_pred = kDt * kDt / 6.0 * wn * wn * a_perp * T;
  const Vec3 dp_pred = 0.5 * dv_pred * T;
  const Vec3 dv_err = nav.state().v_IB_I - (v0 + a * T);
  const Vec3 dp_err = nav.state().p_IB_I - (p0 + v0 * T + 0.5 * a * T * T);
  std::printf(
      "  constant force, spinning: |v err| %.3e m/s (predicted %.3e, misfit %.1e), |p err| %.3e m "
      "(predicted %.3e, misfit %.1e)\n",
      dv_err.norm(), dv_pred.norm(), (dv_err - dv_pred).norm(), dp_err.norm(), dp_pred.norm(),
      (dp_err - dp_pred).norm());
  EXPECT_LT((dv_err - dv_pred).norm(), 0.02 * dv_pred.norm() + 1e-9);
  EXPECT_LT((dp_err - dp_pred).norm(), 0.02 * dp_pred.norm() + 1e-7);
  EXPECT_LT(dv_err.norm(), 1e-5 * (v0 + a * T).norm());
  EXPECT_LT(AttError(kQ0 * AxisAngle(wn * T, w), nav.state().q_IB).norm(), 1e-11);
}

// --- 4. At rest on the rotating WGS-84 Earth, NormalGravity ------------------------------------
// A body fixed to the Earth at a geodetic point: omega_IB_B = R_BE omega_IE, and the specific
// force f = a - g, in E axes omega x (omega x p_E) - g_E(p_E), is constant in body axes, so the
// exact increments are f_B dt and omega_B dt. The algorithm's residuals are of order
// (omega_IE dt)^2 ~ 5e-13 relative and round-off (1e-16 * 6.4e6 m per step, 3e4 steps:
// <~ 2e-5 m if coherent); the vertical channel amplifies by cosh(300 s / 570 s) ~ 1.1. Bounds
// over 300 s: position 1 mm, v_ned 1e-5 m/s, altitude 1 mm, attitude 1e-10 rad, vs 4.5 m and
// 0.03 m/s that a 1e-4 m/s^2 gravitation mismatch (J2 instead of NormalGravity) would give.
TEST(Navigation, StationaryOnRotatingEarth) {
  const Earth earth;
  const Gravity gravity;  // NormalGravity
  ASSERT_EQ(gravity.params().model, GravityParams::Model::NormalGravity);
  const double lat = 28.5 * dynamics::kDegToRad, lon = -80.6 * dynamics::kDegToRad, alt = 10.0;
  const Vec3 p_E = earth.GeodeticToEcef(lat, lon, alt);
  const Mat3 R_EN = Earth::R_EN(lat, lon);
  const Mat3 R_NB = dynamics::RotationFromEuler321({1.2, 85.0 * dynamics::kDegToRad, 0.3});
  const Mat3 R_EB = R_EN * R_NB;
  const Vec3 wE = earth.omega_IE_I();
  const Vec3 f_B = R_EB.transpose() * (wE.cross(wE.cross(p_E)) - gravity.GravitationEcef(p_E));
  const Vec3 w_B = R_EB.transpose() * wE;
  NavState x0;  // t = 0: I = E
  x0.p_IB_I = p_E;
  x0.v_IB_I = wE.cross(p_E);
  x0.q_IB = Quat(R_EB);
  StrapdownNavigator nav(earth, gravity, x0);
  const int n = 30000;
  double max_p = 0.0, max_v = 0.0, max_h = 0.0, max_att = 0.0;
  for (int k = 1; k <= n; ++k) {
    nav.Update(w_B * kDt, f_B * kDt, kDt, Vec3::Zero());
    if (k % 100 != 0) continue;
    const double t = k * kDt;
    const FlightState s = nav.ToFlightState(w_B);
    max_p = std::max(max_p, (nav.state().p_IB_I - earth.R_IE(t) * p_E).norm());
    max_v = std::max(max_v, s.v_ned_m_s.norm());
    max_h = std::max(max_h, std::abs(s.alt_m - alt));
    max_att = std::max(max_att, RotVec(Quat(R_NB.transpose() * s.R_NB)).norm());
    ASSERT_NEAR(s.t_s, t, 1e-9);
  }
  std::printf("  stationary 300 s: max |dp| %.2e m, |v_ned| %.2e m/s, |dh| %.2e m, att %.2e rad\n",
              max_p, max_v, max_h, max_att);
  EXPECT_LT(max_p, 1e-3);
  EXPECT_LT(max_v, 1e-5);
  EXPECT_LT(max_h, 1e-3);
  EXPECT_LT(max_att, 1e-10);
}

// --- 5. Lever arm -------------------------------------------------------------------------------
// Rotation about a fixed axis u at rate w(t) = w0 + w1 cos(W t) (angle w0 t + w1 sin(W t) / W,
// w_dot(0) = 0), CG accelerating at a fixed a along the spin axis (so the rotation residual of
// case 3 is zero), IMU at r from the CG: f_imu_B = R_BI a + w_dot u x r + w^2 u x (u x r),
// integrated by quadrature. The estimated w_dot_k = (w_k - w_{k-1}) / dt is the rate derivative
// half an interval before the centre of interval k, so it is short by w_ddot dt / 2; the CG
// velocity error is then predicted as e(t) = (dt / 2) integral_0^t R_IB w_ddot dt' (u x r)
// (the other residuals, (w dt)^2 terms, are ~1e-4 of it). Checked: the navigated error stays
// within 10% of max|e| of this prediction, and is > 50x smaller than without the removal
// (which leaves the IMU's relative velocity R (w u x r), ~3 m/s).
TEST(Navigation, LeverArmRemoval) {
  const Earth earth;
  const Gravity gravity = NoGravity();
  const Vec3 u = Vec3(1.0, 0.2, -0.1).normalized();
  const double w0 = 1.0, w1 = 0.5, W = 3.0, T = 10.0;
  const Vec3 r(-2.0, 0.3, -0.2);
  const Mat3 R0 = kQ0.toRotationMatrix();
  const Vec3 a = 25.0 * (R0 * u);
  const Vec3 p0(6.4e6, 0.0, 0.0), v0(0.0, 400.0, 100.0);
  auto angle = [&](double t) { return w0 * t + w1 * std::sin(W * t) / W; };
  auto rate = [&](double t) { return w0 + w1 * std::cos(W * t); };
  auto rate_dot = [&](double t) { return -w1 * W * std::sin(W * t); };
  auto rate_ddot = [&](double t) { return -w1 * W * W * std::cos(W * t); };
  auto R_IB = [&](double t) { return Mat3(R0 * AxisAngle(angle(t), u).toRotationMatrix()); };
  const Vec3 uxr = u.cross(r), uuxr = u.cross(uxr);
  auto f_imu = [&](double t) {
    return Vec3(R_IB(t).transpose() * a + rate_dot(t) * uxr + rate(t) * rate(t) * uuxr);
  };
  const int n = static_cast<int>(std::lround(T / kDt));
  std::vector<Vec3> dth(n), dvs(n), e_pred(n);
  Vec3 e = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    const double t0 = k * kDt, t1 = t0 + kDt;
    dth[k] = (angle(t1) - angle(t0)) * u;
    dvs[k] = Integrate(f_imu, t0, t1);
    e += 0.5 * kDt *
         Integrate([&](double t) { return Vec3(R_IB(t) * (rate_ddot(t) * uxr)); }, t0, t1);
    e_pred[k] = e;
  }
  double max_pred = 0.0;
  for (const Vec3& x : e_pred) max_pred = std::max(max_pred, x.norm());

  double max_err[2] = {0.0, 0.0}, max_misfit = 0.0;
  for (int c = 0; c < 2; ++c) {
    NavState x0;
    x0.p_IB_I = p0;
    x0.v_IB_I = v0;
    x0.q_IB = kQ0;
    StrapdownNavigator nav(earth, gravity, x0);
    for (int k = 0; k < n; ++k) {
      nav.Update(dth[k], dvs[k], kDt, c == 0 ? r : Vec3::Zero());
      const double t = (k + 1) * kDt;
      const Vec3 err = nav.state().v_IB_I - (v0 + a * t);
      max_err[c] = std::max(max_err[c], err.norm());
      if (c == 0) max_misfit = std::max(max_misfit, (err - e_pred[k]).norm());
    }
  }
  std::printf(
      "  lever arm: max CG velocity error %.3e m/s (lag prediction max %.3e, misfit %.2e); "
      "without removal %.3f m/s\n",
      max_err[0], max_pred, max_misfit, max_err[1]);
  EXPECT_LT(max_misfit, 0.1 * max_pred);
  EXPECT_LT(max_err[0], 1.1 * max_pred);
  EXPECT_GT(max_err[1], 50.0 * max_err[0]);
}

// --- 6. Initial alignment errors ---------------------------------------------------------------
// Measured back at the true position: NED components of the position error and of the
// Earth-relative velocity error (R_IN = R_IE(t) R_EN(lat, lon)), body rotation vector of
// q_true^-1 q_nav. Pure arithmetic: bounds 1e-8 m, 1e-11 m/s, 1e-14 rad (round-off on 6.4e6 m,
// 1e3 m/s, O(1) quaternions).
TEST(Navigation, PerturbInitialStateAppliesTheGivenErrors) {
  const Earth earth;
  const double t = 123.4;
  NavState truth;
  truth.t_s = t;
  truth.p_IB_I = earth.PositionEcefToInertial(earth.GeodeticToEcef(0.7, 0.35, 5e3), t);
  truth.v_IB_I = Vec3(300.0, -800.0, 1200.0);
  truth.q_IB = kQ0;
  AlignmentErrors err;
  err.attitude_rad = Vec3(1e-3, -2e-3, 5e-4);
  err.position_ned_m = Vec3(10.0, -20.0, 5.0);
  err.velocity_ned_m_s = Vec3(0.1, -0.2, 0.05);
  const NavState x = PerturbInitialState(truth, earth, err);

  const dynamics::Geodetic geo =
      earth.EcefToGeodetic(earth.PositionInertialToEcef(truth.p_IB_I, t));
  const Mat3 R_IN = earth.R_IE(t) * Earth::R_EN(geo.lat_rad, geo.lon_rad);
  const Vec3 wI = earth.omega_IE_I();
  const Vec3 dp_ned = R_IN.transpose() * (x.p_IB_I - truth.p_IB_I);
  const Vec3 dv_ned = R_IN.transpose() *
                      ((x.v_IB_I - wI.cross(x.p_IB_I)) - (truth.v_IB_I - wI.cross(truth.p_IB_I)));
  const Vec3 datt = AttError(truth.q_IB, x.q_IB);
  std::printf("  alignment errors: misfit p %.1e m, v %.1e m/s, att %.1e rad\n",
              (dp_ned - err.position_ned_m).norm(), (dv_ned - err.velocity_ned_m_s).norm(),
              (datt - err.attitude_rad).norm());
  EXPECT_LT((dp_ned - err.position_ned_m).norm(), 1e-8);
  EXPECT_LT((dv_ned - err.velocity_ned_m_s).norm(), 1e-11);
  EXPECT_LT((datt - err.attitude_rad).norm(), 1e-14);
  EXPECT_EQ(x.t_s, t);
  EXPECT_NEAR(x.q_IB.norm(), 1.0, 1e-15);
  // The body-axis (right) convention: R_IB_nav = R_IB_true exp([att x]).
  const Mat3 R_expect = kQ0.toRotationMatrix() *
                        AxisAngle(err.attitude_rad.norm(), err.attitude_rad).toRotationMatrix();
  EXPECT_LT((x.q_IB.toRotationMatrix() - R_expect).norm(), 1e-15);
  // Zero errors: the truth itself.
  const NavState same = PerturbInitialState(truth, earth, AlignmentErrors{});
  EXPECT_EQ(same.p_IB_I, truth.p_IB_I);
  EXPECT_EQ(same.v_IB_I, truth.v_IB_I);
  EXPECT_LT(AttError(truth.q_IB, same.q_IB).norm(), 1e-15);
}

// --- 7. ToFlightState = the truth model's FlightState
// --------------------------------------------- A state at t = 123.4 s given to
// dynamics::RocketModel::Outputs and to the navigator: the FlightState fields (as
// scenarios/closed_loop.cpp fills them from ModelOutputs) agree to round-off. Also against
// independently built values (geodetic point, NED velocity, Euler angles): 1e-9 m/s, 1e-6 m
// (GeographicLib inverse), 1e-12 rad.
TEST(Navigation, ToFlightStateMatchesTruthModelOutputs) {
  dynamics::EnvironmentParams env;
  env.atmosphere = false;
  dynamics::VehicleParams veh;
  dynamics::StageParams s;
  s.name = "s";
  s.dry.mass_kg = 100.0;
  s.dry.inertia_kg_m2 = Vec3(1.0, 2.0, 3.0).asDiagonal();
  veh.stages = {s};
  const dynamics::RocketModel model(env, veh);
  const Earth& earth = model.earth();
  const Gravity gravity(env.gravity);

  const double t = 123.4, lat = -0.6, lon = 2.5, alt = 35e3;
  const Vec3 v_ned(150.0, -320.0, -60.0), w_B(0.01, -0.02, 0.3);
  const dynamics::Euler321 eul{-2.0, 0.6, 0.9};
  const Vec3 p_E = earth.GeodeticToEcef(lat, lon, alt);
  const Mat3 R_EN = Earth::R_EN(lat, lon), R_NB = dynamics::RotationFromEuler321(eul);
  NavState x;
  x.t_s = t;
  x.p_IB_I = earth.PositionEcefToInertial(p_E, t);
  x.v_IB_I = earth.VelocityEcefToInertial(p_E, R_EN * v_ned, t);
  x.q_IB = Quat(earth.R_IE(t) * R_EN * R_NB);

  std::vector<double> y(static_cast<std::size_t>(model.state_size()), 0.0), ydot(y.size());
  for (int i = 0; i < 3; ++i) {
    y[dynamics::StateLayout::kPos + i] = x.p_IB_I[i];
    y[dynamics::StateLayout::kVel + i] = x.v_IB_I[i];
    y[dynamics::StateLayout::kOmega + i] = w_B[i];
  }
  y[dynamics::StateLayout::kQuat] = x.q_IB.w();
  y[dynamics::StateLayout::kQuat + 1] = x.q_IB.x();
  y[dynamics::StateLayout::kQuat + 2] = x.q_IB.y();
  y[dynamics::StateLayout::kQuat + 3] = x.q_IB.z();
  dynamics::DiscreteState d;
  d.attached[0] = true;
  dynamics::ModelOutputs o;
  model.Outputs(t, y.data(), d, ydot.data(), &o);

  const StrapdownNavigator nav(earth, gravity, x);
  const FlightState f = nav.ToFlightState(w_B);
  EXPECT_EQ(f.t_s, o.t_s);
  EXPECT_EQ(f.p_IB_I, o.p_IB_I);
  EXPECT_EQ(f.v_IB_I, o.v_IB_I);
  EXPECT_EQ(f.omega_IB_B, o.omega_IB_B);
  EXPECT_LT((f.v_ned_m_s - o.v_ned_m_s).norm(), 1e-12);
  EXPECT_LT((f.R_NB - o.R_NB).norm(), 1e-15);
  EXPECT_NEAR(f.alt_m, o.geodetic.alt_m, 1e-9);
  // Against the values the state was built from.
  EXPECT_LT((f.v_ned_m_s - v_ned).norm(), 1e-9);
  EXPECT_LT(RotVec(Quat(R_NB.transpose() * f.R_NB)).norm(), 1e-12);
  EXPECT_NEAR(f.alt_m, alt, 1e-6);
}

// --- 8. Perfect increments of a truth flight --------------------------------------------------
// End to end with the truth model (CVODE): one thrusting stage with gimbal and roll-torque
// commands (no autopilot: the rates grow from 0.3 to 1.6 rad/s, omega_dot up to 1.1 rad/s^2,
// omega and omega_dot not parallel), IMU 3 m ahead of the CG and off axis, rotating WGS-84
// Earth, NormalGravity, vacuum, 30 s. The navigator gets TakeIncrements and the lever arm
// imu - cg at the interval's end. Its first-order error is the contract's omega_dot lag
// (case 5): per interval (omega_dot_avg - omega_dot_est) x r dt with the estimate half an
// interval early, predicted from the truth's omega_dot at the interval ends as
// e += R_IB(mid) ((wd_k - wd_{k-1}) / 2 x r) dt (first interval: the estimate is 0, so
// R_IB(mid) (wd_avg x r) dt). Checked: the velocity error minus e stays below 15% of max|e|
// (measured ~9%) and falls by > 2.5x from 100 to 200 Hz (second order: 4x; an unexplained
// first-order error: 2x); the same for v_ned; position error <= 30 s x max velocity error;
// attitude error < 2e-7 rad (second-order coning residual of the varying rates, falls 4x at
// 200 Hz; the truth's attitude tolerance is 1e-9); without the lever arm the velocity error
// is > 30x larger.
struct TruthFlightErrors {
  double v = 0, v_pred = 0, v_misfit = 0, vned_misfit = 0, p = 0, h = 0, att = 0;
};

TruthFlightErrors FlyTruth(double dt, bool lever_arm) {
  dynamics::TruthParams p;
  p.environment.atmosphere = false;
  p.initial.lat_rad = 0.5;
  p.initial.lon_rad = -1.4;
  p.initial.alt_m = 2e3;
  p.initial.v_ned_m_s = Vec3(20.0, 5.0, -100.0);
  p.initial.euler = {0.2, 1.2, -0.3};
  p.initial.omega_IB_B_rad_s = Vec3(0.3, -0.05, 0.04);
  dynamics::StageParams s;
  s.name = "s";
  s.dry.mass_kg = 2000.0;
  s.dry.cg_m = Vec3(5.0, 0, 0);
  s.dry.inertia_kg_m2 = Vec3(800, 12000, 12500).asDiagonal();
  s.propellant_mass_kg = 3000.0;
  s.propellant_cg_full_m = Vec3(4.0, 0, 0);
  s.propellant_cg_empty_m = Vec3(2.0, 0, 0);
  s.propellant_inertia_full_kg_m2 = Vec3(900, 9000, 9000).asDiagonal();
  dynamics::EngineParams& e = s.engine.emplace();
  e.thrust_vac_N = 100e3;
  e.isp_vac_s = 310.0;
  s.ignition_time_s = 0.0;
  p.vehicle.stages = {s};
  p.vehicle.imu_position_m = Vec3(7.5, 0.4, -0.25);
  p.vehicle.tvc.max_roll_torque_Nm = 4000.0;

  dynamics::TruthSimulation sim(p);
  const Earth& earth = sim.model().earth();
  const Gravity gravity(p.environment.gravity);
  dynamics::ModelOutputs o;
  sim.Outputs(&o);
  NavState x0;
  x0.t_s = o.t_s;
  x0.p_IB_I = o.p_IB_I;
  x0.v_IB_I = o.v_IB_I;
  x0.q_IB = o.q_IB;
  StrapdownNavigator nav(earth, gravity, x0);
  std::vector<dynamics::SimEvent> events;
  Vec3 dth, dv;
  sim.TakeIncrements(&dth, &dv);
  TruthFlightErrors m;
  Vec3 e_pred = Vec3::Zero(), wd_prev = o.omega_dot_B,
       r_prev = p.vehicle.imu_position_m - o.mass.cg_m;
  Quat q_prev = o.q_IB;
  const int n = static_cast<int>(std::lround(30.0 / dt));
  for (int k = 1; k <= n; ++k) {
    const double tk = k * dt;
    const int second = static_cast<int>(std::floor(tk + 1e-9));
    const dynamics::Command cmd{0.005 * std::sin(0.7 * tk), -0.0035 * std::cos(1.1 * tk),
                                second % 2 ? 300.0 : -210.0};
    sim.Advance(tk, cmd, &events);
    sim.TakeIncrements(&dth, &dv);
    sim.Outputs(&o);
    const Vec3 r = p.vehicle.imu_position_m - o.mass.cg_m;
    nav.Update(dth, dv, dt, lever_arm ? r : Vec3::Zero());

    const Vec3 wd_err =
        k == 1 ? Vec3(0.5 * (wd_prev + o.omega_dot_B)) : Vec3(0.5 * (o.omega_dot_B - wd_prev));
    e_pred += q_prev.slerp(0.5, o.q_IB) * wd_err.cross(0.5 * (r + r_prev)) * dt;
    wd_prev = o.omega_dot_B;
    r_prev = r;
    q_prev = o.q_IB;

    const FlightState f = nav.ToFlightState(o.omega_IB_B);
    const Vec3 dv_I = f.v_IB_I - o.v_IB_I;
    const Mat3 R_NI = o.R_NB * o.q_IB.conjugate().toRotationMatrix();
    m.v = std::max(m.v, dv_I.norm());
    m.v_pred = std::max(m.v_pred, e_pred.norm());
    m.v_misfit = std::max(m.v_misfit, (dv_I - e_pred).norm());
    m.vned_misfit = std::max(m.vned_misfit, (f.v_ned_m_s - o.v_ned_m_s - R_NI * e_pred).norm());
    m.p = std::max(m.p, (f.p_IB_I - o.p_IB_I).norm());
    m.h = std::max(m.h, std::abs(f.alt_m - o.geodetic.alt_m));
    m.att = std::max(m.att, RotVec(Quat(o.R_NB.transpose() * f.R_NB)).norm());
  }
  EXPECT_FALSE(sim.terminated());
  return m;
}

TEST(Navigation, PerfectIncrementsOfTruthFlight) {
  const TruthFlightErrors a = FlyTruth(0.01, true), b = FlyTruth(0.005, true),
                          c = FlyTruth(0.01, false);
  std::printf(
      "  truth flight 30 s, 100 Hz: max |dv| %.2e m/s, lag prediction %.2e, misfit %.2e "
      "(v_ned %.2e); |dp| %.2e m, |dh| %.2e m, att %.2e rad\n",
      a.v, a.v_pred, a.v_misfit, a.vned_misfit, a.p, a.h, a.att);
  std::printf("  200 Hz: misfit %.2e m/s, att %.2e rad; 100 Hz without lever arm: |dv| %.2e m/s\n",
              b.v_misfit, b.att, c.v);
  EXPECT_LT(a.v_misfit, 0.15 * a.v_pred);
  EXPECT_LT(a.vned_misfit, 0.15 * a.v_pred);
  EXPECT_LT(b.v_misfit, a.v_misfit / 2.5);
  EXPECT_LT(a.p, 30.0 * a.v);
  EXPECT_LT(a.h, a.p + 1e-6);
  EXPECT_LT(a.att, 2e-7);
  EXPECT_GT(c.v, 30.0 * a.v);
}

// --- Update does not allocate -------------------------------------------------------------------
TEST(Navigation, UpdateDoesNotAllocate) {
  const Earth earth;
  const Gravity gravity;  // NormalGravity (GeographicLib)
  NavState x0;
  x0.p_IB_I = earth.GeodeticToEcef(0.5, 0.2, 100.0);
  x0.q_IB = kQ0;
  StrapdownNavigator nav(earth, gravity, x0);
  ASSERT_TRUE(support::CountsAllocations());
  const long before = support::AllocationCount();
  for (int k = 0; k < 1000; ++k) {
    nav.Update(Vec3(1e-3, -2e-3, 3e-3), Vec3(0.1, 0.0, -0.098), kDt, Vec3(1.0, 0.2, -0.1));
  }
  const FlightState f = nav.ToFlightState(Vec3::Zero());
  EXPECT_EQ(support::AllocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(f.alt_m));
}

}  // namespace
}  // namespace rocketsim::gnc
