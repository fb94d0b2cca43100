// Likely mistakes in a valid scenario: things the loader accepts because they can be meant,
// but that a user rarely means. `rocketsim check` and `rocketsim run` print them to stderr
// ("rocketsim: warning: FILE: key 'K': ..."); they never stop a run.
#pragma once

#include <string>
#include <vector>

#include "scenarios/loader.h"

namespace rocketsim::scenarios {

struct Warning {
  std::string key;      // the key path the warning is about
  std::string message;  // what is likely wrong and what it does to the run
};

// At most one warning per cause:
// - a fault that starts at or after the end of the flight (it never acts), or ends before
//   it starts being sampled;
// - an FDI channel whose pfa (or explicit threshold), with its persistence rule, predicts more
//   than 0.1 false alarms per flight for the flight's sample count (each one can exclude a
//   healthy sensor);
// - a trajectory output interval so long that the flight has fewer than 10 rows (staging,
//   manoeuvres and faults fall between them);
// - a stage whose nominal burn (its propellant at its mass flow) ends after duration_s;
// - with guidance.orbit, a target inclination below the launch site's geocentric latitude
//   (no orbit of it passes over the site), and a guided stage whose ideal delta-v
//   ve ln(m0 / (m0 - m_prop)) (with the stages above it) is below the target's perigee speed
//   less an upper bound of the speed at its ignition (the lower stages' ideal delta-v plus
//   the Earth's rotation speed at the site): a shortfall even without losses.
std::vector<Warning> ScenarioWarnings(const flight::Scenario& s);

// Expected number of alarm decisions per flight on pure noise: n_samples times the
// probability that at least m of n chi-square(dof) samples exceed the threshold (samples
// taken as independent).
double ExpectedFalseAlarms(double threshold, int dof, int m, int n, double n_samples);

}  // namespace rocketsim::scenarios
