// A campaign's figures as plain data: filled once from runs.csv (SummarizeCampaign,
// campaign_summary.h), written as summary.json (ReportJson), read back from it
// (ReportFromJson) and printed as the one campaign table (CampaignTable) that `rocketsim
// montecarlo`, `rocketsim plot` on a campaign directory and the Python module all show.
// Field names are summary.json's keys; docs/montecarlo.md describes them and the table.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace rocketsim::montecarlo {

// k successes in n trials: rate = k / n (NaN when n = 0) with its 95 % Wilson score interval
// [lo, hi] ([0, 1] when n = 0). JSON {k, n, rate (null when n = 0), ci95: [lo, hi]}.
struct Rate {
  long k = 0, n = 0;
  double rate = 0.0, lo = 0.0, hi = 1.0;
  static Rate Of(long k, long n);
  bool Defined() const { return n > 0; }
};

// Detection delays of the detected faulty runs, seconds.
struct DelayFigures {
  long n = 0;
  double median = 0.0, p95 = 0.0, mean = 0.0, min = 0.0, max = 0.0;
};

// One point of the per-run ROC over the peak statistics (rates NaN for an empty set).
struct RocFigure {
  double threshold_scale = 0.0, false_alarm_rate = 0.0, detection_rate = 0.0;
};

// Per-sample rates in one window relative to the drawn onset (campaign_windows.h).
struct WindowFigures {
  std::string name;
  double from_onset_s = 0.0, to_onset_s = 0.0;
  bool detection = false;  // faulty runs count detections (after the onset), else false alarms
  Rate fault_free_raw, fault_free_comp, faulty_raw, faulty_comp;
};

// |truth - target| over the inserted runs (n = 0: the others are absent, NaN).
struct AbsErrorFigures {
  long n = 0;
  double median_abs = 0.0, p95_abs = 0.0, max_abs = 0.0;
};

// One flying configuration's mission outcome over its flown runs that completed.
struct MissionFigures {
  long flown_runs = 0, not_inserted = 0;
  Rate success, success_faulty_runs, success_fault_free_runs;
  AbsErrorFigures perigee_alt_m, apogee_alt_m, inclination_deg, plane_angle_deg;
  // Flown runs per orbit status (flight::OrbitStatuses(): reached, propellant_exhausted,
  // target_unreachable, not_inserted); empty when read from a summary without them.
  std::map<std::string, long> orbit_status_runs;
};

// A configuration's thresholds set to its false-alarm budget on fault-free calibration
// flights (campaign_calibration.h), and the false-alarm rates its runs achieved at them.
struct CalibratedThreshold {
  std::string channel;                // gyro, accel
  std::optional<double> sweep_value;  // with a sweep
  double threshold = 0.0;             // on the decision statistic
  long flights = 0, samples = 0;      // calibration flights and their decision samples
  long exceed = 0;                    // calibration flights (per mission) or at most this many
                                      // samples (per sample) above the threshold
};
struct CalibrationFigures {
  std::string budget;  // per_mission, per_sample
  double budget_value = 0.0;
  long flights = 0;  // calibration flights
  std::vector<CalibratedThreshold> thresholds;
  // On the evaluation runs: fault-free runs with any alarm (after the persistence rule), and
  // each channel's decision samples in alarm over the runs' fault-free parts.
  Rate achieved_per_mission, achieved_per_sample_gyro, achieved_per_sample_accel;
};
nlohmann::json CalibrationFiguresJson(const CalibrationFigures& c);
CalibrationFigures CalibrationFiguresFromJson(const nlohmann::json& j);

// The rows of one configuration with one sweep value.
struct SweepValueFigures {
  double value = 0.0;
  long runs = 0, faulty_runs = 0, excluded_at_onset = 0;
  Rate per_sample_false_alarm, per_sample_false_alarm_gyro, per_sample_false_alarm_accel;
  Rate per_mission_false_alarm, missed_detection, correct_isolation;
  std::optional<double> detection_delay_median_s;
  std::vector<WindowFigures> per_sample_windows;
};

// --- fault sizes in min_step units and paired comparisons (campaign_report_sizes.h) -------

// One size bin [lo, hi) (the last closed) in min_step units of one configuration's faults of
// one type: detection and correct isolation over its scored faulty runs (flight completed,
// sensor not excluded at the onset), mission success over its flown faulty rows that have an
// outcome (absent without `mission` or for a monitor), the median delay of the detected.
struct SizeBinFigures {
  double lo_min_step = 0.0, hi_min_step = 0.0;
  Rate detected, correct_isolation;
  std::optional<Rate> mission_success;
  std::optional<double> detection_delay_median_s;
};

