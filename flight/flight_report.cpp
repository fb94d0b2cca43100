#include "flight/flight_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace rocketsim::flight {

using dynamics::kRadToDeg;
using dynamics::ModelOutputs;
using nlohmann::json;

namespace {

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

json ExtremesJson(const FlightExtremes& x) {
  return {{"max_qbar_Pa", x.qbar_Pa.value},
          {"t_max_qbar_s", x.qbar_Pa.t_s},
          {"max_mach", x.mach.value},
          {"t_max_mach_s", x.mach.t_s},
          {"max_specific_force_g", x.specific_force_g.value},
          {"t_max_specific_force_s", x.specific_force_g.t_s},
          {"max_body_rate_deg_s", x.body_rate_deg_s.value},
          {"t_max_body_rate_s", x.body_rate_deg_s.t_s},
          {"max_alt_m", x.alt_m.value},
          {"t_max_alt_s", x.alt_m.t_s}};
}

json ImuJson(const ImuReport& imu) {
  return {{"rate_hz", imu.rate_hz},
          {"sampling", "interval averages over the tick (delta-angle and delta-velocity / dt)"},
          {"gyro", DrawnErrorsJson(imu.gyro, true)},
          {"accel", DrawnErrorsJson(imu.accel, false)},
          {"faults", FaultListJson(imu.faults)}};
}

json NavigationJson(const NavigationReport& n) {
  return {
      {"feedback", n.feedback == Scenario::Feedback::Truth ? "truth" : "navigation"},
      {"onboard_model_time_constant_s", n.onboard_model_time_constant_s},
      {"end_error", NavErrorJson(n.end_error)},
      {"end_error_without_fdi", NavErrorJson(n.end_error_without_fdi)},
      {"model_substitution_ticks", n.model_substitution_ticks},
      {"without_fdi_note",
       "a shadow navigation from all sensors (plain least squares, no FDI) on the same flight"}};
}

json DispersionsJson(const dynamics::Dispersions& d) {
  return {{"thrust_scale", d.thrust_scale},
          {"isp_scale", d.isp_scale},
          {"dry_mass_scale", d.dry_mass_scale},
          {"cg_offset_m", {d.cg_offset_m.x(), d.cg_offset_m.y(), d.cg_offset_m.z()}},
          {"aero_axial_scale", d.aero_axial_scale},
          {"aero_normal_scale", d.aero_normal_scale},
          {"aero_moment_scale", d.aero_moment_scale}};
}

json IntegratorJson(const dynamics::CvodeIntegrator::Stats& st) {
  return {{"steps", st.steps},
          {"rhs_evals", st.rhs_evals},
          {"error_test_failures", st.err_test_fails},
          {"nonlinear_iterations", st.nonlin_iters},
          {"nonlinear_convergence_failures", st.nonlin_conv_fails},
          {"root_function_evals", st.root_evals}};
}

bool IsStagingEvent(const std::string& type) {
  return type == "ignition" || type == "cutoff" || type == "burnout" || type == "separation" ||
         type == "apogee";
}

// The orbit line of the digest: the insertion against the target, and the orbit status.
std::string OrbitLine(const Insertion& i) {
  const std::string apo =
      std::isfinite(i.truth.apogee_alt_m)
          ? fmt::format("{:.2f} km ({:+.0f} m)", i.truth.apogee_alt_m / 1e3, i.apogee_err_m)
          : "unbound";
  const std::string raan = std::isfinite(i.raan_err_rad)
                               ? fmt::format("{:+.4f} deg", i.raan_err_rad * kRadToDeg)
                               : std::string("undefined");
  std::string line = fmt::format(
      "  orbit at the end of thrust ({:.2f} s, {}): perigee {:.2f} km ({:+.0f} m), apogee {}, "
      "inclination {:.4f} deg ({:+.4f}), plane {:.4f} deg off the target's (RAAN {}); {:.0f} "
      "kg of propellant left ({:.0f} m/s)\n",
      i.t_s, i.by, i.truth.perigee_alt_m / 1e3, i.perigee_err_m, apo, i.truth.i_rad * kRadToDeg,
      i.inclination_err_rad * kRadToDeg, i.plane_angle_rad * kRadToDeg, raan,
      std::max(0.0, i.propellant_left_kg), std::max(0.0, i.margin_dv_m_s));
  line += "  orbit status: " + i.status + (i.reason.empty() ? "" : " (" + i.reason + ")") + "\n";
  return line;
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

void FlightExtremes::Update(const ModelOutputs& o, const Eigen::Vector3d& f_avg) {
  qbar_Pa.Update(o.air.qbar_Pa, o.t_s);
  mach.Update(o.air.mach, o.t_s);
  specific_force_g.Update(f_avg.norm() / dynamics::kG0, o.t_s);
  body_rate_deg_s.Update(o.omega_IB_B.norm() * kRadToDeg, o.t_s);
  alt_m.Update(o.geodetic.alt_m, o.t_s);
}

std::string FlightReport::TerminatedBy() const {
  return impact                          ? "impact"
         : status == Status::Failed      ? "failure"
         : status == Status::Interrupted ? "interrupt"
                                         : "duration";
}

const std::vector<std::string>& SummaryFirstKeys() {
  static const std::vector<std::string> k = {
      "run",  "status",        "failure",    "interrupted_at_s", "scenario",   "source",
      "seed", "terminated_by", "duration_s", "sim_time_s",       "final_state"};
  return k;
}

json FlightReport::Json() const {
  json s;
  s["run"] = run.Json();
  s["scenario"] = scenario;
  s["source"] = source;
  s["seed"] = seed;
  s["tick_rate_hz"] = tick_rate_hz;
  s["duration_s"] = duration_s;
  if (imu) s["imu"] = ImuJson(*imu);
  s["status"] = status == Status::Failed        ? "failed"
                : status == Status::Interrupted ? "interrupted"
                                                : "ok";
  if (status == Status::Failed) s["failure"] = {{"t_s", end_t_s}, {"reason", failure_reason}};
  if (status == Status::Interrupted) s["interrupted_at_s"] = end_t_s;
  s["sim_time_s"] = sim_time_s;
  s["wall_time_s"] = wall_time_s;
  s["real_time_factor"] = wall_time_s > 0 ? sim_time_s / wall_time_s : 0.0;
  s["terminated_by"] = TerminatedBy();
  json ev = json::array();
  for (const auto& e : events)
    ev.push_back({{"t_s", e.t_s}, {"event", e.type}, {"detail", e.detail}});
  s["events"] = ev;
  if (!fdi.empty()) {
    json faults = json::array(), fa = json::object(), fin = json::object();
    for (const FdiChannelReport& c : fdi) {
      for (const auto& f : c.faults) faults.push_back(f);
      fa[sensors::ToString(c.kind)] = c.false_alarms;
      fin[sensors::ToString(c.kind)] = c.final_state;
    }
    s["faults"] = faults;
    s["false_alarms"] = fa;
    s["fdi"] = fin;
  }
  if (navigation) s["navigation"] = NavigationJson(*navigation);
  s["dispersions"] = DispersionsJson(dispersions);
  s["orbit"] = orbit;
  s["final_state"] = FinalState(final_state);
  s["extremes"] = ExtremesJson(extremes);
  s["integrator"] = IntegratorJson(integrator);
  return s;
}

std::string FlightReport::Digest() const {
  const std::string by = TerminatedBy();
  const ModelOutputs& f = final_state;
  std::string d = fmt::format(
      "  ended: {} at t = {:.2f} s, altitude {:.1f} km, speed {:.1f} m/s (inertial {:.1f} m/s)\n",
      by == "impact"     ? "ground impact"
      : by == "duration" ? "end of the flight time"
                         : by,
      f.t_s, f.geodetic.alt_m / 1000.0, f.v_ned_m_s.norm(), f.v_IB_I.norm());
  std::string staging, fdi_lines;
  for (const auto& e : events) {
    const std::string line =
        fmt::format("{}{}{} at {:.2f} s", e.type, e.detail.empty() ? "" : " ", e.detail, e.t_s);
    if (IsStagingEvent(e.type)) {
      staging += (staging.empty() ? "" : ", ") + line;
    } else if (e.type.rfind("fdi_", 0) == 0 || e.type.rfind("fault_", 0) == 0) {
      fdi_lines += "    " + line + "\n";
    }
  }
  if (!staging.empty()) d += "  events: " + staging + "\n";
  if (!fdi_lines.empty()) d += "  faults and FDI:\n" + fdi_lines;
  if (!orbit.is_null()) {
    d += insertion ? OrbitLine(*insertion)
                   : "  orbit: the guided stage's thrust had not ended\n  orbit status: "
                     "not_inserted\n";
  }
  if (navigation) {
    const NavError& e = navigation->end_error;
    d += fmt::format("  navigation error at the end: {:.2f} m, {:.4f} m/s, {:.5f} deg\n",
                     e.position_ned_m.norm(), e.velocity_ned_m_s.norm(),
                     e.attitude_rad.norm() * kRadToDeg);
  }
  return d;
}

}  // namespace rocketsim::flight
