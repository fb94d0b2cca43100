// Shared by the loader tests: load a scenario text that must be rejected.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenarios/loader.h"
#include "scenarios/yaml_reader.h"

namespace rocketsim::scenarios::test {

// Loads and expects an InputError; returns it (a default error when none was thrown, after
// recording the test failure).
inline InputError RejectScenario(const std::string& text, const std::string& file,
                                 const std::vector<std::string>& overrides = {}) {
  try {
    const flight::Scenario s = LoadScenario(text, file, overrides);
    ADD_FAILURE() << "accepted (scenario '" << s.name << "')";
  } catch (const InputError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw something other than InputError: " << e.what();
  }
  return InputError("<none>", -1, "<none>", "<none>");
}

}  // namespace rocketsim::scenarios::test
