// The 6-DOF equations of motion of the truth vehicle, in the inertial frame I (Earth-centred,
// equal to ECEF at t = 0). RocketModel is a pure function object: Derivatives() is const and
// has no side effects, so CVODE may call it at any trial state.
//
// Continuous state y (see StateLayout):
//   p_IB_I (3)   position of the vehicle CG, inertial axes [m]
//   v_IB_I (3)   inertial velocity [m/s]
//   q_IB (4)     attitude quaternion (w, x, y, z), maps body components to inertial
//   omega_IB_B (3) body angular rate with respect to inertial, body axes [rad/s]
//   theta_B (3)  integral of omega_IB_B [rad]          (IMU delta-angle quadrature)
//   vel_B (3)    integral of the specific force at the IMU, body axes [m/s] (delta-velocity)
//   propellant (n_stages) propellant remaining per stage [kg]
// Discrete state (changed only between CVODE calls, by events and control ticks): which
// stages are attached, which one is burning and since when, and the actuator segment of the
// current tick (commands held from t0; the actuators respond in closed form, see
// RateLimitedLagResponse).
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "dynamics/atmosphere.h"
#include "dynamics/earth.h"
#include "dynamics/gravity.h"
#include "dynamics/mass_properties.h"
#include "dynamics/math.h"
#include "dynamics/vehicle.h"
#include "dynamics/wind.h"

namespace rocketsim::dynamics {

inline constexpr int kMaxStages = 8;

struct EnvironmentParams {
  EarthParams earth;
  GravityParams gravity;
  WindParams wind;
  bool atmosphere = true;  // false: vacuum (no air data, no back-pressure)
};

struct StateLayout {
  static constexpr int kPos = 0, kVel = 3, kQuat = 6, kOmega = 10, kTheta = 13, kDeltaV = 16,
                       kProp = 19;
  static constexpr int Size(int n_stages) { return kProp + n_stages; }
};

// Actuator commands, held constant between control ticks.
struct Command {
  double gimbal_pitch_rad = 0.0;
  double gimbal_yaw_rad = 0.0;
  double roll_torque_Nm = 0.0;
  double rcs_pitch_Nm = 0.0, rcs_yaw_Nm = 0.0;  // reaction-control torques, body y and z
};

// Actuator positions at t0 and the (limited) commands held from t0.
struct ActuatorSegment {
  double t0_s = 0.0;
  double gimbal0_rad[2] = {0.0, 0.0};     // pitch, yaw at t0
  double gimbal_cmd_rad[2] = {0.0, 0.0};  // clamped to the gimbal limit
  double roll_torque0_Nm = 0.0;
  double roll_torque_cmd_Nm = 0.0;    // clamped to the torque limit
  double rcs0_Nm[2] = {0.0, 0.0};     // pitch, yaw reaction-control torques at t0
  double rcs_cmd_Nm[2] = {0.0, 0.0};  // clamped to TvcParams::max_rcs_torque_Nm
};

struct DiscreteState {
  std::array<bool, kMaxStages> attached{};
  std::array<bool, kMaxStages> burning{};            // the engine of stage i burns
  std::array<double, kMaxStages> ignition_time_s{};  // of each burning engine
  // Of a burning engine whose commanded cut-off has started its tail-off (EngineParams::
  // tail_off_s); +inf: none. Thrust and mass flow fall linearly from it.
  std::array<double, kMaxStages> cutoff_time_s = InfinityArray();
  ActuatorSegment actuators;
  static std::array<double, kMaxStages> InfinityArray() {
    std::array<double, kMaxStages> a{};
    a.fill(std::numeric_limits<double>::infinity());
    return a;
  }
  bool AnyBurning() const {
    for (const bool b : burning) {
      if (b) return true;
    }
    return false;
  }
};

// How much of ModelOutputs an evaluation fills.
//   Full: everything.
//   Flight: what guidance, the autopilot's vehicle knowledge, navigation errors and the
//     flight extremes read: time, position, velocity, attitude (R_NB, not the Euler angles),
//     rate, geodetic position, NED velocity, mass properties, atmosphere, air data, wind,
//     thrust and actuators. The rest (Euler angles, aerodynamics, gravitation, specific
//     forces, angular acceleration) is left NaN. About half the cost of Full.
enum class OutputDetail { Flight, Full };

// Everything the model computes at one (t, y): used for logging, the IMU and guidance.
struct ModelOutputs {
  double t_s = 0.0;
  Vec3 p_IB_I, v_IB_I, omega_IB_B;
  Quat q_IB;
  Vec3 p_IB_E, v_IB_E;  // ECEF position; Earth-relative velocity in ECEF axes
  Geodetic geodetic{};
  Vec3 v_ned_m_s;  // Earth-relative velocity, local NED axes
  Mat3 R_NB;       // body -> local NED
  Euler321 euler;  // of R_NB
  MassProperties mass;
  AtmosphereState atmosphere{};
  AirData air;
  Vec3 wind_ned_m_s;
  ThrustOutput thrust;              // all burning engines together
  double gimballed_thrust_N = 0.0;  // of the engine the TVC gimbals (0: none burns)
  AeroOutput aero;
  Vec3 gravity_I;             // gravitational acceleration, inertial axes
  Vec3 specific_force_cg_B;   // non-gravitational acceleration of the CG, body axes
  Vec3 specific_force_imu_B;  // at the IMU location (lever arm included)
  Vec3 omega_dot_B;
  Vec3 gimbal_rad;  // (pitch, yaw, 0) actual
  double roll_torque_Nm = 0.0;
};

class RocketModel {
 public:
  RocketModel(const EnvironmentParams& env, const VehicleParams& vehicle);

