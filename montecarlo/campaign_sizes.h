// A campaign's figures by fault size in min_step units (faults.size, docs/montecarlo.md):
// per configuration and fault type (step, ramp), over both channels and per channel, the
// runs.csv rows binned by
// fault_size_min_step at the edges size_bins_min_step, each bin's detection, correct-isolation
// and mission-success rates (95 % Wilson intervals) and median detection delay, and the
// hit/miss POD fit of detection against size (pod.h) with its a50 and a90. Stuck outputs have
// no size and are left out.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "montecarlo/campaign.h"
#include "montecarlo/campaign_report.h"

namespace rocketsim::montecarlo {

using RowCell = std::function<const std::string&(const std::string&)>;

// The report's yardstick section from the campaign (its min_step per sensor in deg/h and mg).
MinStepInfo MinStepInfoOf(const Campaign& c);

// One configuration's faulty rows with a size, for the campaign report.
class FaultSizeTotals {
 public:
  // One row of the configuration (any row: only completed faulty step and ramp rows with a
  // fault_size_min_step count). Throws std::runtime_error on a malformed cell.
  void Add(const Campaign& c, const RowCell& cell);
  // Per fault type drawn with a size (step, ramp in that order): the bins at the campaign's
  // edges and the POD fit, over both channels' faults (channel "all"); then, when the
  // campaign draws faults on both channels, the same per channel (gyro, accel). `flies`: the
  // configuration has mission outcomes.
  std::vector<FaultSizeFigures> Figures(const Campaign& c, bool flies) const;

 private:
  struct Trial {
    double size_min_step = 0.0, delay_s = 0.0;
    bool scored = false, detected = false, correct = false;
    int mission = -1;  // mission_success 0 / 1, -1: none (a monitor, no mission)
  };
  std::map<std::string, std::vector<Trial>> by_type_;  // "<type>" and "<channel> <type>"
  FaultSizeFigures TypeFigures(const Campaign& c, bool flies, const std::string& channel,
                               const std::string& type) const;
  SizeBinFigures Bin(const std::vector<Trial>& trials, double lo, double hi, bool last,
                     bool mission) const;
};

}  // namespace rocketsim::montecarlo
