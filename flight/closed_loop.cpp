#include "flight/closed_loop.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rocketsim::flight {

namespace {

using Feedback = Scenario::Feedback;
using Source = fdi::ChannelConfig::RegressorSource;

gnc::FlightState FlightStateFromTruth(const dynamics::ModelOutputs& o) {
  gnc::FlightState s;
  s.t_s = o.t_s;
  s.p_IB_I = o.p_IB_I;
  s.v_IB_I = o.v_IB_I;
  s.v_ned_m_s = o.v_ned_m_s;
  s.R_NB = o.R_NB;
  s.omega_IB_B = o.omega_IB_B;
  s.alt_m = o.geodetic.alt_m;
  return s;
}

gnc::VehicleKnowledge KnowledgeFromTruth(const dynamics::ModelOutputs& o,
                                         const dynamics::TruthSimulation& sim) {
  gnc::VehicleKnowledge k;
  k.mass_kg = o.mass.mass_kg;
  k.inertia_kg_m2 = o.mass.inertia_kg_m2;
  k.cg_m = o.mass.cg_m;
  k.thrust_N = o.gimballed_thrust_N;  // the control authority: boosters do not gimbal
  const int b = sim.model().GimballedStage(sim.discrete());
  if (b >= 0) {
    k.gimbal_point_m =
        sim.model().vehicle().stages[static_cast<std::size_t>(b)].engine->gimbal_point_m;
  }
  return k;
}

std::string FaultName(const sensors::FaultTransition& tr) {
  return std::string(sensors::ToString(tr.kind)) + " " + std::to_string(tr.sensor_index + 1) + " " +
         sensors::ToString(tr.type);
}

gnc::NavState NavStateFromTruth(const dynamics::ModelOutputs& o) {
  gnc::NavState x;
  x.t_s = o.t_s;
  x.p_IB_I = o.p_IB_I;
  x.v_IB_I = o.v_IB_I;
  x.q_IB = o.q_IB;
  return x;
}

Eigen::Matrix<double, 3, Eigen::Dynamic> PseudoInverse(const sensors::MatN3& H) {
  return (H.transpose() * H).inverse() * H.transpose();
}

const Eigen::Vector3d* Regressor(const FdiMonitor& m, const Eigen::Vector3d& truth,
                                 const Eigen::Vector3d& model) {
  switch (m.channel().config().regressor) {
    case Source::Ls:
      return nullptr;
    case Source::Truth:
      return &truth;
    case Source::Model:
      return &model;
  }
  return nullptr;
}

}  // namespace

std::uint64_t ImuSeed(std::uint64_t scenario_seed) {
  return sensors::DeriveSeed(scenario_seed, 0x1AB5);
}

fdi::ChannelConfig MakeChannelConfig(const fdi::ChannelConfig& spec, sensors::SensorKind kind,
                                     const sensors::Imu& imu, const sensors::ImuConfig& config) {
  fdi::ChannelConfig c = spec;
  const sensors::SensorErrorParams& e =
      kind == sensors::SensorKind::Gyro ? config.gyro : config.accel;
  c.H = imu.axes_body(kind);
  c.noise_sigma = imu.errors(kind).noise_sigma;
  c.error_bias_sigma = e.bias_sigma;
  c.error_scale_factor_sigma = e.scale_factor_sigma;
  c.error_misalignment_sigma_rad = e.misalignment_sigma_rad;
  return c;
}

NavError ComputeNavError(const gnc::NavState& nav, const dynamics::ModelOutputs& truth,
                         const dynamics::Earth& earth) {
  NavError e;
  const Eigen::Matrix3d R_EN =
      dynamics::Earth::R_EN(truth.geodetic.lat_rad, truth.geodetic.lon_rad);
  const Eigen::Matrix3d R_NI = R_EN.transpose() * earth.R_IE(truth.t_s).transpose();
  e.position_ned_m = R_NI * (nav.p_IB_I - truth.p_IB_I);
  e.velocity_ned_m_s = R_NI * (nav.v_IB_I - truth.v_IB_I);
  const Eigen::AngleAxisd d(truth.q_IB.conjugate() * nav.q_IB);
  e.attitude_rad = d.angle() * d.axis();
  return e;
}

