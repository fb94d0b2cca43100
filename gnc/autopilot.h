// Attitude autopilot: quaternion attitude error -> commanded angular acceleration per axis
// (second-order: alpha = wn^2 e + 2 zeta wn (w_ref - w)), inverted through the vehicle
// knowledge into TVC gimbal angles (pitch, yaw) and a roll torque. Gains are the natural
// frequency and damping ratio of each axis, so they stay meaningful as mass and thrust change.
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
