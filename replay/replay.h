// An FDI replay: the FDI of one or both channels (parity, raw and compensated GLT,
// isolation, reconfiguration; the compensation's regressor from least squares) run on
// recorded samples instead of inside a flight. Each sample goes through the same channel
// and monitor code as in a flight (flight::FdiMonitor), so a flight's imu.csv replayed
// with its own scenario gives that flight's fdi_<channel>.csv rows and FDI events exactly.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "output/run_id.h"
#include "replay/config.h"
#include "replay/data.h"

namespace rocketsim::replay {

struct ReplayOptions {
  bool write_files = true;  // false: nothing on disk, the summary is ReplayResult::summary
  std::string out_dir;      // created if needed; rocketsim's files of an earlier run removed
};

struct ReplayResult {
  bool ok = true;
  std::string reason;  // when !ok (the compensation filter lost positivity, ...)
  output::RunId run_id;
  nlohmann::json summary;  // what summary.json holds (docs/outputs.md "fdi replay")
  std::vector<std::string> removed_files;
};

// Writes fdi_<channel>.csv (when config.fdi_csv), events.csv and summary.json into
// options.out_dir. A failure inside the FDI keeps the rows written so far and marks the
// summary "failed". Throws output::OutputError when the directory cannot be written.
ReplayResult RunReplay(const ReplayConfig& config, const ReplayData& data,
                       const ReplayOptions& options);

}  // namespace rocketsim::replay
