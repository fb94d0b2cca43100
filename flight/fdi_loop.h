// The in-loop FDI of one sensor type: flight software. Runs fdi::Channel on the IMU outputs
// of one tick (parity vector, GLT, compensation, isolation, reconfiguration) and reports its
// decisions as events: the onset of the decision alarm, each isolation and each
// reconfiguration or state change. It knows nothing of injected faults; fdi_scorer.h
// compares its decisions with them.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/truth_simulation.h"
#include "fdi/channel.h"
#include "fdi/model_residuals.h"
#include "sensors/imu.h"

namespace rocketsim::flight {

// What one tick of the in-loop FDI gives its readers (the fdi_<channel>.csv record and the
// scorer): the channel's output, the trusted set the tick's data met (its start), and whether
// the compensation filter was still settling (after the start or a reset), in which case the
// compensated statistic is not used for scoring.
struct FdiTick {
  double t_s = 0.0;
  const fdi::ChannelOutput* out = nullptr;
  std::uint32_t trusted_before = 0;
  bool comp_settling = false;
  // Analytic redundancy (config.analytic.mode != off, else null / None): the model residuals
  // after this tick and who made this tick's decision (parity, model, undecided or none).
  const fdi::ModelResiduals* model = nullptr;
  fdi::DecidedBy decided_by = fdi::DecidedBy::None;
  bool model_alarm = false;  // some trusted sensor's T_j above the model test's threshold
};

class FdiLoop {
 public:
  FdiLoop(sensors::SensorKind kind, const fdi::ChannelConfig& config);

  // One tick: z the sensor outputs, regressor the external w_hat / f_hat when the channel's
  // source is truth or model (ignored, may be null, for ls). Appends the tick's decision
  // events. Throws std::runtime_error (naming the keys that decide it) when the compensation
  // filter fails.
  // model_prediction: the onboard model's w_pred / f_pred of the tick, used by the analytic
  // redundancy (fdi/model_residuals.h) when config.analytic.mode != off (else ignored).
  // Decision rules where parity runs out, after the parity decision of the tick:
  //  isolate: 4 trusted at the tick's start and the parity alarm up -> the model's
  //    separation rule isolates one sensor, else the tick is "undecided"; decisions only
  //    within the first analytic.hold_ticks of the alarm (the anchor is held meanwhile);
  //  detect_and_isolate: also with 3 trusted (no parity) the model test alarms and
  //    isolates on its own, down to 2 sensors (no 3-axis estimate: w_ls NaN, navigation then
  //    coasts on the onboard model); never below 2.
  const FdiTick& Update(double t_s, const sensors::VecN& z, const Eigen::Vector3d* regressor,
                        std::vector<dynamics::SimEvent>* events,
                        const Eigen::Vector3d* model_prediction = nullptr);
  // Whether the onboard model's anchor to this channel's estimate must hold this tick (a
  // decision is pending: parity in alarm at 4 sensors, within analytic.hold_ticks of the
  // alarm's onset); always false with analytic off.
  bool anchor_hold() const { return anchor_hold_; }
  const FdiTick& last() const { return tick_; }
  const fdi::Channel& channel() const { return channel_; }
  sensors::SensorKind kind() const { return kind_; }
  // {"state", "n_trusted", "excluded_sensors", "decide", "regressor"} for summary.json.
  nlohmann::json FinalState() const;

 private:
  const fdi::ChannelOutput& UpdateChannel(double t_s, const sensors::VecN& z,
                                          const Eigen::Vector3d* regressor);
  void Events(double t_s, const fdi::ChannelOutput& o, std::vector<dynamics::SimEvent>* events);
  void Analytic(double t_s, const sensors::VecN& z, const Eigen::Vector3d& x_pred,
                std::vector<dynamics::SimEvent>* events);
  void IsolateByModel(double t_s, int j, const sensors::VecN& z,
                      std::vector<dynamics::SimEvent>* events);

  sensors::SensorKind kind_;
  std::string name_;
  fdi::Channel channel_;
  FdiTick tick_;
  std::int64_t ticks_since_reset_ = 0;
  bool prev_alarm_ = false;
  fdi::ChannelState prev_state_ = fdi::ChannelState::Nominal;
  std::optional<fdi::ModelResiduals> model_;
  bool anchor_hold_ = false;
  int pending_ticks_ = 0;  // ticks of the current pending-decision episode
  bool prev_model_alarm_ = false, prev_undecided_ = false;
  int isolations_by_model_ = 0, undecided_episodes_ = 0;
};

}  // namespace rocketsim::flight
