// The closed-loop runner: one flight of a scenario, tick by tick (architecture.md "One
// closed-loop tick"), streaming its outputs into a run directory.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "flight/scenario.h"
#include "output/run_id.h"
#include "output/table_sink.h"

namespace rocketsim::flight {

// A run's tables in memory (RunOptions::tables): the rows of the files of the same names,
// for the files the scenario selects (null where it does not, or where the scenario has no
// IMU, navigation or FDI channel).
struct RunTables {
  std::unique_ptr<output::ColumnTable> trajectory, navigation, imu, fdi_gyro, fdi_accel;
};

struct RunOptions {
  // false: nothing is written to disk (out_dir is unused); the summary is RunResult::summary.
  bool write_files = true;
  // Set: filled with the tables (in addition to any files).
  RunTables* tables = nullptr;
  std::string out_dir;    // created if needed
  bool progress = false;  // one-line progress on stderr
  // When set and it becomes true (a signal handler may set it), the flight stops at the
  // next tick and its files are closed on whole rows, summary.json "interrupted".
  const std::atomic<bool>* stop = nullptr;
};

struct RunResult {
  bool ok = false;
  bool interrupted = false;  // stopped through RunOptions::stop (ok stays true)
  std::string reason;        // when !ok
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  long ticks = 0;
  long rhs_evals = 0;
  // A few lines on what happened: how the flight ended, the staging events, FDI alarms and
  // isolations with times and sensors, the navigation error at the end.
  std::string digest;
  output::RunId run_id;
  nlohmann::json summary;  // what summary.json holds
  // rocketsim's own files of an earlier run that were removed from the output directory
  // before this run wrote its own (relative to it).
  std::vector<std::string> removed_files;
};

// Runs the flight. Input errors are expected to have been caught by the loader; a runtime
// failure (CVODE gives up, a non-finite state) stops the run, keeps what was written and
// marks summary.json "failed" (ok = false). Throws output::OutputError if the run directory
// cannot be written.
RunResult RunScenario(const Scenario& s, const RunOptions& options);

}  // namespace rocketsim::flight
