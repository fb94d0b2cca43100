#include "flight/fdi_loop.h"

#include <bit>
#include <cstdio>
#include <stdexcept>

namespace rocketsim::flight {

using nlohmann::json;

namespace {
const char* RegressorName(fdi::ChannelConfig::RegressorSource r) {
  switch (r) {
    case fdi::ChannelConfig::RegressorSource::Ls:
      return "ls";
    case fdi::ChannelConfig::RegressorSource::Truth:
      return "truth";
    case fdi::ChannelConfig::RegressorSource::Model:
      return "model";
  }
  return "?";
}
}  // namespace

FdiLoop::FdiLoop(sensors::SensorKind kind, const fdi::ChannelConfig& config)
    : kind_(kind), name_(sensors::ToString(kind)), channel_(config) {
  if (config.analytic.mode != fdi::ModelResidualConfig::Mode::Off)
    model_.emplace(config.H, config.noise_sigma, config.analytic);
}

const fdi::ChannelOutput& FdiLoop::UpdateChannel(double t_s, const sensors::VecN& z,
                                                 const Eigen::Vector3d* regressor) {
  try {
    return channel_.Update(z, regressor);
  } catch (const std::runtime_error& e) {
    // Only a run can tell (the filter's conditioning depends on the flight's rates): say
    // which keys decide it.
    const bool gyro = kind_ == sensors::SensorKind::Gyro;
    const std::string imu = gyro ? "imu.gyro" : "imu.accel";
    char t[32];
    std::snprintf(t, sizeof t, "%.9g", t_s);
    throw std::runtime_error(
        std::string(e.what()) + " at t = " + t + " s in the " + (gyro ? "gyro" : "accelerometer") +
        " FDI channel: its sensor noise is too small against the errors its compensation "
        "filter estimates; raise " +
        imu + (gyro ? ".noise_1sigma_deg_h" : ".noise_1sigma_g") + ", lower " + imu +
        (gyro ? ".bias_1sigma_deg_h" : ".bias_1sigma_g") + ", " + imu + ".scale_factor_3sigma or " +
        imu +
        ".misalignment_3sigma_arcsec, "
        "or set fdi." +
        (gyro ? "gyro" : "accel") + ".decide: raw (no compensation filter)");
  }
}

const FdiTick& FdiLoop::Update(double t_s, const sensors::VecN& z, const Eigen::Vector3d* regressor,
                               std::vector<dynamics::SimEvent>* events,
                               const Eigen::Vector3d* model_prediction) {
  const uint32_t trusted_before = channel_.trusted_mask();  // the set this tick's data meets
  const fdi::ChannelOutput& o = UpdateChannel(t_s, z, regressor);
  const fdi::ChannelConfig& cfg = channel_.config();
  // The compensated statistic is not trusted while its filter settles (after the start and
  // after each reset), whichever statistic makes the channel's decisions.
  const bool comp_settling = ticks_since_reset_ < cfg.settle_ticks;
  ++ticks_since_reset_;
  if (o.reconfigured && cfg.reset_on_reconfiguration) ticks_since_reset_ = 0;
  tick_ = {t_s, &o, trusted_before, comp_settling};
  Events(t_s, o, events);
  if (model_ && model_prediction) Analytic(t_s, z, *model_prediction, events);
  return tick_;
}

// Decision alarm onsets, isolations, reconfigurations and state changes.
void FdiLoop::Events(double t_s, const fdi::ChannelOutput& o,
                     std::vector<dynamics::SimEvent>* events) {
  const bool raw = channel_.config().decide == fdi::ChannelConfig::Decide::Raw;
  if (o.alarm && !prev_alarm_) {
    const char* stat = raw ? "FD" : "FD*";
    const double v = raw ? o.fd : o.fd_star;
    events->push_back(
        {t_s, "fdi_alarm",
         name_ + " " + stat + " = " + std::to_string(v) + " > " + std::to_string(o.threshold)});
  }
  prev_alarm_ = o.alarm;
  if (o.isolated_sensor >= 0) {
    events->push_back(
        {t_s, "fdi_isolation", name_ + " sensor " + std::to_string(o.isolated_sensor + 1)});
  }
  if (o.reconfigured || o.state != prev_state_) {
    events->push_back({t_s, "fdi_reconfiguration",
                       name_ + " " + std::to_string(o.n_trusted) + " sensors trusted, " +
                           fdi::ToString(o.state)});
  }
  prev_state_ = o.state;
}

// The analytic-redundancy decisions of the tick (rules in fdi_loop.h), after parity's.
void FdiLoop::Analytic(double t_s, const sensors::VecN& z, const Eigen::Vector3d& x_pred,
                       std::vector<dynamics::SimEvent>* events) {
  using Mode = fdi::ModelResidualConfig::Mode;
  model_->Update(z, x_pred);
  const fdi::ChannelOutput& o = channel_.output();
  const uint32_t before = tick_.trusted_before;
  const int n_start = std::popcount(before);
  tick_.model = &*model_;
  tick_.model_alarm = model_->Alarm(before);
  tick_.decided_by = o.isolated_sensor >= 0 ? fdi::DecidedBy::Parity : fdi::DecidedBy::None;
  const bool detect3 = n_start == 3 && model_->config().mode == Mode::DetectAndIsolate;
  if (detect3 && tick_.model_alarm && !prev_model_alarm_) {
    events->push_back({t_s, "fdi_alarm",
                       name_ + " model T = " + std::to_string(model_->MaxStatistic(before)) +
                           " > " + std::to_string(model_->threshold()) + " by model"});
  }
  prev_model_alarm_ = detect3 && tick_.model_alarm;
  // A decision is pending while parity alarms at 4 trusted sensors, or (detect_and_isolate)
  // while at 3 a model statistic is above its hold level. The model decides within the first
  // hold_ticks of the episode only: a held model drifts away with its own error.
  const bool pending =
      o.isolated_sensor < 0 && ((n_start == 4 && o.alarm) || (detect3 && model_->Hold(before)));
  pending_ticks_ = pending ? pending_ticks_ + 1 : 0;
  const bool open = pending && pending_ticks_ <= model_->config().hold_ticks;
  const bool decide = n_start == 4 || tick_.model_alarm;
  bool undecided = pending && decide && !open;  // past the hold: the alarm stays undecided
  if (open && decide) {
    const int j = model_->Decide(before, &undecided);
    undecided = j < 0;  // at 4: nothing or more than one stands out
    if (j >= 0) IsolateByModel(t_s, j, z, events);
  }
  if (undecided) tick_.decided_by = fdi::DecidedBy::Undecided;
  if (undecided && !prev_undecided_) {
    ++undecided_episodes_;
    events->push_back({t_s, "fdi_undecided",
                       name_ + " no sensor stands out of the model residuals (" +
                           std::to_string(n_start) + " trusted)"});
  }
  prev_undecided_ = undecided;
  anchor_hold_ = open && n_start == 4 && tick_.decided_by != fdi::DecidedBy::Model;
}

void FdiLoop::IsolateByModel(double t_s, int j, const sensors::VecN& z,
                             std::vector<dynamics::SimEvent>* events) {
  channel_.IsolateExternal(j, z);
  const fdi::ChannelOutput& o = channel_.output();
  tick_.decided_by = fdi::DecidedBy::Model;
  ++isolations_by_model_;
  events->push_back(
      {t_s, "fdi_isolation", name_ + " sensor " + std::to_string(j + 1) + " by model"});
  events->push_back(
      {t_s, "fdi_reconfiguration",
       name_ + " " + std::to_string(o.n_trusted) + " sensors trusted, " + fdi::ToString(o.state)});
  prev_state_ = o.state;
}

json FdiLoop::FinalState() const {
  const auto& o = channel_.output();
  json excluded = json::array();
  for (int j = 0; j < channel_.n_sensors(); ++j) {
    if (!((o.trusted_mask >> j) & 1u)) excluded.push_back(j + 1);
  }
  json r = {{"state", fdi::ToString(o.state)},
            {"n_trusted", o.n_trusted},
            {"excluded_sensors", excluded},
            {"decide",
             channel_.config().decide == fdi::ChannelConfig::Decide::Raw ? "raw" : "compensated"},
            {"regressor", RegressorName(channel_.config().regressor)}};
  if (model_) {
    r["analytic"] = fdi::ToString(model_->config().mode);
    r["isolations_by_model"] = isolations_by_model_;
    r["undecided_episodes"] = undecided_episodes_;
  }
  return r;
}

}  // namespace rocketsim::flight
