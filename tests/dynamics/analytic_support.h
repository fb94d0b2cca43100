// Building blocks of the analytic truth tests (test_analytic, test_mass_table,
// test_boosters): a free-space world and integrator tolerances tightened below the defaults.
#pragma once

#include "dynamics/truth_simulation.h"

namespace rocketsim::dynamics::test {

inline Mat3 Diag(double a, double b, double c) { return Vec3(a, b, c).asDiagonal(); }

// Free space: no gravitation, no atmosphere, non-rotating Earth. The vehicle starts at 500 km
// over (0, 0) so the impact root can never fire.
inline TruthParams FreeSpace() {
  TruthParams p;
  p.environment.earth.rotation_rate_rad_s = 0.0;
  p.environment.gravity.model = GravityParams::Model::None;
  p.environment.atmosphere = false;
  p.initial.alt_m = 500e3;
  return p;
}

// Every integrator tolerance `factor` times below the defaults (test_analytic.cpp shows
// that the invariants' errors then scale with the tolerance).
inline void TightenTolerances(TruthParams* p, double factor) {
  IntegrationParams& i = p->integration;
  const IntegrationParams d;
  i.rel_tol = d.rel_tol / factor;
  i.abs_tol_position_m = d.abs_tol_position_m / factor;
  i.abs_tol_velocity_m_s = d.abs_tol_velocity_m_s / factor;
  i.abs_tol_attitude = d.abs_tol_attitude / factor;
  i.abs_tol_rate_rad_s = d.abs_tol_rate_rad_s / factor;
  i.abs_tol_mass_kg = d.abs_tol_mass_kg / factor;
}

}  // namespace rocketsim::dynamics::test
