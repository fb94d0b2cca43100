// The scenario loaders' entry points: YAML text or files (or the shipped scenarios embedded
// in the binary) into the plain flight::Scenario struct, validated on the way (InputError,
// yaml_reader.h, names file, line, key and rule).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flight/scenario.h"
#include "input/yaml_reader.h"

namespace rocketsim::scenarios {

// Parses and validates a scenario. `file` names the source in messages; `overrides` are
// "key.path=value" assignments applied before validation. Throws InputError.
flight::Scenario LoadScenario(const std::string& text, const std::string& file,
                              const std::vector<std::string>& overrides = {});

// The scenario document after base: and the overrides, as canonical JSON (yaml_reader.h
// YamlToJson): what a campaign directory's identity records of its scenario.
nlohmann::json ResolvedScenarioDocument(const std::string& path_or_name,
                                        const std::vector<std::string>& overrides);

// Loads a scenario by path, or by the name of a shipped scenario (embedded in the binary,
// e.g. "ascent_nominal" or "ascent_nominal.yaml") when no such file exists.
flight::Scenario LoadScenarioFile(const std::string& path_or_name,
                                  const std::vector<std::string>& overrides = {});

// The same with the overrides as YAML nodes with their sources (yaml_reader.h Override): an
// error in a value one of them sets names the file, line and key where it was written (a
// campaign configuration's key, say); the forms above read theirs as --set assignments.
flight::Scenario LoadScenarioWithOverrides(const std::string& text, const std::string& file,
                                           const std::vector<input::Override>& overrides);
nlohmann::json ResolvedScenarioDocumentWithOverrides(const std::string& path_or_name,
                                                     const std::vector<input::Override>& overrides);
flight::Scenario LoadScenarioFileWithOverrides(const std::string& path_or_name,
                                               const std::vector<input::Override>& overrides);
// "key.path=value" assignments as overrides from --set (ParseOverride each).
std::vector<input::Override> ParseOverrides(const std::vector<std::string>& assignments);

// One fault as a scenario's imu.faults entry gives it (a YAML map: channel, sensor, type,
// onset_s, end_s and the magnitude key in its unit), for this IMU. `file` names the source in
// messages. Throws InputError.
sensors::FaultSpec LoadFault(const std::string& yaml_map, const sensors::ImuConfig& imu,
                             const std::string& file);

// Names of the shipped scenarios (scenarios/data/*.yaml, embedded at build time).
std::vector<std::string> EmbeddedScenarioNames();
// Names of the shipped campaigns (scenarios/campaigns/*.yaml, embedded as campaigns/<name>).
std::vector<std::string> EmbeddedCampaignNames();
// Text of a shipped scenario, or "" when there is none of that name.
std::string EmbeddedScenarioText(const std::string& name);

}  // namespace rocketsim::scenarios
