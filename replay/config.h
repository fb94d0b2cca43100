// Configuration of an FDI replay (`rocketsim fdi replay DATA.csv --config C`): which sensors
// recorded the data (axes, mounting, sample rate, noise and the error sigmas the
// compensation filter's prior is made of), how the samples are given (rates or increments)
// and the FDI of each channel. C is either a replay configuration file, whose `imu` and
// `fdi` sections have a scenario's keys and rules, or a scenario (a shipped name or a
// scenario file), whose `imu` and `fdi` sections are used as they are: a flight's imu.csv
// replayed with its own scenario gives that flight's FDI.
#pragma once

#include <string>
#include <vector>

#include "scenarios/loader.h"

namespace rocketsim::replay {

// How DATA.csv gives each sample: the sensor outputs as rates (gyro_<i>_rad_s,
// accel_<i>_m_s2; imu.csv's columns), or as the increments over the sample interval
// (gyro_<i>_rad, accel_<i>_m_s: delta angle, delta velocity), which the replay divides by
// the interval 1 / rate_hz.
enum class SampleForm { Rate, Increment };

struct ReplayConfig {
  std::string name;           // the configuration's (or scenario's) name: the run id's
  std::string file;           // as given, or embedded:<name>.yaml
  std::string resolved_json;  // the document after overrides, canonical JSON
  bool from_scenario = false;
  SampleForm samples = SampleForm::Rate;
  sensors::ImuConfig imu;  // rate_hz, axes, R_BC, error parameters, faults known in the data
  flight::Scenario::FdiChannelSpec gyro, accel;  // enabled: replayed
  bool fdi_csv = true;                           // write fdi_<channel>.csv
};

// Loads a replay configuration file, or a scenario (a shipped scenario's name, or a file
// with a top-level `vehicle` or `base` key). `overrides` are "key.path=value" as for a
// scenario. Throws input::InputError (file, line, key, rule), also for an FDI channel
// whose regressor needs a flight (truth, model).
ReplayConfig LoadReplayConfig(const std::string& path_or_name,
                              const std::vector<std::string>& overrides = {});

// The column names of one channel's sensor i (1-based) in DATA.csv for a sample form.
std::string SensorColumn(sensors::SensorKind kind, int i, SampleForm form);
// The fault-flag column of a channel's sensor i (imu.csv's gyro_<i>_fault, accel_<i>_fault).
std::string FaultColumn(sensors::SensorKind kind, int i);

}  // namespace rocketsim::replay
