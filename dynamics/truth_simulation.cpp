#include "dynamics/truth_simulation.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rocketsim::dynamics {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Events closer than this to a time are treated as simultaneous with it [s].
constexpr double kTimeEps = 1e-9;
}  // namespace

TruthSimulation::TruthSimulation(const TruthParams& params)
    : params_(params),
      model_(params.environment, params.vehicle),
      equatorial_radius_m_(model_.earth().equatorial_radius_m()) {
  const auto& v = params_.vehicle;
  const int n = static_cast<int>(v.stages.size());
  if (n < 1 || n > kMaxStages) {
    throw std::invalid_argument("vehicle must have 1.." + std::to_string(kMaxStages) + " stages");
  }
  using L = StateLayout;
  const int size = L::Size(n);
  std::vector<double> y0(static_cast<std::size_t>(size), 0.0);

  // Initial state from geodetic position, NED velocity and Euler angles at t0.
  const InitialConditions& ic = params_.initial;
  const Earth& earth = model_.earth();
  const Vec3 p_E = earth.GeodeticToEcef(ic.lat_rad, ic.lon_rad, ic.alt_m);
  const Mat3 R_EN = earth.R_EN(ic.lat_rad, ic.lon_rad);
  const Mat3 R_IE = earth.R_IE(ic.t0_s);
  const Vec3 p_I = R_IE * p_E;
  const Vec3 v_I = R_IE * (R_EN * ic.v_ned_m_s) + earth.omega_IE_I().cross(p_I);
  const Quat q_IB(R_IE * R_EN * RotationFromEuler321(ic.euler));
  Vec3 omega0 = ic.omega_IB_B_rad_s;
  if (ic.rates_relative_to_earth)
    omega0 += q_IB.toRotationMatrix().transpose() * earth.omega_IE_I();
  for (int i = 0; i < 3; ++i) {
    y0[L::kPos + i] = p_I[i];
    y0[L::kVel + i] = v_I[i];
    y0[L::kOmega + i] = omega0[i];
  }
  y0[L::kQuat] = q_IB.w();
  y0[L::kQuat + 1] = q_IB.x();
  y0[L::kQuat + 2] = q_IB.y();
  y0[L::kQuat + 3] = q_IB.z();
  for (int i = 0; i < n; ++i) {
    y0[L::kProp + i] = v.stages[i].propellant_mass_kg;
    discrete_.attached[i] = true;
  }

  ignition_at_.assign(n, kInf);
  separation_at_.assign(n, kInf);
  cutoff_at_.assign(n, kInf);
  burned_out_.assign(n, false);
  thrust_table_end_.assign(n, kInf);
  for (int i = 0; i < n; ++i) {
    const StageParams& s = v.stages[i];
    if (s.engine && !s.ignition_after_separation) ignition_at_[i] = s.ignition_time_s;
    if (s.separation == StageParams::Separation::AtTime) separation_at_[i] = s.separation_time_s;
  }

  const IntegrationParams& ip = params_.integration;
  IntegratorOptions opt;
  opt.method = ip.method;
  opt.rel_tol = ip.rel_tol;
  opt.max_step_s = ip.max_step_s;
  opt.max_order = ip.max_order;
  opt.abs_tol.assign(static_cast<std::size_t>(size), 0.0);
  for (int i = 0; i < 3; ++i) {
    opt.abs_tol[L::kPos + i] = ip.abs_tol_position_m;
    opt.abs_tol[L::kVel + i] = ip.abs_tol_velocity_m_s;
    opt.abs_tol[L::kOmega + i] = ip.abs_tol_rate_rad_s;
    opt.abs_tol[L::kTheta + i] = ip.abs_tol_attitude;
    opt.abs_tol[L::kDeltaV + i] = ip.abs_tol_velocity_m_s;
  }
  for (int i = 0; i < 4; ++i) opt.abs_tol[L::kQuat + i] = ip.abs_tol_attitude;
  for (int i = 0; i < n; ++i) opt.abs_tol[L::kProp + i] = ip.abs_tol_mass_kg;

  ydot_scratch_.resize(static_cast<std::size_t>(size));
  restart_y_.reserve(static_cast<std::size_t>(size));
  OdeProblem prob;
  prob.rhs = [this](double t, const double* y, double* ydot) { return Rhs(t, y, ydot); };
  prob.num_roots = kBurnout0 + n;
  prob.roots = [this](double t, const double* y, double* g) { return Roots(t, y, g); };
  prob.root_directions = {+1, -1, -1};
  prob.root_directions.resize(static_cast<std::size_t>(kBurnout0 + n), -1);

  // Events due at t0 (typically first-stage ignition) happen before integration starts.
  std::vector<SimEvent> initial_events;
  next_scheduled_ = kInf;
  integrator_ = std::make_unique<CvodeIntegrator>(prob, opt, ic.t0_s, y0);
  ProcessScheduled(ic.t0_s, &initial_events);
  pending_initial_events_ = std::move(initial_events);
}

