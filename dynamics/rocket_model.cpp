#include "dynamics/rocket_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rocketsim::dynamics {

namespace {
// Gain of the constraint-stabilisation term that keeps |q| = 1 without projection:
// d|q|^2/dt = 2 k (1 - |q|^2) |q|^2, so a norm error decays with time constant 1 / (2 k).
constexpr double kQuatNormGain = 1.0;

Vec3 Load3(const double* p) { return Vec3(p[0], p[1], p[2]); }
void Store3(double* p, const Vec3& v) {
  p[0] = v.x();
  p[1] = v.y();
  p[2] = v.z();
}
}  // namespace

RocketModel::RocketModel(const EnvironmentParams& env, const VehicleParams& vehicle)
    : env_(env), vehicle_(vehicle), earth_(env.earth), gravity_(env.gravity), wind_(env.wind) {
  booster_lines_.resize(vehicle_.stages.size());
  for (std::size_t i = 0; i < vehicle_.stages.size(); ++i) {
    const StageParams& s = vehicle_.stages[i];
    if (!s.boosters || !s.engine) continue;
    // Booster 1's thrust line: the body x axis tilted by the cant angle toward the vehicle
    // axis, in the plane through the axis and its thrust point.
    const Vec3 p1 = s.engine->gimbal_point_m;
    Vec3 radial(0.0, p1.y(), p1.z());
    radial = radial.norm() > 0.0 ? Vec3(radial / radial.norm()) : Vec3::Zero();
    const double c = s.boosters->cant_rad;
    const Vec3 d1 = std::cos(c) * Vec3::UnitX() - std::sin(c) * radial;
    for (const double phi : s.boosters->roll_positions_rad) {
      const Mat3 R = RollRotation(phi);
      booster_lines_[i].push_back({R * d1, R * p1, R * s.engine->nozzle_exit_m.value_or(p1)});
    }
  }
}

int RocketModel::GimballedStage(const DiscreteState& d) const {
  for (std::size_t i = 0; i < vehicle_.stages.size(); ++i) {
    if (d.burning[i] && !vehicle_.stages[i].boosters) return static_cast<int>(i);
  }
  return -1;
}

void RocketModel::Actuators(const ActuatorSegment& a, double t, double* gimbal_rad, double* roll_Nm,
                            double* rcs_Nm) const {
  const TvcParams& tvc = vehicle_.tvc;
  const double s = std::max(t - a.t0_s, 0.0);
  for (int i = 0; i < 2; ++i) {
    gimbal_rad[i] = RateLimitedLagResponse(a.gimbal0_rad[i], a.gimbal_cmd_rad[i],
                                           tvc.time_constant_s, tvc.max_gimbal_rate_rad_s, s);
  }
  *roll_Nm =
      RateLimitedLagResponse(a.roll_torque0_Nm, a.roll_torque_cmd_Nm, tvc.roll_time_constant_s,
                             std::numeric_limits<double>::infinity(), s);
  if (!rcs_Nm) return;
  for (int i = 0; i < 2; ++i) {
    rcs_Nm[i] = RateLimitedLagResponse(a.rcs0_Nm[i], a.rcs_cmd_Nm[i], tvc.roll_time_constant_s,
                                       std::numeric_limits<double>::infinity(), s);
  }
}

ActuatorSegment RocketModel::NextSegment(const ActuatorSegment& previous, double t,
                                         const Command& c) const {
  const TvcParams& tvc = vehicle_.tvc;
  ActuatorSegment a;
  a.t0_s = t;
  Actuators(previous, t, a.gimbal0_rad, &a.roll_torque0_Nm, a.rcs0_Nm);
  a.gimbal_cmd_rad[0] = std::clamp(c.gimbal_pitch_rad, -tvc.max_gimbal_rad, tvc.max_gimbal_rad);
  a.gimbal_cmd_rad[1] = std::clamp(c.gimbal_yaw_rad, -tvc.max_gimbal_rad, tvc.max_gimbal_rad);
  a.roll_torque_cmd_Nm =
      std::clamp(c.roll_torque_Nm, -tvc.max_roll_torque_Nm, tvc.max_roll_torque_Nm);
  a.rcs_cmd_Nm[0] = std::clamp(c.rcs_pitch_Nm, -tvc.max_rcs_torque_Nm, tvc.max_rcs_torque_Nm);
  a.rcs_cmd_Nm[1] = std::clamp(c.rcs_yaw_Nm, -tvc.max_rcs_torque_Nm, tvc.max_rcs_torque_Nm);
  return a;
}

