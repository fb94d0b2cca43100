// The flight computer's own dynamics model of the vehicle: the reference paper's proposal
// for a regressor w_hat (and f_hat) that does not come from the possibly faulty sensors.
//
// Design. The model is the truth's equations of motion (dynamics::RocketModel) evaluated
// with the NOMINAL vehicle (the scenario's vehicle section before dispersions) in still
// air, so everything the truth does differently (thrust level, Isp, dry mass, CG,
// aerodynamic coefficients, wind) is model error. Per tick [t_k, t_k+1]:
//  1. Predict: from the navigated position, velocity and attitude at t_k, the model's own
//     body-rate state w_m, its own propellant masses and the actuator segment that the
//     commands issued at t_k start (actuator positions as measured by the actuators'
//     position sensors, commands held over the tick, nominal actuator dynamics), evaluate
//     the angular acceleration and the specific force at the IMU at t_k and, after an Euler
//     predictor step, at t_k+1 (Heun). With d_w the estimated angular-acceleration
//     disturbance and b_f the specific-force bias, the interval averages
//       w_pred = w_m + dt (wdot_0 / 3 + wdot_1 / 6 + d_w / 2),  f_pred = (f_0 + f_1) / 2 + b_f
//     are the regressors of the tick's FDI update (what the sensors measure over the tick).
//  2. Correct (after FDI): anchor to the fault-tolerant sensor estimates w_s, f_s of the
//     same interval. Rates: a critically damped second-order observer of natural frequency
//     1/tau (a = dt / tau, e = w_s - w_pred):
//       w_m(t_k+1) = w_m + dt ((wdot_0 + wdot_1) / 2 + d_w) + 2 a e,   d_w += (a / tau) e;
//     specific force, first order: b_f += a (f_s - f_pred).
//     Why second order for the rates: a dispersed CG, thrust or aerodynamic moment is a
//     nearly constant angular-acceleration error (the autopilot trims it with the gimbal,
//     which the nominal model believes to turn the vehicle); a first-order anchor would
//     leave a steady rate error tau * d (measured: 0.03 rad/s with a 1 cm lateral CG offset
//     in stage 2), far above what the gyro compensation tolerates (|A| ~ 1e-4 turns it into
//     a parity residual of 0.6 deg/h against 0.01 deg/h of noise). d_w removes it.
//     tau trades model error against fault leakage: a sensor fault enters the regressor
//     only through the anchor, with the observer's dynamics (time scale tau), instead of
//     at once as with `ls`.
// At each staging event b_f and d_w restart from zero (they describe the previous
// configuration's errors).
// The staging sequence (which stages are attached, which engine burns and since when) is
// the truth's, as the flight computer's sequencer commands or detects it; the propellant
// masses are the model's own, integrated with the nominal mass flow.
#pragma once

#include <array>
#include <vector>

#include "dynamics/rocket_model.h"
#include "gnc/flight_state.h"
#include "gnc/navigation.h"

namespace rocketsim::gnc {

struct OnboardModelParams {
  double time_constant_s = 2.0;  // tau of the anchoring to the sensors (> 0)
};

class OnboardModel {
 public:
  // env: the truth's environment (its wind is replaced by still air); nominal: the
  // undispersed vehicle; omega0: the body rate at t0 as the initial alignment knows it.
  OnboardModel(const dynamics::EnvironmentParams& env, const dynamics::VehicleParams& nominal,
               const OnboardModelParams& params, const Vec3& omega0_IB_B);

  // Evaluates the model at the initial state (knowledge() for the first tick).
  void Prime(const NavState& nav, const dynamics::DiscreteState& d);

  // Step 1 above. d: the staging state with the actuator segment of the tick.
  // gravitation_I: the gravitational acceleration at nav's position (inertial axes) when
  // the caller has it (navigation does); it also stands in at the predicted end, where only
  // the angular acceleration and the specific force are read and neither depends on it.
  void Predict(const NavState& nav, const dynamics::DiscreteState& d, double dt_s,
               const Vec3* gravitation_I = nullptr);
  const Vec3& w_pred() const { return w_pred_; }
  const Vec3& f_pred() const { return f_pred_; }

  // Step 2 above; a non-finite w_s or f_s skips that anchor (no trusted estimate left).
  void Correct(const Vec3& w_s, const Vec3& f_s, double dt_s);

  // Mass properties and thrust the flight software believes in, at the last Predict's end
  // state (the start of the next tick), for the autopilot.
  const VehicleKnowledge& knowledge() const { return knowledge_; }
  const Vec3& omega() const { return w_m_; }
  const dynamics::VehicleParams& vehicle() const { return model_.vehicle(); }

 private:
  void Knowledge(const dynamics::ModelOutputs& o, const dynamics::DiscreteState& d);

  OnboardModelParams p_;
  dynamics::RocketModel model_;
  std::vector<double> y_, y1_, ydot0_, ydot1_;
  dynamics::ModelOutputs out0_, out1_;
  Vec3 w_m_, w_end_ = Vec3::Zero();
  Vec3 b_f_ = Vec3::Zero();
  Vec3 d_w_ = Vec3::Zero();  // angular-acceleration disturbance estimate [rad/s^2]
  bool configuration_seen_ = false;
  std::array<bool, dynamics::kMaxStages> last_burning_{};
  std::array<bool, dynamics::kMaxStages> last_attached_{};
  Vec3 w_pred_ = Vec3::Zero(), f_pred_ = Vec3::Zero();
  std::vector<double> prop_end_;
  VehicleKnowledge knowledge_;
};

}  // namespace rocketsim::gnc
