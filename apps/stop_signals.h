// SIGINT and SIGTERM as a request to stop: the first one sets a flag that runs check at
// every tick (and campaigns before every new flight), so that they end cleanly with whole
// rows and summaries; a second one ends the process at once (default action).
#pragma once

#include <atomic>

namespace rocketsim::apps {

// Installs the handlers (idempotent).
void InstallStopHandlers();

// Set by the first SIGINT or SIGTERM.
const std::atomic<bool>& StopRequested();

// The signal that set it (0: none); the exit status is 128 + this.
int StopSignal();

}  // namespace rocketsim::apps
