// `rocketsim check` (validate a scenario or a campaign, warn on likely mistakes, --print the
// resolved scenario), `rocketsim list` and `rocketsim reference`.
#pragma once

#include <string>
#include <vector>

#include "scenarios/loader.h"

namespace rocketsim::apps {

// "rocketsim: warning: FILE: key 'K': message" on stderr for each of the scenario's warnings.
void PrintWarnings(const flight::Scenario& s);

// Exit status: 0 valid (warnings do not change it), 2 invalid.
int Check(const std::string& path_or_name, const std::vector<std::string>& sets, bool print);

// The shipped scenarios, then the shipped campaigns (as campaigns/<name>), one a line.
int List();

// The scenario key reference (docs/scenario_reference.md) on stdout.
int Reference();

}  // namespace rocketsim::apps
