#include "apps/schema_cmd.h"

#include <fstream>
#include <iostream>

#include "scenarios/schema_json.h"

namespace rocketsim::apps {

int Schema(bool campaign, const std::string& out) {
  const nlohmann::json schema = scenarios::JsonSchema(campaign ? scenarios::Document::Campaign
                                                               : scenarios::Document::Scenario);
  const std::string text = schema.dump(2) + "\n";
  if (out.empty()) {
    std::cout << text;
    return 0;
  }
  std::ofstream f(out);
  f << text;
  if (!f.flush()) {
    std::cerr << "rocketsim: error: cannot write " << out << "\n";
    return 1;
  }
  return 0;
}

}  // namespace rocketsim::apps
