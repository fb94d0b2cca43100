// The report of one flight: its figures computed once, as typed values, at the end of the
// run; summary.json (Json(), keys: docs/outputs.md and docs/summary.schema.json) and the run
// digest printed after `rocketsim run` (Digest()) are both written from it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/cvode_integrator.h"
#include "dynamics/dispersions.h"
#include "dynamics/rocket_model.h"
#include "dynamics/truth_simulation.h"
#include "flight/closed_loop.h"
#include "flight/orbit_report.h"
#include "flight/scenario.h"
#include "output/run_id.h"
#include "sensors/imu.h"

namespace rocketsim::flight {

// The largest value a flight reached, with its time, sampled at every tick.
struct Extreme {
  double value = -std::numeric_limits<double>::infinity();
  double t_s = std::numeric_limits<double>::quiet_NaN();
  void Update(double v, double t) {
    if (v > value) {
      value = v;
      t_s = t;
    }
  }
};
struct FlightExtremes {
  Extreme qbar_Pa, mach, specific_force_g, body_rate_deg_s, alt_m;
  // o needs only OutputDetail::Flight. The specific force is the tick's interval average at
  // the IMU (what the accelerometers measure); f_avg is zero before the first tick.
  void Update(const dynamics::ModelOutputs& o, const Eigen::Vector3d& f_avg);
};

// The IMU of the flight: its sample rate, the errors drawn for its sensors, its faults.
struct ImuReport {
  double rate_hz = 0.0;
  sensors::DrawnErrors gyro, accel;
  std::vector<sensors::FaultSpec> faults;
};

// One FDI channel's scoring against the injected faults (fdi_scorer.h) and its final state.
struct FdiChannelReport {
  sensors::SensorKind kind = sensors::SensorKind::Gyro;
  nlohmann::json faults;        // summary.json faults[] entries of this channel
  nlohmann::json false_alarms;  // false_alarms.<channel>
  nlohmann::json final_state;   // fdi.<channel>
};

struct NavigationReport {
  Scenario::Feedback feedback = Scenario::Feedback::Navigation;
  double onboard_model_time_constant_s = 0.0;
  NavError end_error, end_error_without_fdi;
  long model_substitution_ticks = 0;
};

struct FlightReport {
  enum class Status { Ok, Failed, Interrupted };

  // What flew.
  output::RunId run;
  std::string scenario, source;
  std::uint64_t seed = 0;
  double tick_rate_hz = 0.0, duration_s = 0.0;
  std::optional<ImuReport> imu;
  dynamics::Dispersions dispersions;
  // How it ended.
  Status status = Status::Ok;
  std::string failure_reason;  // when Failed
  double end_t_s = 0.0;        // the truth's time when the flight stopped
  bool impact = false;         // the truth ended on the ground
  double sim_time_s = 0.0, wall_time_s = 0.0;
  dynamics::ModelOutputs final_state;
  FlightExtremes extremes;
  std::vector<dynamics::SimEvent> events;
  // Flight software.
  std::vector<FdiChannelReport> fdi;  // the channels flown, gyro first
  std::optional<NavigationReport> navigation;
  nlohmann::json orbit;                // summary.json "orbit" (null without guidance.orbit)
  std::optional<Insertion> insertion;  // with guidance.orbit, once the guided thrust ended
  dynamics::CvodeIntegrator::Stats integrator;

  // "impact", "failure", "interrupt" or "duration".
  std::string TerminatedBy() const;
  nlohmann::json Json() const;
  // A few lines on what happened: how the flight ended, the staging events, FDI alarms and
  // isolations with times and sensors, the orbit at the end of thrust, the navigation error
  // at the end.
  std::string Digest() const;
};

// summary.json's imu.faults: the injected faults, 1-based sensors, magnitudes in SI.
nlohmann::json FaultListJson(const std::vector<sensors::FaultSpec>& faults);

// summary.json's first keys, in this order (the others follow sorted).
const std::vector<std::string>& SummaryFirstKeys();

}  // namespace rocketsim::flight
