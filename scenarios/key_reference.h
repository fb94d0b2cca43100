// The scenario key reference (docs/scenario_reference.md), generated from the key
// declarations (schema.h): every key a scenario file can hold, with its type, unit, default,
// rule and meaning.
#pragma once

#include <string>

#include "scenarios/schema.h"

namespace rocketsim::scenarios {

// The reference as Markdown (`rocketsim reference`).
std::string ScenarioKeyReference();

}  // namespace rocketsim::scenarios
