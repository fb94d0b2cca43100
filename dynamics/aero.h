// Aerodynamics: air data from the air-relative velocity, and the forces and moments of a
// configuration's coefficient tables. Pure functions of parameters and state.
#pragma once

#include <optional>

#include "dynamics/math.h"
#include "dynamics/table.h"

namespace rocketsim::dynamics {

struct AeroParams {
  // Coefficient tables are functions of (Mach, angle [rad]). Mode AlphaBeta: CA(M, alpha_t),
  // CN(M, alpha), CY(M, beta), Cl(M, alpha_t), Cm(M, alpha), Cn(M, beta), body-axis
  // coefficients (X = -q S CA, Y = q S CY, Z = -q S CN; L, M, N = q S l C). Mode Total:
  // CN(M, alpha_t) and Cm(M, alpha_t) act in the plane of the total angle of attack
  // (axisymmetric body); CY and Cn must be absent. CD(M, alpha_t) is a drag coefficient along
  // the air-relative velocity, added to the others. Absent tables are zero.
  enum class AngleMode { AlphaBeta, Total } angle_mode = AngleMode::Total;
  double reference_area_m2 = 0.0;
  double reference_length_m = 1.0;
  Vec3 moment_reference_m = Vec3::Zero();
  std::optional<Table2D> CA, CN, CY, Cl, Cm, Cn, CD;
  double Clp = 0.0, Cmq = 0.0, Cnr = 0.0;  // damping derivatives [1/rad], rate * l / (2 V)
};

struct AirData {
  Vec3 v_air_B_m_s = Vec3::Zero();  // vehicle velocity relative to the air, body axes
  double airspeed_m_s = 0.0;
  double mach = 0.0;
  double qbar_Pa = 0.0;
  double alpha_rad = 0.0;        // atan2(w, u)
  double beta_rad = 0.0;         // asin(v / V)
  double alpha_total_rad = 0.0;  // acos(u / V)
};

AirData ComputeAirData(const Vec3& v_air_B_m_s, double density_kg_m3, double speed_of_sound_m_s);

struct AeroOutput {
  Vec3 force_B_N = Vec3::Zero();
  Vec3 moment_cg_B_Nm = Vec3::Zero();  // about the vehicle CG
};

AeroOutput ComputeAero(const AeroParams& a, const AirData& air, const Vec3& omega_B_rad_s,
                       const Vec3& cg_m);

}  // namespace rocketsim::dynamics
