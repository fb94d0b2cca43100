// Monte Carlo campaigns: a base scenario, per-run random draws (the sensors'
// Table 1 errors through the run's seed, fault presence, channel, sensor, type, size and
// onset, vehicle dispersions), and the FDI configurations compared side by side: as monitors
// on the same sensor stream of the same flight (paired comparisons) while one configuration
// flies the vehicle, or (`fly: each`) each flying its own vehicle on the same draws, so that
// each one's isolations and navigation decide its own mission outcome (`mission`).
//
// Run i is a pure function of the campaign file and i: its random draws come from
// DeriveSeed(campaign seed, i), so any split over threads or MPI ranks gives the same rows.
// runs.csv columns: docs/montecarlo.md.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "flight/scenario.h"
#include "input/yaml_reader.h"

namespace rocketsim::montecarlo {

struct UniformRange {
  double lo = 0.0, hi = 0.0;
  double Draw(double u) const { return lo + (hi - lo) * u; }
};

// A fault size range and how it is drawn from a uniform u in [0, 1): uniform, lo + (hi - lo) u,
// or log-uniform, lo (hi / lo)^u (ln of the size uniform on [ln lo, ln hi]; needs lo > 0).
struct SizeRange {
  enum class Distribution { Uniform, LogUniform };
  double lo = 0.0, hi = 0.0;
  Distribution distribution = Distribution::Uniform;
  double Draw(double u) const;
};

// The detectability yardstick of a campaign's fault sizes: each sensor's smallest step
// detected with probability pd on one sample by the raw GLT at per-sample false-alarm
// probability pfa (fdi::DesignTable, the full sensor set), from the base scenario's IMU layout
// and per-sample white-noise sigma. One yardstick for every configuration, so that a size in
// min_step units is the same physical fault for all of them. A ramp's size in min_step units
// is the step it has grown to ramp_time_s after its onset: rate = size min_step / ramp_time_s.
struct MinStepYardstick {
  double pfa = 1e-6, pd = 0.5, ramp_time_s = 10.0;
  // Per sensor (0-based), SI (rad/s, m/s^2); empty when the channel has no white noise
  // (min_step undefined: fault_size_min_step is then empty).
  std::vector<double> gyro, accel;
  const std::vector<double>& Of(sensors::SensorKind k) const {
    return k == sensors::SensorKind::Gyro ? gyro : accel;
  }
};

struct CampaignFaults {
  double probability = 0.0;                   // a fault in a run
  std::vector<sensors::SensorKind> channels;  // drawn uniformly
  int sensor_lo = 1, sensor_hi = 6;           // 1-based, inclusive, drawn uniformly
  std::vector<sensors::FaultType> types;      // Step, Ramp and/or Stuck, drawn uniformly
  UniformRange onset_s;
  // Magnitudes in external units (size_in_min_step false): steps deg/h and mg; ramps
  // deg/h/s and mg/s.
  SizeRange step_gyro_deg_h, step_accel_mg, ramp_gyro_deg_h_per_s, ramp_accel_mg_per_s;
  // `size: {unit: min_step, ...}`: steps and ramps sized in multiples of min_step instead.
  bool size_in_min_step = false;
  SizeRange size_min_step;
  MinStepYardstick min_step;
  // Edges of the size bins of the report, in min_step units (strictly increasing, > 0).
  std::vector<double> size_bins_min_step = {0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0};
};

// A false-alarm budget to which a configuration's thresholds are calibrated on fault-free
// flights (`calibration`, montecarlo/campaign_calibration.h). PerMission: at most this share
// of fault-free missions with any alarm (after the persistence rule), split evenly between
// the configuration's FDI channels; PerSample: at most this share of each channel's decision
// samples in alarm.
struct FalseAlarmBudget {
  enum class Kind { None, PerMission, PerSample };
  Kind kind = Kind::None;
  double value = 0.0;
  bool Calibrates() const { return kind != Kind::None; }
};

// The calibration flights (runs 0: none): fault-free, with the campaign's dispersions and
// every configuration's statistics side by side, on seeds disjoint from the runs'.
struct CampaignCalibration {
  long runs = 0;
  FalseAlarmBudget budget;  // the configurations' default
};

struct CampaignConfig {
  std::string name;
  FalseAlarmBudget budget;  // Kind::None: flies the thresholds its keys give
  // Applied to the base scenario (fdi.<channel>.<key>), as the campaign file's nodes.
  std::vector<input::Override> overrides;
  // The base with them (its fdi specs are this config's), one per sweep value (one without
  // a sweep).
  std::vector<flight::Scenario> scenarios;
};

// An optional sweep: run i flies sweep value values[i % values.size()], which sets every
// key k_j to base_j * value (e.g. both sensor types' noise as multiples of Table 1).
struct CampaignSweep {
  std::string name;
  std::vector<std::string> keys;
  std::vector<double> base;
  std::vector<double> values;
};

// A per-sample counting window, [onset + from_onset_s, onset + to_onset_s) of each run's
// drawn fault onset (per_sample_windows; what is counted: docs/montecarlo.md). It lies wholly
// before the onset (to_onset_s <= 0) or wholly after it (from_onset_s >= 0).
struct CampaignSampleWindow {
  std::string name;  // [a-z0-9_]+, unique: the runs.csv columns w_<name>_...
  double from_onset_s = 0.0, to_onset_s = 0.0;
  bool after_onset() const { return from_onset_s >= 0.0; }
};

// Insertion tolerances of the mission outcome (`mission`; enabled false: none): a run
// succeeds when its guided stage's thrust ends with |truth - target| within each.
struct CampaignMission {
  bool enabled = false;
  double perigee_alt_m = 0.0, apogee_alt_m = 0.0, inclination_rad = 0.0;
  std::optional<double> plane_angle_rad;  // unset: the plane angle is not checked
};

struct Campaign {
  std::string name, description, file;
  std::string scenario;                   // base scenario name or path
  std::vector<std::string> scenario_set;  // its overrides
  long runs = 0;
  std::uint64_t seed = 1;
  CampaignFaults faults;
  dynamics::Dispersions dispersion_sigma;  // 1-sigma of normal draws, per component
  std::vector<CampaignConfig> configs;
  int fly = 0;              // index of the configuration that flies
  bool fly_each = false;    // `fly: each`: every configuration flies its own
  CampaignMission mission;  // enabled false: no mission outcome
  CampaignCalibration calibration;
  CampaignSweep sweep;                               // values empty: no sweep
  std::vector<CampaignSampleWindow> sample_windows;  // empty: none (no w_* columns)
  nlohmann::json document;  // the campaign file as canonical JSON (YamlToJson)
  bool Calibrates() const {
    for (const auto& k : configs)
      if (k.budget.Calibrates()) return true;
    return false;
  }
  bool Flies(std::size_t config) const { return fly_each || static_cast<int>(config) == fly; }
  std::size_t SweepIndex(long run) const {
    return sweep.values.empty() ? 0 : static_cast<std::size_t>(run) % sweep.values.size();
  }
};

}  // namespace rocketsim::montecarlo
