// The Python extension `rocketsim._rocketsim` (pybind11): scenarios, whole runs with their
// tables handed to NumPy without copying, and the closed loop one tick at a time. The
// Python package `rocketsim` (python/rocketsim/__init__.py) wraps it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "dynamics/truth_simulation.h"
#include "flight/closed_loop.h"
#include "flight/fdi_monitor.h"
#include "flight/runner.h"
#include "input/yaml_reader.h"
#include "montecarlo/campaign.h"
#include "montecarlo/campaign_calibration.h"
#include "montecarlo/campaign_file.h"
#include "montecarlo/campaign_run.h"
#include "montecarlo/campaign_summary.h"
#include "montecarlo/executor.h"
#include "montecarlo/runs_file.h"
#include "output/writers.h"
#include "scenarios/loader.h"

#ifndef ROCKETSIM_VERSION
#define ROCKETSIM_VERSION "unknown"
#endif
#ifndef ROCKETSIM_SUNDIALS
#define ROCKETSIM_SUNDIALS "SUNDIALS unknown"
#endif

namespace py = pybind11;
using rocketsim::flight::Scenario;

namespace {

// A NumPy array that owns `v` (moved in): no copy of the data.
py::array_t<double> Adopt(std::vector<double>&& v) {
  auto* heap = new std::vector<double>(std::move(v));
  py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>({static_cast<py::ssize_t>(heap->size())},
                             {static_cast<py::ssize_t>(sizeof(double))}, heap->data(), owner);
}

py::array_t<double> Copy(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) a.mutable_at(i) = v[i];
  return a;
}

py::array_t<double> Copy3(const Eigen::Vector3d& v) { return Copy(Eigen::VectorXd(v)); }

// {column name: array}, in the table's column order; the table's columns are moved out.
py::dict Columns(std::unique_ptr<rocketsim::output::ColumnTable>& t) {
  py::dict d;
  if (!t) return d;
  for (std::size_t i = 0; i < t->columns(); ++i)
    d[py::str(t->names()[i])] = Adopt(std::move(t->mutable_column(i)));
  t.reset();
  return d;
}

std::shared_ptr<Scenario> Load(const std::string& path_or_name,
                               const std::vector<std::string>& sets) {
  auto s = std::make_shared<Scenario>(rocketsim::scenarios::LoadScenarioFile(path_or_name, sets));
  rocketsim::dynamics::TruthSimulation probe(s->truth);  // what `rocketsim check` also builds
  return s;
}

// run(): flies the scenario with the GIL released. Returns (tables, summary JSON text,
// digest); files only when out_dir is given.
py::tuple Run(const std::shared_ptr<const Scenario>& scenario, const std::string& out_dir,
              long long seed) {
  Scenario s = *scenario;
  if (seed >= 0) s.seed = static_cast<std::uint64_t>(seed);
  rocketsim::flight::RunTables tables;
  rocketsim::flight::RunOptions opt;
  opt.write_files = !out_dir.empty();
  opt.out_dir = out_dir;
  opt.tables = &tables;
  rocketsim::flight::RunResult r;
  {
    py::gil_scoped_release release;
    r = rocketsim::flight::RunScenario(s, opt);
  }
  py::dict t;
  t["trajectory"] = Columns(tables.trajectory);
  t["navigation"] = Columns(tables.navigation);
  t["imu"] = Columns(tables.imu);
  t["fdi_gyro"] = Columns(tables.fdi_gyro);
  t["fdi_accel"] = Columns(tables.fdi_accel);
  return py::make_tuple(t, r.summary.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                        r.digest, r.ok, r.reason);
}

// Flies `todo` on `jobs` threads without the GIL, appending each result to `path`; the
// calling thread polls for Ctrl-C (no new flight starts, those in flight finish) and calls
// progress(done, total). Returns the Python error that stopped it (null: none); rethrows a
// flight's or the file's failure.
std::unique_ptr<py::error_already_set> FlyInto(const std::vector<long>& todo, int jobs,
                                               const std::function<std::string(long)>& work,
                                               const std::filesystem::path& path, long total,
                                               py::object progress) {
  std::ofstream out(path, std::ios::app | std::ios::binary);
  if (!out) throw std::runtime_error("cannot append to " + path.string());
  std::atomic<long> done{total - static_cast<long>(todo.size())};
  std::atomic<bool> cancel{false}, finished{false};
  std::exception_ptr failure;
  std::unique_ptr<py::error_already_set> python_error;  // Ctrl-C, or the progress callback's
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        rocketsim::montecarlo::RunIndices(
            todo, jobs, work,
            [&](long, const std::string& rows) {
              out << rows;
              out.flush();
              if (!out) throw std::runtime_error("cannot write " + path.string());
              ++done;
            },
            &cancel);
      } catch (...) {
        failure = std::current_exception();
      }
      finished = true;
    });
    long reported = -1;
    while (!finished.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      py::gil_scoped_acquire gil;
      if (python_error) continue;
      try {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (!progress.is_none() && done.load() != reported) {
          reported = done.load();
          progress(reported, total);
        }
      } catch (py::error_already_set& e) {
        python_error = std::make_unique<py::error_already_set>(std::move(e));
        cancel = true;
      }
    }
    worker.join();
  }
  out.close();
  if (failure) std::rethrow_exception(failure);
  if (!python_error && !progress.is_none()) progress(done.load(), total);
  return python_error;
}

