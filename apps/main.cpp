// rocketsim command line (rocketsim --help, rocketsim COMMAND --help; README.md):
//   run [SCENARIO] [--out DIR] [--seed N] [--set key.path=value ...] [--outputs LIST] [--quiet]
//   run --campaign CAMPAIGN --index I [--config NAME] [--calibration CSV] [--set ...] [--out DIR]
//   check SCENARIO|CAMPAIGN [--set ...] [--print]
//   list | reference | schema [--campaign] [--out FILE]
//   plot RUN_DIR [--out DIR]
//   compare RUN_DIR... [--out DIR] [--raw] [--tmin T] [--tmax T]
//   montecarlo CAMPAIGN [--runs N] [--jobs J] [--out DIR] [--resume]
//   fdi design --noise-sigma S [--axes A] [--pfa P] [--pd D] ...
//   fdi replay DATA.csv --config CONFIG [--set ...] [--out DIR]
// Exit status: 0 ok, 2 bad input (nothing written), 3 runtime failure (outputs kept,
// summary.json marked failed).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "apps/check_cmd.h"
#include "apps/fdi_cmd.h"
#include "apps/montecarlo_cmd.h"
#include "apps/python_scripts.h"
#include "apps/schema_cmd.h"
#include "apps/stop_signals.h"
#include "flight/runner.h"
#include "input/yaml_reader.h"
#include "montecarlo/campaign.h"
#include "montecarlo/campaign_calibration.h"
#include "montecarlo/campaign_draw.h"
#include "montecarlo/campaign_file.h"
#include "output/writers.h"
#include "scenarios/loader.h"

namespace {

// `run --campaign`: the thresholds of `calibration_csv` (a campaign directory's), or a note
// that a calibrating campaign's run is flown at its file's thresholds.
void CalibrateRun(const std::string& calibration_csv, rocketsim::montecarlo::Campaign* c) {
  if (calibration_csv.empty()) {
    if (c->Calibrates()) {
      std::cerr << "rocketsim: note: campaign " << c->name
                << " calibrates its thresholds; this run flies its file's (give --calibration "
                   "DIR/calibration.csv of the campaign's output for the calibrated ones)\n";
    }
    return;
  }
  if (!c->Calibrates())
    throw rocketsim::input::InputError("--calibration", 0, "calibration",
                                       "campaign " + c->name + " calibrates no threshold");
  try {
    rocketsim::montecarlo::ApplyCalibration(
        rocketsim::montecarlo::CalibrateThresholds(*c, calibration_csv), c);
  } catch (const std::runtime_error& e) {
    throw rocketsim::input::InputError("--calibration", 0, "calibration", e.what());
  }
}

constexpr const char* kDefaultScenario = "paper_accel_step";
constexpr int kExitInput = 2;
constexpr int kExitRuntime = 3;

rocketsim::flight::Scenario Load(const std::string& path, const std::vector<std::string>& sets,
                                 long long seed) {
  auto s = rocketsim::scenarios::LoadScenarioFile(path, sets);
  if (seed >= 0) s.seed = static_cast<std::uint64_t>(seed);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "rocketsim: 6-DOF launch-vehicle simulation for redundant-IMU fault detection "
      "and isolation"};
  app.set_version_flag(
      "--version", std::string("rocketsim ") + ROCKETSIM_VERSION + " (" + ROCKETSIM_SUNDIALS + ")");
  app.require_subcommand(1);

