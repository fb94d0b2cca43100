// Closed-loop upper-stage guidance to a target orbit: linear-sine steering with iterative
// updates of its coefficients and of the time to go (a planar powered explicit guidance in
// the family of the Space Shuttle's PEG and the Saturn IGM), with an out-of-plane channel of
// the same form that flies the vehicle into the target plane, and an engine cut-off
// commanded, within the control tick, when the orbital energy of the target is reached.
// The derivation, its assumptions and its limits: docs/guidance.md.
//
// Frames and units: inertial frame I (Earth-centred, rotating Earth's frame at t = 0), SI.
// The target is given as perigee and apogee altitude above the Earth model's equatorial
// radius, and an inclination to the equator; insertion is at perigee.
#pragma once

#include <optional>
#include <string>

#include "dynamics/earth.h"
#include "gnc/flight_state.h"

namespace rocketsim::gnc {

struct OrbitTarget {
  double perigee_alt_m = 200e3;  // above the equatorial radius
  double apogee_alt_m = 200e3;   // >= perigee_alt_m
  // [0, pi]; unset: the plane the vehicle flies in when the closed loop starts (the
  // inclination the launch site and azimuth give), held to the cut-off.
  std::optional<double> inclination_rad;
};

struct OrbitGuidanceParams {
  bool enabled = false;
  OrbitTarget target;
  std::string stage;           // the guided stage: closed loop from its ignition ...
  double start_delay_s = 2.0;  // ... plus this (the engine at full thrust)
  double cycle_s = 0.5;        // major cycle: A, B and T recomputed
  double terminal_s = 4.0;     // time to go below which the steering is held and the
                               // cut-off is timed on the energy
  double max_turn_rate_rad_s = 3.0 * dynamics::kDegToRad;  // of the commanded thrust direction
  // The thrust is steered, not the body axis: the measured specific force's direction in
  // the axes of the attitude last commanded (an engine trimmed off the axis to put its
  // thrust through the centre of mass, the autopilot's standing attitude error), low-pass
  // filtered with this time constant (0: steer the body axis), turns the commanded
  // attitude so that the thrust points where the guidance wants it; at most
  // max_thrust_trim_rad.
  double thrust_trim_time_constant_s = 2.0;
  double max_thrust_trim_rad = 2.0 * dynamics::kDegToRad;
  // Set by the loader from the vehicle and the environment:
  double exhaust_velocity_m_s = 0.0;  // of the guided stage's engine (Isp_vac g0)
  double tail_off_s = 0.0;            // of that engine (EngineParams::tail_off_s)
  double mu_m3_s2 = 3.986004418e14;
  double reference_radius_m = 6378137.0;
};

// The target plane through the position r (inertial): the plane of inclination i containing r,
// n = (sin i cos l, sin i sin l, cos i) with n . r = 0, of its two solutions the one whose
// normal is closer to `prefer` (unit). Beyond the inclination's reach (|latitude of r| > i, or
// > pi - i retrograde) the closest plane, i = |latitude| (reachable false). Without an
// inclination: the plane of r and v (r x v normalised).
struct TargetPlane {
  Vec3 normal_I = Vec3::UnitZ();
  bool reachable = true;
};
TargetPlane TargetPlaneThrough(const Vec3& r_I, const Vec3& v_I,
                               const std::optional<double>& inclination_rad, const Vec3& prefer_I);

// One guidance output.
struct OrbitGuidanceCommand {
  Vec3 thrust_dir_I = Vec3::UnitX();  // commanded thrust direction (unit, inertial)
  dynamics::Euler321 attitude;        // the same as NED -> body Euler angles (roll 0)
  Mat3 R_NB = Mat3::Identity();       // the commanded attitude as a rotation (body -> NED)
  double t_go_s = 0.0;                // predicted time to cut-off
  std::optional<double> cutoff_at_s;  // set once: command the engine cut-off at this time
};

// What the guidance reports about its solution (summary.json).
struct OrbitGuidanceStatus {
  bool started = false, cutoff_commanded = false;
  double start_s = 0.0, cutoff_s = 0.0;
  double t_go_at_start_s = 0.0;  // first converged time to go
  int major_cycles = 0;
  bool converged = false;               // the last major cycle's T iteration converged
  bool insufficient = false;            // the required burn exceeds the propellant left
  Vec3 plane_normal_I = Vec3::Zero();   // target plane, fixed at the start
  double target_inclination_rad = 0.0;  // of that plane (the one flown)
  bool target_reachable = true;  // false: the inclination asked for is below the latitude at the
                                 // start; the closest plane (i = |latitude|) is flown
  double thrust_trim_rad = 0.0;  // last angle between the filtered thrust and the body axis
  // The thrust has ended (commanded cut-off or the measured thrust acceleration below
  // kThrustEndedFraction of its peak since the start): from then on the attitude at that
  // moment is held in inertial axes and the thrust trim no longer learns.
  bool thrust_ended = false;
  double thrust_ended_s = 0.0;
};

// The measured thrust acceleration below this fraction of its peak since the start: the thrust
// has ended (depletion, an engine out); above the accelerometers' errors and faults (< 0.1 m/s^2
// against a guided stage's thrust acceleration of metres per second squared).
inline constexpr double kThrustEndedFraction = 0.1;

class OrbitGuidance {
 public:
  OrbitGuidance(OrbitGuidanceParams p, const dynamics::EarthParams& earth);

