// Loading of a stage's `mass_table`: mass, CG and inertia tabulated against propellant
// fraction remaining, consumed propellant mass or time since ignition, validated and stored
// against consumed propellant mass (dynamics::MassTable). docs/vehicle_data.md.
#pragma once

#include "dynamics/vehicle.h"
#include "input/yaml_reader.h"

namespace rocketsim::scenarios {

// Relative tolerance of the consistency between a table and its engine (and between the
// mass column and the propellant consumed at each row): 0.5 % of the table's mass drop.
inline constexpr double kMassTableTolerance = 0.005;

// The `mass_table` map `t` of a stage whose engine is `engine` (nullptr: no engine). Returns
// the table against consumed propellant; *propellant_mass_kg receives the mass drop from
// full to empty (the stage's propellant).
dynamics::MassTable ReadMassTable(const input::Node& t, const dynamics::EngineParams* engine,
                                  double* propellant_mass_kg);

}  // namespace rocketsim::scenarios
