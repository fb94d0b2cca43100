// Loading of a configuration's `aero` map into dynamics::AeroParams (SI units, angles in
// radians), validated like every other section (yaml_reader.h).
#pragma once

#include "dynamics/aero.h"
#include "input/yaml_reader.h"

namespace rocketsim::scenarios {

dynamics::AeroParams ReadAero(const input::Node& n);

}  // namespace rocketsim::scenarios