std::vector<long> FirstIndices(long n) {
  std::vector<long> out;
  for (long i = 0; i < n; ++i) out.push_back(i);
  return out;
}

// montecarlo(): a campaign into out_dir (runs.csv, campaign.json, summary.json and, for a
// campaign that calibrates its thresholds, calibration.csv, as `rocketsim montecarlo` writes
// them, so that `rocketsim montecarlo --resume` and `plot` work on it). The flights run on
// `jobs` threads (FlyInto); Ctrl-C stops them, the summary covers what is done, then
// KeyboardInterrupt (during the calibration flights: no runs, no summary). Returns (summary
// JSON text, campaign table text).
py::tuple MonteCarlo(const std::string& campaign, long runs, int jobs, const std::string& out_dir,
                     py::object progress) {
  namespace fs = std::filesystem;
  rocketsim::montecarlo::Campaign c = rocketsim::montecarlo::LoadCampaign(campaign, runs);
  const fs::path dir(out_dir);
  const fs::path runs_csv = dir / "runs.csv";
  if (fs::exists(runs_csv)) {
    throw py::value_error(
        runs_csv.string() +
        " exists: continue it with `rocketsim montecarlo --resume`, or choose another out");
  }
  rocketsim::output::CreateDirectories(dir.string());
  rocketsim::output::WriteJsonFile(
      (dir / "campaign.json").string(),
      rocketsim::montecarlo::CampaignIdentity(
          c, "rocketsim " ROCKETSIM_VERSION " (" ROCKETSIM_SUNDIALS ")"));
  rocketsim::montecarlo::PrepareRunsFile(runs_csv, rocketsim::montecarlo::CampaignRunsHeader(c),
                                         static_cast<int>(c.configs.size()));
  rocketsim::montecarlo::Calibration cal;
  if (c.Calibrates()) {
    const fs::path csv = dir / "calibration.csv";
    rocketsim::montecarlo::PrepareRunsFile(csv, rocketsim::montecarlo::CalibrationHeader(c), 1);
    auto error = FlyInto(
        FirstIndices(c.calibration.runs), jobs,
        [&c](long i) { return rocketsim::montecarlo::FlyCalibrationRun(c, i); }, csv,
        c.calibration.runs, progress);
    if (error) throw std::move(*error);
    cal = rocketsim::montecarlo::CalibrateThresholds(c, csv.string());
    rocketsim::montecarlo::ApplyCalibration(cal, &c);
  }
  auto python_error = FlyInto(
      FirstIndices(c.runs), jobs,
      [&c](long i) { return rocketsim::montecarlo::FlyCampaignRun(c, i); }, runs_csv, c.runs,
      progress);
  // One report: summary.json, the returned summary and the table all come from it.
  const rocketsim::montecarlo::CampaignReport report = rocketsim::montecarlo::SummarizeCampaign(
      c, runs_csv.string(), c.Calibrates() ? &cal : nullptr);
  const nlohmann::json summary = rocketsim::montecarlo::ReportJson(report);
  rocketsim::output::WriteJsonFile((dir / "summary.json").string(), summary);
  if (python_error) throw std::move(*python_error);
  return py::make_tuple(summary.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                        rocketsim::montecarlo::CampaignTable(report));
}

// The closed loop one tick at a time (rocketsim.Flight).
class Flight {
 public:
  explicit Flight(std::shared_ptr<const Scenario> s) : s_(std::move(s)), loop_(*s_) {}

  void Step() {
    if (loop_.finished())
      throw py::value_error("the flight has ended (duration reached or impact)");
    loop_.Step(&events_);
  }
  // Steps until the tick time reaches t_s (to round-off) or the flight ends; the GIL is
  // released meanwhile. Returns the number of ticks flown.
  long StepUntil(double t_s) {
    long n = 0;
    const double reached = t_s - 1e-9 * std::max(1.0, std::abs(t_s));
    py::gil_scoped_release release;
    while (!loop_.finished() &&
           loop_.outputs(rocketsim::dynamics::OutputDetail::Flight).t_s < reached) {
      loop_.Step(&events_);
      ++n;
    }
    return n;
  }

  double t_s() const { return loop_.outputs(rocketsim::dynamics::OutputDetail::Flight).t_s; }
  long tick() const { return loop_.tick(); }
  bool finished() const { return loop_.finished(); }

