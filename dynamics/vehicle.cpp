#include "dynamics/vehicle.h"

#include <algorithm>
#include <cmath>
#include <utility>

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
