#include "flight/run_tables.h"

#include <cmath>

#include "flight/orbit_report.h"

namespace rocketsim::flight {

using dynamics::kRadToDeg;
using dynamics::ModelOutputs;

const std::vector<std::string>& TrajectoryColumns() {
  static const std::vector<std::string> cols = {"t_s",
                                                "lat_deg",
                                                "lon_deg",
                                                "alt_m",
                                                "v_north_m_s",
                                                "v_east_m_s",
                                                "v_down_m_s",
                                                "yaw_deg",
                                                "pitch_deg",
                                                "roll_deg",
                                                "omega_x_rad_s",
                                                "omega_y_rad_s",
                                                "omega_z_rad_s",
                                                "mass_kg",
                                                "mach",
                                                "qbar_Pa",
                                                "alpha_deg",
                                                "beta_deg",
                                                "alpha_total_deg",
                                                "thrust_N",
                                                "p_I_x_m",
                                                "p_I_y_m",
                                                "p_I_z_m",
                                                "v_I_x_m_s",
                                                "v_I_y_m_s",
                                                "v_I_z_m_s",
                                                "p_E_x_m",
                                                "p_E_y_m",
                                                "p_E_z_m",
                                                "v_E_x_m_s",
                                                "v_E_y_m_s",
                                                "v_E_z_m_s",
                                                "q_IB_w",
                                                "q_IB_x",
                                                "q_IB_y",
                                                "q_IB_z",
                                                "gimbal_pitch_deg",
                                                "gimbal_yaw_deg",
                                                "roll_torque_Nm",
                                                "f_imu_x_m_s2",
                                                "f_imu_y_m_s2",
                                                "f_imu_z_m_s2",
                                                "f_imu_g",
                                                "speed_m_s",
                                                "airspeed_m_s",
                                                "gravity_m_s2",
                                                "density_kg_m3",
                                                "pressure_Pa",
                                                "temperature_K",
                                                "speed_of_sound_m_s",
                                                "cg_x_m",
                                                "aero_force_x_N",
                                                "aero_force_y_N",
                                                "aero_force_z_N",
                                                "wind_north_m_s",
                                                "wind_east_m_s",
                                                "wind_down_m_s"};
  static const std::vector<std::string> all = [] {
    std::vector<std::string> c = cols;
    c.insert(c.end(), OrbitColumns().begin(), OrbitColumns().end());
    return c;
  }();
  return all;
}

void TrajectoryRow(const ModelOutputs& o, std::vector<double>* row) {
  row->clear();
  const auto push = [row](double v) { row->push_back(v); };
  const auto push3 = [row](const dynamics::Vec3& v) {
    row->push_back(v.x());
    row->push_back(v.y());
    row->push_back(v.z());
  };
  push(o.t_s);
  push(o.geodetic.lat_rad * kRadToDeg);
  push(o.geodetic.lon_rad * kRadToDeg);
  push(o.geodetic.alt_m);
  push3(o.v_ned_m_s);
  push(o.euler.yaw_rad * kRadToDeg);
  push(o.euler.pitch_rad * kRadToDeg);
  push(o.euler.roll_rad * kRadToDeg);
  push3(o.omega_IB_B);
  push(o.mass.mass_kg);
  push(o.air.mach);
  push(o.air.qbar_Pa);
  push(o.air.alpha_rad * kRadToDeg);
  push(o.air.beta_rad * kRadToDeg);
  push(o.air.alpha_total_rad * kRadToDeg);
  push(o.thrust.thrust_N);
  push3(o.p_IB_I);
  push3(o.v_IB_I);
  push3(o.p_IB_E);
  push3(o.v_IB_E);
  push(o.q_IB.w());
  push(o.q_IB.x());
  push(o.q_IB.y());
  push(o.q_IB.z());
  push(o.gimbal_rad.x() * kRadToDeg);
  push(o.gimbal_rad.y() * kRadToDeg);
  push(o.roll_torque_Nm);
  push3(o.specific_force_imu_B);
  push(o.specific_force_imu_B.norm() / dynamics::kG0);
  push(o.v_ned_m_s.norm());
  push(o.air.airspeed_m_s);
  push(o.gravity_I.norm());
  push(o.atmosphere.density_kg_m3);
  push(o.atmosphere.pressure_Pa);
  push(o.atmosphere.temperature_K);
  push(o.atmosphere.speed_of_sound_m_s);
  push(o.mass.cg_m.x());
  push3(o.aero.force_B_N);
  push3(o.wind_ned_m_s);
}

const std::vector<std::string>& NavigationColumns() {
  static const std::vector<std::string> cols = {"t_s",
                                                "nav_lat_deg",
                                                "nav_lon_deg",
                                                "nav_alt_m",
                                                "nav_v_north_m_s",
                                                "nav_v_east_m_s",
                                                "nav_v_down_m_s",
                                                "nav_yaw_deg",
                                                "nav_pitch_deg",
                                                "nav_roll_deg",
                                                "true_lat_deg",
                                                "true_lon_deg",
                                                "true_alt_m",
                                                "true_v_north_m_s",
                                                "true_v_east_m_s",
                                                "true_v_down_m_s",
                                                "true_yaw_deg",
                                                "true_pitch_deg",
                                                "true_roll_deg",
                                                "err_north_m",
                                                "err_east_m",
                                                "err_down_m",
                                                "err_v_north_m_s",
                                                "err_v_east_m_s",
                                                "err_v_down_m_s",
                                                "err_att_x_deg",
                                                "err_att_y_deg",
                                                "err_att_z_deg",
                                                "err_pos_m",
                                                "err_vel_m_s",
                                                "err_att_deg",
                                                "err_pos_without_fdi_m",
                                                "err_vel_without_fdi_m_s",
                                                "err_att_without_fdi_deg",
                                                "w_hat_x_rad_s",
                                                "w_hat_y_rad_s",
                                                "w_hat_z_rad_s",
                                                "w_model_x_rad_s",
                                                "w_model_y_rad_s",
                                                "w_model_z_rad_s",
                                                "f_hat_x_m_s2",
                                                "f_hat_y_m_s2",
                                                "f_hat_z_m_s2",
                                                "f_model_x_m_s2",
                                                "f_model_y_m_s2",
                                                "f_model_z_m_s2"};
  return cols;
}

void NavigationRow(const ClosedLoop& loop, std::vector<double>* row) {
  row->clear();
  const auto push3 = [row](const dynamics::Vec3& v, double k = 1.0) {
    for (int i = 0; i < 3; ++i) row->push_back(v[i] * k);
  };
  const ModelOutputs& o = loop.outputs();
  const gnc::FlightState n = loop.navigator()->ToFlightState(loop.w_hat());
  const dynamics::Geodetic g = loop.truth().model().earth().EcefToGeodetic(
      loop.truth().model().earth().PositionInertialToEcef(n.p_IB_I, n.t_s));
  const dynamics::Euler321 e = dynamics::Euler321FromRotation(n.R_NB);
  row->push_back(o.t_s);
  row->push_back(g.lat_rad * kRadToDeg);
  row->push_back(g.lon_rad * kRadToDeg);
  row->push_back(g.alt_m);
  push3(n.v_ned_m_s);
  row->push_back(e.yaw_rad * kRadToDeg);
  row->push_back(e.pitch_rad * kRadToDeg);
  row->push_back(e.roll_rad * kRadToDeg);
  row->push_back(o.geodetic.lat_rad * kRadToDeg);
  row->push_back(o.geodetic.lon_rad * kRadToDeg);
  row->push_back(o.geodetic.alt_m);
  push3(o.v_ned_m_s);
  row->push_back(o.euler.yaw_rad * kRadToDeg);
  row->push_back(o.euler.pitch_rad * kRadToDeg);
  row->push_back(o.euler.roll_rad * kRadToDeg);
  const NavError err = loop.nav_error();
  const NavError err0 = loop.nav_error_without_fdi();
  push3(err.position_ned_m);
  push3(err.velocity_ned_m_s);
  push3(err.attitude_rad, kRadToDeg);
  row->push_back(err.position_ned_m.norm());
  row->push_back(err.velocity_ned_m_s.norm());
  row->push_back(err.attitude_rad.norm() * kRadToDeg);
  row->push_back(err0.position_ned_m.norm());
  row->push_back(err0.velocity_ned_m_s.norm());
  row->push_back(err0.attitude_rad.norm() * kRadToDeg);
  push3(loop.w_hat());
  push3(loop.w_model());
  push3(loop.f_hat());
  push3(loop.f_model());
}

std::vector<std::string> ImuColumns(const sensors::ImuConfig& c) {
  std::vector<std::string> cols = {"t_s",      "w_x_rad_s", "w_y_rad_s", "w_z_rad_s",
                                   "f_x_m_s2", "f_y_m_s2",  "f_z_m_s2"};
  for (int i = 1; i <= c.gyro_axes.rows(); ++i)
    cols.push_back("gyro_" + std::to_string(i) + "_rad_s");
  for (int i = 1; i <= c.accel_axes.rows(); ++i)
    cols.push_back("accel_" + std::to_string(i) + "_m_s2");
  for (int i = 1; i <= c.gyro_axes.rows(); ++i)
    cols.push_back("gyro_" + std::to_string(i) + "_fault");
  for (int i = 1; i <= c.accel_axes.rows(); ++i)
    cols.push_back("accel_" + std::to_string(i) + "_fault");
  return cols;
}

void ImuRow(const ClosedLoop& loop, std::vector<double>* row) {
  const sensors::ImuSample& sample = loop.sample();
  const Eigen::Vector3d& w = loop.w_avg();
  const Eigen::Vector3d& f = loop.f_avg();
  row->assign({sample.t_s, w.x(), w.y(), w.z(), f.x(), f.y(), f.z()});
  for (int i = 0; i < sample.z_gyro.size(); ++i) row->push_back(sample.z_gyro[i]);
  for (int i = 0; i < sample.z_accel.size(); ++i) row->push_back(sample.z_accel[i]);
  for (int i = 0; i < sample.z_gyro.size(); ++i) row->push_back((sample.gyro_fault_mask >> i) & 1u);
  for (int i = 0; i < sample.z_accel.size(); ++i)
    row->push_back((sample.accel_fault_mask >> i) & 1u);
}

}  // namespace rocketsim::flight
