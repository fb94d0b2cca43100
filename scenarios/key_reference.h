// The scenario key reference (docs/scenario_reference.md), generated from the loader itself:
// every shipped scenario, and variants of them that take the branches none of them takes
// (other phase types, fault types, wind modes, ...), is loaded under a KeyRecorder
// (yaml_reader.h), and every key read is listed with its type, unit, default and rule.
#pragma once

#include <string>

namespace rocketsim::scenarios {

// The reference as Markdown. Throws InputError if a variant no longer loads (the variants
// are part of the reference: a key they stop reaching would silently leave it).
std::string ScenarioKeyReference();

// The unit a key's suffix names ("_deg_h" -> "deg/h", "_m_s2" -> "m/s^2", ...), or "".
std::string UnitOfKey(const std::string& key);

}  // namespace rocketsim::scenarios