int TruthSimulation::Rhs(double t, const double* y, double* ydot) const {
  model_.Derivatives(t, y, discrete_, ydot);
  for (std::size_t i = 0; i < ydot_scratch_.size(); ++i) {
    if (!std::isfinite(ydot[i])) return 1;  // recoverable: CVODE retries with a smaller step
  }
  return 0;
}

int TruthSimulation::Roots(double t, const double* y, double* g) const {
  using L = StateLayout;
  g[kScheduled] = std::isfinite(next_scheduled_) ? t - next_scheduled_ : -1.0;
  // 1 mm below the ground, so that round-off at rest on the pad is not an impact. Every
  // point of the ellipsoid lies within the sphere of radius a, so the geodetic altitude is
  // at least r - a: where that bound alone is clear of the ground the root function takes
  // it and skips the geodetic inversion. The function then jumps between two positive
  // values, which is no sign change, so no root is found or missed there.
  const double r = std::sqrt(y[L::kPos] * y[L::kPos] + y[L::kPos + 1] * y[L::kPos + 1] +
                             y[L::kPos + 2] * y[L::kPos + 2]);
  const double above = r - equatorial_radius_m_ - params_.ground_alt_m;
  g[kImpact] = above > 1.0 ? above + 1e-3 : model_.Altitude(t, y) - params_.ground_alt_m + 1e-3;
  g[kApogee] = apogee_armed_ ? model_.RadialVelocity(t, y) : 1.0;
  const int n = static_cast<int>(burned_out_.size());
  for (int i = 0; i < n; ++i) g[kBurnout0 + i] = discrete_.burning[i] ? y[L::kProp + i] : 1.0;
  return 0;
}

void TruthSimulation::UpdateSchedule() {
  next_scheduled_ = kInf;
  const int n = static_cast<int>(ignition_at_.size());
  for (int i = 0; i < n; ++i) {
    next_scheduled_ = std::min({next_scheduled_, ignition_at_[i], separation_at_[i]});
    if (discrete_.burning[i])
      next_scheduled_ = std::min({next_scheduled_, thrust_table_end_[i], cutoff_at_[i]});
  }
}

void TruthSimulation::Ignite(int stage, double t, std::vector<SimEvent>* events) {
  const VehicleParams& v = params_.vehicle;
  const StageParams& s = v.stages[stage];
  ignition_at_[stage] = kInf;
  if (!discrete_.attached[stage]) return;
  const int n = static_cast<int>(v.stages.size());
  for (int j = 0; j < n; ++j) {
    if (!discrete_.burning[j] || MayBurnInParallel(v, j, stage)) continue;
    // The loader rejects such a sequence from the nominal burn times; a dispersed vehicle
    // that burns longer can still get here.
    throw std::runtime_error("stage '" + s.name + "' ignites while stage '" + v.stages[j].name +
                             "' is still burning (only booster groups burn in parallel with "
                             "the stage above them)");
  }
  if (discrete_.burning[stage] || state()[StateLayout::kProp + stage] <= 0.0) return;
  discrete_.burning[stage] = true;
  discrete_.ignition_time_s[stage] = t;
  thrust_table_end_[stage] = kInf;
  if (s.engine->mode == EngineParams::ThrustMode::Table) {
    thrust_table_end_[stage] = t + s.engine->thrust_vac_table->x().back();
  }
  events->push_back({t, "ignition", s.name});
}

