// Loading of the `vehicle` section: stages (mass properties, engines, staging), TVC, and
// the aerodynamics of each configuration (aero_loader.h). YAML values become
// dynamics::VehicleParams in SI units; every rule broken is an InputError (yaml_reader.h).
#pragma once

#include <string>

#include "dynamics/vehicle.h"
#include "input/yaml_reader.h"

namespace rocketsim::scenarios {

// The whole `vehicle` map, validated, including the staging sequence.
dynamics::VehicleParams ReadVehicle(const input::Node& n);

// An inertia tensor {xx, yy, zz, xy, xz, yz} [kg m^2] (products in the positive-integral
// convention, Ixy = integral of x y dm), positive definite and obeying the triangle
// inequality on its principal moments; allow_zero also accepts the zero tensor.
dynamics::Mat3 ReadInertia(const input::Node& parent, const std::string& key, bool allow_zero);

// The rule an inertia tensor breaks (not positive definite, or principal moments violating
// the triangle inequality), or "" when it is a valid rigid-body inertia.
std::string InertiaTensorProblem(const dynamics::Mat3& J);

}  // namespace rocketsim::scenarios
