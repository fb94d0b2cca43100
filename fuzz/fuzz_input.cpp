// Fuzz target for everything a user's text reaches before a flight: the scenario loader
// (with base: resolution and validation), --set overrides, and the campaign loader.
//
// Input layout: the first byte picks the target (0: scenario, 1: scenario plus overrides,
// 2: campaign); for 1 the text after the first NUL byte holds one --set assignment per
// line. A rejection must be an InputError (exit 2 with file, line, key and rule); any other
// exception, a crash, a sanitizer report, a hang or a memory blow-up is a finding. A
// scenario that loads is also built into the truth model, as `rocketsim check` does
// (exceptions from that are exit 2 too).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dynamics/truth_simulation.h"
#include "input/yaml_reader.h"
#include "montecarlo/campaign.h"
#include "montecarlo/campaign_file.h"
#include "scenarios/loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using rocketsim::input::InputError;
  if (size == 0) return 0;
  const int mode = data[0] % 3;
  std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::vector<std::string> sets;
  if (mode == 1) {
    const auto nul = text.find('\0');
    if (nul != std::string::npos) {
      std::string rest = text.substr(nul + 1);
      text.resize(nul);
      std::size_t start = 0;
      while (start <= rest.size()) {
        const auto end = rest.find('\n', start);
        const std::string line =
            rest.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (!line.empty()) sets.push_back(line);
        if (end == std::string::npos) break;
        start = end + 1;
      }
    }
  }
  try {
    if (mode == 2) {
      (void)rocketsim::montecarlo::ParseCampaign(text, "fuzz_campaign.yaml");
    } else {
      const rocketsim::flight::Scenario s =
          rocketsim::scenarios::LoadScenario(text, "fuzz.yaml", sets);
      try {
        rocketsim::dynamics::TruthSimulation probe(s.truth);
      } catch (const std::exception&) {  // NOLINT(bugprone-empty-catch): exit 2 in `check`
      }
    }
  } catch (const InputError&) {             // NOLINT(bugprone-empty-catch): the expected rejection
  } catch (const std::invalid_argument&) {  // NOLINT(bugprone-empty-catch): exit 2 as well
  }
  return 0;
}
