// Readers of a scenario's guidance and autopilot sections: the attitude programme, the
// closed-loop orbit guidance (completed from the vehicle and the environment once both are
// read) and the autopilot gains.
#pragma once

#include <utility>

#include "gnc/autopilot.h"
#include "gnc/guidance.h"
#include "input/yaml_reader.h"
#include "scenarios/loader.h"

namespace rocketsim::scenarios {

// The guidance section. orbit_ae: guidance.orbit's semi-major axis and eccentricity when the
// target is given so (first 0 otherwise), for CompleteOrbitGuidance.
gnc::GuidanceParams ReadGuidance(const input::Node& n, std::pair<double, double>* orbit_ae);

// Completes guidance.orbit from the vehicle (the guided stage's exhaust velocity and
// tail-off) and the environment (GM, the equatorial radius the altitudes are measured from).
void CompleteOrbitGuidance(const input::Node& root, const std::pair<double, double>& orbit_ae,
                           flight::Scenario* s);

// The autopilot section.
gnc::AutopilotParams ReadAutopilot(const input::Node& n);

}  // namespace rocketsim::scenarios
