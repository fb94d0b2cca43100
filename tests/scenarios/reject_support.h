// Shared by the loader tests: load a scenario text that must be rejected.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "input/yaml_reader.h"
#include "scenarios/loader.h"

namespace rocketsim::scenarios::test {

// Loads and expects an InputError; returns it (a default error when none was thrown, after
// recording the test failure).
inline input::InputError RejectScenario(const std::string& text, const std::string& file,
                                        const std::vector<std::string>& overrides = {}) {
  try {
    const flight::Scenario s = LoadScenario(text, file, overrides);
    ADD_FAILURE() << "accepted (scenario '" << s.name << "')";
  } catch (const input::InputError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw something other than InputError: " << e.what();
  }
  return input::InputError("<none>", -1, "<none>", "<none>");
}

}  // namespace rocketsim::scenarios::test
