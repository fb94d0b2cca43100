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

#include "dynamics/aero.h"
#include "dynamics/math.h"
#include "dynamics/table.h"

namespace rocketsim::dynamics {

struct MassElement {
  double mass_kg = 0.0;
  Vec3 cg_m = Vec3::Zero();           // centre of mass, body axes from the reference point
  Mat3 inertia_kg_m2 = Mat3::Zero();  // about its own centre of mass, body axes
};

struct EngineParams {
  enum class ThrustMode { Vacuum, Table } mode = ThrustMode::Vacuum;
  double thrust_vac_N = 0.0;  // Vacuum mode: constant vacuum thrust
  std::optional<Table1D>
      thrust_vac_table;                // Table mode: vacuum thrust [N] vs time since ignition [s]
  double isp_vac_s = 0.0;              // mass flow = vacuum thrust / (Isp g0) ...
  double mass_flow_kg_s = 0.0;         // ... unless this is > 0 (constant mass flow)
  double nozzle_exit_area_m2 = 0.0;    // back-pressure loss: F = F_vac - p_ambient A_e
  Vec3 gimbal_point_m = Vec3::Zero();  // where the thrust acts (body axes)
  // Where the exhaust leaves the control volume (body axes): the lever arm of the jet-damping
  // term of the variable-mass rotational equations. Unset: the gimbal point.
  std::optional<Vec3> nozzle_exit_m;
  // After a commanded cut-off (guidance's engine cut-off), thrust and mass flow fall
  // linearly to zero over this time [s]; 0: at once. The tail-off impulse is then
  // F (tail_off_s / 2), F the thrust at the cut-off command.
  double tail_off_s = 0.0;
};

// Stage mass properties tabulated against the propellant consumed since ignition (the loader
// converts tables given against propellant fraction or time since ignition to this form).
// Rows are linearly interpolated in consumed mass; the inertia is about the row's own CG.
struct MassTable {
  std::vector<double> consumed_kg;     // strictly increasing, 0 (full) ... mass drop (empty)
  std::vector<double> mass_kg;         // whole stage (structure + propellant), non-increasing
  std::vector<Vec3> cg_m;              // body axes from the reference point
  std::vector<Mat3> inertia_cg_kg_m2;  // about the row's CG, body axes
};

// A group of identical strap-on boosters (parallel staging). The stage's mass description,
// engine and thrust point describe ONE booster, the first, in body axes; booster k is that
// one turned about the body x axis by roll_positions_rad[k] (the first entry is 0). The
// propellant state of the stage is the propellant of one booster (all burn alike); mass,
// thrust and mass flow of the group are the booster's times the count. Booster nozzles do
// not gimbal: each thrust line is the body x axis tilted by cant_rad toward the vehicle axis
// (in the plane through the axis and the booster's thrust point).
struct BoosterGroup {
  std::vector<double> roll_positions_rad;  // one per booster, size 2..6
  double cant_rad = 0.0;
  int count() const { return static_cast<int>(roll_positions_rad.size()); }
};

struct StageParams {
  std::string name;
  // Set: this stage is a group of strap-on boosters, which burns in parallel with the stage
  // above it (the core) and adds `aero_increment` to that configuration's aerodynamics
  // while attached.
  std::optional<BoosterGroup> boosters;
  // Mass properties: either the dry element plus a draining propellant (dry, propellant_*),
  // or, when mass_table is set, the table alone (then dry and propellant_cg/inertia are
  // unused and propellant_mass_kg is the table's mass drop from full to empty).
  MassElement dry;
  double propellant_mass_kg = 0.0;
  Vec3 propellant_cg_full_m = Vec3::Zero();
  Vec3 propellant_cg_empty_m = Vec3::Zero();
  Mat3 propellant_inertia_full_kg_m2 = Mat3::Zero();  // about the propellant's own CG, full
  std::optional<MassTable> mass_table;
  std::optional<EngineParams> engine;
  // Ignition: at an absolute time, or (when ignition_after_separation) this long after the
  // stage below has separated.
  bool ignition_after_separation = false;
  double ignition_time_s = 0.0;
  enum class Separation { Never, AtTime, AtBurnout } separation = Separation::Never;
  double separation_time_s = 0.0;  // AtTime: absolute time; AtBurnout: delay after burnout
  std::optional<AeroParams> aero;  // used while this stage is the lowest one attached
                                   // (booster groups excepted, see below)
  // Booster groups only: coefficients added (as separate forces and moments with their own
  // reference geometry) to those of the configuration they are strapped to.
  std::optional<AeroParams> aero_increment;
};

struct TvcParams {
  double max_gimbal_rad = 5.0 * kDegToRad;
  double max_gimbal_rate_rad_s = 20.0 * kDegToRad;
  double time_constant_s = 0.05;  // first-order actuator lag
  double max_roll_torque_Nm = 0.0;
  double roll_time_constant_s = 0.05;  // first-order lag of the roll-control torque
  // Pitch and yaw reaction control (thrusters that act without the main engine), per axis,
  // with the roll-control torque's lag; 0: none.
  double max_rcs_torque_Nm = 0.0;
};

// Exact response of the rate-limited first-order actuator x' = clamp((c - x) / tau, -r, r)
// to a command c held from s = 0, starting at x0, after s seconds. (Integrated in closed
// form, so the actuator is exact and the RHS stays continuous across command changes.)
double RateLimitedLagResponse(double x0, double c, double tau, double rate, double s);

struct VehicleParams {
  std::string name;
  std::vector<StageParams> stages;  // bottom (first to burn) first
  TvcParams tvc;
  // Rotational equation (docs/vehicle_data.md): Rigid, J w_dot = M - w x J w about the
  // current CG; Full adds the variable-mass terms of a body-fixed control volume, the rate of
  // the inertia (-J_dot w) and the jet damping (-sum mdot r_e x (w x r_e)).
  enum class RotationalTerms { Rigid, Full } variable_mass_terms = RotationalTerms::Rigid;
  Vec3 imu_position_m = Vec3::Zero();
};

// Can stages a < b burn at the same time? Only when every stage from a to b - 1 is a booster
// group (boosters strap onto the stage above them; any other stage sits below the next one
// and must be gone, or at least burnt out, before the next one ignites).
bool MayBurnInParallel(const VehicleParams& v, std::size_t a, std::size_t b);

// Rotation about the body x axis by angle phi (booster placement): maps booster 1's
// body-axis vectors to booster k's.
Mat3 RollRotation(double phi_rad);

struct ThrustOutput {
  double thrust_N = 0.0;  // magnitude after back-pressure loss (>= 0)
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
// Propellant used from ignition to `burn_time_s` at full thrust [kg]: the mass flow is linear
// between a thrust table's times (and constant beyond its ends), so trapezoids between them
// are exact.
double PropellantUsed(const EngineParams& e, double burn_time_s);
// How long a burn with `propellant_kg` loaded lasts [s]: until the propellant is used up or a
// thrust table ends (where the truth simulation burns out), whichever comes first; +inf when
// neither happens (no mass flow).
double BurnDuration(const EngineParams& e, double propellant_kg);

}  // namespace rocketsim::dynamics