void TruthSimulation::Burnout(int stage, double t, std::vector<SimEvent>* events) {
  if (!discrete_.burning[stage]) return;
  const StageParams& s = params_.vehicle.stages[stage];
  discrete_.burning[stage] = false;
  burned_out_[stage] = true;
  thrust_table_end_[stage] = kInf;
  cutoff_at_[stage] = kInf;
  discrete_.cutoff_time_s[stage] = kInf;
  events->push_back({t, "burnout", s.name});
  if (s.separation == StageParams::Separation::AtBurnout) {
    separation_at_[stage] = t + s.separation_time_s;
  }
}

void TruthSimulation::CommandCutoff(int stage, double t_s) {
  if (stage < 0 || stage >= static_cast<int>(cutoff_at_.size()) || !discrete_.burning[stage])
    return;
  if (params_.vehicle.stages[stage].boosters) return;
  if (cutoff_at_[stage] < kInf || discrete_.cutoff_time_s[stage] < kInf) return;
  cutoff_at_[stage] = std::max(t_s, t());
  UpdateSchedule();
}

void TruthSimulation::Cutoff(int stage, double t, std::vector<SimEvent>* events) {
  cutoff_at_[stage] = kInf;
  if (!discrete_.burning[stage]) return;
  const StageParams& s = params_.vehicle.stages[stage];
  events->push_back({t, "cutoff", s.name});
  const double tail = s.engine->tail_off_s;
  if (tail > 0.0) {
    discrete_.cutoff_time_s[stage] = t;
    thrust_table_end_[stage] = std::min(thrust_table_end_[stage], t + tail);
  } else {
    Burnout(stage, t, events);
  }
}

void TruthSimulation::Separate(int stage, double t, std::vector<SimEvent>* events) {
  separation_at_[stage] = kInf;
  if (!discrete_.attached[stage]) return;
  if (discrete_.burning[stage]) Burnout(stage, t, events);
  separation_at_[stage] = kInf;
  discrete_.attached[stage] = false;
  events->push_back({t, "separation", params_.vehicle.stages[stage].name});
  // Stages that ignite after this separation are scheduled now.
  const int n = static_cast<int>(params_.vehicle.stages.size());
  if (stage + 1 < n) {
    const StageParams& next = params_.vehicle.stages[stage + 1];
    if (next.engine && next.ignition_after_separation) {
      ignition_at_[stage + 1] = t + next.ignition_time_s;
    }
  }
}

void TruthSimulation::ProcessScheduled(double t, std::vector<SimEvent>* events) {
  // Repeat until nothing more is due at t (a separation may schedule an ignition at t).
  for (int guard = 0; guard < 4 * kMaxStages; ++guard) {
    bool any = false;
    const int n = static_cast<int>(ignition_at_.size());
    for (int i = 0; i < n; ++i) {
      if (discrete_.burning[i] && cutoff_at_[i] <= t + kTimeEps) {
        Cutoff(i, t, events);
        any = true;
      }
    }
    for (int i = 0; i < n; ++i) {
      if (discrete_.burning[i] && thrust_table_end_[i] <= t + kTimeEps) {
        Burnout(i, t, events);
        any = true;
      }
    }
    for (int i = 0; i < n; ++i) {
      if (separation_at_[i] <= t + kTimeEps) {
        Separate(i, t, events);
        any = true;
      }
    }
    for (int i = 0; i < n; ++i) {
      if (ignition_at_[i] <= t + kTimeEps) {
        Ignite(i, t, events);
        any = true;
      }
    }
    if (!any) break;
  }
  UpdateSchedule();
}