  std::string scenario = kDefaultScenario;
  std::string out_dir;
  long long seed = -1;
  std::vector<std::string> sets;
  auto* run = app.add_subcommand("run", "Fly a scenario and write its outputs");
  run->add_option("scenario", scenario,
                  "Scenario file, or the name of a shipped scenario (default: paper_accel_step)");
  run->add_option("--out", out_dir, "Output directory (default: runs/<scenario name>/)");
  bool quiet = false;
  run->add_flag("--quiet", quiet, "Print only the one-line result, not the run digest");
  std::vector<std::string> outputs;
  run->add_option("--outputs", outputs,
                  "Files to write besides summary.json, comma-separated: trajectory, events, kml, "
                  "navigation, imu, fdi "
                  "(sets output.files; default: the scenario's)")
      ->delimiter(',');
  run->add_option("--seed", seed, "Random seed (overrides the scenario's)")
      ->check(CLI::Range(0LL, 2000000000LL));
  run->add_option("--set", sets, "Override a scenario key: key.path=value (repeatable)")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  std::string run_campaign;
  long run_index = -1;
  auto* campaign_opt =
      run->add_option("--campaign", run_campaign,
                      "Fly run --index of a Monte Carlo campaign alone (its flying configuration, "
                      "with all its files; --set applies to the campaign's scenario)");
  run->add_option("--index", run_index, "Run index within --campaign")
      ->needs(campaign_opt)
      ->check(CLI::NonNegativeNumber);
  std::string run_config;
  run->add_option("--config", run_config,
                  "With --campaign: the configuration to fly (default: the campaign's fly:, with "
                  "fly: each the first)")
      ->needs(campaign_opt);
  std::string run_calibration;
  run->add_option("--calibration", run_calibration,
                  "With --campaign: fly at the thresholds calibrated in this calibration.csv "
                  "(of the campaign's output directory), as the campaign's run did")
      ->needs(campaign_opt);

  std::string check_scenario;
  auto* check = app.add_subcommand(
      "check",
      "Validate a scenario or a campaign without running it; warn (stderr) on likely mistakes");
  check
      ->add_option("scenario", check_scenario,
                   "Scenario or campaign file, or a shipped name (rocketsim list)")
      ->required();
  check->add_option("--set", sets, "Override a scenario key: key.path=value (repeatable)")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  bool check_print = false;
  check->add_flag("--print", check_print,
                  "Print the resolved scenario (base: and --set applied) as YAML");

  auto* list = app.add_subcommand("list", "List the shipped scenarios and campaigns");
  auto* reference = app.add_subcommand(
      "reference",
      "Print the scenario key reference (every key, type, unit, default, rule) as Markdown");
  auto* schema = app.add_subcommand(
      "schema",
      "Print the JSON Schema of scenario files (--campaign: of campaign files) for editors");
  bool schema_campaign = false;
  std::string schema_out;
  schema->add_flag("--campaign", schema_campaign, "The schema of campaign files");
  schema->add_option("--out", schema_out, "Write it to this file (default: stdout)");

  std::string plot_dir, plot_out;
  auto* plot = app.add_subcommand(
      "plot",
      "Write PNG plots of a run directory (trajectory; FDI detection, isolation, parity and a zoom "
      "on each fault) or of a Monte Carlo campaign directory (rates per configuration)");
  plot->add_option("run_dir", plot_dir,
                   "Directory written by rocketsim run or rocketsim montecarlo")
      ->required();
  plot->add_option("--out", plot_out, "Where to write the PNGs (default: RUN_DIR/plots)");

  std::vector<std::string> compare_dirs;
  std::string compare_out;
  bool compare_raw = false;
  double compare_tmin = 0.0, compare_tmax = 0.0;
  auto* compare =
      app.add_subcommand("compare",
                         "Overlay FD*(t) of several runs of one fault scenario (e.g. one per FDI "
                         "regressor) and print their detection delays");
  compare->add_option("run_dirs", compare_dirs, "Run directories written by rocketsim run")
      ->required()
      ->expected(1, -1);
  compare->add_option("--out", compare_out,
                      "Where to write compare_<channel>.png (default: FIRST_RUN_DIR/compare)");
  compare->add_flag("--raw", compare_raw, "Also draw the uncompensated FD(t) of the first run");
  auto* compare_tmin_opt = compare->add_option("--tmin", compare_tmin, "Time axis start [s]")
                               ->check(CLI::Range(-1e9, 1e9));
  auto* compare_tmax_opt = compare->add_option("--tmax", compare_tmax, "Time axis end [s]")
                               ->check(CLI::Range(-1e9, 1e9));

