// The orbit of a flight: osculating elements of the true state for trajectory.csv (from a
// chosen event on), and, with closed-loop orbit guidance, the insertion: the elements at the
// end of the guided stage's thrust against the target, what the flight software believed
// then, the propellant margin, and whether the guidance could reach its target (summary.json
// "orbit").
//
// The target plane is scored independently of the flight software's errors: the guidance's
// rule (gnc::TargetPlaneThrough, the plane of the target inclination through the position,
// the branch the guidance picked) applied to the TRUE state at the tick the closed loop
// starts; without an inclination target, the true orbit plane then. With unit normals n (the
// achieved orbit's, r x v / |r x v|) and n_T (the target's):
//   plane angle = acos(n . n_T)                     [0, 180 deg]
//   RAAN error  = RAAN(n) - RAAN(n_T), wrapped to (-180, 180] deg, RAAN(n) = atan2(n_x, -n_y)
//   inclination error = i(n) - i_target, i_target the inclination asked for (or i(n_T)).
// To first order, a plane rotation about the position at argument of latitude u by a small
// angle d changes the inclination by d cos u and the RAAN by d sin u / sin i, so that
// plane angle^2 ~ di^2 + (sin i dRAAN)^2: at u = 90 deg (the orbit's northern-most point) the
// inclination barely changes while the plane does (docs/guidance.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dynamics/orbit_elements.h"
#include "flight/closed_loop.h"
#include "flight/scenario.h"

namespace rocketsim::flight {

// trajectory.csv's orbit columns (after the others).
const std::vector<std::string>& OrbitColumns();

// Whether the guidance reached its target: "reached" (commanded cut-off to a reachable
// target), "propellant_exhausted" (the thrust ended by depletion before the cut-off),
// "target_unreachable" (the inclination asked for is below the latitude at the start: the
// closest plane was flown), "not_inserted" (the guided stage's thrust had not ended).
const std::vector<std::string>& OrbitStatuses();

// The angle between two unit orbit normals [rad], and the difference of their RAANs
// RAAN(n) - RAAN(n_ref) wrapped to (-pi, pi] (NaN when either plane is equatorial).
double PlaneAngle(const dynamics::Vec3& n, const dynamics::Vec3& n_ref);
double RaanError(const dynamics::Vec3& n, const dynamics::Vec3& n_ref);

// The insertion of a run against its target (also what a campaign scores).
struct Insertion {
  bool reached = false;  // the guided stage's thrust ended
  double t_s = 0.0;      // at the end of the tick in which it ended
  std::string by;        // "guidance" (commanded cut-off) or "depletion"
  dynamics::OrbitalElements truth{}, navigation{};
  bool has_navigation = false;  // a navigated state existed (an IMU flew)
  double perigee_err_m = 0.0, apogee_err_m = 0.0, inclination_err_rad = 0.0;  // truth - target
  // Against the target plane (header comment); _nav: the navigated orbit's (NaN without).
  double plane_angle_rad = 0.0, raan_err_rad = 0.0;
  double plane_angle_nav_rad = 0.0, raan_err_nav_rad = 0.0;
  double target_inclination_rad = 0.0;  // the inclination errors are against this
  double propellant_left_kg = 0.0, margin_dv_m_s = 0.0;
  std::string status = "not_inserted";  // OrbitStatuses()
  std::string reason;                   // why, when not "reached"
};

class OrbitReport {
 public:
  explicit OrbitReport(const Scenario& s);

  // After each ClosedLoop::Step(): the tick's new events (for the chosen event and the
  // insertion).
  void AfterTick(const ClosedLoop& loop, const std::vector<dynamics::SimEvent>& new_events);
  // Appends the orbit columns of a trajectory row (NaN before the chosen event).
  void AppendColumns(const dynamics::ModelOutputs& o, std::vector<double>* row) const;
  // summary.json "orbit": null without guidance.orbit.
  nlohmann::json Json(const ClosedLoop& loop) const;
  const Insertion& insertion() const { return ins_; }

 private:
  const Scenario& s_;
  double mu_, radius_;
  bool columns_on_;  // the chosen event has happened
  int stage_ = -1;   // the guided stage (-1: no orbit guidance)
  // The true state at the end of the last tick before the guidance started, and the target
  // plane from the true state at its start.
  dynamics::Vec3 r_prev_ = dynamics::Vec3::Zero(), v_prev_ = dynamics::Vec3::Zero();
  bool have_target_plane_ = false, target_reachable_ = true;
  dynamics::Vec3 target_n_ = dynamics::Vec3::UnitZ();
  Insertion ins_;

  void TargetPlaneAtStart(const ClosedLoop& loop);
  void Insert(const ClosedLoop& loop);
  void Status();
};

// Elements as JSON (angles in degrees, altitudes above the reference radius).
nlohmann::json ElementsJson(const dynamics::OrbitalElements& e);

}  // namespace rocketsim::flight
