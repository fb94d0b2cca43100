#include "dynamics/mass_properties.h"

#include <algorithm>
#include <cstddef>

namespace rocketsim::dynamics {

Mat3 ParallelAxis(double m, const Vec3& r) {
  return m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
}

MassElement StageMass(const StageParams& s, double propellant_kg) {
  // The dry element and the remaining propellant. The propellant's CG moves linearly from
  // full to empty with the fraction used, and its inertia about its own CG scales with the
  // fraction remaining (a draining tank).
  MassElement e;
  e.mass_kg = s.dry.mass_kg;
  Vec3 first_moment = s.dry.mass_kg * s.dry.cg_m;
  double m = 0.0, frac = 0.0;
  Vec3 cg = Vec3::Zero();
  if (s.propellant_mass_kg > 0.0) {
    m = std::max(propellant_kg, 0.0);
    frac = m / s.propellant_mass_kg;
    cg = s.propellant_cg_empty_m + frac * (s.propellant_cg_full_m - s.propellant_cg_empty_m);
    e.mass_kg += m;
    first_moment += m * cg;
  }
  e.cg_m = first_moment / e.mass_kg;
  e.inertia_kg_m2 = s.dry.inertia_kg_m2 + ParallelAxis(s.dry.mass_kg, s.dry.cg_m - e.cg_m);
  if (m > 0.0) {
    e.inertia_kg_m2 += frac * s.propellant_inertia_full_kg_m2 + ParallelAxis(m, cg - e.cg_m);
  }
  return e;
}

MassProperties ComputeMassProperties(const VehicleParams& v, const double* propellant_kg,
                                     const bool* attached) {
  // Every attached stage's element (a booster group: one per booster, each turned to its
  // place about the body x axis), combined about the total CG.
  // (Plain arrays: Eigen's fixed-size types are not initialised, so this costs nothing.)
  double m[kMaxMassElements];
  Vec3 c[kMaxMassElements];
  Mat3 J[kMaxMassElements];
  std::size_t count = 0;
  MassProperties mp;
  Vec3 first_moment = Vec3::Zero();
  const std::size_t n = v.stages.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!attached[i]) continue;
    const StageParams& s = v.stages[i];
    const MassElement unit = StageMass(s, propellant_kg[i]);
    if (!s.boosters) {
      m[count] = unit.mass_kg;
      c[count] = unit.cg_m;
      J[count] = unit.inertia_kg_m2;
      ++count;
    } else {
      for (const double phi : s.boosters->roll_positions_rad) {
        const Mat3 R = RollRotation(phi);
        m[count] = unit.mass_kg;
        c[count] = R * unit.cg_m;
        J[count] = R * unit.inertia_kg_m2 * R.transpose();
        ++count;
      }
    }
  }
  for (std::size_t k = 0; k < count; ++k) {
    mp.mass_kg += m[k];
    first_moment += m[k] * c[k];
  }
  if (mp.mass_kg <= 0.0) return mp;
  mp.cg_m = first_moment / mp.mass_kg;
  for (std::size_t k = 0; k < count; ++k) mp.inertia_kg_m2 += J[k] + ParallelAxis(m[k], c[k] - mp.cg_m);
  return mp;
}

}  // namespace rocketsim::dynamics
