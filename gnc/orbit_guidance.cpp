#include "gnc/orbit_guidance.h"

#include <algorithm>
#include <cmath>

namespace rocketsim::gnc {

namespace {

// The thrust integrals over [0, T] of a(t) = ve / (tau - t) (constant thrust and mass
// flow: the acceleration of a rocket burning its mass down), docs/guidance.md:
//   b0 = int a, b1 = int a t, c0 = int (T - t) a, c1 = int (T - t) t a.
struct Integrals {
  double b0, b1, c0, c1;
};
Integrals ThrustIntegrals(double ve, double tau, double T) {
  Integrals k;
  k.b0 = -ve * std::log(1.0 - T / tau);
  k.b1 = k.b0 * tau - ve * T;
  k.c0 = k.b0 * T - k.b1;
  k.c1 = k.c0 * tau - 0.5 * ve * T * T;
  return k;
}

// Solves [b0 b1; c0 c1] [x; y] = [dv; dr].
void Solve2(const Integrals& k, double dv, double dr, double* x, double* y) {
  const double det = k.b0 * k.c1 - k.b1 * k.c0;
  *x = (k.c1 * dv - k.b1 * dr) / det;
  *y = (k.b0 * dr - k.c0 * dv) / det;
}

// Turns `from` toward `to` by at most max_angle (both unit).
Vec3 TurnToward(const Vec3& from, const Vec3& to, double max_angle) {
  const double c = std::clamp(from.dot(to), -1.0, 1.0);
  const double angle = std::acos(c);
  if (angle <= max_angle || angle < 1e-12) return to;
  Vec3 axis = from.cross(to);
  if (axis.norm() < 1e-12) axis = from.unitOrthogonal();
  return Eigen::AngleAxisd(max_angle, axis.normalized()) * from;
}

}  // namespace

TargetPlane TargetPlaneThrough(const Vec3& r, const Vec3& v,
                               const std::optional<double>& inclination_rad, const Vec3& prefer) {
  // The plane of inclination i through r: n = (sin i cos l, sin i sin l, cos i) with n . r = 0,
  // i.e. rho cos(l - phi0) = -z cot i (rho, phi0: r's equatorial radius and longitude).
  TargetPlane out;
  out.normal_I = r.cross(v).normalized();
  if (!inclination_rad) return out;
  const double i = *inclination_rad;
  const double si = std::sin(i), ci = std::cos(i);
  if (std::fabs(si) < 1e-9) {
    out.normal_I = Vec3(0.0, 0.0, prefer.z() >= 0.0 ? 1.0 : -1.0);
    out.reachable = std::fabs(r.z()) <= 1e-6 * r.norm();
    return out;
  }
  const double rho = std::hypot(r.x(), r.y());
  const double phi0 = std::atan2(r.y(), r.x());
  // Beyond the reach of the inclination (|latitude| > i): the closest plane, i = |latitude|.
  const double c_raw = -r.z() * ci / (si * std::max(rho, 1.0));
  out.reachable = std::fabs(c_raw) <= 1.0 + 1e-12;
  const double d = std::acos(std::clamp(c_raw, -1.0, 1.0));
  Vec3 best = Vec3::Zero();
  for (const double l : {phi0 + d, phi0 - d}) {
    Vec3 n(si * std::cos(l), si * std::sin(l), ci);
    n -= n.dot(r.normalized()) * r.normalized();  // exactly in the plane's normal space
    n.normalize();
    if (best.isZero() || n.dot(prefer) > best.dot(prefer)) best = n;
  }
  out.normal_I = best;
  return out;
}

OrbitGuidance::OrbitGuidance(OrbitGuidanceParams p, const dynamics::EarthParams& earth)
    : p_(std::move(p)), earth_(earth) {}

OrbitGuidance::Solution OrbitGuidance::Solve(const Vec3& r_I, const Vec3& v_I, double accel,
                                             double T_guess) const {
  const double mu = p_.mu_m3_s2;
  const double r = r_I.norm();
  const Vec3 rhat = r_I / r;
  const Vec3 hhat = n_I_.cross(rhat).normalized();
  const double rdot = v_I.dot(rhat), vh = v_I.dot(hhat), vn = v_I.dot(n_I_), rn = r_I.dot(n_I_);
  const double ve = p_.exhaust_velocity_m_s, tau = ve / accel;
  const double rT = p_.reference_radius_m + p_.target.perigee_alt_m;
  const double aT =
      p_.reference_radius_m + 0.5 * (p_.target.perigee_alt_m + p_.target.apogee_alt_m);
  const double vT = std::sqrt(mu * (2.0 / rT - 1.0 / aT));  // at perigee, horizontal
  const double hT = rT * vT;
  Solution s;
  const double C0 = (mu / (r * r) - vh * vh / r) / accel;
  const double h0 = r * vh;
  // The steering coefficients for a time to go T (radial and out-of-plane channels).
  const auto coefficients = [&](double T, Solution* out) {
    const Integrals k = ThrustIntegrals(ve, tau, T);
    // Radial: r'' = a (A + B t) once the steering's C term cancels gravity less centrifugal.
    Solve2(k, 0.0 - rdot, rT - r - rdot * T, &out->A, &out->B);
    // Out of the target plane: the same form, to null the offset and its rate at T.
    Solve2(k, -vn, -rn - vn * T, &out->An, &out->Bn);
  };
  // Angular momentum short of the target after a burn of T: h0 + int r a f_theta dt - hT,
  // the integral by Simpson's rule along the predicted radial profile
  // r(t) = r0 + rdot0 t + A c0(t) + B c1(t), with f_theta = sqrt(1 - f_r^2 - f_n^2) and the
  // gravity term C of f_r linear in t between its present and its target value.
  const auto shortfall = [&](double T, const Solution& c) {
    const double CT = (mu / (rT * rT) - vT * vT / rT) / (accel / (1.0 - T / tau));
    constexpr int kN = 32;  // even
    double sum = 0.0;
    for (int j = 0; j <= kN; ++j) {
      const double t = T * j / kN;
      const Integrals kt = ThrustIntegrals(ve, tau, t);
      const double rt = r + rdot * t + c.A * kt.c0 + c.B * kt.c1;
      const double at = accel / (1.0 - t / tau);
      const double fr = std::clamp(c.A + c.B * t + C0 + (CT - C0) * t / T, -0.9, 0.9);
      const double fn = std::clamp(c.An + c.Bn * t, -0.5, 0.5);
      const double w = (j == 0 || j == kN) ? 1.0 : (j % 2 ? 4.0 : 2.0);
      sum += w * rt * at * std::sqrt(std::max(0.0, 1.0 - fr * fr - fn * fn));
    }
    return h0 + sum * T / (3.0 * kN) - hT;
  };
  double T = std::clamp(T_guess, 1.0, 0.999 * tau);
  for (int it = 0; it < 30; ++it) {
    coefficients(T, &s);
    const double g = shortfall(T, s);
    // Newton on T: the angular momentum gained by burning longer is about rT aT f_theta(T).
    const double step = std::clamp(-g / (rT * accel / (1.0 - T / tau)), -0.5 * T, 0.5 * T);
    const double Tn = std::clamp(T + step, 1e-2, 0.999 * tau);
    if (!std::isfinite(Tn)) break;
    const bool done = std::fabs(Tn - T) < 1e-4;
    T = Tn;
    if (done) {
      coefficients(T, &s);
      s.converged = true;
      break;
    }
  }
  s.T = T;
  return s;
}

OrbitGuidanceCommand OrbitGuidance::Hold(const Mat3& R_IN) const {
  OrbitGuidanceCommand cmd;
  cmd.thrust_dir_I = hold_IB_.col(0);
  cmd.R_NB = R_IN.transpose() * hold_IB_;
  cmd.attitude = dynamics::Euler321FromRotation(cmd.R_NB);
  return cmd;
}

void OrbitGuidance::ApplyThrustTrim(const FlightState& s, const Vec3& f_B, bool learn, double dt,
                                    OrbitGuidanceCommand* cmd) {
  // Thrust, not body axis: the measured thrust direction in the axes of the attitude last
  // commanded, t = R_cmd^T R_NB f_B / |f_B| (the engine's trim off the body axis and the
  // autopilot's standing attitude error together), filtered; the attitude is turned by the
  // rotation Q that takes t onto the x axis, so that R_cmd' t = R_cmd Q t = u_N. The filter
  // learns only while the engine thrusts (the tail-off's thrust keeps its direction).
  if (p_.thrust_trim_time_constant_s > 0.0 && learn && f_B.norm() > 1e-3) {
    const Vec3 t_B = (has_last_cmd_ ? Mat3(last_cmd_NB_.transpose() * s.R_NB) : Mat3::Identity()) *
                     f_B.normalized();
    thrust_B_ = thrust_B_.isZero()
                    ? t_B
                    : (thrust_B_ + dt / (p_.thrust_trim_time_constant_s + dt) * (t_B - thrust_B_))
                          .normalized();
  }
  cmd->R_NB = dynamics::RotationFromEuler321(cmd->attitude);
  if (!thrust_B_.isZero()) {
    const double angle = std::acos(std::clamp(thrust_B_.x(), -1.0, 1.0));
    st_.thrust_trim_rad = angle;
    if (angle > 1e-12) {
      const Vec3 axis = thrust_B_.cross(Vec3::UnitX()).normalized();
      const Mat3 Q =
          Eigen::AngleAxisd(std::min(angle, p_.max_thrust_trim_rad), axis).toRotationMatrix();
      cmd->attitude = dynamics::Euler321FromRotation(cmd->R_NB * Q);
      cmd->R_NB = dynamics::RotationFromEuler321(cmd->attitude);
    }
  }
  last_cmd_NB_ = cmd->R_NB;
  has_last_cmd_ = true;
}

void OrbitGuidance::Start(const FlightState& s, const Mat3& R_IN) {
  const Vec3& r_I = s.p_IB_I;
  const Vec3& v_I = s.v_IB_I;
  st_.started = true;
  st_.start_s = s.t_s;
  const TargetPlane plane =
      TargetPlaneThrough(r_I, v_I, p_.target.inclination_rad, r_I.cross(v_I).normalized());
  n_I_ = plane.normal_I;
  st_.plane_normal_I = n_I_;
  st_.target_reachable = plane.reachable;
  st_.target_inclination_rad = std::acos(std::clamp(n_I_.z(), -1.0, 1.0));
  last_dir_I_ = R_IN * s.R_NB.col(0);
  hold_IB_ = R_IN * s.R_NB;
}

OrbitGuidanceCommand OrbitGuidance::Update(const FlightState& s, double accel, double burn_left_s,
                                           double dt, const Vec3& f_B) {
  const double t = s.t_s;
  const Vec3& r_I = s.p_IB_I;
  const Vec3& v_I = s.v_IB_I;
  // Local NED in inertial axes at the believed position.
  const Mat3 R_IE = earth_.R_IE(t);
  const dynamics::Geodetic g = earth_.EcefToGeodetic(R_IE.transpose() * r_I);
  const Mat3 R_IN = R_IE * dynamics::Earth::R_EN(g.lat_rad, g.lon_rad);
  if (!st_.started) Start(s, R_IN);
  // The thrust has ended (commanded cut-off, or the thrust acceleration gone): from now on the
  // attitude last commanded is held in inertial axes.
  peak_accel_ = std::max(peak_accel_, accel);
  if (!st_.thrust_ended && (done_ || accel < kThrustEndedFraction * peak_accel_)) {
    st_.thrust_ended = true;
    st_.thrust_ended_s = t;
  }
  if (st_.thrust_ended) return Hold(R_IN);
  OrbitGuidanceCommand cmd;
  const double mu = p_.mu_m3_s2;
  const double r = r_I.norm();
  const Vec3 rhat = r_I / r;
  const Vec3 hhat = n_I_.cross(rhat).normalized();
  const bool thrusting = accel > 1e-3;
  if (thrusting && !terminal_ &&
      (st_.major_cycles == 0 || t - cycle_start_s_ >= p_.cycle_s - 1e-9)) {
    MajorCycle(s, accel, burn_left_s, hhat, rhat);
  }
  const double elapsed = t - cycle_start_s_;
  cmd.t_go_s = std::max(0.0, sol_.T - elapsed);
  if (!terminal_ && sol_.converged && cmd.t_go_s <= p_.terminal_s) terminal_ = true;
  // Steering: linear in time within the cycle, the gravity term from the present state.
  const double vh = v_I.dot(hhat);
  const double a_safe = std::max(accel, 1e-3);
  const double C = (mu / (r * r) - vh * vh / r) / a_safe;
  const double Cn = mu * r_I.dot(n_I_) / (r * r * r) / a_safe;
  const double fr = std::clamp(sol_.A + sol_.B * elapsed + C, -0.9, 0.9);
  const double fn = std::clamp(sol_.An + sol_.Bn * elapsed + Cn, -0.5, 0.5);
  const double fh = std::sqrt(std::max(0.0, 1.0 - fr * fr - fn * fn));
  Vec3 u = (fr * rhat + fh * hhat + fn * n_I_).normalized();
  if (!thrusting) u = last_dir_I_;  // before thrust: hold
  u = TurnToward(last_dir_I_, u, p_.max_turn_rate_rad_s * dt);
  last_dir_I_ = u;
  cmd.thrust_dir_I = u;
  const Vec3 u_N = R_IN.transpose() * u;
  cmd.attitude.yaw_rad = std::atan2(u_N.y(), u_N.x());
  cmd.attitude.pitch_rad = std::atan2(-u_N.z(), std::hypot(u_N.x(), u_N.y()));
  cmd.attitude.roll_rad = 0.0;
  ApplyThrustTrim(s, f_B, thrusting, dt, &cmd);
  hold_IB_ = R_IN * cmd.R_NB;
  if (thrusting && terminal_) CutoffOnEnergy(s, accel, u, dt, &cmd);
  return cmd;
}

void OrbitGuidance::MajorCycle(const FlightState& s, double accel, double burn_left_s,
                               const Vec3& hhat, const Vec3& rhat) {
  const double t = s.t_s;
  const double mu = p_.mu_m3_s2;
  // First guess: the rocket equation for the horizontal speed to gain plus the vertical
  // speed to lose (each cycle after: the previous T less the time elapsed).
  double guess = sol_.T - (t - cycle_start_s_);
  if (st_.major_cycles == 0) {
    const double rT = p_.reference_radius_m + p_.target.perigee_alt_m;
    const double aT =
        p_.reference_radius_m + 0.5 * (p_.target.perigee_alt_m + p_.target.apogee_alt_m);
    const double dv0 = std::fabs(std::sqrt(mu * (2.0 / rT - 1.0 / aT)) - s.v_IB_I.dot(hhat)) +
                       std::fabs(s.v_IB_I.dot(rhat));
    guess = p_.exhaust_velocity_m_s / accel * (1.0 - std::exp(-dv0 / p_.exhaust_velocity_m_s));
  }
  sol_ = Solve(s.p_IB_I, s.v_IB_I, accel, guess);
  cycle_start_s_ = t;
  if (st_.major_cycles == 0) st_.t_go_at_start_s = sol_.T;
  ++st_.major_cycles;
  st_.converged = sol_.converged;
  st_.insufficient = sol_.T > burn_left_s;
  if (sol_.converged && sol_.T <= p_.terminal_s) terminal_ = true;
}

void OrbitGuidance::CutoffOnEnergy(const FlightState& s, double accel, const Vec3& u, double dt,
                                   OrbitGuidanceCommand* cmd) {
  // Cut-off on the energy of the target orbit (the semi-major axis), within this tick.
  const double mu = p_.mu_m3_s2;
  const double aT =
      p_.reference_radius_m + 0.5 * (p_.target.perigee_alt_m + p_.target.apogee_alt_m);
  const double E = 0.5 * s.v_IB_I.squaredNorm() - mu / s.p_IB_I.norm(), E_T = -mu / (2.0 * aT);
  const double E_rate = s.v_IB_I.dot(u) * accel;       // thrust power per unit mass
  const double E_tail = E_rate * 0.5 * p_.tail_off_s;  // gained during the tail-off
  if (E_rate > 0.0 && E + E_rate * dt + E_tail >= E_T) {
    cmd->cutoff_at_s = s.t_s + std::max(0.0, (E_T - E - E_tail) / E_rate);
    done_ = true;
    st_.cutoff_commanded = true;
    st_.cutoff_s = *cmd->cutoff_at_s;
  }
}

}  // namespace rocketsim::gnc
