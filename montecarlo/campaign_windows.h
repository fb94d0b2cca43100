// Per-sample detection and false-alarm counts of a campaign over time windows placed
// relative to each run's drawn fault onset (the campaign key `per_sample_windows`; what is
// counted and why: docs/montecarlo.md). Each sample is one tick of one statistic, with no
// persistence rule, so that its rate compares with the chi-square probabilities per sample.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "flight/fdi_monitor.h"
#include "input/yaml_reader.h"
#include "montecarlo/campaign.h"
#include "montecarlo/campaign_draw.h"
#include "montecarlo/campaign_report.h"

namespace rocketsim::montecarlo {

// At most this many windows (each adds four runs.csv columns).
inline constexpr std::size_t kMaxSampleWindows = 8;

// The campaign's optional `per_sample_windows` list under `root` (empty when absent), validated
// (InputError naming file, line, key and rule).
std::vector<CampaignSampleWindow> ReadSampleWindows(const input::Node& root);

// The windows in flight time for a run: [onset + from, onset + to) of its drawn onset.
std::vector<flight::FdiScorer::SampleWindow> SampleWindowTimes(const Campaign& c, const RunDraw& d);

// The runs.csv columns of the windows, each with its leading comma ("" without windows):
// w_<name>_n_raw, w_<name>_k_raw, w_<name>_n_comp, w_<name>_k_comp per window.
std::string SampleWindowColumns(const Campaign& c);

// What a run's row counts in window w, from its two channels' figures: in a faulty run's
// window after the onset, the faulty channel's faulty samples (detection trials); in every
// other case (a window before the onset, a fault-free run) the fault-free samples of both
// channels (false-alarm trials).
flight::FdiScorer::SampleCounts RunWindowCounts(const Campaign& c, const RunDraw& d, std::size_t w,
                                                const flight::FdiScorer::CampaignFigures& gyro,
                                                const flight::FdiScorer::CampaignFigures& accel);

// The row's cells for SampleWindowColumns, each with its leading comma.
std::string SampleWindowCells(const Campaign& c, const RunDraw& d,
                              const flight::FdiScorer::CampaignFigures& gyro,
                              const flight::FdiScorer::CampaignFigures& accel);

// The counts of one configuration's rows summed over fault-free and over faulty runs, for
// the campaign report.
class SampleWindowTotals {
 public:
  // One row whose flight completed; `cell` returns the text of a column of that row.
  // Throws std::runtime_error if a cell is not a count.
  void Add(const Campaign& c, bool faulty_run,
           const std::function<const std::string&(const std::string&)>& cell);
  // Per window in campaign order, its rates over fault-free and over faulty runs.
  std::vector<WindowFigures> Figures(const Campaign& c) const;

 private:
  std::vector<std::array<flight::FdiScorer::SampleCounts, 2>>
      totals_;  // per window: [fault-free, faulty]
};

}  // namespace rocketsim::montecarlo
