#include "flight/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "dynamics/truth_simulation.h"
#include "flight/closed_loop.h"
#include "flight/fdi_monitor.h"
#include "flight/orbit_report.h"
#include "gnc/autopilot.h"
#include "gnc/guidance.h"
#include "output/writers.h"
#include "sensors/imu.h"

namespace rocketsim::flight {

using dynamics::kRadToDeg;
using dynamics::ModelOutputs;
using nlohmann::json;

namespace {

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

// One navigation.csv row at the current tick: the navigated state, the truth, their
// difference (NavError), the shadow all-sensor navigation's error, and the last tick's
// fault-tolerant estimates and onboard-model predictions (interval averages).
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

json FinalState(const ModelOutputs& o) {
  return {{"t_s", o.t_s},
          {"lat_deg", o.geodetic.lat_rad * kRadToDeg},
          {"lon_deg", o.geodetic.lon_rad * kRadToDeg},
          {"alt_m", o.geodetic.alt_m},
          {"v_ned_m_s", {o.v_ned_m_s.x(), o.v_ned_m_s.y(), o.v_ned_m_s.z()}},
          {"speed_m_s", o.v_ned_m_s.norm()},
          {"inertial_speed_m_s", o.v_IB_I.norm()},
          {"yaw_deg", o.euler.yaw_rad * kRadToDeg},
          {"pitch_deg", o.euler.pitch_rad * kRadToDeg},
          {"roll_deg", o.euler.roll_rad * kRadToDeg},
          {"omega_IB_B_rad_s", {o.omega_IB_B.x(), o.omega_IB_B.y(), o.omega_IB_B.z()}},
          {"mass_kg", o.mass.mass_kg},
          {"p_I_m", {o.p_IB_I.x(), o.p_IB_I.y(), o.p_IB_I.z()}},
          {"v_I_m_s", {o.v_IB_I.x(), o.v_IB_I.y(), o.v_IB_I.z()}}};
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

json DrawnErrorsJson(const sensors::DrawnErrors& e, bool gyro) {
  // External units: deg/h (gyro) or mg (accelerometer) for biases and noise, arcsec for
  // misalignment, dimensionless scale factors.
  const double unit = gyro ? sensors::kDegPerHourToRadPerS : 1e-3 * sensors::kG0;
  json bias = json::array(), sf = json::array(), ma = json::array();
  for (int i = 0; i < e.bias.size(); ++i) {
    bias.push_back(e.bias[i] / unit);
    sf.push_back(e.scale_factor[i]);
    ma.push_back({e.misalignment_rad(i, 0) / sensors::kArcsecToRad,
                  e.misalignment_rad(i, 1) / sensors::kArcsecToRad});
  }
  const std::string u = gyro ? "deg_h" : "mg";
  return {{"bias_" + u, bias},
          {"scale_factor", sf},
          {"misalignment_arcsec", ma},
          {"noise_1sigma_" + u, e.noise_sigma / unit}};
}

// The largest values a flight reached, each with its time, sampled at every tick.
struct Extreme {
  double value = -std::numeric_limits<double>::infinity();
  double t_s = std::numeric_limits<double>::quiet_NaN();
  void Update(double v, double t) {
    if (v > value) {
      value = v;
      t_s = t;
    }
  }
};
struct FlightExtremes {
  Extreme qbar_Pa, mach, specific_force_g, body_rate_deg_s, alt_m;
  // o needs only OutputDetail::Flight. The specific force is the tick's interval average at
  // the IMU (what the accelerometers measure); f_avg is zero before the first tick.
  void Update(const ModelOutputs& o, const Eigen::Vector3d& f_avg) {
    qbar_Pa.Update(o.air.qbar_Pa, o.t_s);
    mach.Update(o.air.mach, o.t_s);
    specific_force_g.Update(f_avg.norm() / dynamics::kG0, o.t_s);
    body_rate_deg_s.Update(o.omega_IB_B.norm() * kRadToDeg, o.t_s);
    alt_m.Update(o.geodetic.alt_m, o.t_s);
  }
  json Json() const {
    return {{"max_qbar_Pa", qbar_Pa.value},
            {"t_max_qbar_s", qbar_Pa.t_s},
            {"max_mach", mach.value},
            {"t_max_mach_s", mach.t_s},
            {"max_specific_force_g", specific_force_g.value},
            {"t_max_specific_force_s", specific_force_g.t_s},
            {"max_body_rate_deg_s", body_rate_deg_s.value},
            {"t_max_body_rate_s", body_rate_deg_s.t_s},
            {"max_alt_m", alt_m.value},
            {"t_max_alt_s", alt_m.t_s}};
  }
};

// The run digest (RunResult::digest) from the summary.
std::string Digest(const json& s) {
  std::string d;
  char line[256];
  const json& f = s["final_state"];
  const std::string by = s["terminated_by"].get<std::string>();
  std::snprintf(line, sizeof line,
                "  ended: %s at t = %.2f s, altitude %.1f km, speed %.1f m/s (inertial %.1f m/s)\n",
                by == "impact"     ? "ground impact"
                : by == "duration" ? "end of the flight time"
                                   : by.c_str(),
                f["t_s"].get<double>(), f["alt_m"].get<double>() / 1000.0,
                f["speed_m_s"].get<double>(), f["inertial_speed_m_s"].get<double>());
  d += line;
  std::string staging, fdi;
  for (const auto& e : s["events"]) {
    const std::string type = e["event"].get<std::string>();
    const std::string detail = e["detail"].get<std::string>();
    std::snprintf(line, sizeof line, "%s%s%s at %.2f s", type.c_str(), detail.empty() ? "" : " ",
                  detail.c_str(), e["t_s"].get<double>());
    if (type == "ignition" || type == "cutoff" || type == "burnout" || type == "separation" ||
        type == "apogee") {
      staging += (staging.empty() ? "" : ", ") + std::string(line);
    } else if (type.rfind("fdi_", 0) == 0 || type.rfind("fault_", 0) == 0) {
      fdi += "    " + std::string(line) + "\n";
    }
  }
  if (!staging.empty()) d += "  events: " + staging + "\n";
  if (!fdi.empty()) d += "  faults and FDI:\n" + fdi;
  if (s.contains("orbit") && !s["orbit"].is_null()) {
    const json& o = s["orbit"];
    if (o["insertion"].is_null()) {
      d += "  orbit: the guided stage's thrust had not ended\n";
    } else {
      const json& i = o["insertion"];
      const json& t = i["truth"];
      const json& e = i["errors"];
      char apo[64] = "unbound";
      if (!t["apogee_alt_m"].is_null()) {
        std::snprintf(apo, sizeof apo, "%.2f km (%+.0f m)", t["apogee_alt_m"].get<double>() / 1e3,
                      e["apogee_alt_m"].get<double>());
      }
      std::snprintf(
          line, sizeof line,
          "  orbit at the end of thrust (%.2f s, %s): perigee %.2f km (%+.0f m), apogee %s, "
          "inclination %.4f deg (%+.4f); %.0f kg of propellant left (%.0f m/s)\n",
          i["t_s"].get<double>(), i["by"].get<std::string>().c_str(),
          t["perigee_alt_m"].get<double>() / 1e3, e["perigee_alt_m"].get<double>(), apo,
          t["i_deg"].get<double>(), e["inclination_deg"].get<double>(),
          std::max(0.0, i["propellant_left_kg"].get<double>()),
          std::max(0.0, i["margin_dv_m_s"].get<double>()));
      d += line;
    }
  }
  if (s.contains("navigation")) {
    const json& e = s["navigation"]["end_error"];
    std::snprintf(line, sizeof line, "  navigation error at the end: %.2f m, %.4f m/s, %.5f deg\n",
                  e["position_m"].get<double>(), e["velocity_m_s"].get<double>(),
                  e["attitude_deg"].get<double>());
    d += line;
  }
  return d;
}

bool AllFinite(const double* y, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(y[i])) return false;
  }
  return true;
}

}  // namespace

