// One Imu::Sample() call: 6 gyros + 6 accelerometers, Table 1 errors, white noise,
// Gauss-Markov drift on both types. Run with the default repetitions and read the
// median, e.g. ./bench_imu --benchmark_filter=BM_ImuSample
#include <benchmark/benchmark.h>

#include "sensors/imu.h"

namespace rs = rocketsim::sensors;

namespace {

rs::ImuConfig FullConfig(int n_per_type, bool extras, bool faults, bool gm = true) {
  rs::ImuConfig c;  // Table 1 errors, noise on
  if (n_per_type == 12) {
    c.gyro_axes.resize(12, 3);
    c.gyro_axes << rs::DodecahedronAxes(), -rs::DodecahedronAxes();
    c.accel_axes = c.gyro_axes;
  }
  for (rs::SensorErrorParams* p : {&c.gyro, &c.accel}) {
    if (gm) {
      p->gm_sigma = 0.5 * p->bias_sigma;
      p->gm_tau_s = 300.0;
    }
    if (extras) {
      p->quantum = 1e-7;
      p->saturation = 1e3;
    }
  }
  if (faults) {
    c.faults = {{rs::SensorKind::Accel, 0, rs::FaultType::Step, 0.0, 1e9, 5e-4},
                {rs::SensorKind::Gyro, 3, rs::FaultType::Ramp, 0.0, 1e9, 1e-7},
                {rs::SensorKind::Gyro, 5, rs::FaultType::NoiseScale, 0.0, 1e9, 3.0}};
  }
  return c;
}

void Run(benchmark::State& state, const rs::ImuConfig& c) {
  rs::Imu imu(c, 12345);
  rs::ImuSample out;
  int64_t tick = 0;
  Eigen::Vector3d w(0.01, -0.02, 0.03), f(25.0, 0.3, -0.4);
  for (auto _ : state) {
    imu.Sample(tick++, w, f, out);
    benchmark::DoNotOptimize(out.z_gyro.data());
    benchmark::DoNotOptimize(out.z_accel.data());
    benchmark::ClobberMemory();
    w.x() += 1e-9;  // the truth changes every tick
  }
  state.SetItemsProcessed(state.iterations());
}

// 6 + 6 sensors, all Eq. 1 errors, noise, Gauss-Markov (the budget case: <= 0.3 us).
void BM_ImuSample_6x6(benchmark::State& state) { Run(state, FullConfig(6, false, false)); }
// The paper's case: all Eq. 1 errors and noise, extras off (paper model).
void BM_ImuSample_6x6_NoGaussMarkov(benchmark::State& state) {
  Run(state, FullConfig(6, false, false, false));
}
// Plus quantisation, saturation and three active faults.
void BM_ImuSample_6x6_AllExtrasFaults(benchmark::State& state) {
  Run(state, FullConfig(6, true, true));
}
// 12 + 12 sensors (the maximum), everything on.
void BM_ImuSample_12x12_AllExtrasFaults(benchmark::State& state) {
  Run(state, FullConfig(12, true, true));
}

}  // namespace

BENCHMARK(BM_ImuSample_6x6)->Repetitions(10)->ReportAggregatesOnly(true);
BENCHMARK(BM_ImuSample_6x6_NoGaussMarkov)->Repetitions(10)->ReportAggregatesOnly(true);
BENCHMARK(BM_ImuSample_6x6_AllExtrasFaults)->Repetitions(10)->ReportAggregatesOnly(true);
BENCHMARK(BM_ImuSample_12x12_AllExtrasFaults)->Repetitions(10)->ReportAggregatesOnly(true);
