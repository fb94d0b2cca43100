// The truth world: the rocket model integrated by CVODE between control ticks, with the
// discrete events (ignition, burnout, separation, ground impact, apogee) found as CVODE root
// functions. Discrete logic runs only here, between CVODE calls, never inside the RHS.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dynamics/cvode_integrator.h"
#include "dynamics/rocket_model.h"

namespace rocketsim::dynamics {

struct InitialConditions {
  double lat_rad = 0.0, lon_rad = 0.0, alt_m = 0.0;  // geodetic
  Vec3 v_ned_m_s = Vec3::Zero();                     // Earth-relative, local NED
  Euler321 euler;                                    // NED -> body
  Vec3 omega_IB_B_rad_s = Vec3::Zero();              // body rate w.r.t. inertial ...
  bool rates_relative_to_earth = false;              // ... or w.r.t. the Earth (a vehicle
                                                     // at rest on the pad turns with it)
  double t0_s = 0.0;
};

struct IntegrationParams {
  IntegratorOptions::Method method = IntegratorOptions::Method::Adams;
  // Defaults: local errors of about 1e-8 relative. On ascent_nominal (380 s) the end
  // position differs from a 1000x tighter run by about 0.9 m and the velocity by 6 mm/s,
  // mostly from abs_tol_rate_rad_s (tests/dynamics/test_convergence.cpp); the IMU's own
  // errors move a navigated state far more (a Table 1 accelerometer bias: ~0.2 m/s).
  double rel_tol = 1e-8;
  double abs_tol_position_m = 1e-3;
  double abs_tol_velocity_m_s = 1e-6;
  double abs_tol_attitude = 1e-9;  // quaternion components, integrated angle [rad]
  double abs_tol_rate_rad_s = 1e-9;
  double abs_tol_mass_kg = 1e-3;
  double max_step_s = 0.0;
  int max_order = 0;  // 0: CVODE default
};

struct TruthParams {
  EnvironmentParams environment;
  VehicleParams vehicle;
  InitialConditions initial;
  IntegrationParams integration;
  double ground_alt_m = 0.0;  // impact when the geodetic altitude falls below this
};

struct SimEvent {
  double t_s = 0.0;
  std::string type;    // ignition, cutoff, burnout, separation, impact, apogee
  std::string detail;  // e.g. the stage name
};

class TruthSimulation {
 public:
  explicit TruthSimulation(const TruthParams& params);

  // Integrates to t_next with the command held constant. Events found on the way are
  // processed at their exact time and appended to `events`. After ground impact the
  // simulation stops at the impact time (terminated() becomes true).
  void Advance(double t_next, const Command& cmd, std::vector<SimEvent>* events);

  // Commands the engine of `stage` (not a booster group) to cut off at t_s (now, if t_s is
  // not after the current time), with the tail-off of its EngineParams. Events: "cutoff" at
  // the command, "burnout" when the thrust has ended. Ignored when the stage does not burn
  // or a cut-off is already commanded.
  void CommandCutoff(int stage, double t_s);

  double t() const { return integrator_->t(); }
  bool terminated() const { return terminated_; }
  const double* state() const { return integrator_->y(); }
  const DiscreteState& discrete() const { return discrete_; }
  const RocketModel& model() const { return model_; }
  // What the model computes at the current time, to the given detail.
  void Outputs(ModelOutputs* out, OutputDetail detail = OutputDetail::Full) const {
    model_.Outputs(t(), state(), discrete_, ydot_scratch_.data(), out, detail);
  }

  // Integrated body rate and IMU specific force since the previous call [rad, m/s]
  // (the IMU's delta-angle and delta-velocity increments, from the quadrature states).
  void TakeIncrements(Vec3* delta_theta_B, Vec3* delta_v_B);

  // Integrator statistics over the whole flight (CVodeReInit resets CVODE's own counters).
  CvodeIntegrator::Stats stats() const;
  long num_steps() const { return stats().steps; }
  long num_rhs_evals() const { return stats().rhs_evals; }

 private:
  // Root functions: the next scheduled event, ground impact, apogee, then one burnout per
  // stage (kBurnout0 + stage: its propellant, while it burns).
  enum Root { kScheduled = 0, kImpact = 1, kApogee = 2, kBurnout0 = 3 };
  int Rhs(double t, const double* y, double* ydot) const;
  int Roots(double t, const double* y, double* g) const;
  void ProcessScheduled(double t, std::vector<SimEvent>* events);
  void Ignite(int stage, double t, std::vector<SimEvent>* events);
  void Burnout(int stage, double t, std::vector<SimEvent>* events);
  void Cutoff(int stage, double t, std::vector<SimEvent>* events);
  void Separate(int stage, double t, std::vector<SimEvent>* events);
  void UpdateSchedule();
  void Restart();

  TruthParams params_;
  RocketModel model_;
  double equatorial_radius_m_;  // of the Earth's ellipsoid
  DiscreteState discrete_;
  std::unique_ptr<CvodeIntegrator> integrator_;
  mutable std::vector<double> ydot_scratch_;
  std::vector<double> restart_y_;  // the state copied for a restart (sized once)
  // Timed events still to come, per stage: ignition and separation times (+inf: none).
  std::vector<double> ignition_at_, separation_at_, cutoff_at_;
  std::vector<bool> burned_out_;
  double next_scheduled_ = 0.0;
  std::vector<double> thrust_table_end_;  // per stage: when its thrust table ends (+inf: none)
  bool terminated_ = false;
  CvodeIntegrator::Stats stats_before_;
  Vec3 last_theta_ = Vec3::Zero(), last_dv_ = Vec3::Zero();
  std::vector<SimEvent> pending_initial_events_;  // events at t0, reported by the first Advance
  // The apogee root is watched until it is found, then again once the radial velocity has
  // exceeded kApogeeRearm_m_s: in a nearly circular orbit the radial velocity hovers about
  // zero (J2, round-off) and would give roots closer together than CVODE can separate.
  static constexpr double kApogeeRearm_m_s = 1.0;
  bool apogee_armed_ = true;
};

}  // namespace rocketsim::dynamics
