#include "dynamics/mass_properties.h"

#include <algorithm>
#include <vector>

namespace rocketsim::dynamics {

namespace {

// d/dt of (|r|^2 E - r r^T) is D(r, r_dot) = 2 (r . r_dot) E - r_dot r^T - r r_dot^T.
Mat3 ParallelAxisRate(const Vec3& r, const Vec3& r_dot) {
  return 2.0 * r.dot(r_dot) * Mat3::Identity() - r_dot * r.transpose() - r * r_dot.transpose();
}

// Dry element plus a draining propellant tank.
MassElement DryAndPropellant(const StageParams& s, double remaining_kg, MassElement* d_dm) {
  const double P = s.propellant_mass_kg;
  if (P <= 0.0) {
    if (d_dm != nullptr) *d_dm = MassElement{};
    return s.dry;
  }
  const double m = std::clamp(remaining_kg, 0.0, P);
  const double frac = m / P;
  const Vec3 cg_p =
      s.propellant_cg_empty_m + frac * (s.propellant_cg_full_m - s.propellant_cg_empty_m);
  MassElement e;
  e.mass_kg = s.dry.mass_kg + m;
  e.cg_m = (s.dry.mass_kg * s.dry.cg_m + m * cg_p) / e.mass_kg;
  // Two bodies about their common CG: the parallel-axis terms sum to that of the reduced mass
  // m_d m / (m_d + m) at their separation (one term instead of two).
  const Vec3 d = cg_p - s.dry.cg_m;
  e.inertia_kg_m2 = s.dry.inertia_kg_m2 + frac * s.propellant_inertia_full_kg_m2 +
                    ParallelAxis(s.dry.mass_kg * m / e.mass_kg, d);
  if (d_dm != nullptr) {
    // Differentiating each part's own inertia and parallel-axis term about the moving stage
    // CG: the CG motion drops out, since sum m_k (c_k - c) = 0 (see ElementInertiaRate).
    const Vec3 dcg_p = (s.propellant_cg_full_m - s.propellant_cg_empty_m) / P;
    const Vec3 r_p = cg_p - e.cg_m;
    d_dm->mass_kg = 1.0;
    d_dm->cg_m = (cg_p + m * dcg_p - e.cg_m) / e.mass_kg;
    d_dm->inertia_kg_m2 = s.propellant_inertia_full_kg_m2 / P + ParallelAxis(1.0, r_p) +
                          m * ParallelAxisRate(r_p, dcg_p);
  }
  return e;
}

// Linear interpolation of the table rows in consumed propellant.
MassElement FromTable(const StageParams& s, double remaining_kg, MassElement* d_dm) {
  const MassTable& t = *s.mass_table;
  const std::vector<double>& b = t.consumed_kg;
  const double P = s.propellant_mass_kg;
  const double used = P - std::clamp(remaining_kg, 0.0, P);
  // Segment [b[i], b[i+1]] holding `used` (the last one at the empty end).
  const std::size_t n = b.size();
  std::size_t i = static_cast<std::size_t>(std::upper_bound(b.begin(), b.end(), used) - b.begin());
  i = std::min(std::max<std::size_t>(i, 1), n - 1) - 1;
  const double h = b[i + 1] - b[i];
  const double w = (used - b[i]) / h;
  MassElement e;
  e.mass_kg = t.mass_kg[i] + w * (t.mass_kg[i + 1] - t.mass_kg[i]);
  e.cg_m = t.cg_m[i] + w * (t.cg_m[i + 1] - t.cg_m[i]);
  e.inertia_kg_m2 = t.inertia_cg_kg_m2[i] + w * (t.inertia_cg_kg_m2[i + 1] - t.inertia_cg_kg_m2[i]);
  if (d_dm != nullptr) {
    // d/d(remaining) = -d/d(consumed): the segment's slope, negated.
    d_dm->mass_kg = -(t.mass_kg[i + 1] - t.mass_kg[i]) / h;
    d_dm->cg_m = -(t.cg_m[i + 1] - t.cg_m[i]) / h;
    d_dm->inertia_kg_m2 = -(t.inertia_cg_kg_m2[i + 1] - t.inertia_cg_kg_m2[i]) / h;
  }
  return e;
}

// Combines elements about their common CG in one pass, without storing them (this runs in
// every right-hand-side evaluation): inertias are summed about the first element's CG, which
// keeps the parallel-axis offsets as short as those from the total CG, and moved to the total
// CG at the end.
class MassAccumulator {
 public:
  void Add(const MassElement& e) {
    if (count_++ == 0) origin_ = e.cg_m;
    const Vec3 r = e.cg_m - origin_;
    mass_ += e.mass_kg;
    first_moment_ += e.mass_kg * r;
    inertia_origin_ += e.inertia_kg_m2 + ParallelAxis(e.mass_kg, r);
  }

