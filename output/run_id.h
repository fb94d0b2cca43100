// The identity of one run: which scenario (its name and a hash of the resolved scenario
// document), which seed, which rocketsim, and when it started. summary.json carries it as
// "run", and every file the run writes starts with it as a comment line, so that files of
// different runs cannot be mistaken for one run's (`rocketsim plot` and `compare` refuse a
// directory whose files disagree).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace rocketsim::output {

// CRC-64/XZ (Boost.CRC) of the text, as 16 lower-case hex digits. An identity check against
// accidental mix-ups, not a cryptographic digest.
std::string Crc64Hex(const std::string& text);

struct RunId {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string version;        // "0.1.0" (rocketsim --version)
  std::string start_utc;      // ISO 8601, milliseconds, e.g. 2026-12-18T22:40:01.234Z
  std::string scenario_hash;  // Crc64Hex of the resolved scenario document (canonical JSON)
  std::string id;             // Crc64Hex of all of the above: the token files are matched on

  // Now, for the scenario named `scenario` whose resolved document is `resolved`.
  static RunId Start(const std::string& scenario, std::uint64_t seed, const std::string& resolved);
  // "rocketsim run_id=<id> scenario=<name> seed=<n> version=<v> start_utc=<t> scenario_hash=<h>"
  // (without the comment marker; CSV files write it after "# ").
  std::string Line() const;
  nlohmann::json Json() const;
};

}  // namespace rocketsim::output
