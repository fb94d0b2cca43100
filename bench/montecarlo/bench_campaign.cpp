// The fdi_rates campaign's throughput. BM_FdiRatesCampaign/jobs:J flies runs
// 0..31 of the shipped campaign (300 s flights, both FDI channels at 100 Hz, navigation, the
// onboard model, 4 FDI configurations on the same sensor stream) with J worker threads, no
// files written, and reports runs per second and the projected wall time of the 1,000-run
// campaign.
//
// BM_FdiRatesSpeedup measures the 1 -> 2 job speed-up as the ratio of adjacent timings: each
// iteration flies the 32 runs with 1 job and then with 2, so both see the same machine
// state (this VM's speed drifts by 20-30 % over minutes, which made the ratio of two
// separate benchmarks' medians unreliable). Its speedup counter is per pair; the median
// over the repetitions is the figure. bench/README.md also times the real 1,000-run command.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <vector>

#include "montecarlo/campaign.h"
#include "montecarlo/campaign_file.h"
#include "montecarlo/campaign_run.h"
#include "montecarlo/executor.h"

namespace {

void BM_FdiRatesCampaign(benchmark::State& state) {
  const auto c = rocketsim::montecarlo::LoadCampaign("fdi_rates");
  const int jobs = static_cast<int>(state.range(0));
  std::vector<long> idx;
  for (long i = 0; i < 32; ++i) idx.push_back(i);
  long runs = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    rocketsim::montecarlo::RunIndices(
        idx, jobs, [&](long i) { return rocketsim::montecarlo::FlyCampaignRun(c, i); },
        [&](long, const std::string& rows) { bytes += rows.size(); });
    runs += static_cast<long>(idx.size());
  }
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsRate);
  state.counters["projected_1000_runs_s"] =
      benchmark::Counter(static_cast<double>(runs) / 1000.0,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  benchmark::DoNotOptimize(bytes);
}
BENCHMARK(BM_FdiRatesCampaign)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->UseRealTime();

double FlyRunsSeconds(const rocketsim::montecarlo::Campaign& c, const std::vector<long>& idx,
                      int jobs, std::size_t* bytes) {
  const auto t0 = std::chrono::steady_clock::now();
  rocketsim::montecarlo::RunIndices(
      idx, jobs, [&](long i) { return rocketsim::montecarlo::FlyCampaignRun(c, i); },
      [&](long, const std::string& rows) { *bytes += rows.size(); });
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_FdiRatesSpeedup(benchmark::State& state) {
  const auto c = rocketsim::montecarlo::LoadCampaign("fdi_rates");
  std::vector<long> idx;
  for (long i = 0; i < 32; ++i) idx.push_back(i);
  std::size_t bytes = 0;
  double t1 = 0.0, t2 = 0.0;
  for (auto _ : state) {
    t1 = FlyRunsSeconds(c, idx, 1, &bytes);
    t2 = FlyRunsSeconds(c, idx, 2, &bytes);
  }
  state.counters["jobs1_s"] = t1;
  state.counters["jobs2_s"] = t2;
  state.counters["speedup"] = t1 / t2;
  benchmark::DoNotOptimize(bytes);
}
BENCHMARK(BM_FdiRatesSpeedup)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
