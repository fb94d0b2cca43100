// Paired comparisons of a campaign's configurations: they fly the same draws (monitors on
// one flight, or `fly: each`), so each binary outcome of two configurations A and B forms
// pairs over the runs scored in both. Per pair and outcome, the discordant counts (A yes /
// B no, A no / B yes) and the exact McNemar p-value (stats.h):
//   detected, correct_isolation   over the faulty runs that completed in both and whose
//                                 sensor neither had excluded at the onset;
//   mission_false_alarm           over the fault-free runs that completed in both;
//   mission_success               (campaigns with `mission`, both configurations flying)
//                                 over the runs with an outcome in both; and the same
//                                 over the fault-free runs (mission_success_fault_free) and
//                                 over each channel's faulty runs
//                                 (mission_success_<channel>_faults).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "montecarlo/campaign.h"
#include "montecarlo/campaign_report.h"
#include "montecarlo/campaign_sizes.h"

namespace rocketsim::montecarlo {

class PairTotals {
 public:
  // One runs.csv row (any configuration; its `config` and `run` cells say which).
  // Throws std::runtime_error for a configuration the campaign does not have.
  void Add(const Campaign& c, const RowCell& cell);
  // Every pair (i < j in campaign order) with its outcomes.
  std::vector<PairFigures> Figures(const Campaign& c) const;

 private:
  struct Outcome {
    bool seen = false, ok = false, fault = false, scored = false, detected = false, correct = false,
         mission_fa = false;
    int mission = -1;     // mission_success 0 / 1, -1: none
    std::string channel;  // the faulty channel (empty: no fault)
  };
  std::map<long, std::vector<Outcome>> runs_;
};

}  // namespace rocketsim::montecarlo
