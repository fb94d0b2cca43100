#include "dynamics/vehicle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace rocketsim::dynamics {

bool MayBurnInParallel(const VehicleParams& v, std::size_t a, std::size_t b) {
  if (a > b) std::swap(a, b);
  for (std::size_t i = a; i < b; ++i) {
    if (!v.stages[i].boosters) return false;
  }
  return true;
}

Mat3 RollRotation(double phi_rad) {
  const double c = std::cos(phi_rad), s = std::sin(phi_rad);
  Mat3 R;
  R << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
  return R;
}

double RateLimitedLagResponse(double x0, double c, double tau, double rate, double s) {
  const double e0 = c - x0;
  const double band = rate * tau;  // |c - x| below which the rate limit no longer binds
  if (std::fabs(e0) <= band || !std::isfinite(rate)) return c - e0 * std::exp(-s / tau);
  const double sign = e0 > 0.0 ? 1.0 : -1.0;
  const double s1 = (std::fabs(e0) - band) / rate;  // end of the rate-limited ramp
  if (s <= s1) return x0 + sign * rate * s;
  return c - sign * band * std::exp(-(s - s1) / tau);
}

double VacuumThrust(const EngineParams& e, double burn_time_s) {
  if (e.mode == EngineParams::ThrustMode::Table) return (*e.thrust_vac_table)(burn_time_s);
  return e.thrust_vac_N;
}

double MassFlow(const EngineParams& e, double burn_time_s) {
  if (e.mass_flow_kg_s > 0.0) return e.mass_flow_kg_s;
  return VacuumThrust(e, burn_time_s) / (e.isp_vac_s * kG0);
}

double PropellantUsed(const EngineParams& e, double burn_time_s) {
  if (e.mass_flow_kg_s > 0.0 || e.mode == EngineParams::ThrustMode::Vacuum)
    return MassFlow(e, 0.0) * burn_time_s;
  double used = 0.0, t0 = 0.0;
  for (double x : e.thrust_vac_table->x()) {
    if (x <= t0) continue;
    if (x >= burn_time_s) break;
    used += 0.5 * (MassFlow(e, t0) + MassFlow(e, x)) * (x - t0);
    t0 = x;
  }
  return used + 0.5 * (MassFlow(e, t0) + MassFlow(e, burn_time_s)) * (burn_time_s - t0);
}

double BurnDuration(const EngineParams& e, double propellant_kg) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (propellant_kg <= 0.0) return 0.0;
  const bool table = e.mode == EngineParams::ThrustMode::Table;
  const double table_end = table ? e.thrust_vac_table->x().back() : kInf;
  if (e.mass_flow_kg_s > 0.0 || !table) {
    const double mdot = MassFlow(e, 0.0);
    return mdot > 0.0 ? std::min(propellant_kg / mdot, table_end) : table_end;
  }
  // Isp with a thrust table: segment by segment, the mass flow m0 + (m1 - m0) s / h is linear,
  // so the time at which the remaining propellant is used solves a quadratic.
  double used = 0.0, t0 = 0.0;
  std::vector<double> ends;
  for (double x : e.thrust_vac_table->x()) {
    if (x > t0) ends.push_back(x);
  }
  for (const double t1 : ends) {
    const double m0 = MassFlow(e, t0), m1 = MassFlow(e, t1), h = t1 - t0;
    const double segment = 0.5 * (m0 + m1) * h;
    if (used + segment >= propellant_kg) {
      const double rest = propellant_kg - used, a = 0.5 * (m1 - m0) / h;
      // a s^2 + m0 s = rest, in the form that stays accurate when a is small.
      const double disc = std::sqrt(std::max(0.0, m0 * m0 + 4.0 * a * rest));
      return m0 + disc > 0.0 ? t0 + 2.0 * rest / (m0 + disc) : t1;
    }
    used += segment;
    t0 = t1;
  }
  return table_end;
}

ThrustOutput ComputeThrust(const EngineParams& e, double burn_time_s, double ambient_pressure_Pa,
                           double gimbal_pitch_rad, double gimbal_yaw_rad) {
  ThrustOutput out;
  const double f_vac = VacuumThrust(e, burn_time_s);
  out.mass_flow_kg_s = MassFlow(e, burn_time_s);
  out.thrust_N = std::max(f_vac - ambient_pressure_Pa * e.nozzle_exit_area_m2, 0.0);
  const double cp = std::cos(gimbal_pitch_rad), sp = std::sin(gimbal_pitch_rad);
  const double cy = std::cos(gimbal_yaw_rad), sy = std::sin(gimbal_yaw_rad);
  out.force_B_N = out.thrust_N * Vec3(cp * cy, -sy, sp * cy);
  return out;
}

}  // namespace rocketsim::dynamics
