// A JSON Schema (draft 2020-12) of scenario files or of campaign files, generated from the key
// declarations (schema.h): for editors' YAML language servers (`rocketsim schema`), and for
// checking files before they are loaded. It says what the declarations say (types, choices,
// ranges, required keys, one-of groups, keys that apply only with some choice, no other keys);
// the rules that compare values with each other (sizes that must match, sensor numbers up to
// the layout's count, staging sequences) stay with the loader (`rocketsim check`).
#pragma once

#include <nlohmann/json.hpp>

#include "scenarios/schema.h"

namespace rocketsim::scenarios {

// The schema of a scenario file (with `base:` every key is optional, as its base may give it;
// `null` removes a key and is allowed everywhere) or of a campaign file.
nlohmann::json JsonSchema(Document d);

}  // namespace rocketsim::scenarios
