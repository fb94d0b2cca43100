// Open-loop attitude programme: a sequence of phases (vertical rise, pitch-over kick,
// gravity turn, attitude tables), an optional roll programme during the vertical rise and
// sinusoidal weaves superimposed on any axis. The output is the commanded body attitude
// with respect to local NED (R_NB_cmd) as 3-2-1 Euler angles.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dynamics/table.h"
#include "gnc/flight_state.h"
#include "gnc/orbit_guidance.h"

namespace rocketsim::gnc {

struct GuidancePhase {
  enum class Type { Vertical, Kick, GravityTurn, Table } type = Type::Vertical;
  double end_s = 0.0;                  // the phase runs from the previous end to this time
  double pitch_rate_rad_s = 0.0;       // Kick: constant pitch rate (negative pitches over)
  double blend_time_constant_s = 5.0;  // GravityTurn: blend from the held attitude to gamma
  // Table: absolute time -> angle; an absent table holds azimuth (yaw) or 0 (roll), and
  // pitch continues from the phase's start value.
  std::optional<dynamics::Table1D> pitch_rad, yaw_rad, roll_rad;
};

struct Weave {
  enum class Axis { Roll, Pitch, Yaw } axis = Axis::Yaw;
  double amplitude_rad = 0.0;
  double frequency_hz = 0.1;
  double start_s = 0.0, end_s = 0.0;
};

struct RollProgram {
  double start_s = 0.0, end_s = 0.0;
  double pad_azimuth_rad = 0.0;  // heading of body z on the pad; rolls to the flight azimuth
};

struct GuidanceParams {
  bool enabled = true;
  double azimuth_rad = 90.0 * dynamics::kDegToRad;
  std::vector<GuidancePhase> phases;  // ordered by end_s
  std::optional<RollProgram> roll_program;
  std::vector<Weave> weaves;
  // Set: from the guided stage's ignition on, closed-loop guidance to this orbit replaces
  // the programme (gnc/orbit_guidance.h).
  std::optional<OrbitGuidanceParams> orbit;
};

struct GuidanceCommand {
  dynamics::Euler321 attitude;  // commanded NED -> body Euler angles
  int phase = -1;               // index of the active phase
};

class Guidance {
 public:
  explicit Guidance(GuidanceParams p);
  // Call once per control tick, in time order (phase transitions latch the held attitude).
  GuidanceCommand Update(const FlightState& s);
  const GuidanceParams& params() const { return p_; }

 private:
  GuidanceParams p_;
  int phase_ = -1;
  double phase_start_s_ = 0.0;
  dynamics::Euler321 phase_start_cmd_{};
  dynamics::Euler321 last_cmd_{};
  bool started_ = false;
};

}  // namespace rocketsim::gnc
