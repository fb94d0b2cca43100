// `rocketsim schema [--campaign] [--out FILE]`: the JSON Schema of scenario files (or of
// campaign files), generated from the key declarations, for editors' YAML language servers.
#pragma once

#include <string>

namespace rocketsim::apps {

// Writes the schema to `out` (stdout when empty). Exit status: 0, or 1 when `out` cannot be
// written.
int Schema(bool campaign, const std::string& out);

}  // namespace rocketsim::apps
