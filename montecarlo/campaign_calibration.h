// Thresholds set to a false-alarm budget (the campaign keys `calibration`,
// `false_alarm_per_mission`, `false_alarm_per_sample`; docs/montecarlo.md).
//
// Before its runs, a campaign flies calibration flights: fault-free, with its dispersions and
// each flight's own sensor errors, on seeds disjoint from the runs' (DrawCalibrationRun), the
// flying configuration's vehicle with every calibrated configuration's FDI watching the same
// sensor stream, none of them isolating (so each statistic sees the full sensor set all
// flight, as it does up to a first alarm). Each records, per channel, the alarm levels L_t of
// its decision statistic (flight/alarm_level.h: alarm at threshold T <=> L_t > T), into
// calibration.csv. Then, per configuration, sweep value and channel, with N flights:
//   per mission, budget a over c channels (a_c = a / c, a union bound): T = the r-th smallest
//     of the flights' peak levels, r = ceil((1 - a_c)(N + 1)). For a new flight exchangeable
//     with the calibration flights, P(peak > T) <= 1 - r / (N + 1) <= a_c (the order-
//     statistic bound of conformal prediction), so P(any alarm) <= a. Needs N >= 1/a_c - 1.
//   per sample, budget a: T = the smallest grid edge e_j (50 per decade) with at most
//     floor(a n) of the n pooled decision samples at or above it (so at most a n above T);
//     the grid costs at most a 4.7 % higher threshold than the exact quantile.
// The thresholds replace the configuration's (ChannelConfig::threshold: every sensor-set
// size; after an isolation the statistic has fewer degrees of freedom and the same threshold
// is conservative). The evaluation runs then fly at them; the summary reports the achieved
// rates on the runs with their Wilson intervals (campaign_summary.h).
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "montecarlo/campaign.h"

namespace rocketsim::montecarlo {

struct ChannelCalibration {
  bool calibrated = false;  // false: the channel has no FDI (or the configuration no budget)
  double threshold = 0.0;   // on the decision statistic (FD or FD*)
  long flights = 0;         // calibration flights used
  long samples = 0;         // their decision samples
  // Per mission: calibration flights whose peak level exceeds the threshold. Per sample: an
  // upper bound on the calibration samples above it (those at or above its grid edge).
  long exceed = 0;
};

// One configuration: per sweep value (one without a sweep), the gyro and accelerometer
// channels.
struct ConfigCalibration {
  std::vector<std::array<ChannelCalibration, 2>> by_value;
};

// Every configuration's, in campaign order (by_value empty: not calibrated).
struct Calibration {
  std::vector<ConfigCalibration> configs;
};

// calibration.csv: header (no newline) and the row of calibration flight `index` (with '\n').
// Columns: run, sweep_value, seed, status, then per calibrated configuration <name>_gyro_peak,
// <name>_gyro_samples, <name>_gyro_hist, and the same for accel (hist: the sparse level
// histogram of a per-sample budget, else empty; empty cells for a channel without FDI).
std::string CalibrationHeader(const Campaign& c);
std::string FlyCalibrationRun(const Campaign& c, long index);

// The thresholds from calibration.csv's rows 0 .. calibration.runs - 1. std::runtime_error
// naming the file when a row is malformed or missing, a calibration flight failed, or a
// budget cannot be met by the flights (too few, or a level beyond the histogram's grid).
Calibration CalibrateThresholds(const Campaign& c, const std::string& csv_path);

// Sets the calibrated thresholds in every configuration's scenarios.
void ApplyCalibration(const Calibration& cal, Campaign* c);

// Exact round trip (for handing the thresholds to every MPI rank).
nlohmann::json CalibrationJson(const Calibration& cal);
Calibration CalibrationFromJson(const nlohmann::json& j);

}  // namespace rocketsim::montecarlo
