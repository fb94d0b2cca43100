// Attitude autopilot: quaternion attitude error -> commanded angular acceleration per axis
// (second-order: alpha = wn^2 e + 2 zeta wn (w_ref - w)), inverted through the vehicle
// knowledge into TVC gimbal angles (pitch, yaw) and a roll torque. Gains are the natural
// frequency and damping ratio of each axis, so they stay meaningful as mass and thrust change.
// Without gimballed thrust (a coast) the pitch and yaw moments go to the reaction control
// (Command::rcs_pitch_Nm, rcs_yaw_Nm; the vehicle clamps them to vehicle.tvc.max_rcs_torque_Nm,
// 0 without one: pitch and yaw then coast free), and the roll error is the twist of the error
// rotation about the body x axis (TwistAboutX) weighted by max(0, cos swing), so that free
// pitch and yaw errors do not leak into the roll command and the roll channel only damps the
// roll rate when the body axis points more than 90 deg from the commanded one (with the
// error small, the twist is the rotation vector's x component; docs/guidance.md, after the
// cut-off).
#pragma once

#include "dynamics/rocket_model.h"
#include "gnc/flight_state.h"

namespace rocketsim::gnc {

struct AxisGains {
  double natural_frequency_rad_s = 1.5;
  double damping_ratio = 0.7;
};

struct AutopilotParams {
  bool enabled = true;
  AxisGains roll{2.0, 0.7}, pitch{1.5, 0.7}, yaw{1.5, 0.7};
  bool rate_feedforward = true;  // feed the commanded attitude's rate forward
};

// The twist about the body x axis of a rotation (swing-twist decomposition q = q_swing q_twist,
// q_twist about x; q_swing about an axis normal to x) [rad], in (-pi, pi]; swing_cos (when not
// null): the cosine of the swing angle (the angle between x and its image).
double TwistAboutX(const Eigen::AngleAxisd& rotation, double* swing_cos = nullptr);

class Autopilot {
 public:
  explicit Autopilot(const AutopilotParams& p) : p_(p) {}
  dynamics::Command Update(const FlightState& s, const VehicleKnowledge& k, const Mat3& R_NB_cmd,
                           double dt_s);
  // Attitude error (rotation vector from the current to the commanded body attitude, body
  // axes) of the last update [rad].
  const Vec3& attitude_error_rad() const { return error_; }

 private:
  AutopilotParams p_;
  bool have_prev_ = false;
  Mat3 prev_cmd_ = Mat3::Identity();
  Vec3 error_ = Vec3::Zero();
};

}  // namespace rocketsim::gnc
