// The closed loop of one flight: the truth world, the redundant IMU, and the flight software
// (FDI on both sensor types, strapdown navigation from the sensors FDI still trusts, the
// onboard dynamics model, guidance and autopilot). Tests can step it directly; the runner
// adds the outputs on top.
//
// One Step() is one tick of architecture.md:
//  1. guidance and autopilot on the state source (the navigation solution and the onboard
//     model's vehicle knowledge, or with `feedback: truth` the truth) -> commands held over
//     the tick;
//  2. the onboard model predicts the tick's interval-average body rate and specific force
//     (the `model` regressors) from the navigated state and the commands;
//  3. truth advanced to t_k+1 (events found on the way); the IMU sampled from the truth's
//     delta-angle and delta-velocity over the tick (interval averages); fault starts and
//     ends reported as events;
//  4. FDI on each channel (its regressor: least squares, the onboard model or the truth);
//     the fault-tolerant least-squares estimates w_hat, f_hat from the trusted sensors
//     (all sensors when a channel's FDI is off);
//  5. navigation advanced with w_hat dt, f_hat dt; the onboard model anchored to them; a
//     second, shadow navigation from all sensors (no FDI) runs alongside for comparison
//     (unless DisableShadowNavigation()).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dynamics/truth_simulation.h"
#include "fdi/channel.h"
#include "flight/fdi_monitor.h"
#include "flight/scenario.h"
#include "gnc/autopilot.h"
#include "gnc/guidance.h"
#include "gnc/navigation.h"
#include "gnc/onboard_model.h"
#include "gnc/orbit_guidance.h"
#include "sensors/imu.h"

namespace rocketsim::flight {

// Seed of the IMU's random streams for a scenario seed.
std::uint64_t ImuSeed(std::uint64_t scenario_seed);

// A channel configuration completed from the IMU: its axes in body axes, its noise sigma and
// the error sigmas the compensation filter's initial covariance is derived from.
fdi::ChannelConfig MakeChannelConfig(const fdi::ChannelConfig& spec, sensors::SensorKind kind,
                                     const sensors::Imu& imu, const sensors::ImuConfig& config);

// Navigation error: navigated minus true, position and velocity in local NED at the true
// position, attitude as the rotation vector from the true to the navigated body (body axes).
struct NavError {
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ned_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude_rad = Eigen::Vector3d::Zero();
};
NavError ComputeNavError(const gnc::NavState& nav, const dynamics::ModelOutputs& truth,
                         const dynamics::Earth& earth);
nlohmann::json NavErrorJson(const NavError& e);

class ClosedLoop {
 public:
  // fdi_csv_dir: where the FDI monitors write fdi_<channel>.csv (empty: no CSV).
  // file_comment: the first line of those files, after "# " (the run id; empty: none).
  explicit ClosedLoop(const Scenario& s, const std::string& fdi_csv_dir = "",
                      const std::string& file_comment = "");
  ~ClosedLoop();

  // The truth's outputs at the current tick, evaluated on first use after each Step() and
  // only to the detail asked for: a tick's guidance, autopilot knowledge, navigation error
  // and flight extremes need only dynamics::OutputDetail::Flight, trajectory rows Full, and
  // a Monte Carlo flight reads them only at its end.
  const dynamics::ModelOutputs& outputs(
      dynamics::OutputDetail detail = dynamics::OutputDetail::Full) const {
    const int need = detail == dynamics::OutputDetail::Full ? 2 : 1;
    if (out_detail_ < need) {
      truth_.Outputs(&out_, detail);
      out_detail_ = need;
    }
    return out_;
  }
  long tick() const { return k_; }
  // Duration reached or the flight terminated (ground impact).
  bool finished() const { return k_ >= n_ticks_ || truth_.terminated(); }

  void Step(std::vector<dynamics::SimEvent>* events);

  // Injects a fault between ticks (a FaultSpec as the scenario's imu.faults give it): it
  // must start at or after the next tick; the FDI monitors score it like the scenario's
  // own. Throws std::invalid_argument when it is not valid for this IMU or starts too early.
  void InjectFault(const sensors::FaultSpec& f);
  double next_tick_time() const { return TickTime(k_ + 1); }

  // Drops the shadow all-sensor navigation (nav_error_without_fdi() is then zeros). For
  // callers that do not report it, such as Monte Carlo runs; call before the first Step().
  void DisableShadowNavigation() { nav_nofdi_.reset(); }

  // Whether the last Step() produced an IMU sample (not on the tick of an impact, whose
  // interval is partial), the sample, and the true interval averages of the last tick (also
  // without an IMU).
  bool has_sample() const { return has_sample_; }
  const sensors::ImuSample& sample() const { return sample_; }
  const Eigen::Vector3d& w_avg() const { return w_avg_; }
  const Eigen::Vector3d& f_avg() const { return f_avg_; }

