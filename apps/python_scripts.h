// `rocketsim plot` and `rocketsim compare`: the embedded plot scripts (plots/*.py),
// run with PythonInterpreter().
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace rocketsim::apps {

// $ROCKETSIM_PYTHON when set, else Debian's /usr/bin/python3 (the python3 first on PATH may
// be another installation that cannot see Debian's python3-matplotlib).
std::string PythonInterpreter();

// Plots a run directory (or, when it holds runs.csv, a campaign directory) into out
// (default RUN_DIR/plots). Returns the script's exit status.
int Plot(const std::string& run_dir, const std::string& out);

// Overlays FD*(t) of several runs; returns the exit status.
int Compare(const std::vector<std::string>& run_dirs, const std::string& out, bool raw,
            const CLI::Option* tmin_opt, double tmin, const CLI::Option* tmax_opt, double tmax);

}  // namespace rocketsim::apps