  rocketsim::apps::FdiDesignOptions design;
  auto* fdi = app.add_subcommand(
      "fdi",
      "FDI without a flight: the design table of a sensor layout, the replay of recorded samples");
  fdi->require_subcommand(1);
  auto* fdi_design = fdi->add_subcommand(
      "design",
      "Detectability and isolability of a sensor layout for the raw GLT on white noise: per sensor "
      "and "
      "for the full and reduced sets, v_j'v_j, the smallest step detected with probability --pd "
      "per "
      "sample, the probability of isolating it, the pair hardest to tell apart");
  fdi_design
      ->add_option("--axes", design.axes, "dodecahedron, or a file with one axis 'x y z' per line")
      ->capture_default_str();
  fdi_design->add_option("--sensors", design.sensors, "Use the first n axes (default: all)");
  fdi_design
      ->add_option("--noise-sigma", design.noise_sigma,
                   "Per-sample noise sigma (the steps come out in its unit)")
      ->required()
      ->check(CLI::PositiveNumber);
  fdi_design->add_option("--pfa", design.pfa, "Per-sample false-alarm probability")
      ->check(CLI::Range(1e-15, 0.5));
  fdi_design->add_option("--pd", design.pd, "Per-sample detection probability of the smallest step")
      ->check(CLI::Range(1e-6, 0.999999));
  fdi_design
      ->add_option("--isolations", design.max_isolations,
                   "Reduced sets with up to this many sensors out")
      ->check(CLI::Range(0, 8));
  fdi_design
      ->add_option("--samples", design.samples,
                   "Monte Carlo samples per sensor and set (isolation)")
      ->check(CLI::Range(100, 10000000));
  fdi_design->add_option("--json", design.json_path, "Also write the table as JSON to this file");

  rocketsim::apps::FdiReplayOptions replay;
  auto* fdi_replay = fdi->add_subcommand(
      "replay",
      "The FDI (parity, raw and compensated GLT, isolation, reconfiguration; ls regressor) on "
      "recorded "
      "redundant-IMU samples, e.g. a flight's imu.csv or a rate-table recording");
  fdi_replay
      ->add_option("data", replay.data,
                   "CSV: t_s and one column per sensor (gyro_<i>_rad_s, accel_<i>_m_s2, "
                   "or increments gyro_<i>_rad, accel_<i>_m_s)")
      ->required();
  fdi_replay
      ->add_option("--config", replay.config,
                   "Replay configuration (imu and fdi sections as in a scenario), or a scenario to "
                   "take them from")
      ->required();
  fdi_replay->add_option("--set", replay.sets,
                         "Override a configuration key: key.path=value (repeatable)");
  fdi_replay->add_option("--out", replay.out_dir,
                         "Output directory (default: runs/replay_<config name>/)");
  fdi_replay->add_flag("--quiet", replay.quiet, "Only the one-line result");

  rocketsim::apps::MonteCarloOptions mc;
  auto* montecarlo = app.add_subcommand(
      "montecarlo",
      "Run a Monte Carlo campaign: many flights, FDI configurations compared side by side");
  montecarlo
      ->add_option("campaign", mc.campaign,
                   "Campaign file (YAML), or a shipped campaign (rocketsim list: campaigns/<name>)")
      ->required();
  montecarlo->add_option("--runs", mc.runs, "Number of runs (default: the campaign's)")
      ->check(CLI::Range(1L, 1000000L));
  montecarlo->add_option("--jobs", mc.jobs, "Worker threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  montecarlo->add_option("--out", mc.out_dir, "Output directory (default: runs/<campaign name>/)");
  montecarlo->add_flag("--resume", mc.resume, "Complete an interrupted campaign in --out");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitInput;
  }

  using rocketsim::input::InputError;
  if (plot->parsed()) return rocketsim::apps::Plot(plot_dir, plot_out);
  if (montecarlo->parsed()) {
    mc.argc = &argc;
    mc.argv = &argv;
    return rocketsim::apps::RunMonteCarlo(mc);
  }
  if (compare->parsed()) {
    return rocketsim::apps::Compare(compare_dirs, compare_out, compare_raw, compare_tmin_opt,
                                    compare_tmin, compare_tmax_opt, compare_tmax);
  }
  if (fdi_design->parsed()) return rocketsim::apps::FdiDesign(design);
  if (fdi_replay->parsed()) return rocketsim::apps::FdiReplay(replay);
  if (list->parsed()) return rocketsim::apps::List();
  if (reference->parsed()) return rocketsim::apps::Reference();
  if (schema->parsed()) return rocketsim::apps::Schema(schema_campaign, schema_out);
  if (check->parsed()) return rocketsim::apps::Check(check_scenario, sets, check_print);
  if (!outputs.empty()) {
    std::string list_text;
    for (const std::string& name : outputs) list_text += (list_text.empty() ? "" : ", ") + name;
    sets.push_back("output.files=[" + list_text + "]");
  }

