// Strapdown inertial navigation in the inertial frame I of the truth model (Earth-centred,
// equal to ECEF at t = 0), at the IMU rate, from the fault-tolerant delta-angle and
// delta-velocity increments of one IMU interval.
//
// Per interval k of length dt (increments dtheta_k = integral of omega_IB_B, dv_k = integral
// of the specific force at the IMU, both body axes):
//  - lever arm: the terms (omega_dot x r + omega x (omega x r)) dt that the IMU senses at
//    r = imu - cg (body axes) but the CG does not are removed from dv_k first, in body axes:
//    dv_k <- dv_k - (...) dt, with omega = dtheta_k / dt (interval average) and omega_dot =
//    (omega_k - omega_{k-1}) / ((dt_k + dt_{k-1}) / 2) (difference of consecutive interval
//    averages, i.e. centred half an interval before the interval's centre; 0 at the first
//    interval). The corrected dv_k is the one used below and kept as dv_{k-1};
//  - attitude: rotation vector phi = dtheta_k + (1/12) dtheta_{k-1} x dtheta_k (two-sample
//    coning correction, exact for classical coning to second order), q_IB <- q_IB exp(phi),
//    normalised;
//  - velocity: dv_I = R_IB(k-1) (dv_k + 1/2 dtheta_k x dv_k
//    + 1/12 (dtheta_{k-1} x dv_k + dv_{k-1} x dtheta_k)) (rotation and two-sample sculling
//    corrections), plus gravitation (the configured Gravity model, evaluated in ECEF at the
//    rotated position R_EI(t) p_I) integrated by the trapezoidal rule, its end value at the
//    predicted end position p + (v + (dv_I + g dt) / 2) dt;
//  - position: trapezoidal on velocity; the gravitation at the new position is kept for the
//    next interval.
// At the first interval (no previous increments) the coning and sculling terms are zero.
// The rotation correction, like the rest of this second-order algorithm, neglects the
// second-order terms of the attitude change within the interval: for a body turning at rate
// w under a specific force f fixed in I, it leaves a velocity error rate of about
// (w dt)^2 / 6 times the part of f normal to w. The half-interval lag of omega_dot is first
// order: it leaves a CG velocity error (dt / 2) integral of R_IB (omega_ddot x r) dt, which
// telescopes for a fixed attitude but accumulates while the body turns.
// The navigated point is the vehicle CG (as the truth's p_IB_I, v_IB_I).
#pragma once

#include "dynamics/earth.h"
#include "dynamics/gravity.h"
#include "gnc/flight_state.h"

namespace rocketsim::gnc {

struct NavState {
  double t_s = 0.0;
  Vec3 p_IB_I = Vec3::Zero();
  Vec3 v_IB_I = Vec3::Zero();
  Quat q_IB = Quat::Identity();
};

// Initial alignment errors: a small rotation of the navigated body attitude with respect to
// the true one (rotation vector in body axes, rad: q_nav = q_true exp(attitude_rad)), and
// position and velocity errors in local NED axes at the true position (geodetic lat/lon of
// the true position). The velocity error is that of the Earth-relative velocity
// v - omega_IE x p, the v_ned of ToFlightState: p_nav = p + R_IN dp, v_nav = v + R_IN dv +
// omega_IE x (R_IN dp), with R_IN = R_IE(t) R_EN(lat, lon).
struct AlignmentErrors {
  Vec3 attitude_rad = Vec3::Zero();
  Vec3 position_ned_m = Vec3::Zero();
  Vec3 velocity_ned_m_s = Vec3::Zero();
};

// The true initial state perturbed by the alignment errors (at time truth.t_s).
NavState PerturbInitialState(const NavState& truth, const dynamics::Earth& earth,
                             const AlignmentErrors& errors);

// Switches for tests and studies. sculling_correction covers the two-sample (1/12) terms
// only; the rotation correction 1/2 dtheta x dv is always applied.
struct NavigationOptions {
  bool coning_correction = true;
  bool sculling_correction = true;
};

class StrapdownNavigator {
 public:
  // earth and gravity must outlive the navigator.
  StrapdownNavigator(const dynamics::Earth& earth, const dynamics::Gravity& gravity,
                     const NavState& initial, NavigationOptions options = {});

  // Advances by one IMU interval of dt_s (> 0). lever_arm_B_m: IMU position minus CG, body
  // axes, as the flight software knows it. No heap allocation.
  void Update(const Vec3& dtheta_rad, const Vec3& dv_m_s, double dt_s, const Vec3& lever_arm_B_m);

  const NavState& state() const { return x_; }
  // Gravitation at the current position (inertial axes), as the next Update() starts from.
  const Vec3& gravitation_I() const { return g_prev_I_; }

  // The navigated state as the flight software's FlightState (Earth-relative NED velocity,
  // body-to-NED attitude, geodetic altitude), with the body rate the caller supplies (e.g.
  // the last interval's fault-tolerant w_hat). Computed as dynamics::RocketModel computes
  // its ModelOutputs from the truth state, so a perfect navigation state gives the truth's
  // FlightState.
  FlightState ToFlightState(const Vec3& omega_IB_B) const;

 private:
  const dynamics::Earth& earth_;
  const dynamics::Gravity& gravity_;
  NavigationOptions opt_;
  NavState x_;
  // Previous interval: dtheta, lever-arm-corrected dv, average rate dtheta / dt, dt.
  Vec3 prev_dtheta_ = Vec3::Zero(), prev_dv_ = Vec3::Zero();
  Vec3 prev_w_ = Vec3::Zero();
  double prev_dt_ = 0.0;
  bool have_prev_ = false;
  Vec3 g_prev_I_ = Vec3::Zero();  // gravitation at the current position, I axes
};

}  // namespace rocketsim::gnc
