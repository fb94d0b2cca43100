// One campaign run flown: its rows of runs.csv.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "montecarlo/campaign.h"

namespace rocketsim::montecarlo {

// runs.csv header (without the newline) and the rows of one run (one per configuration,
// each ending with '\n'). A run whose flight fails still gives its rows (status failed).
// The header ends with four columns per sample window, none without windows, then the
// mission columns (campaign_mission.h), none without `mission`.
std::string CampaignRunsHeader(const Campaign& c);
std::string FlyCampaignRun(const Campaign& c, long index);

}  // namespace rocketsim::montecarlo
