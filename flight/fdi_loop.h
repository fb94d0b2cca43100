// The in-loop FDI of one sensor type: flight software. Runs fdi::Channel on the IMU outputs
// of one tick (parity vector, GLT, compensation, isolation, reconfiguration) and reports its
// decisions as events: the onset of the decision alarm, each isolation and each
// reconfiguration or state change. It knows nothing of injected faults; fdi_scorer.h
// compares its decisions with them.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dynamics/truth_simulation.h"
#include "fdi/channel.h"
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
};

class FdiLoop {
 public:
  FdiLoop(sensors::SensorKind kind, const fdi::ChannelConfig& config);

  // One tick: z the sensor outputs, regressor the external w_hat / f_hat when the channel's
  // source is truth or model (ignored, may be null, for ls). Appends the tick's decision
  // events. Throws std::runtime_error (naming the keys that decide it) when the compensation
  // filter fails.
  const FdiTick& Update(double t_s, const sensors::VecN& z, const Eigen::Vector3d* regressor,
                        std::vector<dynamics::SimEvent>* events);
  const FdiTick& last() const { return tick_; }
  const fdi::Channel& channel() const { return channel_; }
  sensors::SensorKind kind() const { return kind_; }
  // {"state", "n_trusted", "excluded_sensors", "decide", "regressor"} for summary.json.
  nlohmann::json FinalState() const;

 private:
  const fdi::ChannelOutput& UpdateChannel(double t_s, const sensors::VecN& z,
                                          const Eigen::Vector3d* regressor);
  void Events(double t_s, const fdi::ChannelOutput& o, std::vector<dynamics::SimEvent>* events);

  sensors::SensorKind kind_;
  std::string name_;
  fdi::Channel channel_;
  FdiTick tick_;
  std::int64_t ticks_since_reset_ = 0;
  bool prev_alarm_ = false;
  fdi::ChannelState prev_state_ = fdi::ChannelState::Nominal;
};

}  // namespace rocketsim::flight