  const sensors::Imu* imu() const { return imu_.get(); }
  const dynamics::TruthSimulation& truth() const { return truth_; }
  FdiMonitor* fdi_gyro() { return fdi_gyro_.get(); }
  FdiMonitor* fdi_accel() { return fdi_accel_.get(); }
  const FdiMonitor* fdi_gyro() const { return fdi_gyro_.get(); }
  const FdiMonitor* fdi_accel() const { return fdi_accel_.get(); }

  // Extra FDI configurations watching the same sensor stream (Monte Carlo comparisons,
  // paired on the same flight): they never affect the flight. Call before the first Step();
  // needs an IMU. Their regressors come from the same onboard model and truth.
  void AddMonitors(const std::vector<Scenario::FdiChannelSpec>& gyro,
                   const std::vector<Scenario::FdiChannelSpec>& accel);
  // Monitor i of AddMonitors (null where that channel was disabled).
  const FdiMonitor* monitor_gyro(std::size_t i) const { return extra_gyro_[i].get(); }
  const FdiMonitor* monitor_accel(std::size_t i) const { return extra_accel_[i].get(); }
  FdiMonitor* monitor_gyro(std::size_t i) { return extra_gyro_[i].get(); }
  FdiMonitor* monitor_accel(std::size_t i) { return extra_accel_[i].get(); }

  // Flight software (null / meaningless without an IMU).
  const gnc::StrapdownNavigator* navigator() const { return nav_.get(); }
  const gnc::StrapdownNavigator* navigator_without_fdi() const { return nav_nofdi_.get(); }
  const gnc::OnboardModel* onboard_model() const { return model_.get(); }
  // The model's predictions for the last tick (before its anchoring) and the fault-tolerant
  // estimates navigation used.
  const Eigen::Vector3d& w_model() const { return w_model_; }
  const Eigen::Vector3d& f_model() const { return f_model_; }
  const Eigen::Vector3d& w_hat() const { return w_hat_; }
  const Eigen::Vector3d& f_hat() const { return f_hat_; }
  // The closed-loop orbit guidance (null without guidance.orbit).
  const gnc::OrbitGuidance* orbit_guidance() const { return orbit_.get(); }
  // Ticks on which a channel had fewer than 3 trusted sensors and navigation used the
  // onboard model's prediction instead.
  long model_substitution_ticks() const { return substitutions_; }
  // Navigation error against the truth now (zeros without an IMU).
  NavError nav_error() const;
  NavError nav_error_without_fdi() const;

 private:
  gnc::FlightState FeedbackState() const;
  // An FDI monitor of the IMU's channel `kind` (null when the spec is disabled).
  std::unique_ptr<FdiMonitor> MakeMonitor(sensors::SensorKind kind,
                                          const Scenario::FdiChannelSpec& spec,
                                          const std::string& csv_path,
                                          const std::string& csv_comment = "") const;

  const Scenario& s_;
  dynamics::TruthSimulation truth_;
  gnc::Guidance guidance_;
  std::unique_ptr<gnc::OrbitGuidance> orbit_;  // guidance.orbit (null: none)
  int orbit_stage_ = -1;                       // its guided stage
  gnc::Autopilot autopilot_;
  std::unique_ptr<sensors::Imu> imu_;
  std::unique_ptr<FdiMonitor> fdi_gyro_, fdi_accel_;
  std::vector<std::unique_ptr<FdiMonitor>> extra_gyro_, extra_accel_;
  dynamics::Gravity nav_gravity_;
  std::unique_ptr<gnc::StrapdownNavigator> nav_, nav_nofdi_;
  std::unique_ptr<gnc::OnboardModel> model_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> ls_gyro_, ls_accel_;  // all-sensor LS pseudo-inverses
  mutable dynamics::ModelOutputs out_;                           // see outputs()
  mutable int out_detail_ = 0;  // of out_: 0 stale, 1 Flight, 2 Full
  dynamics::Command cmd_;
  sensors::ImuSample sample_;
  Eigen::Vector3d w_avg_ = Eigen::Vector3d::Zero(), f_avg_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_model_ = Eigen::Vector3d::Zero(), f_model_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_hat_ = Eigen::Vector3d::Zero(), f_hat_ = Eigen::Vector3d::Zero();
  long substitutions_ = 0;
  std::vector<dynamics::SimEvent> scratch_events_;  // the extra monitors' events (dropped)
  bool has_sample_ = false;
  // Tick k starts at t0 + k / rate (computed from k, so that times print as entered: 0.1,
  // not the 0.09999999999999999 that repeated additions of 0.01 give).
  double TickTime(long k) const { return t0_ + static_cast<double>(k) / rate_hz_; }
  double dt_, t0_, rate_hz_;
  long n_ticks_;
  long k_ = 0;
};

}  // namespace rocketsim::flight