nlohmann::json NavErrorJson(const NavError& e) {
  auto v = [](const Eigen::Vector3d& x, double k) {
    return nlohmann::json{x.x() * k, x.y() * k, x.z() * k};
  };
  return {{"position_m", e.position_ned_m.norm()},
          {"velocity_m_s", e.velocity_ned_m_s.norm()},
          {"attitude_deg", e.attitude_rad.norm() * dynamics::kRadToDeg},
          {"position_ned_m", v(e.position_ned_m, 1.0)},
          {"velocity_ned_m_s", v(e.velocity_ned_m_s, 1.0)},
          {"attitude_body_deg", v(e.attitude_rad, dynamics::kRadToDeg)}};
}

ClosedLoop::ClosedLoop(const Scenario& s, const std::string& fdi_csv_dir,
                       const std::string& file_comment)
    : s_(s),
      truth_(s.truth),
      guidance_(s.guidance),
      autopilot_(s.autopilot),
      nav_gravity_(s.truth.environment.gravity),
      dt_(1.0 / s.tick_rate_hz),
      t0_(s.truth.initial.t0_s),
      rate_hz_(s.tick_rate_hz),
      n_ticks_(std::lround(s.duration_s * s.tick_rate_hz)) {
  truth_.Outputs(&out_);
  out_detail_ = 2;
  if (s.guidance.enabled && s.guidance.orbit) {
    orbit_ = std::make_unique<gnc::OrbitGuidance>(*s.guidance.orbit, s.truth.environment.earth);
    const auto& st = s.truth.vehicle.stages;
    for (std::size_t i = 0; i < st.size(); ++i) {
      if (st[i].name == s.guidance.orbit->stage) orbit_stage_ = static_cast<int>(i);
    }
  }
  if (!s.imu) return;
  imu_ = std::make_unique<sensors::Imu>(*s.imu, ImuSeed(s.seed));
  auto csv = [&](sensors::SensorKind kind) {
    return s.fdi_csv && !fdi_csv_dir.empty()
               ? fdi_csv_dir + "/fdi_" + sensors::ToString(kind) + ".csv"
               : "";
  };
  fdi_gyro_ = MakeMonitor(sensors::SensorKind::Gyro, s.fdi_gyro, csv(sensors::SensorKind::Gyro),
                          file_comment);
  fdi_accel_ = MakeMonitor(sensors::SensorKind::Accel, s.fdi_accel, csv(sensors::SensorKind::Accel),
                           file_comment);
  ls_gyro_ = PseudoInverse(imu_->axes_body(sensors::SensorKind::Gyro));
  ls_accel_ = PseudoInverse(imu_->axes_body(sensors::SensorKind::Accel));

  const dynamics::Earth& earth = truth_.model().earth();
  const gnc::NavState x0 = gnc::PerturbInitialState(NavStateFromTruth(out_), earth, s.alignment);
  nav_ = std::make_unique<gnc::StrapdownNavigator>(earth, nav_gravity_, x0, s.navigation);
  nav_nofdi_ = std::make_unique<gnc::StrapdownNavigator>(earth, nav_gravity_, x0, s.navigation);
  model_ = std::make_unique<gnc::OnboardModel>(s.truth.environment, s.nominal_vehicle,
                                               s.onboard_model, out_.omega_IB_B);
  model_->Prime(x0, truth_.discrete());
  w_hat_ = w_model_ = out_.omega_IB_B;
  f_hat_ = f_model_ = out_.specific_force_imu_B;
}

ClosedLoop::~ClosedLoop() = default;

void ClosedLoop::InjectFault(const sensors::FaultSpec& f) {
  if (!imu_) throw std::invalid_argument("the scenario has no IMU to inject a fault into");
  imu_->AddFault(f, k_ + 1);
  const int index = static_cast<int>(imu_->config().faults.size()) - 1;
  for (FdiMonitor* m : {fdi_gyro_.get(), fdi_accel_.get()}) {
    if (m) m->scorer().AddFault(index, f);
  }
  for (auto* list : {&extra_gyro_, &extra_accel_}) {
    for (auto& m : *list) {
      if (m) m->scorer().AddFault(index, f);
    }
  }
}

