#include "dynamics/aero.h"

#include <algorithm>
#include <cmath>

namespace rocketsim::dynamics {

namespace {

// A coefficient given as a 2-D table of (Mach, angle2) or as a 3-D table of (Mach, angle3,
// third); absent is zero. The 2-D angle argument depends on the coefficient (alpha, beta or
// alpha_t), the 3-D ones do not (AeroParams).
double Coef(const std::optional<Table2D>& t2, const std::optional<Table3D>& t3, double mach,
            double angle2, double angle3, double third) {
  if (t3) return (*t3)(mach, angle3, third);
  return t2 ? (*t2)(mach, angle2) : 0.0;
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

AeroOutput ComputeAero(const AeroParams& p, const AirData& air, const Vec3& omega_IB_B_rad_s,
                       const Vec3& omega_EB_B_rad_s, const Vec3& cg_m) {
  AeroOutput out;
  const double V = air.airspeed_m_s;
  if (V < 1e-6 || air.qbar_Pa <= 0.0) return out;
  const AeroParams::Tables3D& t3 = p.tables_3d;
  const double qS = air.qbar_Pa * p.reference_area_m2;
  const double b = p.reference_span_m.value_or(p.reference_length_m);
  const double c = p.reference_chord_m.value_or(p.reference_length_m);
  const double qSb = qS * b, qSc = qS * c;
  const double M = air.mach;
  const double at = air.alpha_total_rad;
  const Vec3 x_w = air.v_air_B_m_s / V;  // wind x axis: along the air-relative velocity
  Vec3 F = Vec3::Zero();
  Vec3 Mom = Vec3::Zero();
  if (p.angle_mode == AeroParams::AngleMode::AlphaBeta) {
    const double a = air.alpha_rad, be = air.beta_rad;
    F.x() = -qS * Coef(p.CA, t3.CA, M, at, a, be);
    Mom.x() = qSb * Coef(p.Cl, t3.Cl, M, at, a, be);
    F.z() = -qS * Coef(p.CN, t3.CN, M, a, a, be);
    F.y() = qS * Coef(p.CY, t3.CY, M, be, a, be);
    Mom.y() = qSc * Coef(p.Cm, t3.Cm, M, a, a, be);
    Mom.z() = qSb * Coef(p.Cn, t3.Cn, M, be, a, be);
    if (p.CL || t3.CL || p.CC || t3.CC) {
      // Lift is normal to the velocity in the body x-z plane, positive toward -z_B for
      // positive alpha: z_w = (-sin alpha, 0, cos alpha), and y_w = z_w x x_w completes the
      // right-handed wind frame (= (-cos a sin b, cos b, -sin a sin b)).
      const Vec3 z_w(-std::sin(a), 0.0, std::cos(a));
      const Vec3 y_w = z_w.cross(x_w);
      F += qS * (Coef(p.CC, t3.CC, M, be, a, be) * y_w - Coef(p.CL, t3.CL, M, a, a, be) * z_w);
    }
    if (p.CD || t3.CD) F += -qS * Coef(p.CD, t3.CD, M, at, a, be) * air.v_air_B_m_s / V;
  } else {
    // Aerodynamic roll angle phi_a of the cross-flow (v, w): n = (0, sin phi_a, cos phi_a) is
    // the unit cross-flow direction; the normal force opposes it and the moment acts about the
    // axis perpendicular to the total-angle plane. With no cross-flow n = z_B.
    const double v = air.v_air_B_m_s.y(), w = air.v_air_B_m_s.z();
    const double cross = std::hypot(v, w);
    const double s = cross > 0.0 ? v / cross : 0.0;
    const double co = cross > 0.0 ? w / cross : 1.0;
    const double phi = std::atan2(v, w);  // 0 with no cross-flow (atan2(0, 0) = 0)
    F.x() = -qS * Coef(p.CA, t3.CA, M, at, at, phi);
    Mom.x() = qSb * Coef(p.Cl, t3.Cl, M, at, at, phi);
    const double CN = Coef(p.CN, t3.CN, M, at, at, phi);
    const double Cm = Coef(p.Cm, t3.Cm, M, at, at, phi);
    F.y() = -qS * CN * s;
    F.z() = -qS * CN * co;
    Mom.y() = qSc * Cm * co;
    Mom.z() = -qSc * Cm * s;
    if (p.CL || t3.CL) {
      // Lift in the total-angle plane, normal to the velocity: z_w = -sin(a_t) x_B +
      // cos(a_t) n (equal to the alpha_beta z_w when beta = 0 and w > 0).
      const Vec3 z_w(-std::sin(at), std::cos(at) * s, std::cos(at) * co);
      F += -qS * Coef(p.CL, t3.CL, M, at, at, phi) * z_w;
    }
    if (p.CD || t3.CD) F += -qS * Coef(p.CD, t3.CD, M, at, at, phi) * air.v_air_B_m_s / V;
  }
  // Damping: the air mass rotates with the Earth, so the rate relative to it is the rate
  // relative to the Earth (the wind field's own rotation is neglected).
  const Vec3& omega =
      p.damping_rates == AeroParams::DampingRates::Air ? omega_EB_B_rad_s : omega_IB_B_rad_s;
  const double kb = b / (2.0 * V), kc = c / (2.0 * V);
  Mom.x() += qSb * p.Clp * omega.x() * kb;
  Mom.y() += qSc * p.Cmq * omega.y() * kc;
  Mom.z() += qSb * p.Cnr * omega.z() * kb;
  out.force_B_N = F;
  out.moment_cg_B_Nm = Mom + (p.moment_reference_m - cg_m).cross(F);
  return out;
}

}  // namespace rocketsim::dynamics
