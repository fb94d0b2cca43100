// Benchmark: one FDI tick of both channels (parity, GLT raw and compensated, 12-state
// filter update each), gyros and accelerometers, n = 6 dodecahedron, paper Table 1 errors,
// 1 kHz manoeuvre data generated beforehand. Heap allocations are counted by the replaced
// global operator new of tests/support/alloc_counter; the allocs_per_tick counter must be 0.
#include <benchmark/benchmark.h>

#include <vector>

#include "alloc_counter.h"  // tests/support
#include "fdi/channel.h"
#include "synthetic.h"  // tests/fdi: Eq. 1 data generator

namespace {

using namespace rocketsim::fdi;
namespace t = rocketsim::fdi::testing;

constexpr int kSamples = 4096;

struct Data {
  std::vector<VecN> zg, za;
};

Data MakeData() {
  t::Rng rng(1);
  const MatN3 H = t::Dodecahedron();
  const auto eg = t::DrawErrors(H, 0.05 * t::kDegPerHour, 5e-5 / 3, 15 * t::kArcsec / 3, rng);
  const auto ea =
      t::DrawErrors(H, t::AccelErrors::bias, t::AccelErrors::sf, t::AccelErrors::ma, rng);
  Data d;
  for (int k = 0; k < kSamples; ++k) {
    d.zg.push_back(t::Measure(H, eg, t::ManoeuvreRate(1e-3 * k), 0.01 * t::kDegPerHour, rng));
    d.za.push_back(t::Measure(H, ea, t::ManoeuvreForce(1e-3 * k), t::AccelErrors::noise, rng));
  }
  return d;
}

ChannelConfig Config(bool gyro) {
  ChannelConfig c;
  c.H = t::Dodecahedron();
  c.noise_sigma = gyro ? 0.01 * t::kDegPerHour : t::AccelErrors::noise;
  c.error_bias_sigma = gyro ? 0.05 * t::kDegPerHour : t::AccelErrors::bias;
  c.error_scale_factor_sigma = 5e-5 / 3;
  c.error_misalignment_sigma_rad = 15 * t::kArcsec / 3;
  c.pfa = 1e-6;
  c.decide = ChannelConfig::Decide::Compensated;
  c.settle_ticks = 200;
  c.process_noise_a = 1e-20;
  c.process_noise_b = 1e-20;
  return c;
}

void BM_FdiTickBothChannels(benchmark::State& state) {
  const Data d = MakeData();
  Channel gyro(Config(true)), accel(Config(false));
  // Warm up past the settling period so the steady-state path is timed.
  for (int k = 0; k < 1000; ++k) {
    gyro.Update(d.zg[k % kSamples]);
    accel.Update(d.za[k % kSamples]);
  }
  if (!rocketsim::support::CountsAllocations())
    state.SkipWithError("the allocation counter is not live");
  const long a0 = rocketsim::support::AllocationCount();
  long ticks = 0;
  int k = 0;
  double sink = 0;
  for (auto _ : state) {
    const auto& og = gyro.Update(d.zg[k]);
    const auto& oa = accel.Update(d.za[k]);
    sink += og.fd_star + oa.fd_star;
    benchmark::DoNotOptimize(sink);
    k = (k + 1) & (kSamples - 1);
    ++ticks;
  }
  const long allocs = rocketsim::support::AllocationCount() - a0;
  state.counters["allocs_per_tick"] = double(allocs) / double(ticks);
  state.counters["n_trusted_g"] = gyro.n_trusted();
  state.counters["n_trusted_a"] = accel.n_trusted();
  if (allocs != 0) state.SkipWithError("heap allocation inside the FDI tick");
}
BENCHMARK(BM_FdiTickBothChannels)->Unit(benchmark::kNanosecond);

// One channel alone, for reference.
void BM_FdiTickAccelChannel(benchmark::State& state) {
  const Data d = MakeData();
  Channel accel(Config(false));
  for (int k = 0; k < 1000; ++k) accel.Update(d.za[k % kSamples]);
  if (!rocketsim::support::CountsAllocations())
    state.SkipWithError("the allocation counter is not live");
  const long a0 = rocketsim::support::AllocationCount();
  long ticks = 0;
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(accel.Update(d.za[k]).fd_star);
    k = (k + 1) & (kSamples - 1);
    ++ticks;
  }
  state.counters["allocs_per_tick"] =
      double(rocketsim::support::AllocationCount() - a0) / double(ticks);
}
BENCHMARK(BM_FdiTickAccelChannel)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