  py::dict Truth() const {
    const auto& o = loop_.outputs();
    py::dict d;
    d["t_s"] = o.t_s;
    d["omega_IB_B_rad_s"] = Copy3(o.omega_IB_B);
    d["specific_force_imu_B_m_s2"] = Copy3(o.specific_force_imu_B);
    d["p_IB_I_m"] = Copy3(o.p_IB_I);
    d["v_IB_I_m_s"] = Copy3(o.v_IB_I);
    d["v_ned_m_s"] = Copy3(o.v_ned_m_s);
    d["lat_deg"] = o.geodetic.lat_rad * rocketsim::dynamics::kRadToDeg;
    d["lon_deg"] = o.geodetic.lon_rad * rocketsim::dynamics::kRadToDeg;
    d["alt_m"] = o.geodetic.alt_m;
    d["q_IB"] = Copy(Eigen::Vector4d(o.q_IB.w(), o.q_IB.x(), o.q_IB.y(), o.q_IB.z()));
    d["yaw_deg"] = o.euler.yaw_rad * rocketsim::dynamics::kRadToDeg;
    d["pitch_deg"] = o.euler.pitch_rad * rocketsim::dynamics::kRadToDeg;
    d["roll_deg"] = o.euler.roll_rad * rocketsim::dynamics::kRadToDeg;
    d["mass_kg"] = o.mass.mass_kg;
    d["qbar_Pa"] = o.air.qbar_Pa;
    d["mach"] = o.air.mach;
    // The last tick's interval averages (what the IMU integrates).
    d["omega_avg_B_rad_s"] = Copy3(loop_.w_avg());
    d["specific_force_avg_B_m_s2"] = Copy3(loop_.f_avg());
    return d;
  }

  py::object ImuSample() const {
    if (!loop_.imu() || !loop_.has_sample()) return py::none();
    const auto& x = loop_.sample();
    py::dict d;
    d["t_s"] = x.t_s;
    d["gyro_rad_s"] = Copy(x.z_gyro);
    d["accel_m_s2"] = Copy(x.z_accel);
    d["gyro_fault_mask"] = x.gyro_fault_mask;
    d["accel_fault_mask"] = x.accel_fault_mask;
    return d;
  }

  py::object Fdi(const std::string& channel) const {
    const rocketsim::flight::FdiMonitor* m = channel == "gyro"    ? loop_.fdi_gyro()
                                             : channel == "accel" ? loop_.fdi_accel()
                                                                  : nullptr;
    if (channel != "gyro" && channel != "accel")
      throw py::value_error("channel must be 'gyro' or 'accel'");
    if (m == nullptr) return py::none();
    const auto& o = m->channel().output();
    py::dict d;
    d["tick"] = o.tick;
    d["p"] = Copy(o.p);
    d["p_star"] = Copy(o.p_star);
    d["fd"] = o.fd;
    d["fd_star"] = o.fd_star;
    d["threshold"] = o.threshold;
    d["fi"] = Copy(o.fi);
    d["fi_star"] = Copy(o.fi_star);
    d["alarm_raw"] = o.alarm_raw;
    d["alarm_comp"] = o.alarm_comp;
    d["alarm"] = o.alarm;
    d["isolated_sensor"] = o.isolated_sensor + 1;  // 1-based, 0: none (as fdi_<channel>.csv)
    d["n_trusted"] = o.n_trusted;
    d["trusted_mask"] = o.trusted_mask;
    std::vector<int> trusted;
    for (int j = 0; j < 32; ++j) {
      if ((o.trusted_mask >> j) & 1u) trusted.push_back(j + 1);
    }
    d["trusted"] = trusted;
    d["state"] = rocketsim::fdi::ToString(o.state);
    d["settling"] = o.settling;
    d["e_hat_norm"] = o.e_hat_norm;
    d["e_hat"] = Copy(Eigen::VectorXd(m->channel().compensator().e_hat()));
    d["w_ls"] = Copy3(o.w_ls);
    return d;
  }

  py::object Navigation() const {
    const auto* nav = loop_.navigator();
    if (nav == nullptr) return py::none();
    const auto& x = nav->state();
    const auto e = loop_.nav_error();
    py::dict d;
    d["t_s"] = x.t_s;
    d["p_IB_I_m"] = Copy3(x.p_IB_I);
    d["v_IB_I_m_s"] = Copy3(x.v_IB_I);
    d["q_IB"] = Copy(Eigen::Vector4d(x.q_IB.w(), x.q_IB.x(), x.q_IB.y(), x.q_IB.z()));
    d["position_error_ned_m"] = Copy3(e.position_ned_m);
    d["velocity_error_ned_m_s"] = Copy3(e.velocity_ned_m_s);
    d["attitude_error_rad"] = Copy3(e.attitude_rad);
    d["w_hat_rad_s"] = Copy3(loop_.w_hat());
    d["f_hat_m_s2"] = Copy3(loop_.f_hat());
    return d;
  }

