#include "output/run_id.h"

#include <boost/crc.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>

#ifndef ROCKETSIM_VERSION
#define ROCKETSIM_VERSION "unknown"
#endif

namespace rocketsim::output {

std::string Crc64Hex(const std::string& text) {
  boost::crc_optimal<64, 0x42F0E1EBA9EA3693ULL, ~0ULL, ~0ULL, true, true> crc;
  crc.process_bytes(text.data(), text.size());
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(crc.checksum()));
  return buf;
}

RunId RunId::Start(const std::string& scenario, std::uint64_t seed, const std::string& resolved) {
  RunId r;
  r.scenario = scenario;
  r.seed = seed;
  r.version = ROCKETSIM_VERSION;
  const auto now = std::chrono::system_clock::now();
  const std::time_t secs = std::chrono::system_clock::to_time_t(now);
  const long ms = static_cast<long>(
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
  std::tm utc{};
  gmtime_r(&secs, &utc);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03ldZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, ms);
  r.start_utc = buf;
  r.scenario_hash = Crc64Hex(resolved);
  r.id = Crc64Hex(r.scenario + '\n' + std::to_string(r.seed) + '\n' + r.version + '\n' +
                  r.start_utc + '\n' + r.scenario_hash);
  return r;
}

std::string RunId::Line() const {
  return "rocketsim run_id=" + id + " scenario=" + scenario + " seed=" + std::to_string(seed) +
         " version=" + version + " start_utc=" + start_utc + " scenario_hash=" + scenario_hash;
}

nlohmann::json RunId::Json() const {
  return {{"id", id},           {"scenario", scenario},   {"seed", seed},
          {"version", version}, {"start_utc", start_utc}, {"scenario_hash", scenario_hash}};
}

}  // namespace rocketsim::output
