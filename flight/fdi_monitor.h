// One FDI channel as the simulation sees it: the in-loop FDI (fdi_loop.h, flight software,
// which knows no fault), its per-tick record fdi_<channel>.csv (fdi_table.h) and its scoring
// against the injected faults (fdi_scorer.h). The closed loop and the replay hold one per
// channel and configuration; only the simulation side hands the fault mask on, to the record
// and the scorer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "flight/fdi_loop.h"
#include "flight/fdi_scorer.h"
#include "flight/fdi_table.h"

namespace rocketsim::flight {

class FdiMonitor {
 public:
  // faults: all faults of the run (those of other channels are ignored); csv_path empty:
  // no CSV; csv_comment: the CSV's first line, after "# " (empty: none).
  FdiMonitor(sensors::SensorKind kind, const fdi::ChannelConfig& config,
             const std::vector<sensors::FaultSpec>& faults, const std::string& csv_path,
             const std::string& csv_comment = "");

  // One tick: the in-loop FDI decides (appending its events), then the record and the
  // scorer see the tick; fault_mask: bit j set when an injected fault acts on sensor j.
  const fdi::ChannelOutput& Update(double t_s, const sensors::VecN& z,
                                   const Eigen::Vector3d* regressor,
                                   std::vector<dynamics::SimEvent>* events,
                                   std::uint32_t fault_mask = 0,
                                   const Eigen::Vector3d* model_prediction = nullptr);

  const FdiLoop& loop() const { return loop_; }
  const fdi::Channel& channel() const { return loop_.channel(); }
  FdiTable& table() { return table_; }
  FdiScorer& scorer() { return scorer_; }
  const FdiScorer& scorer() const { return scorer_; }

 private:
  FdiLoop loop_;
  FdiTable table_;
  FdiScorer scorer_;
};

}  // namespace rocketsim::flight