void ClosedLoop::AddMonitors(const std::vector<Scenario::FdiChannelSpec>& gyro,
                             const std::vector<Scenario::FdiChannelSpec>& accel) {
  if (!imu_) throw std::invalid_argument("FDI monitors need an IMU");
  const Scenario::FdiChannelSpec off;
  for (std::size_t i = 0; i < gyro.size() || i < accel.size(); ++i) {
    extra_gyro_.push_back(
        MakeMonitor(sensors::SensorKind::Gyro, i < gyro.size() ? gyro[i] : off, ""));
    extra_accel_.push_back(
        MakeMonitor(sensors::SensorKind::Accel, i < accel.size() ? accel[i] : off, ""));
  }
}

std::unique_ptr<FdiMonitor> ClosedLoop::MakeMonitor(sensors::SensorKind kind,
                                                    const Scenario::FdiChannelSpec& spec,
                                                    const std::string& csv_path,
                                                    const std::string& csv_comment) const {
  if (!spec.enabled) return nullptr;
  return std::make_unique<FdiMonitor>(kind, MakeChannelConfig(spec.config, kind, *imu_, *s_.imu),
                                      s_.imu->faults, csv_path, csv_comment);
}

gnc::FlightState ClosedLoop::FeedbackState() const {
  if (s_.feedback == Feedback::Truth || !nav_)
    return FlightStateFromTruth(outputs(dynamics::OutputDetail::Flight));
  return nav_->ToFlightState(w_hat_);
}

