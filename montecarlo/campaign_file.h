// A campaign file: parsing and validation into a Campaign, and the identity a campaign
// directory keeps to refuse resuming a different campaign.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "montecarlo/campaign.h"

namespace rocketsim::montecarlo {

// Parses and validates a campaign (InputError naming file, line, key and rule). `runs`
// > 0 overrides the file's run count; `extra_set` are overrides applied to the campaign's
// scenario after its own `set:` (`rocketsim run --campaign ... --set`).
Campaign LoadCampaign(const std::string& path, long runs = 0,
                      const std::vector<std::string>& extra_set = {});
// The same from the campaign's text; `file` names it in errors and resolves its scenario.
Campaign ParseCampaign(const std::string& text, const std::string& file, long runs = 0,
                       const std::vector<std::string>& extra_set = {});
// Whether path_or_name is a campaign (a file with a top-level `configurations:` key, or the
// name of a shipped campaign that is not also a shipped scenario's).
bool IsCampaign(const std::string& path_or_name);
// (The shipped campaigns' names: EmbeddedCampaignNames(), scenario.h.)

// What makes a campaign directory's runs what they are: the campaign document without its
// run count (a campaign may be extended), the scenario it flies after base: and set:, and
// the program that flies it (`program`: its version string). Kept in campaign.json.
nlohmann::json CampaignIdentity(const Campaign& c, const std::string& program);

// The places where two identities differ, as "key: old -> new" (at most `max` of them).
// Values are compared as resolved, not as written: scalars that spell the same number
// (0.01, 1.0e-2) or boolean (true, yes), and `set:` overrides of one key with such values,
// are the same.
std::vector<std::string> IdentityDifferences(const nlohmann::json& was, const nlohmann::json& now,
                                             std::size_t max = 8);

}  // namespace rocketsim::montecarlo