  MassProperties Result() const {
    MassProperties mp;
    mp.mass_kg = mass_;
    if (mass_ <= 0.0) return mp;
    const Vec3 offset = first_moment_ / mass_;  // total CG from the origin
    mp.cg_m = origin_ + offset;
    mp.inertia_kg_m2 = inertia_origin_ - ParallelAxis(mass_, offset);
    return mp;
  }

 private:
  int count_ = 0;
  Vec3 origin_ = Vec3::Zero();
  double mass_ = 0.0;
  Vec3 first_moment_ = Vec3::Zero();    // about origin_
  Mat3 inertia_origin_ = Mat3::Zero();  // about origin_
};

// A booster's element (or its derivatives) turned about the body x axis by phi: the CG turns,
// the inertia transforms as a tensor, the mass stays.
MassElement RollElement(const MassElement& e, double phi_rad) {
  const Mat3 R = RollRotation(phi_rad);
  return {e.mass_kg, R * e.cg_m, R * e.inertia_kg_m2 * R.transpose()};
}

}  // namespace

Mat3 ParallelAxis(double m, const Vec3& r) {
  return m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
}

MassElement StageMass(const StageParams& s, double propellant_remaining_kg, MassElement* d_dm) {
  if (s.mass_table) return FromTable(s, propellant_remaining_kg, d_dm);
  return DryAndPropellant(s, propellant_remaining_kg, d_dm);
}

MassProperties CombineMassElements(const MassElement* elements, std::size_t n) {
  MassAccumulator acc;
  for (std::size_t k = 0; k < n; ++k) acc.Add(elements[k]);
  return acc.Result();
}

MassProperties ComputeMassProperties(const VehicleParams& v, const double* propellant_kg,
                                     const bool* attached) {
  MassAccumulator acc;
  for (std::size_t i = 0; i < v.stages.size(); ++i) {
    if (!attached[i]) continue;
    const StageParams& s = v.stages[i];
    const MassElement e = StageMass(s, propellant_kg[i]);
    if (!s.boosters) {
      acc.Add(e);
      continue;
    }
    // A booster group: one element per booster, the first one's turned to each place.
    for (const double phi : s.boosters->roll_positions_rad) acc.Add(RollElement(e, phi));
  }
  return acc.Result();
}

// With r_k = c_k - c the offsets from the total CG, I = sum_k [I_k + m_k (|r_k|^2 E - r_k r_k^T)]
// and dI/dt = sum_k [dI_k/dt + dm_k/dt (|r_k|^2 E - r_k r_k^T) + m_k D(r_k, dc_k/dt - dc/dt)].
// D is linear in r and sum_k m_k r_k = 0, so the total CG's motion drops out: every term
// belongs to an element whose own mass properties change, and the others contribute nothing.
Mat3 ElementInertiaRate(const MassElement& element, const MassElement& d_dm, double dm_dt,
                        const Vec3& cg_total_m) {
  const Vec3 r = element.cg_m - cg_total_m;
  return dm_dt * (d_dm.inertia_kg_m2 +
                  d_dm.mass_kg * (r.squaredNorm() * Mat3::Identity() - r * r.transpose()) +
                  element.mass_kg * ParallelAxisRate(r, d_dm.cg_m));
}

Mat3 InertiaRate(const VehicleParams& v, const double* propellant_kg,
                 const double* propellant_rate_kg_s, const bool* attached,
                 const MassProperties& mp) {
  Mat3 rate = Mat3::Zero();
  for (std::size_t i = 0; i < v.stages.size(); ++i) {
    if (!attached[i] || propellant_rate_kg_s[i] == 0.0) continue;
    const StageParams& s = v.stages[i];
    MassElement d_dm;
    const MassElement e = StageMass(s, propellant_kg[i], &d_dm);
    if (!s.boosters) {
      rate += ElementInertiaRate(e, d_dm, propellant_rate_kg_s[i], mp.cg_m);
      continue;
    }
    // Each booster burns at the rate of the stage's state (one booster's propellant).
    for (const double phi : s.boosters->roll_positions_rad) {
      rate += ElementInertiaRate(RollElement(e, phi), RollElement(d_dm, phi),
                                 propellant_rate_kg_s[i], mp.cg_m);
    }
  }
  return rate;
}

}  // namespace rocketsim::dynamics