  // A fault given as a YAML/JSON map of imu.faults fields (units as in the scenario).
  void InjectFault(const std::string& map_text) {
    if (!s_->imu)
      throw py::value_error("the scenario has no imu section: no sensor to inject a fault into");
    loop_.InjectFault(rocketsim::scenarios::LoadFault(map_text, *s_->imu, "inject_fault"));
  }
  double NextTickTime() const { return loop_.next_tick_time(); }
  // summary.json's "faults" so far (every injected or scenario fault of the FDI channels).
  std::string FaultResults() const {
    nlohmann::json all = nlohmann::json::array();
    for (const auto* m : {loop_.fdi_gyro(), loop_.fdi_accel()}) {
      if (m == nullptr) continue;
      for (const auto& f : m->scorer().FaultResults()) all.push_back(f);
    }
    return all.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }

  // Events since the last call, as (t_s, event, detail).
  std::vector<std::tuple<double, std::string, std::string>> TakeEvents() {
    std::vector<std::tuple<double, std::string, std::string>> out;
    for (const auto& e : events_) out.emplace_back(e.t_s, e.type, e.detail);
    events_.clear();
    return out;
  }

 private:
  std::shared_ptr<const Scenario> s_;
  rocketsim::flight::ClosedLoop loop_;
  std::vector<rocketsim::dynamics::SimEvent> events_;
};

}  // namespace

PYBIND11_MODULE(_rocketsim, m) {
  m.doc() = "rocketsim's C++ core (use the rocketsim package, which wraps it).";
  m.attr("__version__") = ROCKETSIM_VERSION;

  static py::exception<rocketsim::input::InputError> scenario_error(m, "ScenarioError",
                                                                    PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const rocketsim::input::InputError& e) {
      py::object type = py::reinterpret_borrow<py::object>(scenario_error.ptr());
      py::object err = type(py::str(e.what()));
      err.attr("file") = e.file();
      err.attr("line") = e.line();
      err.attr("key") = e.key();
      err.attr("rule") = e.rule();
      PyErr_SetObject(scenario_error.ptr(), err.ptr());
    }
  });

  py::class_<Scenario, std::shared_ptr<Scenario>>(m, "Scenario",
                                                  "A validated scenario (rocketsim.load).")
      .def_readonly("name", &Scenario::name, "Scenario name (names runs/<name>/).")
      .def_readonly("description", &Scenario::description)
      .def_readonly("source", &Scenario::source,
                    "File path, or embedded:<name>.yaml for a shipped scenario.")
      .def_readonly("seed", &Scenario::seed, "Random seed (sensor errors and noise).")
      .def_readonly("duration_s", &Scenario::duration_s, "Flight time [s].")
      .def_readonly("tick_rate_hz", &Scenario::tick_rate_hz, "Control, IMU and FDI rate [Hz].")
      .def_property_readonly(
          "yaml", [](const Scenario& s) { return s.resolved_yaml; },
          "The resolved scenario (base: and overrides applied) as YAML.")
      .def("__repr__", [](const Scenario& s) {
        return "<rocketsim.Scenario '" + s.name + "' " + std::to_string(s.duration_s) + " s from " +
               s.source + ">";
      });

  m.def("_load", &Load, py::arg("path_or_name"), py::arg("sets"));
  m.def("_run", &Run, py::arg("scenario"), py::arg("out_dir"), py::arg("seed"));
  m.def("_montecarlo", &MonteCarlo, py::arg("campaign"), py::arg("runs"), py::arg("jobs"),
        py::arg("out_dir"), py::arg("progress"));
  m.def("_shipped_scenarios", &rocketsim::scenarios::EmbeddedScenarioNames);
  m.def("_shipped_campaigns", &rocketsim::scenarios::EmbeddedCampaignNames);

  py::class_<Flight>(m, "_Flight")
      .def(py::init<std::shared_ptr<const Scenario>>(), py::keep_alive<1, 2>())
      .def("step", &Flight::Step)
      .def("step_until", &Flight::StepUntil)
      .def_property_readonly("t_s", &Flight::t_s)
      .def_property_readonly("tick", &Flight::tick)
      .def_property_readonly("finished", &Flight::finished)
      .def("truth", &Flight::Truth)
      .def("imu_sample", &Flight::ImuSample)
      .def("fdi", &Flight::Fdi)
      .def("navigation", &Flight::Navigation)
      .def("take_events", &Flight::TakeEvents)
      .def("inject_fault", &Flight::InjectFault)
      .def_property_readonly("next_tick_time", &Flight::NextTickTime)
      .def("fault_results", &Flight::FaultResults);
}
