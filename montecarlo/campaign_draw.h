// The random draws of one campaign run (a pure function of the campaign and the run index)
// and the scenario each configuration flies for it.
#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "montecarlo/campaign.h"

namespace rocketsim::montecarlo {

struct RunDraw {
  std::uint64_t seed = 0;  // the run's scenario seed (sensor errors and noise)
  bool fault = false;
  sensors::FaultSpec spec;
  double size = 0.0;  // in `unit`
  std::string unit;   // deg_h, mg, deg_h_per_s, mg_per_s
  // The size in the campaign's min_step units (MinStepYardstick): a step's magnitude, a
  // ramp's rate times ramp_time_s, over the faulty sensor's min_step. NaN for a stuck output,
  // no fault, or a channel without white noise.
  double size_min_step = std::numeric_limits<double>::quiet_NaN();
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
// The draws of calibration flight `index`: the same draws from a stream disjoint from the
// runs' (so no calibration flight repeats an evaluation run's sensors or vehicle), without a
// fault.
RunDraw DrawCalibrationRun(const Campaign& c, long index);

// The yardstick's min_step per sensor of both channels (y->gyro, y->accel; SI) at y->pfa and
// y->pd, from the layout's axes and per-sample white-noise sigma (fdi::DesignTable, full set);
// a channel without white noise gets none (empty).
void FillYardstick(const sensors::ImuConfig& imu, MinStepYardstick* y);

// Configuration `config`'s scenario for run `index` (-1: the flying configuration, with
// `fly: each` the first; what `rocketsim run --campaign C --index i [--config NAME]` flies).
flight::Scenario CampaignRunScenario(const Campaign& c, long index, RunDraw* draw = nullptr,
                                     int config = -1);
// Configuration `config`'s scenario (-1 as above) for the draws `d` of run `index` (its
// sweep value and name).
flight::Scenario DrawScenario(const Campaign& c, long index, const RunDraw& d, int config = -1);

}  // namespace rocketsim::montecarlo
