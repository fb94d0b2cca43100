// Mass properties of the vehicle: every attached stage's dry element and remaining
// propellant, combined about the current centre of mass.
#pragma once

#include <cstddef>

#include "dynamics/math.h"
#include "dynamics/vehicle.h"

namespace rocketsim::dynamics {

// Total mass properties of the attached stages.
struct MassProperties {
  double mass_kg = 0.0;
  Vec3 cg_m = Vec3::Zero();
  Mat3 inertia_kg_m2 = Mat3::Zero();  // about the total CG, body axes
};

// propellant_kg[i]: propellant remaining in stage i; attached[i]: stage i still on the vehicle.
MassProperties ComputeMassProperties(const VehicleParams& v, const double* propellant_kg,
                                     const bool* attached);

// Upper bound on the mass elements of one vehicle: stages, with up to six per booster group.
inline constexpr std::size_t kMaxMassElements = 8 * 6;

// One stage's mass, CG and inertia about that CG (body axes) with propellant_kg left; for a
// booster group, those of one booster (the first) with propellant_kg in it.
MassElement StageMass(const StageParams& s, double propellant_kg);

// Inertia of a point mass m at offset r from the reference point (parallel-axis term).
Mat3 ParallelAxis(double m, const Vec3& r);

}  // namespace rocketsim::dynamics
