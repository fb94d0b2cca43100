#include "dynamics/mass_properties.h"

#include <algorithm>

namespace rocketsim::dynamics {

Mat3 ParallelAxis(double m, const Vec3& r) {
  return m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
}

MassProperties ComputeMassProperties(const VehicleParams& v, const double* propellant_kg,
                                     const bool* attached) {
  // Each stage contributes its dry element and its remaining propellant. The propellant's CG
  // moves linearly from full to empty with the fraction used, and its inertia about its own
  // CG scales with the fraction remaining (a draining tank).
  MassProperties mp;
  Vec3 first_moment = Vec3::Zero();
  const std::size_t n = v.stages.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!attached[i]) continue;
    const StageParams& s = v.stages[i];
    mp.mass_kg += s.dry.mass_kg;
    first_moment += s.dry.mass_kg * s.dry.cg_m;
    if (s.propellant_mass_kg > 0.0) {
      const double m = std::max(propellant_kg[i], 0.0);
      const double frac = m / s.propellant_mass_kg;
      const Vec3 cg = s.propellant_cg_empty_m + frac * (s.propellant_cg_full_m - s.propellant_cg_empty_m);
      mp.mass_kg += m;
      first_moment += m * cg;
    }
  }
  if (mp.mass_kg <= 0.0) return mp;
  mp.cg_m = first_moment / mp.mass_kg;
  for (std::size_t i = 0; i < n; ++i) {
    if (!attached[i]) continue;
    const StageParams& s = v.stages[i];
    mp.inertia_kg_m2 += s.dry.inertia_kg_m2 + ParallelAxis(s.dry.mass_kg, s.dry.cg_m - mp.cg_m);
    if (s.propellant_mass_kg > 0.0) {
      const double m = std::max(propellant_kg[i], 0.0);
      const double frac = m / s.propellant_mass_kg;
      const Vec3 cg = s.propellant_cg_empty_m + frac * (s.propellant_cg_full_m - s.propellant_cg_empty_m);
      mp.inertia_kg_m2 += frac * s.propellant_inertia_full_kg_m2 + ParallelAxis(m, cg - mp.cg_m);
    }
  }
  return mp;
}

}  // namespace rocketsim::dynamics
