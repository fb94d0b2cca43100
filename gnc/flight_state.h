// What the flight software knows about the vehicle at a control tick. Guidance and the
// autopilot read only this: today it is filled from truth (the state-source seam); the
// navigation issue replaces the source with the strapdown solution and the onboard model.
#pragma once

#include "dynamics/math.h"

namespace rocketsim::gnc {

using dynamics::Mat3;
using dynamics::Quat;
using dynamics::Vec3;

struct FlightState {
  double t_s = 0.0;
  Vec3 p_IB_I = Vec3::Zero();
  Vec3 v_IB_I = Vec3::Zero();
  Vec3 v_ned_m_s = Vec3::Zero();   // Earth-relative velocity, local NED
  Mat3 R_NB = Mat3::Identity();    // body -> local NED
  Vec3 omega_IB_B = Vec3::Zero();  // body rates w.r.t. inertial [rad/s]
  double alt_m = 0.0;
};

// Mass properties and propulsion as the flight software believes them.
struct VehicleKnowledge {
  double mass_kg = 0.0;
  Mat3 inertia_kg_m2 = Mat3::Identity();
  Vec3 cg_m = Vec3::Zero();
  double thrust_N = 0.0;  // thrust of the gimballed engine (0 when none burns)
  Vec3 gimbal_point_m = Vec3::Zero();
};

}  // namespace rocketsim::gnc