  // run
  rocketsim::flight::Scenario s;
  try {
    if (!run_campaign.empty()) {
      if (run_index < 0) throw InputError(run_campaign, 0, "", "--campaign needs --index");
      if (seed >= 0)
        throw InputError(run_campaign, 0, "",
                         "--campaign runs take no --seed (the campaign draws each run's seed)");
      // A campaign flies without FDI files and KML; one run flown alone writes them all
      // (after the campaign's own set:, so that --set still decides).
      std::vector<std::string> all_files = {"fdi.csv=true", "output.kml=true"};
      all_files.insert(all_files.end(), sets.begin(), sets.end());
      auto c = rocketsim::montecarlo::LoadCampaign(run_campaign, 0, all_files);
      CalibrateRun(run_calibration, &c);
      if (run_index >= c.runs) {
        throw InputError(run_campaign, 0, "runs",
                         "--index " + std::to_string(run_index) + " is beyond the campaign's " +
                             std::to_string(c.runs) + " runs");
      }
      int config = -1;
      for (std::size_t k = 0; k < c.configs.size(); ++k) {
        if (c.configs[k].name == run_config) config = static_cast<int>(k);
      }
      if (!run_config.empty() && config < 0) {
        throw InputError(run_campaign, 0, "configurations",
                         "--config '" + run_config + "' names none of its configurations");
      }
      s = rocketsim::montecarlo::CampaignRunScenario(c, run_index, nullptr, config);
    } else {
      s = Load(scenario, sets, seed);
    }
    rocketsim::dynamics::TruthSimulation probe(s.truth);
  } catch (const InputError& e) {
    std::cerr << "rocketsim: error: " << e.what() << "\n";
    return kExitInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "rocketsim: error: " << scenario << ": " << e.what() << "\n";
    return kExitInput;
  } catch (const std::exception& e) {  // e.g. GeographicLib refusing an Earth or gravity model
    std::cerr << "rocketsim: error: " << scenario
              << ": the environment or vehicle cannot be built from these values: " << e.what()
              << "\n";
    return kExitInput;
  }
  rocketsim::apps::PrintWarnings(s);
  if (out_dir.empty()) out_dir = "runs/" + s.name;
  rocketsim::flight::RunOptions opt;
  opt.out_dir = out_dir;
  opt.progress = isatty(fileno(stderr)) != 0;
  rocketsim::apps::InstallStopHandlers();
  opt.stop = &rocketsim::apps::StopRequested();
  try {
    const auto r = rocketsim::flight::RunScenario(s, opt);
    if (r.interrupted) {
      std::cerr << "rocketsim: interrupted at t = " << r.sim_time_s << " s (outputs kept in "
                << out_dir << ", summary.json status \"interrupted\")\n";
      return 128 + rocketsim::apps::StopSignal();
    }
    if (!r.ok) {
      std::cerr << "rocketsim: run failed at t = " << r.sim_time_s << " s: " << r.reason
                << " (outputs kept in " << out_dir << ")\n";
      return kExitRuntime;
    }
    std::printf("%s: %.1f s flown in %.3f s wall (%.0fx real time); outputs in %s\n",
                s.name.c_str(), r.sim_time_s, r.wall_time_s,
                r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0, out_dir.c_str());
    if (!r.removed_files.empty() && !quiet) {
      std::printf("  replaced an earlier run's files in %s: %zu removed before this run (",
                  out_dir.c_str(), r.removed_files.size());
      for (std::size_t i = 0; i < r.removed_files.size() && i < 6; ++i) {
        std::printf("%s%s", i ? ", " : "", r.removed_files[i].c_str());
      }
      std::printf("%s); other files left alone\n", r.removed_files.size() > 6 ? ", ..." : "");
    }
    if (!quiet) std::fputs(r.digest.c_str(), stdout);
    return 0;
  } catch (const rocketsim::output::OutputError& e) {
    std::cerr << "rocketsim: error: " << e.what() << "\n";
    return kExitRuntime;
  }
}
