// Vehicle physics: stages (mass properties), propulsion, aerodynamics, thrust-vector control.
// Everything here is a pure function of parameters and the current state; nothing is stored.
//
// Body frame B: x along the vehicle axis toward the nose, y right, z down in the pitch plane
// at launch. Positions of mass centres, gimbal points, the moment reference point and the IMU
// are given in body axes from one fixed structural reference point of the vehicle.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dynamics/math.h"
#include "dynamics/aero.h"
#include "dynamics/table.h"

namespace rocketsim::dynamics {

struct MassElement {
  double mass_kg = 0.0;
  Vec3 cg_m = Vec3::Zero();            // centre of mass, body axes from the reference point
  Mat3 inertia_kg_m2 = Mat3::Zero();   // about its own centre of mass, body axes
};

struct EngineParams {
  enum class ThrustMode { Vacuum, Table } mode = ThrustMode::Vacuum;
  double thrust_vac_N = 0.0;                 // Vacuum mode: constant vacuum thrust
  std::optional<Table1D> thrust_vac_table;   // Table mode: vacuum thrust [N] vs time since ignition [s]
  double isp_vac_s = 0.0;                    // mass flow = vacuum thrust / (Isp g0) ...
  double mass_flow_kg_s = 0.0;               // ... unless this is > 0 (constant mass flow)
  double nozzle_exit_area_m2 = 0.0;          // back-pressure loss: F = F_vac - p_ambient A_e
  Vec3 gimbal_point_m = Vec3::Zero();        // where the thrust acts (body axes)
};

struct StageParams {
  std::string name;
  MassElement dry;
  double propellant_mass_kg = 0.0;
  Vec3 propellant_cg_full_m = Vec3::Zero();
  Vec3 propellant_cg_empty_m = Vec3::Zero();
  Mat3 propellant_inertia_full_kg_m2 = Mat3::Zero();  // about the propellant's own CG, full
  std::optional<EngineParams> engine;
  // Ignition: at an absolute time, or (when ignition_after_separation) this long after the
  // stage below has separated.
  bool ignition_after_separation = false;
  double ignition_time_s = 0.0;
  enum class Separation { Never, AtTime, AtBurnout } separation = Separation::Never;
  double separation_time_s = 0.0;    // AtTime: absolute time; AtBurnout: delay after burnout
  std::optional<AeroParams> aero;    // used while this stage is the lowest one attached
};

struct TvcParams {
  double max_gimbal_rad = 5.0 * kDegToRad;
  double max_gimbal_rate_rad_s = 20.0 * kDegToRad;
  double time_constant_s = 0.05;     // first-order actuator lag
  double max_roll_torque_Nm = 0.0;
  double roll_time_constant_s = 0.05;  // first-order lag of the roll-control torque
};

// Exact response of the rate-limited first-order actuator x' = clamp((c - x) / tau, -r, r)
// to a command c held from s = 0, starting at x0, after s seconds. (Integrated in closed
// form, so the actuator is exact and the RHS stays continuous across command changes.)
double RateLimitedLagResponse(double x0, double c, double tau, double rate, double s);

struct VehicleParams {
  std::string name;
  std::vector<StageParams> stages;   // bottom (first to burn) first
  TvcParams tvc;
  Vec3 imu_position_m = Vec3::Zero();
};

struct ThrustOutput {
  double thrust_N = 0.0;      // magnitude after back-pressure loss (>= 0)
  double mass_flow_kg_s = 0.0;
  Vec3 force_B_N = Vec3::Zero();
};

// Thrust of an engine `burn_time_s` after ignition at ambient pressure p_a, with gimbal
// angles (pitch, yaw) [rad]. A positive pitch gimbal angle gives a positive (nose-up)
// pitching moment and a positive yaw angle a positive yawing moment for an engine behind
// the CG: thrust direction d = (cos dp cos dy, -sin dy, sin dp cos dy).
ThrustOutput ComputeThrust(const EngineParams& e, double burn_time_s, double ambient_pressure_Pa,
                           double gimbal_pitch_rad, double gimbal_yaw_rad);

// Vacuum thrust and mass flow at burn time (no back-pressure, no gimbal).
double VacuumThrust(const EngineParams& e, double burn_time_s);
double MassFlow(const EngineParams& e, double burn_time_s);

}  // namespace rocketsim::dynamics