// The hit/miss POD fit over a type's scored faulty runs (montecarlo/pod.h), sizes in
// min_step; the a_q and their 95 % intervals are absent when the fit is not defined.
struct PodFigures {
  bool defined = false;
  std::string why;
  long n = 0, hits = 0;
  double b0 = 0.0, b1 = 0.0;
  double a50 = 0.0, a50_lo = 0.0, a50_hi = 0.0, a90 = 0.0, a90_lo = 0.0, a90_hi = 0.0;
};

// A configuration's step or ramp faults by size: the bins, the POD fit and the scored runs
// outside the bins (below the first edge, above the last).
struct FaultSizeFigures {
  std::string channel = "all";  // all | gyro | accel: the faulty channel's runs
  std::string fault_type;       // step | ramp
  std::vector<SizeBinFigures> bins;
  PodFigures pod;
  long below = 0, above = 0;
};

// The min_step yardstick of the fault sizes (faults.size), SI per sensor in the report's
// external units.
struct MinStepInfo {
  std::string unit;  // min_step (sizes drawn in min_step) or physical
  double pfa = 0.0, pd = 0.0, ramp_time_s = 0.0;
  std::vector<double> gyro_deg_h, accel_mg;  // per sensor; empty without white noise
  std::vector<double> size_bins_min_step;
};

// One binary outcome of two configurations A and B over the trials both were scored on: the
// discordant counts and the exact McNemar p-value (stats.h).
struct PairedOutcome {
  std::string outcome;  // detected | correct_isolation | mission_false_alarm | mission_success
  long n = 0, a_only = 0, b_only = 0;  // trials; A yes / B no; A no / B yes
  double p_value = 1.0;
};

struct PairFigures {
  std::string a, b;  // configuration names, A before B in campaign order
  std::vector<PairedOutcome> outcomes;
};

// One FDI configuration over all its rows. failed_runs count in no rate; excluded_at_onset:
// faulty runs on a sensor the configuration had already excluded at the onset, left out of
// the missed and isolation rates (whose n is faulty_runs_scored).
struct ConfigFigures {
  std::string name;
  bool flies = false;
  long runs = 0, failed_runs = 0, faulty_runs = 0, faulty_runs_scored = 0;
  Rate excluded_at_onset;
  Rate per_sample_false_alarm, per_sample_false_alarm_gyro, per_sample_false_alarm_accel;
  Rate per_mission_false_alarm, missed_detection, correct_isolation, wrong_isolation;
  std::optional<DelayFigures> detection_delay_s;
  std::vector<RocFigure> roc;
  std::optional<MissionFigures> mission;  // flying configurations of a campaign with `mission`
  std::optional<CalibrationFigures> calibration;  // configurations with a false-alarm budget
  std::vector<WindowFigures> per_sample_windows;
  std::vector<SweepValueFigures> by_sweep_value;  // in the sweep's order
  std::vector<FaultSizeFigures> by_fault_size;    // step, ramp: the types drawn with a size
};

struct SweepInfo {
  std::string name;
  std::vector<std::string> keys;
  std::vector<double> base, values;
};

struct MissionTolerances {
  double perigee_alt_m = 0.0, apogee_alt_m = 0.0, inclination_deg = 0.0;
  std::optional<double> plane_angle_deg;  // unset: not checked
};

struct CampaignReport {
  std::string campaign, file, scenario, fly;  // fly: "each" or the flying configuration
  std::uint64_t seed = 0;
  long runs_planned = 0, runs_completed = 0;
  std::optional<SweepInfo> sweep;
  std::optional<MissionTolerances> mission_tolerances;
  bool has_windows = false;                   // the campaign has per_sample_windows
  std::vector<ConfigFigures> configurations;  // in campaign order
  std::optional<MinStepInfo> min_step;        // campaigns with faults
  std::vector<PairFigures> pairs;             // every pair of configurations, in campaign order
};

// summary.json.
nlohmann::json ReportJson(const CampaignReport& r);
// summary.json read back (std::runtime_error when it is not one).
CampaignReport ReportFromJson(const nlohmann::json& summary);
// A rate's JSON {k, n, rate, ci95}, and read back.
nlohmann::json RateJson(const Rate& r);
Rate RateFromJson(const nlohmann::json& j);

// The campaign table: one line per configuration, then the per-sample windows, the mission
// outcome and the sweep values when the campaign has them.
std::string CampaignTable(const CampaignReport& r);

}  // namespace rocketsim::montecarlo
