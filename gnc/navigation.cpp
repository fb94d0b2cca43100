#include "gnc/navigation.h"

#include <Eigen/Geometry>
#include <cmath>

namespace rocketsim::gnc {
namespace {

// Unit quaternion of the rotation vector phi (rotation by |phi| about phi / |phi|).
Quat QuatExp(const Vec3& phi) {
  const double a2 = phi.squaredNorm();
  const double a = std::sqrt(a2);
  double c, s;  // cos(a/2), sin(a/2)/a
  if (a < 1e-4) {
    // Taylor series; the truncation (a^4/3840 relative) is below round-off for a < 1e-4.
    c = 1.0 - a2 / 8.0 + a2 * a2 / 384.0;
    s = 0.5 - a2 / 48.0 + a2 * a2 / 3840.0;
  } else {
    c = std::cos(0.5 * a);
    s = std::sin(0.5 * a) / a;
  }
  return Quat(c, s * phi.x(), s * phi.y(), s * phi.z());
}

// Gravitation in I components at the inertial position p_I at time t.
Vec3 GravitationInertial(const dynamics::Earth& earth, const dynamics::Gravity& gravity,
                         const Vec3& p_I, double t_s) {
  const Mat3 R_IE = earth.R_IE(t_s);
  return R_IE * gravity.GravitationEcef(R_IE.transpose() * p_I);
}

}  // namespace

NavState PerturbInitialState(const NavState& truth, const dynamics::Earth& earth,
                             const AlignmentErrors& errors) {
  const Mat3 R_IE = earth.R_IE(truth.t_s);
  const dynamics::Geodetic geo = earth.EcefToGeodetic(R_IE.transpose() * truth.p_IB_I);
  const Mat3 R_IN = R_IE * dynamics::Earth::R_EN(geo.lat_rad, geo.lon_rad);

  NavState x = truth;
  const Vec3 dp_I = R_IN * errors.position_ned_m;
  x.p_IB_I = truth.p_IB_I + dp_I;
  // Earth-relative velocity error: (v - w_IE x p) changes by R_IN dv_ned.
  x.v_IB_I = truth.v_IB_I + R_IN * errors.velocity_ned_m_s + earth.omega_IE_I().cross(dp_I);
  x.q_IB = (truth.q_IB * QuatExp(errors.attitude_rad)).normalized();
  return x;
}

StrapdownNavigator::StrapdownNavigator(const dynamics::Earth& earth,
                                       const dynamics::Gravity& gravity, const NavState& initial,
                                       NavigationOptions options)
    : earth_(earth), gravity_(gravity), opt_(options), x_(initial) {
  x_.q_IB.normalize();
  g_prev_I_ = GravitationInertial(earth_, gravity_, x_.p_IB_I, x_.t_s);
}

void StrapdownNavigator::Update(const Vec3& dtheta_rad, const Vec3& dv_m_s, double dt_s,
                                const Vec3& lever_arm_B_m) {
  const double dt = dt_s;
  const double t1 = x_.t_s + dt;

  // Lever arm: the IMU senses (w_dot x r + w x (w x r)) more than the CG. w is the interval
  // average rate; w_dot the difference of consecutive interval averages over the distance of
  // their centres (0 at the first interval).
  const Vec3 w = dtheta_rad / dt;
  Vec3 w_dot = Vec3::Zero();
  if (have_prev_) w_dot = (w - prev_w_) / (0.5 * (dt + prev_dt_));
  const Vec3& r = lever_arm_B_m;
  const Vec3 dv_cg = dv_m_s - (w_dot.cross(r) + w.cross(w.cross(r))) * dt;

  // Attitude: two-sample coning correction.
  Vec3 phi = dtheta_rad;
  if (have_prev_ && opt_.coning_correction) phi += prev_dtheta_.cross(dtheta_rad) / 12.0;

  // Specific-force velocity increment in the body axes at the start of the interval:
  // rotation correction and two-sample sculling.
  Vec3 dv_B = dv_cg + 0.5 * dtheta_rad.cross(dv_cg);
  if (have_prev_ && opt_.sculling_correction) {
    dv_B += (prev_dtheta_.cross(dv_cg) + prev_dv_.cross(dtheta_rad)) / 12.0;
  }
  const Vec3 dv_sf_I = x_.q_IB * dv_B;  // R_IB(k-1)

  // Gravitation by the trapezoidal rule, the end value at a predicted end position.
  const Vec3& p0 = x_.p_IB_I;
  const Vec3 v0 = x_.v_IB_I;
  const Vec3 p_pred = p0 + (v0 + 0.5 * (dv_sf_I + g_prev_I_ * dt)) * dt;
  const Vec3 g_end = GravitationInertial(earth_, gravity_, p_pred, t1);
  const Vec3 v1 = v0 + dv_sf_I + 0.5 * (g_prev_I_ + g_end) * dt;

  x_.p_IB_I = p0 + 0.5 * (v0 + v1) * dt;
  x_.v_IB_I = v1;
  x_.q_IB = (x_.q_IB * QuatExp(phi)).normalized();
  x_.t_s = t1;
  // The next interval's start value: the predicted end differs from the end position by
  // (g_end - g_prev) dt^2 / 4, a few nanometres, so re-evaluating gravitation there would
  // change it by about 1e-14 m/s^2 (the gradient is 3e-6 /s^2).
  g_prev_I_ = g_end;

  prev_dtheta_ = dtheta_rad;
  prev_dv_ = dv_cg;
  prev_w_ = w;
  prev_dt_ = dt;
  have_prev_ = true;
}

FlightState StrapdownNavigator::ToFlightState(const Vec3& omega_IB_B) const {
  // As dynamics::RocketModel computes its ModelOutputs from the truth state.
  const Mat3 R_IE = earth_.R_IE(x_.t_s);
  const Vec3 p_E = R_IE.transpose() * x_.p_IB_I;
  const dynamics::Geodetic geo = earth_.EcefToGeodetic(p_E);
  const Mat3 R_EN = dynamics::Earth::R_EN(geo.lat_rad, geo.lon_rad);
  const Vec3 v_rel_I = x_.v_IB_I - earth_.omega_IE_I().cross(x_.p_IB_I);
  const Vec3 v_E = R_IE.transpose() * v_rel_I;

  FlightState s;
  s.t_s = x_.t_s;
  s.p_IB_I = x_.p_IB_I;
  s.v_IB_I = x_.v_IB_I;
  s.v_ned_m_s = R_EN.transpose() * v_E;
  s.R_NB = R_EN.transpose() * R_IE.transpose() * x_.q_IB.toRotationMatrix();
  s.omega_IB_B = omega_IB_B;
  s.alt_m = geo.alt_m;
  return s;
}

}  // namespace rocketsim::gnc