  // The closed loop starts at t_s (the guided stage's ignition + start_delay_s).
  void Arm(double t_s) { arm_s_ = t_s; }
  // From the start time on, the guidance commands the attitude (once the thrust has ended it
  // holds the attitude last commanded, fixed in inertial axes).
  bool active(double t_s) const { return arm_s_.has_value() && t_s >= *arm_s_ - 1e-9; }
  bool armed() const { return arm_s_.has_value(); }
  bool done() const { return done_; }

  // One control tick: s the state the flight software believes (navigation or truth),
  // accel_m_s2 the measured thrust acceleration (|specific force|), burn_left_s the
  // propellant left over the mass flow (for the performance check), dt_s the tick;
  // specific_force_B the measured specific force in body axes (zero: not known, the body
  // axis is steered).
  OrbitGuidanceCommand Update(const FlightState& s, double accel_m_s2, double burn_left_s,
                              double dt_s, const Vec3& specific_force_B = Vec3::Zero());

  const OrbitGuidanceParams& params() const { return p_; }
  const OrbitGuidanceStatus& status() const { return st_; }

 private:
  struct Solution {
    double A = 0, B = 0, An = 0, Bn = 0, T = 0;
    bool converged = false;
  };
  // The major cycle: iterates T and the steering coefficients at the state (r, v).
  Solution Solve(const Vec3& r, const Vec3& v, double accel, double T_guess) const;
  void Start(const FlightState& s, const Mat3& R_IN);
  void MajorCycle(const FlightState& s, double accel, double burn_left_s, const Vec3& hhat,
                  const Vec3& rhat);
  void CutoffOnEnergy(const FlightState& s, double accel, const Vec3& u, double dt,
                      OrbitGuidanceCommand* cmd);
  // The coast command: the attitude held since the thrust ended, in NED axes at R_IN.
  OrbitGuidanceCommand Hold(const Mat3& R_IN) const;
  // The thrust trim (thrust_B_ learnt from f_B) applied to the command.
  void ApplyThrustTrim(const FlightState& s, const Vec3& f_B, bool learn, double dt,
                       OrbitGuidanceCommand* cmd);

  OrbitGuidanceParams p_;
  dynamics::Earth earth_;
  std::optional<double> arm_s_;
  bool done_ = false;
  bool terminal_ = false;
  Solution sol_;
  double cycle_start_s_ = 0.0;
  Vec3 n_I_ = Vec3::Zero();
  Vec3 last_dir_I_ = Vec3::Zero();
  Vec3 thrust_B_ = Vec3::Zero();  // filtered thrust direction in commanded axes (zero: none yet)
  Mat3 last_cmd_NB_ = Mat3::Identity();  // the attitude last commanded
  bool has_last_cmd_ = false;
  double peak_accel_ = 0.0;          // measured thrust acceleration, peak since the start
  Mat3 hold_IB_ = Mat3::Identity();  // the attitude held after the thrust ended (body -> I)
  OrbitGuidanceStatus st_;
};

}  // namespace rocketsim::gnc