  int state_size() const { return StateLayout::Size(static_cast<int>(vehicle_.stages.size())); }
  const VehicleParams& vehicle() const { return vehicle_; }
  const Earth& earth() const { return earth_; }
  const EnvironmentParams& environment() const { return env_; }

  // ydot = f(t, y) for the given discrete state. When out != nullptr the intermediate
  // quantities are stored there too. gravitation_I: the gravitational acceleration at the
  // position (inertial axes) when the caller already has it; otherwise it is computed.
  void Derivatives(double t, const double* y, const DiscreteState& d, double* ydot,
                   ModelOutputs* out = nullptr, const Vec3* gravitation_I = nullptr) const;

  // The outputs at (t, y) to the given detail; `scratch` receives ydot (state_size()
  // entries; with Flight detail only the propellant rates are meaningful).
  void Outputs(double t, const double* y, const DiscreteState& d, double* scratch,
               ModelOutputs* out, OutputDetail detail = OutputDetail::Full) const;

  // Actuator positions at t within the segment: gimbal (pitch, yaw) [rad], roll torque [N m].
  void Actuators(const ActuatorSegment& a, double t, double* gimbal_rad, double* roll_Nm,
                 double* rcs_Nm = nullptr) const;
  // The segment that starts at t from the positions of `previous` at t with new commands.
  ActuatorSegment NextSegment(const ActuatorSegment& previous, double t, const Command& c) const;

  // The burning stage whose engine the TVC gimbals: the lowest burning stage that is not a
  // booster group (booster nozzles are fixed); -1 when none burns.
  int GimballedStage(const DiscreteState& d) const;

  // Geodetic altitude of the state (used by the impact root function).
  double Altitude(double t, const double* y) const;
  // Radial component of the Earth-relative velocity (apogee root function) [m/s].
  double RadialVelocity(double t, const double* y) const;

 private:
  // Per booster of a group stage (empty for other stages): its thrust direction (unit, body
  // axes), the point where its thrust acts and its nozzle exit (for jet damping).
  struct BoosterLine {
    Vec3 direction_B, point_m, nozzle_exit_m;
  };
  void Evaluate(double t, const double* y, const DiscreteState& d, double* ydot, ModelOutputs* out,
                OutputDetail detail, const Vec3* gravitation_I) const;

  EnvironmentParams env_;
  VehicleParams vehicle_;
  std::vector<std::vector<BoosterLine>> booster_lines_;
  Earth earth_;
  Gravity gravity_;
  Wind wind_;
};

}  // namespace rocketsim::dynamics
