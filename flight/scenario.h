// A scenario as plain parameter structs: what the loaders (scenarios/) produce from YAML and
// one flight (flight/) consumes. Nothing here knows about YAML.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/dispersions.h"
#include "dynamics/truth_simulation.h"
#include "fdi/channel.h"
#include "gnc/autopilot.h"
#include "gnc/guidance.h"
#include "gnc/navigation.h"
#include "gnc/onboard_model.h"
#include "sensors/imu.h"

namespace rocketsim::flight {

struct OutputParams {
  double trajectory_rate_hz = 10.0;  // must divide the tick rate
  bool kml = true;
  bool trajectory = true;  // trajectory.csv
  bool events = true;      // events.csv
  // trajectory.csv's orbit columns start with the first event of this type (and detail, if
  // not empty); type "launch": from the start.
  std::string orbit_after_event = "launch";
  std::string orbit_after_detail;
};

// The files `output.files` (and `rocketsim run --outputs`) can choose; summary.json is always
// written.
inline const std::vector<std::string>& OutputFileNames() {
  static const std::vector<std::string> names = {"trajectory", "events", "kml",
                                                 "navigation", "imu",    "fdi"};
  return names;
}

struct Scenario {
  std::string name;
  std::string description;
  std::string source;  // file path or "embedded:<name>"
  // The scenario document after base:, --set and null removal: as YAML (`check --print`)
  // and as canonical JSON (whose hash identifies the run, output/run_id.h).
  std::string resolved_yaml;
  std::string resolved_json;
  std::uint64_t seed = 1;
  double duration_s = 0.0;
  double tick_rate_hz = 100.0;  // control (and later IMU/FDI) rate
  dynamics::TruthParams truth;
  gnc::GuidanceParams guidance;
  gnc::AutopilotParams autopilot;
  OutputParams output;
  // The redundant IMU, sampled every tick (absent: no IMU). Its position is also the
  // truth model's IMU location (lever arm).
  std::optional<sensors::ImuConfig> imu;
  bool imu_csv = false;  // write imu.csv

  // FDI channels (need the imu section). The sensor axes, noise sigma and error sigmas
  // of each ChannelConfig are filled from the IMU at run time (they follow the IMU's
  // mounting and the configured error model).
  struct FdiChannelSpec {
    bool enabled = false;
    fdi::ChannelConfig config;
  };
  FdiChannelSpec fdi_gyro, fdi_accel;
  bool fdi_csv = true;  // write fdi_gyro.csv / fdi_accel.csv

  // The flight software's navigation (runs whenever there is an IMU) and what guidance and
  // the autopilot fly on: the navigation solution and the onboard model's vehicle
  // knowledge (default with an IMU), or the truth (debug; the only choice without an IMU).
  enum class Feedback { Truth, Navigation };
  Feedback feedback = Feedback::Truth;
  gnc::AlignmentErrors alignment;
  gnc::NavigationOptions navigation;
  bool navigation_csv = true;  // write navigation.csv (at the trajectory rate)
  gnc::OnboardModelParams onboard_model;

  // truth.vehicle = ApplyDispersions(nominal_vehicle, dispersions); the onboard model
  // believes in nominal_vehicle.
  dynamics::VehicleParams nominal_vehicle;
  dynamics::Dispersions dispersions;
};

}  // namespace rocketsim::flight
