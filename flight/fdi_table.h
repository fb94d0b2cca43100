// fdi_<channel>.csv of one FDI channel (columns: docs/outputs.md): every tick's parity
// vectors, statistics, isolation functions and decisions, and, as analysis columns, which
// sensors an injected fault acts on (fault_active, given by the simulation) and the trusted
// set the tick's data met. Rows go to the CSV file and to any further TableSink.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "flight/fdi_loop.h"
#include "output/writers.h"

namespace rocketsim::flight {

class FdiTable {
 public:
  // n_sensors: the channel's; csv_path empty: no file; csv_comment: the file's first line,
  // after "# " (empty: none).
  // analytic: the channel runs the analytic redundancy (adds its columns at the end).
  FdiTable(int n_sensors, const std::string& csv_path, const std::string& csv_comment = "",
           bool analytic = false);
  const std::vector<std::string>& columns() const { return columns_; }
  // Sends every row to `t` as well (it must have columns().size() columns and outlive the
  // rows written).
  void AddSink(output::TableSink* t) { sinks_.push_back(t); }
  // fault_mask: bit j set when an injected fault acts on sensor j this tick.
  void Row(const FdiTick& tick, std::uint32_t fault_mask);
  void Flush();

 private:
  int n_;
  bool analytic_ = false;
  std::unique_ptr<output::CsvWriter> csv_;
  std::vector<output::TableSink*> sinks_;  // csv_ (when written) and AddSink()'s
  std::vector<std::string> columns_;
  std::vector<double> row_;
};

}  // namespace rocketsim::flight
