#include "apps/montecarlo_cmd.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "apps/stop_signals.h"
#include "input/yaml_reader.h"
#include "montecarlo/campaign.h"
#include "montecarlo/campaign_calibration.h"
#include "montecarlo/campaign_file.h"
#include "montecarlo/campaign_report.h"
#include "montecarlo/campaign_run.h"
#include "montecarlo/campaign_summary.h"
#include "montecarlo/executor.h"
#include "montecarlo/mpi_runner.h"
#include "montecarlo/runs_file.h"
#include "output/writers.h"

namespace rocketsim::apps {

namespace {

std::string Duration(double s) {
  char b[32];
  if (!(s >= 0.0) || s > 1e7) return "?";
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  else if (t >= 60)
    std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%lds", t);
  return b;
}

// Progress on stderr: a bar redrawn in place on a terminal, plain lines (every 5 %) when not.
class Progress {
 public:
  Progress(long total, long already, const char* unit = "runs")
      : unit_(unit),
        total_(total),
        done_(already),
        start_done_(already),
        tty_(isatty(fileno(stderr)) != 0),
        t0_(std::chrono::steady_clock::now()) {}
  void Tick() {
    ++done_;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double rate = el > 0 ? static_cast<double>(done_ - start_done_) / el : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : -1.0;
    if (tty_) {
      const int w = 30, fill = static_cast<int>(w * done_ / std::max(1L, total_));
      std::fprintf(stderr, "\r  [%.*s%*s] %ld/%ld %s  %.2f %s/s  ETA %s   ", fill,
                   "##############################", w - fill, "", done_, total_, unit_, rate,
                   unit_, Duration(eta).c_str());
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else {
      const long step = std::max(1L, total_ / 20);
      if (done_ % step == 0 || done_ == total_) {
        std::fprintf(stderr, "  %ld/%ld %s, %.2f %s/s, ETA %s\n", done_, total_, unit_, rate, unit_,
                     Duration(eta).c_str());
      }
    }
  }

 private:
  const char* unit_;
  long total_, done_, start_done_;
  bool tty_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace

namespace {

// Whether the directory may take this campaign's runs: a new directory, or one (--resume)
// whose campaign.json says it holds this campaign. Returns the exit status (0: yes).
int CheckIdentity(const MonteCarloOptions& o, const std::string& dir, bool have_runs,
                  const nlohmann::json& identity, std::string* error) {
  const std::filesystem::path runs_csv = std::filesystem::path(dir) / "runs.csv";
  if (!o.resume && have_runs) {
    *error = runs_csv.string() +
             " exists: finish it with --resume, or choose another --out (nothing was changed)";
    return 2;
  }
  if (!have_runs) return 0;
  std::ifstream in(std::filesystem::path(dir) / "campaign.json");
  nlohmann::json was;
  try {
    if (in) in >> was;
  } catch (const nlohmann::json::exception&) {
    was = nullptr;
  }
  if (was.is_null()) {
    *error = dir +
             " has runs.csv but no readable campaign.json (made by an older rocketsim, or not a "
             "campaign directory): cannot tell which campaign it holds, so it is not resumed "
             "(nothing was changed)";
    return 2;
  }
  if (const auto diffs = montecarlo::IdentityDifferences(was, identity); !diffs.empty()) {
    *error = dir +
             " holds another campaign, or this one with other settings, so it is not resumed "
             "(nothing was changed); it differs at:";
    for (const auto& d : diffs) *error += "\n  " + d;
    return 2;
  }
  return 0;
}

// Rank 0's preparation of the output directory: its identity checked or written, runs.csv
// made or resumed; the runs still to fly (as text, for the other ranks) and how many are done.
// Returns the exit status (0: fly).
int PrepareDirectory(const MonteCarloOptions& o, const montecarlo::Campaign& c,
                     const std::string& dir, std::string* error, std::string* todo_text,
                     long* already) {
  namespace fs = std::filesystem;
  const fs::path runs_csv = fs::path(dir) / "runs.csv";
  std::error_code ec;
  // The directory's identity: what the campaign and its scenario say, and the program.
  nlohmann::json identity;
  try {
    identity =
        montecarlo::CampaignIdentity(c, "rocketsim " ROCKETSIM_VERSION " (" ROCKETSIM_SUNDIALS ")");
  } catch (const std::exception& e) {
    *error = e.what();
    return 2;
  }
  const bool have_runs = fs::exists(runs_csv, ec);
  if (const int st = CheckIdentity(o, dir, have_runs, identity, error); st != 0) return st;
  std::set<long> done;
  try {
    output::CreateDirectories(dir);
    if (!have_runs) output::WriteJsonFile((fs::path(dir) / "campaign.json").string(), identity);
    done = montecarlo::PrepareRunsFile(runs_csv, montecarlo::CampaignRunsHeader(c),
                                       static_cast<int>(c.configs.size()));
  } catch (const std::exception& e) {
    *error = e.what();
    return o.resume ? 2 : 3;
  }
  if (!done.empty() && *done.rbegin() >= c.runs) {
    *error = dir + " already holds runs up to index " + std::to_string(*done.rbegin()) + "; " +
             std::to_string(c.runs) +
             " runs would leave some of them out of the summary (give --runs " +
             std::to_string(*done.rbegin() + 1) + " or more; nothing was changed)";
    return 2;
  }
  for (long i = 0; i < c.runs; ++i) {
    if (done.count(i))
      ++*already;
    else
      *todo_text += std::to_string(i) + " ";
  }
  return 0;
}

// Rank 0, after the flights: summary.json and the table from runs.csv. Returns the exit
// status (128 + signal when interrupted, 3 when flights failed).
int Summarize(const montecarlo::Campaign& c, const std::string& dir,
              const montecarlo::Calibration* cal) {
  const std::filesystem::path runs_csv = std::filesystem::path(dir) / "runs.csv";
  try {
    const montecarlo::CampaignReport report =
        montecarlo::SummarizeCampaign(c, runs_csv.string(), cal);
    output::WriteJsonFile((std::filesystem::path(dir) / "summary.json").string(),
                          montecarlo::ReportJson(report));
    std::cout << montecarlo::CampaignTable(report);
    std::cout << "outputs in " << dir << " (runs.csv, summary.json)\n";
    if (StopRequested().load()) {
      std::cerr << "rocketsim: interrupted after " << report.runs_completed << " of " << c.runs
                << " runs (runs.csv is whole; --resume continues)\n";
      return 128 + StopSignal();
    }
    // Runs whose flight failed are kept (status column) but count in no rate: a campaign
    // with any of them did not measure what it was asked to.
    const long failed =
        report.configurations.empty() ? 0 : report.configurations.front().failed_runs;
    if (failed > 0) {
      std::cerr << "rocketsim: " << failed << " of " << report.runs_completed
                << " flights failed (status in runs.csv); their rates are left out\n";
      return 3;
    }
  } catch (const std::exception& e) {
    std::cerr << "rocketsim: error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}

std::vector<long> Indices(const std::string& text) {
  std::vector<long> out;
  std::istringstream in(text);
  for (long i; in >> i;) out.push_back(i);
  return out;
}

// Flies `todo` over the ranks (work(i) gives index i's rows) and rank 0 appends the rows to
// `path` as each finishes. Returns the exit status (0, or 3 when a flight or the file failed).
int FlyIndices(const MonteCarloOptions& o, const montecarlo::MpiContext& mpi,
               const std::vector<long>& todo, const std::function<std::string(long)>& work,
               const std::filesystem::path& path, long total, long already, const char* unit) {
  const bool root = mpi.IsRoot();
  std::ofstream out;
  std::unique_ptr<Progress> progress;
  std::string error;
  if (root) {
    out.open(path, std::ios::app | std::ios::binary);
    if (!out) error = "cannot append to " + path.string();
    progress = std::make_unique<Progress>(total, already, unit);
  }
  if (montecarlo::BroadcastInt(mpi, error.empty() ? 0 : 3) != 0) {
    if (root) std::cerr << "rocketsim: error: " << error << "\n";
    return 3;
  }
  // SIGINT / SIGTERM: no new flight starts, the ones in flight finish and are written, and
  // --resume continues.
  InstallStopHandlers();
  try {
    montecarlo::RunIndicesDistributed(
        mpi, todo, o.jobs, work,
        [&](long, const std::string& rows) {
          out << rows;
          out.flush();
          if (!out) throw std::runtime_error("cannot write " + path.string());
          progress->Tick();
        },
        &StopRequested());
  } catch (const std::exception& e) {
    if (root) {
      out.close();
      std::cerr << "rocketsim: campaign failed: " << e.what() << " (finished " << unit
                << " kept in " << path.string() << "; --resume continues)\n";
    }
    return 3;
  }
  return 0;
}

// The calibration flights (calibration.csv, resumed as runs.csv is), then the thresholds they
// give, on every rank. Returns the exit status (0: fly the runs).
int Calibrate(const MonteCarloOptions& o, const montecarlo::MpiContext& mpi,
              montecarlo::Campaign* c, const std::string& dir, montecarlo::Calibration* cal) {
  const bool root = mpi.IsRoot();
  const std::filesystem::path csv = std::filesystem::path(dir) / "calibration.csv";
  std::string error, todo_text;
  long already = 0;
  if (root) {
    try {
      const std::set<long> done =
          montecarlo::PrepareRunsFile(csv, montecarlo::CalibrationHeader(*c), 1);
      for (long i = 0; i < c->calibration.runs; ++i) {
        if (done.count(i))
          ++already;
        else
          todo_text += std::to_string(i) + " ";
      }
      std::fprintf(stderr, "%s: calibration: %ld fault-free flights (%ld already done)\n",
                   c->name.c_str(), c->calibration.runs, already);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  if (montecarlo::BroadcastInt(mpi, error.empty() ? 0 : 3) != 0) {
    if (root) std::cerr << "rocketsim: error: " << error << "\n";
    return 3;
  }
  const auto fly = [c](long i) { return montecarlo::FlyCalibrationRun(*c, i); };
  if (const int st = FlyIndices(o, mpi, Indices(montecarlo::BroadcastString(mpi, todo_text)), fly,
                                csv, c->calibration.runs, already, "flights");
      st != 0)
    return st;
  const int stopped = montecarlo::BroadcastInt(mpi, StopRequested().load() ? 1 : 0);
  if (stopped != 0) {
    if (root) {
      std::cerr << "rocketsim: interrupted during the calibration flights (" << csv.string()
                << " is whole; --resume continues)\n";
    }
    return 128 + (root ? StopSignal() : 15);
  }
  std::string text;
  if (root) {
    try {
      text = montecarlo::CalibrationJson(montecarlo::CalibrateThresholds(*c, csv.string())).dump();
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  if (montecarlo::BroadcastInt(mpi, error.empty() ? 0 : 3) != 0) {
    if (root) std::cerr << "rocketsim: error: " << error << "\n";
    return 3;
  }
  *cal = montecarlo::CalibrationFromJson(
      nlohmann::json::parse(montecarlo::BroadcastString(mpi, text)));
  montecarlo::ApplyCalibration(*cal, c);
  return 0;
}

// The whole command on one rank; MPI (when launched under mpirun) splits the runs and rank 0
// alone reads and writes files and prints.
int RunOnRanks(const MonteCarloOptions& o, const montecarlo::MpiContext& mpi) {
  const bool root = mpi.IsRoot();
  montecarlo::Campaign c;
  std::string error;
  try {
    c = montecarlo::LoadCampaign(o.campaign, o.runs);
  } catch (const input::InputError& e) {
    error = e.what();
  } catch (const std::invalid_argument& e) {
    error = o.campaign + ": " + e.what();
  }
  if (montecarlo::BroadcastInt(mpi, error.empty() ? 0 : 2) != 0) {
    if (root) std::cerr << "rocketsim: error: " << error << "\n";
    return 2;
  }
  const std::string dir = o.out_dir.empty() ? "runs/" + c.name : o.out_dir;
  // Rank 0 prepares the output (resume: the runs already done) and tells the others what to do.
  std::string todo_text;
  long already = 0;
  int status = root ? PrepareDirectory(o, c, dir, &error, &todo_text, &already) : 0;
  status = montecarlo::BroadcastInt(mpi, status);
  if (status != 0) {
    if (root) std::cerr << "rocketsim: error: " << error << "\n";
    return status;
  }
  todo_text = montecarlo::BroadcastString(mpi, todo_text);
  montecarlo::Calibration cal;
  if (c.Calibrates()) {
    if (const int st = Calibrate(o, mpi, &c, dir, &cal); st != 0) return st;
  }
  if (root) {
    std::fprintf(stderr, "%s: %ld runs x %zu configurations (%ld already done), %d rank(s), %s\n",
                 c.name.c_str(), c.runs, c.configs.size(), already, mpi.size, dir.c_str());
  }
  const auto fly = [&c](long i) { return montecarlo::FlyCampaignRun(c, i); };
  const std::filesystem::path runs_csv = std::filesystem::path(dir) / "runs.csv";
  if (const int st = FlyIndices(o, mpi, Indices(todo_text), fly, runs_csv, c.runs, already, "runs");
      st != 0)
    return st;
  if (!root) return 0;
  return Summarize(c, dir, c.Calibrates() ? &cal : nullptr);
}

}  // namespace

bool PrintCampaignTable(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "summary.json").string();
  try {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read it");
    const nlohmann::json summary = nlohmann::json::parse(in);
    std::cout << montecarlo::CampaignTable(montecarlo::ReportFromJson(summary)) << std::flush;
    return true;
  } catch (const std::exception& e) {
    std::cerr << "rocketsim: no campaign table: " << path << ": " << e.what()
              << " (`rocketsim montecarlo --resume --out " << dir << "` writes it)\n";
    return false;
  }
}

int RunMonteCarlo(const MonteCarloOptions& o) {
  const montecarlo::MpiContext mpi = montecarlo::MpiInit(o.argc, o.argv);
  const int status = RunOnRanks(o, mpi);
  montecarlo::MpiFinalize(mpi);
  return status;
}

}  // namespace rocketsim::apps
