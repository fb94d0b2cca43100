// Whole-flight and right-hand-side benchmarks for the truth world.
//   BM_AscentNominalFlight/imu:0|1: ascent_nominal end to end through RunScenario
//     (trajectory.csv at 10 Hz, events, KML, summary) into a temporary directory, without or
//     with the redundant IMU at 100 Hz; reports the real-time factor.
//   BM_RhsEvaluation/full:0|1: one RocketModel::Derivatives call at a mid-flight state
//     (t = 60 s, stage 1 burning) with the rigid or the full variable-mass rotational terms.
//   BM_AscentTableFlight: ascent_nominal without IMU, mass properties from 11-row tables.
//   BM_AscentBoostersFlight: ascent_boosters without IMU (core, two boosters, upper stage).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <filesystem>
#include <string>
#include <vector>

#include "dynamics/mass_properties.h"
#include "dynamics/truth_simulation.h"
#include "flight/runner.h"
#include "scenarios/loader.h"

namespace {

using rocketsim::scenarios::LoadScenarioFile;

// Flies scenario s once per benchmark iteration into a temporary directory and reports the
// real-time factor (simulated seconds per wall second), the right-hand-side evaluations per
// flight and the peak resident memory of the process.
void FlyEachIteration(benchmark::State& state, const rocketsim::flight::Scenario& s,
                      const std::string& tag) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("rocketsim_bench_" + tag)).string();
  double sim_s = 0.0;
  long rhs = 0;
  for (auto _ : state) {
    rocketsim::flight::RunOptions opt;
    opt.out_dir = dir;
    const auto r = rocketsim::flight::RunScenario(s, opt);
    if (!r.ok) state.SkipWithError(r.reason.c_str());
    sim_s += r.sim_time_s;
    rhs = r.rhs_evals;
  }
  state.counters["real_time_factor"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["rhs_evals_per_flight"] = static_cast<double>(rhs);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  state.counters["peak_rss_MB"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
  std::filesystem::remove_all(dir);
}

// state.range(0): 1 = with the redundant IMU sampled at 100 Hz (as shipped), 0 = without.
void BM_AscentNominalFlight(benchmark::State& state) {
  auto s = LoadScenarioFile("ascent_nominal");
  if (state.range(0) == 0) s.imu.reset();
  FlyEachIteration(state, s, "flight");
}
BENCHMARK(BM_AscentNominalFlight)
    ->ArgName("imu")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0)
    ->UseRealTime();

// Stage s's dry + propellant description as an 11-row mass table (every 10 % of its
// propellant), as a data book would give it.
rocketsim::dynamics::MassTable TableOf(const rocketsim::dynamics::StageParams& s) {
  rocketsim::dynamics::MassTable t;
  for (int k = 0; k <= 10; ++k) {
    const double used = s.propellant_mass_kg * k / 10.0;
    const auto e = rocketsim::dynamics::StageMass(s, s.propellant_mass_kg - used);
    t.consumed_kg.push_back(used);
    t.mass_kg.push_back(e.mass_kg);
    t.cg_m.push_back(e.cg_m);
    t.inertia_cg_kg_m2.push_back(e.inertia_kg_m2);
  }
  return t;
}

// ascent_nominal without its IMU, every stage's mass properties from an 11-row table made
// from its dry + propellant description: what table-driven mass properties cost.
void BM_AscentTableFlight(benchmark::State& state) {
  auto s = LoadScenarioFile("ascent_nominal");
  s.imu.reset();
  for (auto* v : {&s.truth.vehicle, &s.nominal_vehicle}) {
    for (auto& st : v->stages) {
      if (st.propellant_mass_kg > 0.0) st.mass_table = TableOf(st);
    }
  }
  FlyEachIteration(state, s, "tables");
}
BENCHMARK(BM_AscentTableFlight)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// ascent_boosters without its IMU (and so without FDI and navigation): the truth of a
// three-body vehicle, two engines burning at once for the first 88 s.
void BM_AscentBoostersFlight(benchmark::State& state) {
  auto s = LoadScenarioFile("ascent_boosters");
  s.imu.reset();
  s.fdi_gyro.enabled = s.fdi_accel.enabled = false;
  s.feedback = rocketsim::flight::Scenario::Feedback::Truth;
  FlyEachIteration(state, s, "boosters");
}
BENCHMARK(BM_AscentBoostersFlight)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// The closed-loop paper scenario: truth, IMU at 100 Hz, both FDI channels (raw and
// compensated GLT, 12-state filters), strapdown navigation (plus the shadow all-sensor one)
// and the onboard model every tick, guidance and autopilot on the navigation solution.
// state.range(0): 1 = fdi_gyro.csv / fdi_accel.csv written every tick (as shipped), 0 =
// without the per-tick FDI files (navigation.csv at 10 Hz stays).
void BM_PaperFlight(benchmark::State& state) {
  auto s = LoadScenarioFile("paper_accel_step");
  s.fdi_csv = state.range(0) != 0;
  FlyEachIteration(state, s, "paper");
}
BENCHMARK(BM_PaperFlight)
    ->ArgName("fdi_csv")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0)
    ->UseRealTime();

// The same without the per-tick FDI files, flown on truth (feedback: truth; navigation and
// the onboard model still run): what the flight software on estimates costs on top.
void BM_PaperFlightOnTruth(benchmark::State& state) {
  auto s = LoadScenarioFile("paper_accel_step", {"navigation.feedback=truth"});
  s.fdi_csv = false;
  FlyEachIteration(state, s, "paper_truth");
}
BENCHMARK(BM_PaperFlightOnTruth)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// state.range(0): 0 = the shipped rigid rotational equation, 1 = vehicle.variable_mass_terms
// full (inertia rate and jet damping of the burning stage added).
void BM_RhsEvaluation(benchmark::State& state) {
  const auto s = LoadScenarioFile("ascent_nominal", {std::string("vehicle.variable_mass_terms=") +
                                                     (state.range(0) ? "full" : "rigid")});
  rocketsim::dynamics::TruthSimulation sim(s.truth);
  std::vector<rocketsim::dynamics::SimEvent> ev;
  for (int k = 1; k <= 6000; ++k) sim.Advance(0.01 * k, {}, &ev);  // to t = 60 s, uncontrolled
  const int n = sim.model().state_size();
  std::vector<double> y(sim.state(), sim.state() + n), ydot(static_cast<std::size_t>(n));
  for (auto _ : state) {
    sim.model().Derivatives(sim.t(), y.data(), sim.discrete(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RhsEvaluation)->ArgName("full")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
