// Mass properties of the vehicle: each attached stage is one mass element (mass, CG, inertia
// about its own CG, from StageMass), and the elements are combined about the current total
// centre of mass. The combination knows nothing about how an element was described, so any
// number of elements (for instance several identical strap-on boosters) combine the same way.
#pragma once

#include "dynamics/math.h"
#include "dynamics/vehicle.h"

namespace rocketsim::dynamics {

// Total mass properties of the attached stages.
struct MassProperties {
  double mass_kg = 0.0;
  Vec3 cg_m = Vec3::Zero();
  Mat3 inertia_kg_m2 = Mat3::Zero();  // about the total CG, body axes
};

// One stage with `propellant_remaining_kg` of propellant left: mass, CG and inertia about the
// stage's own CG (a booster group: one booster, the first, with that propellant in it;
// ComputeMassProperties and InertiaRate place one such element per booster). When `d_dm` is given
// it receives the derivatives of the same three with respect to the propellant remaining (d mass /
// dm, d CG / dm, d inertia-about-own-CG / dm), computed analytically (for a table: the slopes of
// the current segment).
//  - dry + propellant: the dry element plus the propellant as a draining tank (its CG moves
//    linearly from full to empty with the fraction used, its inertia about its own CG scales
//    with the fraction remaining);
//  - mass table: linear interpolation of the rows in consumed propellant.
// The remaining mass is clamped to [0, propellant_mass_kg].
MassElement StageMass(const StageParams& s, double propellant_remaining_kg,
                      MassElement* d_dm = nullptr);

// Combines n elements about their common CG.
MassProperties CombineMassElements(const MassElement* elements, std::size_t n);

// propellant_kg[i]: propellant remaining in stage i; attached[i]: stage i still on the vehicle.
MassProperties ComputeMassProperties(const VehicleParams& v, const double* propellant_kg,
                                     const bool* attached);

// Rate of the total inertia about the moving total CG (cg_total_m) contributed by one element
// whose mass changes at dm_dt [kg/s] (d_dm: StageMass's derivatives). Elements whose mass does
// not change contribute nothing (docs/vehicle_data.md derives this), so the total rate is
// the sum over the burning elements only.
Mat3 ElementInertiaRate(const MassElement& element, const MassElement& d_dm, double dm_dt,
                        const Vec3& cg_total_m);

// d/dt of ComputeMassProperties(...).inertia_kg_m2 when the propellant of stage i changes at
// propellant_rate_kg_s[i] (negative while burning); `mp` is ComputeMassProperties at that state.
Mat3 InertiaRate(const VehicleParams& v, const double* propellant_kg,
                 const double* propellant_rate_kg_s, const bool* attached,
                 const MassProperties& mp);

// Inertia of a point mass m at offset r from the reference point (parallel-axis term).
Mat3 ParallelAxis(double m, const Vec3& r);

}  // namespace rocketsim::dynamics