void ClosedLoop::Step(std::vector<dynamics::SimEvent>* events) {
  if (finished()) return;
  const double t_next = TickTime(k_ + 1);
  if (s_.guidance.enabled) {
    const gnc::FlightState fs = FeedbackState();
    gnc::GuidanceCommand gc = guidance_.Update(fs);
    dynamics::Mat3 R_NB_cmd = dynamics::RotationFromEuler321(gc.attitude);
    if (orbit_ && orbit_->active(fs.t_s)) {
      // The thrust acceleration as the accelerometers measure it (the fault-tolerant estimate
      // on navigation), and the propellant left for the performance check.
      const Eigen::Vector3d& f_B = s_.feedback == Feedback::Truth || !nav_ ? f_avg_ : f_hat_;
      const auto& st = truth_.model().vehicle().stages[static_cast<std::size_t>(orbit_stage_)];
      const double mdot = dynamics::MassFlow(*st.engine, 0.0);
      const double left = truth_.state()[dynamics::StateLayout::kProp + orbit_stage_] / mdot;
      const gnc::OrbitGuidanceCommand oc = orbit_->Update(fs, f_B.norm(), left, dt_, f_B);
      // The rotation itself: after the cut-off the held attitude may pass through pitch +-90
      // deg in NED axes, where Euler angles lose the roll.
      R_NB_cmd = oc.R_NB;
      if (oc.cutoff_at_s) truth_.CommandCutoff(orbit_stage_, *oc.cutoff_at_s);
    }
    const gnc::VehicleKnowledge know =
        s_.feedback == Feedback::Navigation && model_
            ? model_->knowledge()
            : KnowledgeFromTruth(outputs(dynamics::OutputDetail::Flight), truth_);
    cmd_ = autopilot_.Update(fs, know, R_NB_cmd, dt_);
  }
  if (model_) {
    dynamics::DiscreteState d = truth_.discrete();
    d.actuators = truth_.model().NextSegment(d.actuators, truth_.t(), cmd_);
    model_->Predict(nav_->state(), d, dt_, &nav_->gravitation_I());
    w_model_ = model_->w_pred();
    f_model_ = model_->f_pred();
  }
  const std::size_t first_new = events->size();
  truth_.Advance(t_next, cmd_, events);
  ++k_;
  if (orbit_ && !orbit_->armed()) {
    for (std::size_t i = first_new; i < events->size(); ++i) {
      const dynamics::SimEvent& e = (*events)[i];
      if (e.type == "ignition" && e.detail == s_.guidance.orbit->stage) {
        orbit_->Arm(e.t_s + s_.guidance.orbit->start_delay_s);
      }
    }
  }
  has_sample_ = false;
  if (!truth_.terminated()) {
    dynamics::Vec3 dtheta, dv;
    truth_.TakeIncrements(&dtheta, &dv);
    w_avg_ = dtheta / dt_;
    f_avg_ = dv / dt_;
  }
  if (imu_ && !truth_.terminated()) {
    imu_->Sample(k_, w_avg_, f_avg_, sample_);
    has_sample_ = true;
    for (int i = 0; i < sample_.num_transitions; ++i) {
      const auto& tr = sample_.transitions[static_cast<std::size_t>(i)];
      events->push_back({sample_.t_s, tr.started ? "fault_start" : "fault_end", FaultName(tr)});
    }
    // FDI, then the fault-tolerant estimates (all sensors where FDI is off).
    const Eigen::Vector3d w_all = ls_gyro_ * sample_.z_gyro;
    const Eigen::Vector3d f_all = ls_accel_ * sample_.z_accel;
    w_hat_ = w_all;
    f_hat_ = f_all;
    if (fdi_gyro_) {
      fdi_gyro_->Update(sample_.t_s, sample_.z_gyro, Regressor(*fdi_gyro_, w_avg_, w_model_),
                        events, sample_.gyro_fault_mask, &w_model_);
      w_hat_ = fdi_gyro_->channel().output().w_ls;
    }
    if (fdi_accel_) {
      fdi_accel_->Update(sample_.t_s, sample_.z_accel, Regressor(*fdi_accel_, f_avg_, f_model_),
                         events, sample_.accel_fault_mask, &f_model_);
      f_hat_ = fdi_accel_->channel().output().w_ls;
    }
    for (auto& m : extra_gyro_) {
      if (m)
        m->Update(sample_.t_s, sample_.z_gyro, Regressor(*m, w_avg_, w_model_), &scratch_events_,
                  sample_.gyro_fault_mask);
    }
    for (auto& m : extra_accel_) {
      if (m)
        m->Update(sample_.t_s, sample_.z_accel, Regressor(*m, f_avg_, f_model_), &scratch_events_,
                  sample_.accel_fault_mask);
    }
    scratch_events_.clear();
    // Fewer than 3 trusted sensors: navigation coasts on the onboard model, which then
    // runs without its anchor on that channel.
    const bool w_sub = !w_hat_.allFinite(), f_sub = !f_hat_.allFinite();
    if (w_sub) w_hat_ = w_model_;
    if (f_sub) f_hat_ = f_model_;
    if (w_sub || f_sub) ++substitutions_;
    const Eigen::Vector3d lever = s_.imu->position_B_m - model_->knowledge().cg_m;
    nav_->Update(w_hat_ * dt_, f_hat_ * dt_, dt_, lever);
    if (nav_nofdi_) nav_nofdi_->Update(w_all * dt_, f_all * dt_, dt_, lever);
    const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::nan(""));
    // Analytic redundancy: a pending model decision holds the anchor (fdi/model_residuals.h).
    const bool w_hold = fdi_gyro_ && fdi_gyro_->loop().anchor_hold();
    const bool f_hold = fdi_accel_ && fdi_accel_->loop().anchor_hold();
    model_->Correct(w_sub || w_hold ? nan : w_hat_, f_sub || f_hold ? nan : f_hat_, dt_);
  }
  out_detail_ = 0;
}

NavError ClosedLoop::nav_error() const {
  if (!nav_) return {};
  return ComputeNavError(nav_->state(), outputs(dynamics::OutputDetail::Flight),
                         truth_.model().earth());
}

NavError ClosedLoop::nav_error_without_fdi() const {
  if (!nav_nofdi_) return {};
  return ComputeNavError(nav_nofdi_->state(), outputs(dynamics::OutputDetail::Flight),
                         truth_.model().earth());
}

}  // namespace rocketsim::flight