json FaultListJson(const std::vector<sensors::FaultSpec>& list) {
  json faults = json::array();
  for (const auto& f : list) {
    faults.push_back({{"channel", sensors::ToString(f.kind)},
                      {"sensor", f.sensor_index + 1},
                      {"type", sensors::ToString(f.type)},
                      {"onset_s", f.onset_s},
                      {"end_s", std::isfinite(f.end_s) ? json(f.end_s) : json(nullptr)},
                      {"magnitude_si", f.magnitude}});
  }
  return faults;
}

RunResult RunScenario(const Scenario& s, const RunOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunResult result;
  const bool files = options.write_files;
  if (files) {
    output::CreateDirectories(options.out_dir);
    result.removed_files = output::RemoveRunFiles(options.out_dir);
  }
  result.run_id = output::RunId::Start(s.name, s.seed, s.resolved_json);
  const std::string id_line = result.run_id.Line();
  // Taken first, so that a run that fills the disk can still say so (summaries are about
  // 10 kB; a larger one is written without the reservation's guarantee).
  std::unique_ptr<output::ReservedJsonFile> summary_file;
  if (files)
    summary_file =
        std::make_unique<output::ReservedJsonFile>(options.out_dir + "/summary.json", 128 * 1024);
  const std::string dir = options.out_dir + "/";
  ClosedLoop loop(s, files ? options.out_dir : "", id_line);
  const dynamics::TruthSimulation& truth = loop.truth();
  const sensors::Imu* imu = loop.imu();
  FdiMonitor* fdi_gyro = loop.fdi_gyro();
  FdiMonitor* fdi_accel = loop.fdi_accel();
  // The files, and the same rows in memory when the caller asks for the tables.
  std::unique_ptr<output::CsvWriter> traj, imu_csv, nav_csv;
  std::unique_ptr<output::EventWriter> events_out;
  std::unique_ptr<output::KmlWriter> kml;
  const bool want_imu = imu && s.imu_csv, want_nav = loop.navigator() && s.navigation_csv;
  if (files) {
    if (s.output.trajectory)
      traj = std::make_unique<output::CsvWriter>(dir + "trajectory.csv", TrajectoryColumns(), 512,
                                                 id_line);
    if (s.output.events)
      events_out = std::make_unique<output::EventWriter>(dir + "events.csv", id_line);
    if (s.output.kml)
      kml = std::make_unique<output::KmlWriter>(dir + "trajectory.kml", s.name, id_line);
    if (want_imu)
      imu_csv =
          std::make_unique<output::CsvWriter>(dir + "imu.csv", ImuColumns(*s.imu), 512, id_line);
    if (want_nav)
      nav_csv = std::make_unique<output::CsvWriter>(dir + "navigation.csv", NavigationColumns(),
                                                    512, id_line);
  }
  output::ColumnTable* traj_table = nullptr;
  output::ColumnTable* imu_table = nullptr;
  output::ColumnTable* nav_table = nullptr;
  if (RunTables* t = options.tables) {
    const auto ticks = static_cast<std::size_t>(std::lround(s.duration_s * s.tick_rate_hz)) + 2;
    const auto rows = static_cast<std::size_t>(s.duration_s * s.output.trajectory_rate_hz) + 2;
    if (s.output.trajectory)
      traj_table =
          (t->trajectory = std::make_unique<output::ColumnTable>(TrajectoryColumns(), rows)).get();
    if (want_nav)
      nav_table =
          (t->navigation = std::make_unique<output::ColumnTable>(NavigationColumns(), rows)).get();
    if (want_imu)
      imu_table = (t->imu = std::make_unique<output::ColumnTable>(ImuColumns(*s.imu), ticks)).get();
    if (fdi_gyro && s.fdi_csv) {
      t->fdi_gyro = std::make_unique<output::ColumnTable>(fdi_gyro->table().columns(), ticks);
      fdi_gyro->table().AddSink(t->fdi_gyro.get());
    }
    if (fdi_accel && s.fdi_csv) {
      t->fdi_accel = std::make_unique<output::ColumnTable>(fdi_accel->table().columns(), ticks);
      fdi_accel->table().AddSink(t->fdi_accel.get());
    }
  }
  std::vector<double> imu_row, nav_row;
  json summary;
  summary["run"] = result.run_id.Json();
  summary["scenario"] = s.name;
  summary["source"] = s.source;
  summary["seed"] = s.seed;
  summary["tick_rate_hz"] = s.tick_rate_hz;
  summary["duration_s"] = s.duration_s;
  if (imu) {
    summary["imu"] = {
        {"rate_hz", s.imu->rate_hz},
        {"sampling", "interval averages over the tick (delta-angle and delta-velocity / dt)"},
        {"gyro", DrawnErrorsJson(imu->gyro_errors(), true)},
        {"accel", DrawnErrorsJson(imu->accel_errors(), false)},
        {"faults", FaultListJson(s.imu->faults)}};
  }
  json events = json::array();
  FlightExtremes extremes;
  OrbitReport orbit(s);

  const long decimation = std::lround(s.tick_rate_hz / s.output.trajectory_rate_hz);
  std::vector<double> row;
  std::vector<dynamics::SimEvent> new_events;
  bool failed = false;

  auto record = [&](const ModelOutputs& o) {
    if (traj || traj_table) {
      TrajectoryRow(o, &row);
      orbit.AppendColumns(o, &row);
      if (traj) traj->Row(row);
      if (traj_table) traj_table->Row(row);
    }
    if (nav_csv || nav_table) {
      NavigationRow(loop, &nav_row);
      if (nav_csv) nav_csv->Row(nav_row);
      if (nav_table) nav_table->Row(nav_row);
    }
    if (kml)
      kml->Point(o.geodetic.lon_rad * kRadToDeg, o.geodetic.lat_rad * kRadToDeg, o.geodetic.alt_m);
  };
  auto write_events = [&]() {
    for (const auto& e : new_events) {
      if (events_out) events_out->Write(e.t_s, e.type, e.detail);
      events.push_back({{"t_s", e.t_s}, {"event", e.type}, {"detail", e.detail}});
    }
    new_events.clear();
  };

  try {
    for (;;) {
      extremes.Update(loop.outputs(dynamics::OutputDetail::Flight), loop.f_avg());
      const bool last = loop.finished();
      if (loop.tick() % decimation == 0 || last) record(loop.outputs());
      if (last) break;
      if (options.stop != nullptr && options.stop->load()) {
        result.interrupted = true;
        break;
      }
      loop.Step(&new_events);
      orbit.AfterTick(loop, new_events);
      if (loop.has_sample()) {
        const sensors::ImuSample& sample = loop.sample();
        for (FdiMonitor* m : {fdi_gyro, fdi_accel}) {
          if (m && m->scorer().detected_this_tick())
            m->scorer().AttachToNewDetections(NavErrorJson(loop.nav_error()));
        }
        if (imu_csv || imu_table) {
          const Eigen::Vector3d& w = loop.w_avg();
          const Eigen::Vector3d& f = loop.f_avg();
          imu_row.assign({sample.t_s, w.x(), w.y(), w.z(), f.x(), f.y(), f.z()});
          for (int i = 0; i < sample.z_gyro.size(); ++i) imu_row.push_back(sample.z_gyro[i]);
          for (int i = 0; i < sample.z_accel.size(); ++i) imu_row.push_back(sample.z_accel[i]);
          for (int i = 0; i < sample.z_gyro.size(); ++i)
            imu_row.push_back((sample.gyro_fault_mask >> i) & 1u);
          for (int i = 0; i < sample.z_accel.size(); ++i)
            imu_row.push_back((sample.accel_fault_mask >> i) & 1u);
          if (imu_csv) imu_csv->Row(imu_row);
          if (imu_table) imu_table->Row(imu_row);
        }
      }
      write_events();
      if (!AllFinite(truth.state(), static_cast<std::size_t>(truth.model().state_size()))) {
        throw std::runtime_error("non-finite state");
      }
      if (options.progress && loop.tick() % 1000 == 0) {
        std::fprintf(stderr, "\r  t = %8.2f s / %.0f s", truth.t(), s.duration_s);
      }
    }
  } catch (const output::OutputError& e) {
    // A failed write (a full disk): the flight stops here; the other files are closed on
    // whole rows and summary.json still goes into its reserved space.
    failed = true;
    result.reason = e.what();
  } catch (const std::exception& e) {
    failed = true;
    result.reason = e.what();
    try {
      write_events();
    } catch (const output::OutputError& w) {
      result.reason += std::string("; then ") + w.what();
    }
  }
  if (options.progress) std::fprintf(stderr, "\r%60s\r", "");
  const auto flush = [&](const std::function<void()>& f) {
    try {
      f();
    } catch (const output::OutputError& e) {
      if (!failed) result.reason = e.what();
      failed = true;
    }
  };
  if (traj) flush([&] { traj->Flush(); });
  if (nav_csv) flush([&] { nav_csv->Flush(); });
  if (imu_csv) flush([&] { imu_csv->Flush(); });
  if (fdi_gyro) flush([&] { fdi_gyro->table().Flush(); });
  if (fdi_accel) flush([&] { fdi_accel->table().Flush(); });
  if (kml) flush([&] { kml->Close(); });

  result.ok = !failed;
  result.sim_time_s = truth.t() - s.truth.initial.t0_s;
  result.ticks = loop.tick();
  result.rhs_evals = truth.num_rhs_evals();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  summary["status"] = failed ? "failed" : result.interrupted ? "interrupted" : "ok";
  if (failed) {
    summary["failure"] = {{"t_s", truth.t()}, {"reason", result.reason}};
  }
  if (result.interrupted) summary["interrupted_at_s"] = truth.t();
  summary["sim_time_s"] = result.sim_time_s;
  summary["wall_time_s"] = result.wall_time_s;
  summary["real_time_factor"] =
      result.wall_time_s > 0 ? result.sim_time_s / result.wall_time_s : 0.0;
  summary["terminated_by"] = truth.terminated()   ? "impact"
                             : failed             ? "failure"
                             : result.interrupted ? "interrupt"
                                                  : "duration";
  summary["events"] = events;
  if (fdi_gyro || fdi_accel) {
    json faults = json::array(), fa = json::object(), fin = json::object();
    for (const FdiMonitor* m : {fdi_gyro, fdi_accel}) {
      if (m == nullptr) continue;
      const std::string ch =
          sensors::ToString(m == fdi_gyro ? sensors::SensorKind::Gyro : sensors::SensorKind::Accel);
      for (const auto& f : m->scorer().FaultResults()) faults.push_back(f);
      fa[ch] = m->scorer().FalseAlarms();
      fin[ch] = m->loop().FinalState();
    }
    summary["faults"] = faults;
    summary["false_alarms"] = fa;
    summary["fdi"] = fin;
  }
  if (loop.navigator()) {
    summary["navigation"] = {
        {"feedback", s.feedback == Scenario::Feedback::Truth ? "truth" : "navigation"},
        {"onboard_model_time_constant_s", s.onboard_model.time_constant_s},
        {"end_error", NavErrorJson(loop.nav_error())},
        {"end_error_without_fdi", NavErrorJson(loop.nav_error_without_fdi())},
        {"model_substitution_ticks", loop.model_substitution_ticks()},
        {"without_fdi_note",
         "a shadow navigation from all sensors (plain least squares, no FDI) on the same flight"}};
  }
  summary["dispersions"] = {{"thrust_scale", s.dispersions.thrust_scale},
                            {"isp_scale", s.dispersions.isp_scale},
                            {"dry_mass_scale", s.dispersions.dry_mass_scale},
                            {"cg_offset_m",
                             {s.dispersions.cg_offset_m.x(), s.dispersions.cg_offset_m.y(),
                              s.dispersions.cg_offset_m.z()}},
                            {"aero_axial_scale", s.dispersions.aero_axial_scale},
                            {"aero_normal_scale", s.dispersions.aero_normal_scale},
                            {"aero_moment_scale", s.dispersions.aero_moment_scale}};
  summary["orbit"] = orbit.Json(loop);
  summary["final_state"] = FinalState(loop.outputs());
  summary["extremes"] = extremes.Json();
  const auto st = truth.stats();
  summary["integrator"] = {{"steps", st.steps},
                           {"rhs_evals", st.rhs_evals},
                           {"error_test_failures", st.err_test_fails},
                           {"nonlinear_iterations", st.nonlin_iters},
                           {"nonlinear_convergence_failures", st.nonlin_conv_fails},
                           {"root_function_evals", st.root_evals}};
  result.digest = Digest(summary);
  static const std::vector<std::string> kFirst = {
      "run",  "status",        "failure",    "interrupted_at_s", "scenario",   "source",
      "seed", "terminated_by", "duration_s", "sim_time_s",       "final_state"};
  if (summary_file) summary_file->Write(summary, kFirst);
  result.summary = std::move(summary);
  return result;
}

}  // namespace rocketsim::flight
