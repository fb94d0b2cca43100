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
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/scenario.h"

namespace rocketsim::scenarios {

struct UniformRange {
  double lo = 0.0, hi = 0.0;
  double Draw(double u) const { return lo + (hi - lo) * u; }
};

struct CampaignFaults {
  double probability = 0.0;                       // a fault in a run
  std::vector<sensors::SensorKind> channels;      // drawn uniformly
  int sensor_lo = 1, sensor_hi = 6;               // 1-based, inclusive, drawn uniformly
  std::vector<sensors::FaultType> types;          // Step and/or Ramp, drawn uniformly
  UniformRange onset_s;
  // Magnitudes in external units, uniform: steps deg/h and mg; ramps deg/h/s and mg/s.
  UniformRange step_gyro_deg_h, step_accel_mg, ramp_gyro_deg_h_per_s, ramp_accel_mg_per_s;
};

struct CampaignConfig {
  std::string name;
  std::vector<std::string> overrides;  // applied to the base scenario (fdi.<channel>.<key>=...)
  // The base with them (its fdi specs are this config's), one per sweep value (one without
  // a sweep).
  std::vector<Scenario> scenarios;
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
  int fly = 0;                             // index of the configuration that flies
  bool fly_each = false;                   // `fly: each`: every configuration flies its own
  CampaignMission mission;                 // enabled false: no mission outcome
  CampaignSweep sweep;                     // values empty: no sweep
  std::vector<CampaignSampleWindow> sample_windows;  // empty: none (no w_* columns)
  nlohmann::json document;                 // the campaign file as canonical JSON (YamlToJson)
  bool Flies(std::size_t config) const { return fly_each || static_cast<int>(config) == fly; }
  std::size_t SweepIndex(long run) const {
    return sweep.values.empty() ? 0 : static_cast<std::size_t>(run) % sweep.values.size();
  }
};

// Parses and validates a campaign (InputError naming file, line, key and rule). `runs`
// > 0 overrides the file's run count; `extra_set` are overrides applied to the campaign's
// scenario after its own `set:` (`rocketsim run --campaign ... --set`).
Campaign LoadCampaign(const std::string& path, long runs = 0, const std::vector<std::string>& extra_set = {});
// The same from the campaign's text; `file` names it in errors and resolves its scenario.
Campaign ParseCampaign(const std::string& text, const std::string& file, long runs = 0,
                       const std::vector<std::string>& extra_set = {});
// Whether path_or_name is a campaign (a file with a top-level `configurations:` key, or the
// name of a shipped campaign that is not also a shipped scenario's).
bool IsCampaign(const std::string& path_or_name);
// (The shipped campaigns' names: EmbeddedCampaignNames(), scenario.h.)

// What makes a campaign directory's runs what they are: the campaign document without its
// run count (a campaign may be extended), the scenario it flies after base: and set:, and
// the program that flies it (`program`: its version string). Kept in campaign.json.
nlohmann::json CampaignIdentity(const Campaign& c, const std::string& program);

// The places where two identities differ, as "key: old -> new" (at most `max` of them).
std::vector<std::string> IdentityDifferences(const nlohmann::json& was, const nlohmann::json& now,
                                             std::size_t max = 8);

struct RunDraw {
  std::uint64_t seed = 0;    // the run's scenario seed (sensor errors and noise)
  bool fault = false;
  sensors::FaultSpec spec;
  double size = 0.0;         // in `unit`
  std::string unit;          // deg_h, mg, deg_h_per_s, mg_per_s
  dynamics::Dispersions dispersions;
  // The 10 s reference window of the fault-free peak (peak_fault_free): the 10 s before the
  // onset in a faulty run; in a fault-free run the 10 s from the onset drawn all the same,
  // so that both peaks of the ROC span windows of one length and one placement.
  double reference_start_s = 0.0;
  // The onset drawn for the run: the fault's onset, in a fault-free run the one drawn all the
  // same (where the per-sample windows are placed).
  double drawn_onset_s = 0.0;
};
RunDraw DrawRun(const Campaign& c, long index);

// Configuration `config`'s scenario for run `index` (-1: the flying configuration, with
// `fly: each` the first; what `rocketsim run --campaign C --index i [--config NAME]` flies).
Scenario CampaignRunScenario(const Campaign& c, long index, RunDraw* draw = nullptr, int config = -1);

// runs.csv header (without the newline) and the rows of one run (one per configuration,
// each ending with '\n'). A run whose flight fails still gives its rows (status failed).
// The header ends with four columns per sample window, none without windows, then the
// mission columns (campaign_mission.h), none without `mission`.
std::string CampaignRunsHeader(const Campaign& c);
std::string FlyCampaignRun(const Campaign& c, long index);

// Statistics per configuration from the rows of runs.csv (any order): rates with 95 %
// Wilson intervals, detection delays, ROC points. Throws std::runtime_error on a malformed
// file.
nlohmann::json SummarizeCampaign(const Campaign& c, const std::string& runs_csv_path);

// A fixed-width table of the summary's main figures, one line per configuration.
std::string CampaignTable(const nlohmann::json& summary);

// A rate as the campaign summary gives it: {k, n, rate (null when n = 0), ci95: [lo, hi]}
// with the 95 % Wilson score interval.
nlohmann::json RateJson(long k, long n);
// A number as runs.csv writes it: shortest round-trip form, "" for NaN.
std::string CsvNumber(double v);
// The cells of one runs.csv line (no quoting: no cell holds a comma); a trailing comma is a
// last, empty cell.
std::vector<std::string> SplitCsvLine(const std::string& line);

}  // namespace rocketsim::scenarios
