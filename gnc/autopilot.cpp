#include "gnc/autopilot.h"

#include <algorithm>
#include <cmath>

namespace rocketsim::gnc {

double TwistAboutX(const Eigen::AngleAxisd& error, double* swing_cos) {
  const Eigen::Quaterniond q(error);
  // q = q_swing q_twist with q_twist = (cos(a/2), sin(a/2), 0, 0): a = 2 atan2(q_x, q_w),
  // wrapped to (-pi, pi] (q and -q are the same rotation); cos(swing / 2)^2 = q_w^2 + q_x^2.
  if (swing_cos) *swing_cos = 2.0 * (q.w() * q.w() + q.x() * q.x()) - 1.0;
  return std::remainder(2.0 * std::atan2(q.x(), q.w()), 2.0 * M_PI);
}

dynamics::Command Autopilot::Update(const FlightState& s, const VehicleKnowledge& k,
                                    const Mat3& R_NB_cmd, double dt_s) {
  dynamics::Command cmd;
  // Error rotation R_BBc = R_BN R_NBc (commanded body in current body axes).
  const Eigen::AngleAxisd err(s.R_NB.transpose() * R_NB_cmd);
  error_ = err.angle() * err.axis();
  Vec3 w_ref = Vec3::Zero();
  if (p_.rate_feedforward && have_prev_ && dt_s > 0.0) {
    // Rate of the commanded attitude, expressed in (approximately) body axes.
    const Eigen::AngleAxisd d(prev_cmd_.transpose() * R_NB_cmd);
    w_ref = d.angle() * d.axis() / dt_s;
  }
  prev_cmd_ = R_NB_cmd;
  have_prev_ = true;
  if (!p_.enabled) return cmd;

  const Vec3 w = s.omega_IB_B;
  Vec3 e = error_;
  if (k.thrust_N <= 0.0) {
    // The twist, weighted by the cosine of the swing: it is undefined when the body x axis
    // is opposite the commanded one, where the roll channel only damps the roll rate.
    double swing_cos = 1.0;
    const double twist = TwistAboutX(err, &swing_cos);
    e.x() = std::max(0.0, swing_cos) * twist;
  }
  auto accel = [&](const AxisGains& g, int i) {
    const double wn = g.natural_frequency_rad_s;
    return wn * wn * e[i] + 2.0 * g.damping_ratio * wn * (w_ref[i] - w[i]);
  };
  const Vec3 alpha(accel(p_.roll, 0), accel(p_.pitch, 1), accel(p_.yaw, 2));
  // Required moments (including the gyroscopic term) from the believed inertia.
  const Vec3 M = k.inertia_kg_m2 * alpha + w.cross(k.inertia_kg_m2 * w);
  cmd.roll_torque_Nm = M.x();
  const double arm = k.cg_m.x() - k.gimbal_point_m.x();  // engine behind the CG: > 0
  if (k.thrust_N > 0.0 && arm > 0.0) {
    const double lT = arm * k.thrust_N;
    cmd.gimbal_pitch_rad = std::asin(std::clamp(M.y() / lT, -1.0, 1.0));
    cmd.gimbal_yaw_rad = std::asin(std::clamp(M.z() / lT, -1.0, 1.0));
  } else {
    // No gimbal authority: the pitch and yaw moments from the reaction control (clamped to
    // its limit by the vehicle; a vehicle without it, limit 0, gets none).
    cmd.rcs_pitch_Nm = M.y();
    cmd.rcs_yaw_Nm = M.z();
  }
  return cmd;
}

}  // namespace rocketsim::gnc
