// Aerodynamics: air data from the air-relative velocity, and the forces and moments of a
// configuration's coefficient tables. Pure functions of parameters and state.
// docs/vehicle_data.md gives the input forms, the frames and the sign conventions.
#pragma once

#include <optional>

#include "dynamics/math.h"
#include "dynamics/table.h"

namespace rocketsim::dynamics {

struct AeroParams {
  // Coefficient tables of (Mach, angle [rad]).
  // Mode AlphaBeta: CA(M, alpha_t), CN(M, alpha), CY(M, beta), Cl(M, alpha_t), Cm(M, alpha),
  // Cn(M, beta), body-axis coefficients (X = -q S CA, Y = q S CY, Z = -q S CN; L = q S b Cl,
  // M = q S c Cm, N = q S b Cn). Wind-axis CD(M, alpha_t), CL(M, alpha), CC(M, beta):
  // F = q S (-CD x_w + CC y_w - CL z_w), x_w along the air-relative velocity,
  // z_w = (-sin alpha, 0, cos alpha), y_w = z_w x x_w.
  // Mode Total (axisymmetric body): CN(M, alpha_t), Cm(M, alpha_t) and CL(M, alpha_t) act in
  // the plane of the total angle of attack; CY, Cn and CC must be absent.
  // Body-axis and wind-axis coefficients add. Absent tables are zero.
  enum class AngleMode { AlphaBeta, Total } angle_mode = AngleMode::Total;
  double reference_area_m2 = 0.0;
  double reference_length_m = 1.0;
  // Per-axis reference lengths, each reference_length_m when absent: span b for Cl, Cn, Clp
  // and Cnr; chord c for Cm and Cmq (data books often give lateral and longitudinal moments
  // on different lengths).
  std::optional<double> reference_span_m, reference_chord_m;
  Vec3 moment_reference_m = Vec3::Zero();
  std::optional<Table2D> CA, CN, CY, Cl, Cm, Cn, CD, CL, CC;
  // The same coefficients against a third argument, used instead of the 2-D table when
  // present: AlphaBeta C(M, alpha, beta); Total C(M, alpha_t, phi_a) with the aerodynamic roll
  // angle phi_a = atan2(v, w) of the cross-flow (the forces still act in the total-angle
  // plane). The loader fills one of the two forms per coefficient.
  struct Tables3D {
    std::optional<Table3D> CA, CN, CY, Cl, Cm, Cn, CD, CL, CC;
  } tables_3d;
  double Clp = 0.0, Cmq = 0.0, Cnr = 0.0;  // damping derivatives [1/rad], rate * l / (2 V)
  // Which body rate the damping derivatives act on: Air, the rate relative to the Earth (the
  // air mass rotates with the Earth; the wind field's own rotation, its shear seen by a
  // moving body, is neglected), or Inertial (omega_IB_B, as some reference sims do).
  enum class DampingRates { Air, Inertial } damping_rates = DampingRates::Air;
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

// omega_IB_B: body rate relative to inertial space; omega_EB_B: body rate relative to the
// Earth (omega_IB_B minus the Earth rate in body axes), both in body axes.
AeroOutput ComputeAero(const AeroParams& a, const AirData& air, const Vec3& omega_IB_B_rad_s,
                       const Vec3& omega_EB_B_rad_s, const Vec3& cg_m);

}  // namespace rocketsim::dynamics
