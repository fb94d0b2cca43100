#include "apps/check_cmd.h"

#include <iostream>
#include <stdexcept>

#include "dynamics/truth_simulation.h"
#include "input/yaml_reader.h"
#include "montecarlo/campaign.h"
#include "montecarlo/campaign_draw.h"
#include "montecarlo/campaign_file.h"
#include "scenarios/key_reference.h"
#include "scenarios/warnings.h"

namespace rocketsim::apps {

namespace {
constexpr int kExitInput = 2;
}

void PrintWarnings(const flight::Scenario& s) {
  for (const auto& w : scenarios::ScenarioWarnings(s)) {
    std::cerr << "rocketsim: warning: " << s.source << ": key '" << w.key << "': " << w.message
              << "\n";
  }
}

int Check(const std::string& path_or_name, const std::vector<std::string>& sets, bool print) {
  try {
    if (montecarlo::IsCampaign(path_or_name)) {
      if (print)
        throw input::InputError(path_or_name, 0, "",
                                "--print prints a scenario; this is a campaign");
      const auto c = montecarlo::LoadCampaign(path_or_name, 0, sets);
      // A campaign often cuts its flights short on purpose: no burn-after-the-end warning.
      const auto run0 = montecarlo::CampaignRunScenario(c, 0);
      for (const auto& w : scenarios::ScenarioWarnings(run0)) {
        if (w.key.rfind("vehicle.stages", 0) == 0) continue;
        std::cerr << "rocketsim: warning: " << c.file << " (its scenario " << run0.source
                  << "): key '" << w.key << "': " << w.message << "\n";
      }
      std::cout << c.file << ": ok (campaign '" << c.name << "', " << c.runs << " runs of '"
                << c.scenario << "', " << c.configs.size() << " FDI configurations)\n";
      return 0;
    }
    const auto s = scenarios::LoadScenarioFile(path_or_name, sets);
    dynamics::TruthSimulation probe(s.truth);  // catches model-level inconsistencies
    PrintWarnings(s);
    if (print) {
      std::cout << "# " << s.source << " resolved (base: and --set applied, nulls removed)\n"
                << s.resolved_yaml;
    } else {
      std::cout << s.source << ": ok (scenario '" << s.name << "', " << s.duration_s << " s)\n";
    }
    return 0;
  } catch (const input::InputError& e) {
    std::cerr << "rocketsim: error: " << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "rocketsim: error: " << path_or_name << ": " << e.what() << "\n";
  } catch (const std::exception& e) {  // e.g. GeographicLib refusing an Earth or gravity model
    std::cerr << "rocketsim: error: " << path_or_name
              << ": the environment or vehicle cannot be built from these values: " << e.what()
              << "\n";
  }
  return kExitInput;
}

int List() {
  for (const auto& n : scenarios::EmbeddedScenarioNames()) std::cout << n << "\n";
  for (const auto& n : scenarios::EmbeddedCampaignNames()) std::cout << "campaigns/" << n << "\n";
  return 0;
}

int Reference() {
  try {
    std::cout << scenarios::ScenarioKeyReference();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "rocketsim: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace rocketsim::apps
