#include "gnc/onboard_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rocketsim::gnc {

namespace {
using L = dynamics::StateLayout;

dynamics::EnvironmentParams StillAir(dynamics::EnvironmentParams env) {
  env.wind = dynamics::WindParams{};
  return env;
}
}  // namespace

OnboardModel::OnboardModel(const dynamics::EnvironmentParams& env,
                           const dynamics::VehicleParams& nominal, const OnboardModelParams& params,
                           const Vec3& omega0_IB_B)
    : p_(params), model_(StillAir(env), nominal), w_m_(omega0_IB_B) {
  if (!(p_.time_constant_s > 0.0)) {
    throw std::invalid_argument("onboard_model.time_constant_s: must be > 0");
  }
  const auto n = static_cast<std::size_t>(model_.state_size());
  y_.assign(n, 0.0);
  y1_.assign(n, 0.0);
  ydot0_.assign(n, 0.0);
  ydot1_.assign(n, 0.0);
  for (std::size_t i = 0; i < nominal.stages.size(); ++i) {
    y_[L::kProp + i] = nominal.stages[i].propellant_mass_kg;
  }
  prop_end_.assign(y_.begin() + L::kProp, y_.end());
  knowledge_.mass_kg = 0.0;
}

void OnboardModel::Knowledge(const dynamics::ModelOutputs& o, const dynamics::DiscreteState& d) {
  knowledge_.mass_kg = o.mass.mass_kg;
  knowledge_.inertia_kg_m2 = o.mass.inertia_kg_m2;
  knowledge_.cg_m = o.mass.cg_m;
  knowledge_.thrust_N = o.gimballed_thrust_N;  // the control authority: boosters do not gimbal
  const int b = model_.GimballedStage(d);
  if (b >= 0) {
    knowledge_.gimbal_point_m =
        model_.vehicle().stages[static_cast<std::size_t>(b)].engine->gimbal_point_m;
  }
}

void OnboardModel::Prime(const NavState& nav, const dynamics::DiscreteState& d) {
  Predict(nav, d, 0.0);
  w_end_ = w_m_;
}

void OnboardModel::Predict(const NavState& nav, const dynamics::DiscreteState& d, double dt_s,
                           const Vec3* gravitation_I) {
  // A staging event changes the vehicle: what the anchors learned about the previous
  // configuration's errors (thrust level, mass, CG) no longer applies.
  if (!configuration_seen_ || d.burning != last_burning_ || d.attached != last_attached_) {
    configuration_seen_ = true;
    b_f_.setZero();
    d_w_.setZero();
    last_burning_ = d.burning;
    last_attached_ = d.attached;
  }
  double* y = y_.data();
  for (int i = 0; i < 3; ++i) {
    y[L::kPos + i] = nav.p_IB_I[i];
    y[L::kVel + i] = nav.v_IB_I[i];
    y[L::kOmega + i] = w_m_[i];
  }
  y[L::kQuat + 0] = nav.q_IB.w();
  y[L::kQuat + 1] = nav.q_IB.x();
  y[L::kQuat + 2] = nav.q_IB.y();
  y[L::kQuat + 3] = nav.q_IB.z();
  std::copy(prop_end_.begin(), prop_end_.end(), y_.begin() + L::kProp);
  model_.Derivatives(nav.t_s, y, d, ydot0_.data(), &out0_, gravitation_I);
  // Euler predictor to t + dt (quaternion renormalised), then the derivative there.
  for (std::size_t i = 0; i < y_.size(); ++i) y1_[i] = y_[i] + dt_s * ydot0_[i];
  Eigen::Map<Eigen::Vector4d> q1(y1_.data() + L::kQuat);
  q1.normalize();
  for (std::size_t i = L::kProp; i < y_.size(); ++i) y1_[i] = std::max(0.0, y1_[i]);
  model_.Derivatives(nav.t_s + dt_s, y1_.data(), d, ydot1_.data(), &out1_, gravitation_I);
  const Vec3& wd0 = out0_.omega_dot_B;
  const Vec3& wd1 = out1_.omega_dot_B;
  w_pred_ = w_m_ + dt_s * (wd0 / 3.0 + wd1 / 6.0 + 0.5 * d_w_);
  w_end_ = w_m_ + dt_s * (0.5 * (wd0 + wd1) + d_w_);
  f_pred_ = 0.5 * (out0_.specific_force_imu_B + out1_.specific_force_imu_B) + b_f_;
  for (std::size_t i = 0; i < prop_end_.size(); ++i) {
    prop_end_[i] = std::max(
        0.0, y_[L::kProp + i] + 0.5 * dt_s * (ydot0_[L::kProp + i] + ydot1_[L::kProp + i]));
  }
  Knowledge(out1_, d);
}

void OnboardModel::Correct(const Vec3& w_s, const Vec3& f_s, double dt_s) {
  const double tau = p_.time_constant_s;
  const double a = std::min(0.5, dt_s / tau);
  w_m_ = w_end_;
  if (w_s.allFinite()) {
    const Vec3 e = w_s - w_pred_;
    w_m_ += 2.0 * a * e;
    d_w_ += (a / tau) * e;
  }
  if (f_s.allFinite()) b_f_ += a * (f_s - f_pred_);
}

}  // namespace rocketsim::gnc
