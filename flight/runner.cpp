#include "flight/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "dynamics/truth_simulation.h"
#include "flight/closed_loop.h"
#include "flight/fdi_monitor.h"
#include "flight/flight_report.h"
#include "flight/orbit_report.h"
#include "flight/run_recorder.h"
#include "gnc/autopilot.h"
#include "gnc/guidance.h"
#include "output/writers.h"
#include "sensors/imu.h"

namespace rocketsim::flight {

namespace {

bool AllFinite(const double* y, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(y[i])) return false;
  }
  return true;
}

// What the report knows before the flight: what flies.
FlightReport StartReport(const Scenario& s, const ClosedLoop& loop, const output::RunId& id) {
  FlightReport r;
  r.run = id;
  r.scenario = s.name;
  r.source = s.source;
  r.seed = s.seed;
  r.tick_rate_hz = s.tick_rate_hz;
  r.duration_s = s.duration_s;
  if (const sensors::Imu* imu = loop.imu())
    r.imu = ImuReport{s.imu->rate_hz, imu->gyro_errors(), imu->accel_errors(), s.imu->faults};
  r.dispersions = s.dispersions;
  return r;
}

// The end of the flight: the flight software's results and the truth's final state.
void FinishReport(const Scenario& s, const ClosedLoop& loop, const OrbitReport& orbit,
                  FlightReport* r) {
  const dynamics::TruthSimulation& truth = loop.truth();
  r->end_t_s = truth.t();
  r->impact = truth.terminated();
  r->final_state = loop.outputs();
  for (const FdiMonitor* m : {loop.fdi_gyro(), loop.fdi_accel()}) {
    if (m == nullptr) continue;
    r->fdi.push_back({m->loop().kind(), m->scorer().FaultResults(), m->scorer().FalseAlarms(),
                      m->loop().FinalState()});
  }
  if (loop.navigator()) {
    r->navigation = NavigationReport{s.feedback, s.onboard_model.time_constant_s, loop.nav_error(),
                                     loop.nav_error_without_fdi(), loop.model_substitution_ticks()};
  }
  r->orbit = orbit.Json(loop);
  if (!r->orbit.is_null() && orbit.insertion().reached) r->insertion = orbit.insertion();
  r->integrator = truth.stats();
}

// Flies the loop tick by tick to its end (or a stop request, a failure, a failed write),
// recording as it goes. Returns whether the flight failed (result->reason says why).
bool Fly(const Scenario& s, const RunOptions& options, ClosedLoop* loop_ptr,
         RunRecorder* recorder_ptr, OrbitReport* orbit_ptr, FlightReport* report_ptr,
         RunResult* result_ptr) {
  ClosedLoop& loop = *loop_ptr;
  RunRecorder& recorder = *recorder_ptr;
  OrbitReport& orbit = *orbit_ptr;
  FlightReport& report = *report_ptr;
  RunResult& result = *result_ptr;
  const dynamics::TruthSimulation& truth = loop.truth();
  const long decimation = std::lround(s.tick_rate_hz / s.output.trajectory_rate_hz);
  std::vector<dynamics::SimEvent> new_events;
  bool failed = false;
  auto write_events = [&]() {
    for (const auto& e : new_events) {
      recorder.Event(e);
      report.events.push_back(e);
    }
    new_events.clear();
  };

  try {
    for (;;) {
      report.extremes.Update(loop.outputs(dynamics::OutputDetail::Flight), loop.f_avg());
      const bool last = loop.finished();
      if (loop.tick() % decimation == 0 || last) recorder.Record(loop, orbit);
      if (last) break;
      if (options.stop != nullptr && options.stop->load()) {
        result.interrupted = true;
        break;
      }
      loop.Step(&new_events);
      orbit.AfterTick(loop, new_events);
      if (loop.has_sample()) {
        for (FdiMonitor* m : {loop.fdi_gyro(), loop.fdi_accel()}) {
          if (m && m->scorer().detected_this_tick())
            m->scorer().AttachToNewDetections(NavErrorJson(loop.nav_error()));
        }
        recorder.RecordImu(loop);
      }
      write_events();
      if (!AllFinite(truth.state(), static_cast<std::size_t>(truth.model().state_size()))) {
        throw std::runtime_error("non-finite state");
      }
      if (options.progress && loop.tick() % 1000 == 0) {
        std::fprintf(stderr, "\r  t = %8.2f s / %.0f s", truth.t(), s.duration_s);
      }
    }
  } catch (const output::OutputError& e) {
    // A failed write (a full disk): the flight stops here; the other files are closed on
    // whole rows and summary.json still goes into its reserved space.
    failed = true;
    result.reason = e.what();
  } catch (const std::exception& e) {
    failed = true;
    result.reason = e.what();
    try {
      write_events();
    } catch (const output::OutputError& w) {
      result.reason += std::string("; then ") + w.what();
    }
  }
  return failed;
}

}  // namespace

RunResult RunScenario(const Scenario& s, const RunOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunResult result;
  const bool files = options.write_files;
  if (files) {
    output::CreateDirectories(options.out_dir);
    result.removed_files = output::RemoveRunFiles(options.out_dir);
  }
  result.run_id = output::RunId::Start(s.name, s.seed, s.resolved_json);
  const std::string id_line = result.run_id.Line();
  // Taken first, so that a run that fills the disk can still say so (summaries are about
  // 10 kB; a larger one is written without the reservation's guarantee).
  std::unique_ptr<output::ReservedJsonFile> summary_file;
  if (files)
    summary_file =
        std::make_unique<output::ReservedJsonFile>(options.out_dir + "/summary.json", 128 * 1024);
  ClosedLoop loop(s, files ? options.out_dir : "", id_line);
  const dynamics::TruthSimulation& truth = loop.truth();
  RunRecorder recorder(s, loop, options, id_line);
  FlightReport report = StartReport(s, loop, result.run_id);
  OrbitReport orbit(s);

  bool failed = Fly(s, options, &loop, &recorder, &orbit, &report, &result);
  if (options.progress) std::fprintf(stderr, "\r%60s\r", "");
  recorder.Close(&failed, &result.reason);

  result.ok = !failed;
  result.sim_time_s = truth.t() - s.truth.initial.t0_s;
  result.ticks = loop.tick();
  result.rhs_evals = truth.num_rhs_evals();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  report.status = failed               ? FlightReport::Status::Failed
                  : result.interrupted ? FlightReport::Status::Interrupted
                                       : FlightReport::Status::Ok;
  report.failure_reason = result.reason;
  report.sim_time_s = result.sim_time_s;
  report.wall_time_s = result.wall_time_s;
  FinishReport(s, loop, orbit, &report);
  result.digest = report.Digest();
  result.summary = report.Json();
  if (summary_file) summary_file->Write(result.summary, SummaryFirstKeys());
  return result;
}

}  // namespace rocketsim::flight