void RocketModel::Derivatives(double t, const double* y, const DiscreteState& d, double* ydot,
                              ModelOutputs* out, const Vec3* gravitation_I) const {
  Evaluate(t, y, d, ydot, out, OutputDetail::Full, gravitation_I);
}

void RocketModel::Evaluate(double t, const double* y, const DiscreteState& d, double* ydot,
                           ModelOutputs* out, OutputDetail detail,
                           const Vec3* gravitation_I) const {
  using L = StateLayout;
  const Vec3 p_I = Load3(y + L::kPos);
  const Vec3 v_I = Load3(y + L::kVel);
  const Quat q_raw(y[L::kQuat], y[L::kQuat + 1], y[L::kQuat + 2], y[L::kQuat + 3]);
  const Vec3 w_B = Load3(y + L::kOmega);
  const double* prop = y + L::kProp;

  const Quat q = q_raw.normalized();
  const Mat3 R_IB = q.toRotationMatrix();
  const Mat3 R_IE = earth_.R_IE(t);
  const Vec3 p_E = R_IE.transpose() * p_I;
  const Geodetic geo = earth_.EcefToGeodetic(p_E);
  const Mat3 R_EN = earth_.R_EN(geo.lat_rad, geo.lon_rad);

  // Atmosphere and air-relative velocity.
  AtmosphereState atm{};
  if (env_.atmosphere) atm = UsStandardAtmosphere1976(geo.alt_m);
  const Vec3 v_rel_I = v_I - earth_.omega_IE_I().cross(p_I);  // Earth-relative, inertial axes
  const Vec3 wind_N = wind_.VelocityNed(geo.alt_m);
  const Vec3 v_air_B = R_IB.transpose() * (v_rel_I - R_IE * (R_EN * wind_N));
  const AirData air = ComputeAirData(v_air_B, atm.density_kg_m3, atm.speed_of_sound_m_s);

  // Mass properties of what is attached.
  const auto& attached = d.attached;
  const MassProperties mp = ComputeMassProperties(vehicle_, prop, attached.data());

  // Actuators (closed-form response to the held commands).
  double gimbal[2], roll_torque, rcs[2];
  Actuators(d.actuators, t, gimbal, &roll_torque, rcs);

  // Propulsion: every burning engine. The TVC gimbals the engines of stages that are not
  // booster groups (normally one); boosters thrust along their fixed, canted lines.
  const std::size_t n_stages = vehicle_.stages.size();
  ThrustOutput thrust;
  Vec3 thrust_moment = Vec3::Zero();
  double gimballed_thrust = 0.0;
  for (std::size_t i = 0; i < n_stages; ++i) {
    ydot[L::kProp + i] = 0.0;
    if (!d.burning[i]) continue;
    const StageParams& s = vehicle_.stages[i];
    const EngineParams& e = *s.engine;
    const double burn_time = t - d.ignition_time_s[i];
    if (!s.boosters) {
      ThrustOutput th = ComputeThrust(e, burn_time, atm.pressure_Pa, gimbal[0], gimbal[1]);
      if (t > d.cutoff_time_s[i]) {  // tail-off after a commanded cut-off
        const double k =
            e.tail_off_s > 0.0 ? std::max(0.0, 1.0 - (t - d.cutoff_time_s[i]) / e.tail_off_s) : 0.0;
        th.thrust_N *= k;
        th.mass_flow_kg_s *= k;
        th.force_B_N *= k;
      }
      thrust.thrust_N += th.thrust_N;
      thrust.mass_flow_kg_s += th.mass_flow_kg_s;
      thrust.force_B_N += th.force_B_N;
      thrust_moment += (e.gimbal_point_m - mp.cg_m).cross(th.force_B_N);
      gimballed_thrust += th.thrust_N;
      ydot[L::kProp + i] = -th.mass_flow_kg_s;
      continue;
    }
    const ThrustOutput one = ComputeThrust(e, burn_time, atm.pressure_Pa, 0.0, 0.0);
    for (const BoosterLine& b : booster_lines_[i]) {
      const Vec3 f = one.thrust_N * b.direction_B;
      thrust.force_B_N += f;
      thrust_moment += (b.point_m - mp.cg_m).cross(f);
    }
    const double count = static_cast<double>(booster_lines_[i].size());
    thrust.thrust_N += count * one.thrust_N;
    thrust.mass_flow_kg_s += count * one.mass_flow_kg_s;
    ydot[L::kProp + i] = -one.mass_flow_kg_s;  // the state is one booster's propellant
  }

  const auto store_flight = [&]() {
    out->t_s = t;
    out->p_IB_I = p_I;
    out->v_IB_I = v_I;
    out->q_IB = q;
    out->omega_IB_B = w_B;
    out->p_IB_E = p_E;
    out->v_IB_E = R_IE.transpose() * v_rel_I;
    out->geodetic = geo;
    out->v_ned_m_s = R_EN.transpose() * out->v_IB_E;
    out->R_NB = R_EN.transpose() * R_IE.transpose() * R_IB;
    out->mass = mp;
    out->atmosphere = atm;
    out->air = air;
    out->wind_ned_m_s = wind_N;
    out->thrust = thrust;
    out->gimballed_thrust_N = gimballed_thrust;
    out->gimbal_rad = Vec3(gimbal[0], gimbal[1], 0.0);
    out->roll_torque_Nm = roll_torque;
  };
  if (detail == OutputDetail::Flight) {
    store_flight();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out->euler = Euler321{nan, nan, nan};
    out->aero = AeroOutput{};
    out->aero.force_B_N = out->aero.moment_cg_B_Nm = Vec3::Constant(nan);
    out->gravity_I = out->specific_force_cg_B = out->specific_force_imu_B = out->omega_dot_B =
        Vec3::Constant(nan);
    return;
  }

  // Aerodynamics of the configuration: that of the lowest attached stage other than a
  // booster group, plus the increment of every booster group still attached. Damping acts
  // on the rate relative to the air, which rotates with the Earth.
  const Vec3 w_EB_B = w_B - R_IB.transpose() * earth_.omega_IE_I();
  AeroOutput aero;
  for (std::size_t i = 0; i < n_stages; ++i) {
    if (!attached[i] || vehicle_.stages[i].boosters) continue;
    if (vehicle_.stages[i].aero)
      aero = ComputeAero(*vehicle_.stages[i].aero, air, w_B, w_EB_B, mp.cg_m);
    break;
  }
  for (std::size_t i = 0; i < n_stages; ++i) {
    const StageParams& s = vehicle_.stages[i];
    if (!attached[i] || !s.boosters || !s.aero_increment) continue;
    const AeroOutput inc = ComputeAero(*s.aero_increment, air, w_B, w_EB_B, mp.cg_m);
    aero.force_B_N += inc.force_B_N;
    aero.moment_cg_B_Nm += inc.moment_cg_B_Nm;
  }

  const Vec3 F_B = thrust.force_B_N + aero.force_B_N;
  const Vec3 M_B = aero.moment_cg_B_Nm + thrust_moment + Vec3(roll_torque, rcs[0], rcs[1]);
  const Vec3 f_cg_B = F_B / mp.mass_kg;
  const Vec3 g_I =
      gravitation_I != nullptr ? *gravitation_I : Vec3(R_IE * gravity_.GravitationEcef(p_E));

  // Rotation about the current CG. Rigid: J w_dot = M - w x J w. Full (variable mass, rigid
  // propellant in a body-fixed control volume, docs/vehicle_data.md): also the rate of
  // the total inertia about the moving CG, -J_dot w, and the jet damping of the exhaust
  // leaving at each nozzle exit, -mdot r_e x (w x r_e). Only burning stages change mass.
  const Mat3& J = mp.inertia_kg_m2;
  Vec3 rot_rhs = M_B - w_B.cross(J * w_B);
  if (vehicle_.variable_mass_terms == VehicleParams::RotationalTerms::Full &&
      thrust.mass_flow_kg_s > 0.0) {
    // ydot's propellant entries hold each stage's (one booster's) mass rate by now.
    const Mat3 J_dot = InertiaRate(vehicle_, prop, ydot + L::kProp, attached.data(), mp);
    Vec3 jet = Vec3::Zero();
    for (std::size_t i = 0; i < n_stages; ++i) {
      if (!d.burning[i]) continue;
      const double mdot = -ydot[L::kProp + i];
      const EngineParams& e = *vehicle_.stages[i].engine;
      if (booster_lines_[i].empty()) {
        const Vec3 r_e = e.nozzle_exit_m.value_or(e.gimbal_point_m) - mp.cg_m;
        jet += mdot * r_e.cross(w_B.cross(r_e));
      } else {
        for (const BoosterLine& b : booster_lines_[i]) {
          const Vec3 r_e = b.nozzle_exit_m - mp.cg_m;
          jet += mdot * r_e.cross(w_B.cross(r_e));
        }
      }
    }
    rot_rhs -= J_dot * w_B + jet;
  }
  const Vec3 w_dot = J.ldlt().solve(rot_rhs);

  // Specific force at the IMU (rigid-body lever arm from the current CG).
  const Vec3 r_imu = vehicle_.imu_position_m - mp.cg_m;
  const Vec3 f_imu_B = f_cg_B + w_dot.cross(r_imu) + w_B.cross(w_B.cross(r_imu));

  Store3(ydot + L::kPos, v_I);
  Store3(ydot + L::kVel, g_I + R_IB * f_cg_B);
  const Quat w_q(0.0, w_B.x(), w_B.y(), w_B.z());
  const Quat qd = q_raw * w_q;
  const double norm_err = kQuatNormGain * (1.0 - q_raw.squaredNorm());
  ydot[L::kQuat] = 0.5 * qd.w() + norm_err * q_raw.w();
  ydot[L::kQuat + 1] = 0.5 * qd.x() + norm_err * q_raw.x();
  ydot[L::kQuat + 2] = 0.5 * qd.y() + norm_err * q_raw.y();
  ydot[L::kQuat + 3] = 0.5 * qd.z() + norm_err * q_raw.z();
  Store3(ydot + L::kOmega, w_dot);

  Store3(ydot + L::kTheta, w_B);
  Store3(ydot + L::kDeltaV, f_imu_B);

  if (out != nullptr) {
    store_flight();
    out->euler = Euler321FromRotation(out->R_NB);
    out->aero = aero;
    out->gravity_I = g_I;
    out->specific_force_cg_B = f_cg_B;
    out->specific_force_imu_B = f_imu_B;
    out->omega_dot_B = w_dot;
  }
}

void RocketModel::Outputs(double t, const double* y, const DiscreteState& d, double* scratch,
                          ModelOutputs* out, OutputDetail detail) const {
  Evaluate(t, y, d, scratch, out, detail, nullptr);
}

double RocketModel::Altitude(double t, const double* y) const {
  const Vec3 p_E = earth_.R_IE(t).transpose() * Load3(y + StateLayout::kPos);
  return earth_.EcefToGeodetic(p_E).alt_m;
}

double RocketModel::RadialVelocity(double, const double* y) const {
  const Vec3 p_I = Load3(y + StateLayout::kPos);
  const Vec3 v_rel = Load3(y + StateLayout::kVel) - earth_.omega_IE_I().cross(p_I);
  return p_I.dot(v_rel) / p_I.norm();
}

}  // namespace rocketsim::dynamics
