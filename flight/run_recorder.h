// The files of a run directory (trajectory.csv, navigation.csv, imu.csv, events.csv,
// trajectory.kml; the FDI channels write their own) and the same rows kept in memory when the
// caller asks for the tables (RunOptions::tables): opened at the start of a run, fed tick by
// tick, closed on whole rows at the end, also after a failure.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "flight/closed_loop.h"
#include "flight/orbit_report.h"
#include "flight/runner.h"
#include "output/csv_writer.h"
#include "output/writers.h"

namespace rocketsim::flight {

class RunRecorder {
 public:
  // Opens the files the scenario selects (with options.write_files) in options.out_dir,
  // each starting with id_line, and the tables of options.tables.
  RunRecorder(const Scenario& s, ClosedLoop& loop, const RunOptions& options,
              const std::string& id_line);
  // A trajectory-rate row: trajectory.csv (with the orbit columns), navigation.csv, KML.
  void Record(const ClosedLoop& loop, const OrbitReport& orbit);
  // The imu.csv row of the tick's sample.
  void RecordImu(const ClosedLoop& loop);
  // An events.csv row.
  void Event(const dynamics::SimEvent& e);
  // Flushes and closes every file. A write that fails (output::OutputError) sets *failed and,
  // when the run had not failed before, *reason.
  void Close(bool* failed, std::string* reason);

 private:
  std::unique_ptr<output::CsvWriter> traj_, imu_csv_, nav_csv_;
  std::unique_ptr<output::EventWriter> events_;
  std::unique_ptr<output::KmlWriter> kml_;
  FdiMonitor* fdi_gyro_;
  FdiMonitor* fdi_accel_;
  output::ColumnTable* traj_table_ = nullptr;
  output::ColumnTable* imu_table_ = nullptr;
  output::ColumnTable* nav_table_ = nullptr;
  std::vector<double> row_, imu_row_, nav_row_;
};

}  // namespace rocketsim::flight
