// The orbit of a flight: osculating elements of the true state for trajectory.csv (from a
// chosen event on), and, with closed-loop orbit guidance, the insertion: the elements at the
// end of the guided stage's thrust against the target, what the flight software believed
// then, the propellant margin (summary.json "orbit").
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

// The insertion of a run against its target (also what a campaign scores).
struct Insertion {
  bool reached = false;  // the guided stage's thrust ended
  double t_s = 0.0;      // at the end of the tick in which it ended
  std::string by;        // "guidance" (commanded cut-off) or "depletion"
  dynamics::OrbitalElements truth{}, navigation{};
  bool has_navigation = false;  // a navigated state existed (an IMU flew)
  double perigee_err_m = 0.0, apogee_err_m = 0.0, inclination_err_rad = 0.0;  // truth - target
  double propellant_left_kg = 0.0, margin_dv_m_s = 0.0;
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
  Insertion ins_;
};

// Elements as JSON (angles in degrees, altitudes above the reference radius).
nlohmann::json ElementsJson(const dynamics::OrbitalElements& e);

}  // namespace rocketsim::flight
