#include "apps/python_scripts.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "apps/montecarlo_cmd.h"

extern const char* const kPlotScript;            // plots/plot_run.py, embedded at build time
extern const char* const kCompareScript;         // plots/compare_runs.py, embedded at build time
extern const char* const kMonteCarloPlotScript;  // plots/plot_montecarlo.py, embedded
// The modules the scripts import (plots/<name>.py), embedded at build time.
extern const char* const kPlotCommonModule;
extern const char* const kPlotRunHelpersModule;
extern const char* const kPlotRunTrajectoryModule;
extern const char* const kPlotRunFdiModule;
extern const char* const kPlotRunZoomModule;

namespace rocketsim::apps {

namespace {
std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The helper modules the embedded scripts import, in dependency order: (module name, text).
struct EmbeddedModule {
  const char* name;
  const char* const* text;
};
constexpr EmbeddedModule kModules[] = {{"plot_common", &kPlotCommonModule},
                                       {"plot_run_helpers", &kPlotRunHelpersModule},
                                       {"plot_run_trajectory", &kPlotRunTrajectoryModule},
                                       {"plot_run_fdi", &kPlotRunFdiModule},
                                       {"plot_run_zoom", &kPlotRunZoomModule}};

// s as a Python bytes literal (printable ASCII kept, every other byte as \xHH).
std::string BytesLiteral(const char* s) {
  std::string out = "b\"";
  for (const char* c = s; *c != '\0'; ++c) {
    const auto byte = static_cast<unsigned char>(*c);
    if (byte >= 0x20 && byte < 0x7f && byte != '\\' && byte != '"') {
      out += *c;
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", byte);
      out += hex;
    }
  }
  return out + "\"";
}

// Feeds an embedded script to python3 on stdin. A first line creates each embedded helper
// module from its text (types.ModuleType, registered in sys.modules), so that the script's
// `import plot_common` works from any directory without the plots/ files; then the script.
void WriteScript(FILE* p, const char* script) {
  std::string prelude = "import sys as _rs_sys, types as _rs_types";
  for (const auto& m : kModules) {
    const std::string name = m.name;
    prelude += "; _rs_m = _rs_types.ModuleType('" + name + "'); _rs_sys.modules['" + name +
               "'] = _rs_m; exec(compile(" + BytesLiteral(*m.text) +
               ".decode('utf-8'), '<embedded plots/" + name + ".py>', 'exec'), _rs_m.__dict__)";
  }
  prelude += "; del _rs_sys, _rs_types, _rs_m\n";
  std::fputs(prelude.c_str(), p);
  std::fputs(script, p);
}
}  // namespace

std::string PythonInterpreter() {
  const char* env = std::getenv("ROCKETSIM_PYTHON");
  return env != nullptr && *env != '\0' ? env : "/usr/bin/python3";
}

// A run directory of `rocketsim montecarlo` (it has runs.csv) gets the campaign plots.
int Plot(const std::string& run_dir, const std::string& out) {
  const bool campaign =
      std::filesystem::is_regular_file(std::filesystem::path(run_dir) / "runs.csv");
  const std::string python = PythonInterpreter();
  if (access(python.c_str(), X_OK) != 0) {
    std::cerr << "rocketsim plot: " << python
              << " not found: apt-get install python3 python3-matplotlib (or set ROCKETSIM_PYTHON "
                 "to a python3 with matplotlib)\n";
    return 2;
  }
  // A campaign's table is the one `rocketsim montecarlo` printed (from summary.json); the
  // script's output (the PNGs written) follows after a blank line.
  if (campaign && PrintCampaignTable(run_dir)) std::cout << "\n" << std::flush;
  std::string cmd = Quote(python) + " - " + Quote(run_dir);
  if (!out.empty()) cmd += " --out " + Quote(out);
  FILE* p = popen(cmd.c_str(), "w");
  if (p == nullptr) {
    std::cerr << "rocketsim plot: cannot start " << python << "\n";
    return 2;
  }
  WriteScript(p, campaign ? kMonteCarloPlotScript : kPlotScript);
  const int status = pclose(p);
  if (status == -1 || !WIFEXITED(status)) return 2;
  return WEXITSTATUS(status);
}

// `rocketsim compare`: checks the run directories, then runs the embedded compare script
// with PythonInterpreter() (as Plot does). Returns the exit status.
int Compare(const std::vector<std::string>& run_dirs, const std::string& out, bool raw,
            const CLI::Option* tmin_opt, double tmin, const CLI::Option* tmax_opt, double tmax) {
  namespace fs = std::filesystem;
  for (const auto& d : run_dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) {
      std::cerr << "rocketsim compare: run directory not found: " << d << "\n";
      return 2;
    }
    if (!fs::is_regular_file(fs::path(d) / "summary.json", ec)) {
      std::cerr << "rocketsim compare: no summary.json in " << d
                << " (not a rocketsim run directory?)\n";
      return 2;
    }
  }
  const std::string python = PythonInterpreter();
  if (access(python.c_str(), X_OK) != 0) {
    std::cerr << "rocketsim compare: " << python
              << " not found: apt-get install python3 python3-matplotlib (or set ROCKETSIM_PYTHON "
                 "to a python3 with matplotlib)\n";
    return 2;
  }
  auto number = [](double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  std::string cmd = Quote(python) + " -";
  if (!out.empty()) cmd += " --out " + Quote(out);
  if (raw) cmd += " --raw";
  if (tmin_opt->count() > 0) cmd += " --tmin " + number(tmin);
  if (tmax_opt->count() > 0) cmd += " --tmax " + number(tmax);
  cmd += " --";  // run directories may start with '-'
  for (const auto& d : run_dirs) cmd += " " + Quote(d);
  FILE* p = popen(cmd.c_str(), "w");
  if (p == nullptr) {
    std::cerr << "rocketsim compare: cannot start " << python << "\n";
    return 2;
  }
  WriteScript(p, kCompareScript);
  const int status = pclose(p);
  if (status == -1 || !WIFEXITED(status)) return 2;
  return WEXITSTATUS(status);
}

}  // namespace rocketsim::apps
