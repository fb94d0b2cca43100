#include "dynamics/aero.h"

#include <algorithm>
#include <cmath>

namespace rocketsim::dynamics {

namespace {
double Lookup(const std::optional<Table2D>& t, double mach, double angle) {
  return t ? (*t)(mach, angle) : 0.0;
}
}  // namespace

AirData ComputeAirData(const Vec3& v_air_B_m_s, double density_kg_m3, double speed_of_sound_m_s) {
  AirData a;
  a.v_air_B_m_s = v_air_B_m_s;
  const double V = v_air_B_m_s.norm();
  a.airspeed_m_s = V;
  a.mach = speed_of_sound_m_s > 0.0 ? V / speed_of_sound_m_s : 0.0;
  a.qbar_Pa = 0.5 * density_kg_m3 * V * V;
  if (V > 1e-9) {
    a.alpha_rad = std::atan2(v_air_B_m_s.z(), v_air_B_m_s.x());
    a.beta_rad = std::asin(std::clamp(v_air_B_m_s.y() / V, -1.0, 1.0));
    a.alpha_total_rad = std::acos(std::clamp(v_air_B_m_s.x() / V, -1.0, 1.0));
  }
  return a;
}

AeroOutput ComputeAero(const AeroParams& p, const AirData& air, const Vec3& omega_B_rad_s,
                       const Vec3& cg_m) {
  AeroOutput out;
  const double V = air.airspeed_m_s;
  if (V < 1e-6 || air.qbar_Pa <= 0.0) return out;
  const double qS = air.qbar_Pa * p.reference_area_m2;
  const double qSl = qS * p.reference_length_m;
  const double M = air.mach;
  const double at = air.alpha_total_rad;
  Vec3 F = Vec3::Zero();
  Vec3 Mom = Vec3::Zero();
  F.x() = -qS * Lookup(p.CA, M, at);
  Mom.x() = qSl * Lookup(p.Cl, M, at);
  if (p.angle_mode == AeroParams::AngleMode::AlphaBeta) {
    F.z() = -qS * Lookup(p.CN, M, air.alpha_rad);
    F.y() = qS * Lookup(p.CY, M, air.beta_rad);
    Mom.y() = qSl * Lookup(p.Cm, M, air.alpha_rad);
    Mom.z() = qSl * Lookup(p.Cn, M, air.beta_rad);
  } else {
    // Aerodynamic roll angle phi_a of the cross-flow (v, w): the normal force opposes it and
    // the moment acts about the axis perpendicular to the total-angle plane.
    const double v = air.v_air_B_m_s.y(), w = air.v_air_B_m_s.z();
    const double cross = std::hypot(v, w);
    const double s = cross > 0.0 ? v / cross : 0.0;
    const double c = cross > 0.0 ? w / cross : 1.0;
    const double CN = Lookup(p.CN, M, at);
    const double Cm = Lookup(p.Cm, M, at);
    F.y() = -qS * CN * s;
    F.z() = -qS * CN * c;
    Mom.y() = qSl * Cm * c;
    Mom.z() = -qSl * Cm * s;
  }
  if (p.CD) F += -qS * (*p.CD)(M, at) * air.v_air_B_m_s / V;
  const double k = p.reference_length_m / (2.0 * V);
  Mom.x() += qSl * p.Clp * omega_B_rad_s.x() * k;
  Mom.y() += qSl * p.Cmq * omega_B_rad_s.y() * k;
  Mom.z() += qSl * p.Cnr * omega_B_rad_s.z() * k;
  out.force_B_N = F;
  out.moment_cg_B_Nm = Mom + (p.moment_reference_m - cg_m).cross(F);
  return out;
}

}  // namespace rocketsim::dynamics