void TruthSimulation::Restart() {
  const CvodeIntegrator::Stats st = integrator_->stats();
  stats_before_.steps += st.steps;
  stats_before_.rhs_evals += st.rhs_evals;
  stats_before_.err_test_fails += st.err_test_fails;
  stats_before_.nonlin_iters += st.nonlin_iters;
  stats_before_.nonlin_conv_fails += st.nonlin_conv_fails;
  stats_before_.root_evals += st.root_evals;
  restart_y_.assign(integrator_->y(), integrator_->y() + integrator_->size());
  integrator_->Reinitialize(integrator_->t(), restart_y_);
}

void TruthSimulation::Advance(double t_next, const Command& cmd, std::vector<SimEvent>* events) {
  if (!pending_initial_events_.empty()) {
    events->insert(events->end(), pending_initial_events_.begin(), pending_initial_events_.end());
    pending_initial_events_.clear();
  }
  if (terminated_) return;
  // New commands take effect now; the actuators move from where they are (the integrator
  // needs no restart: the RHS stays continuous).
  discrete_.actuators = model_.NextSegment(discrete_.actuators, integrator_->t(), cmd);
  if (!apogee_armed_ &&
      model_.RadialVelocity(integrator_->t(), integrator_->y()) > kApogeeRearm_m_s) {
    apogee_armed_ = true;  // the root function stays positive: no restart needed
  }
  // An event due now (a cut-off commanded for the current time) is no root to be found.
  if (next_scheduled_ <= integrator_->t() + kTimeEps) {
    ProcessScheduled(integrator_->t(), events);
    Restart();
  }
  while (integrator_->t() < t_next - kTimeEps) {
    const auto status = integrator_->Advance(t_next);
    if (status == CvodeIntegrator::Status::ReachedTime) break;
    const double t = integrator_->t();
    const std::vector<int>& r = integrator_->roots_found();
    bool restart = false;
    if (r[kImpact] != 0) {
      events->push_back({t, "impact", ""});
      terminated_ = true;
      return;
    }
    if (r[kApogee] != 0) {
      events->push_back({t, "apogee", ""});
      apogee_armed_ = false;  // from ~0 to +1: an upward crossing, which the root ignores
    }
    for (std::size_t i = 0; i < burned_out_.size(); ++i) {
      if (r[kBurnout0 + i] == 0) continue;
      Burnout(static_cast<int>(i), t, events);
      restart = true;
    }
    // A separation due at burnout (after_burnout_s: 0) is due now.
    if (restart) UpdateSchedule();
    if (r[kScheduled] != 0 || next_scheduled_ <= t + kTimeEps) {
      ProcessScheduled(t, events);
      restart = true;
    }
    UpdateSchedule();
    if (restart) Restart();
  }
}

CvodeIntegrator::Stats TruthSimulation::stats() const {
  CvodeIntegrator::Stats st = integrator_->stats();
  st.steps += stats_before_.steps;
  st.rhs_evals += stats_before_.rhs_evals;
  st.err_test_fails += stats_before_.err_test_fails;
  st.nonlin_iters += stats_before_.nonlin_iters;
  st.nonlin_conv_fails += stats_before_.nonlin_conv_fails;
  st.root_evals += stats_before_.root_evals;
  return st;
}

void TruthSimulation::TakeIncrements(Vec3* delta_theta_B, Vec3* delta_v_B) {
  using L = StateLayout;
  const double* y = state();
  const Vec3 theta(y[L::kTheta], y[L::kTheta + 1], y[L::kTheta + 2]);
  const Vec3 dv(y[L::kDeltaV], y[L::kDeltaV + 1], y[L::kDeltaV + 2]);
  *delta_theta_B = theta - last_theta_;
  *delta_v_B = dv - last_dv_;
  last_theta_ = theta;
  last_dv_ = dv;
}

}  // namespace rocketsim::dynamics
