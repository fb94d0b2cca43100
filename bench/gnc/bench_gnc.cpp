// Flight-software micro-benchmarks: one strapdown navigation update and one onboard
// model tick (Predict: two right-hand-side evaluations of the nominal vehicle; Correct), at a
// mid-flight state of ascent_nominal (t = 60 s).
#include <benchmark/benchmark.h>

#include <vector>

#include "dynamics/gravity.h"
#include "dynamics/truth_simulation.h"
#include "gnc/navigation.h"
#include "gnc/onboard_model.h"
#include "scenarios/loader.h"

namespace {

using rocketsim::scenarios::LoadScenarioFile;

struct MidFlight {
  rocketsim::flight::Scenario s = LoadScenarioFile("ascent_nominal");
  rocketsim::dynamics::TruthSimulation sim{s.truth};
  rocketsim::dynamics::ModelOutputs out;
  MidFlight() {
    std::vector<rocketsim::dynamics::SimEvent> ev;
    for (int k = 1; k <= 6000; ++k) sim.Advance(0.01 * k, {}, &ev);  // to t = 60 s, uncontrolled
    sim.Outputs(&out);
  }
  rocketsim::gnc::NavState Nav() const {
    rocketsim::gnc::NavState x;
    x.t_s = out.t_s;
    x.p_IB_I = out.p_IB_I;
    x.v_IB_I = out.v_IB_I;
    x.q_IB = out.q_IB;
    return x;
  }
};

void BM_NavigationUpdate(benchmark::State& state) {
  const MidFlight m;
  const rocketsim::dynamics::Gravity g(m.s.truth.environment.gravity);
  rocketsim::gnc::StrapdownNavigator nav(m.sim.model().earth(), g, m.Nav());
  const Eigen::Vector3d dtheta = m.out.omega_IB_B * 0.01, dv = m.out.specific_force_imu_B * 0.01;
  const Eigen::Vector3d lever(18.0, 0.3, 0.0);
  for (auto _ : state) {
    nav.Update(dtheta, dv, 0.01, lever);
    benchmark::DoNotOptimize(nav.state());
  }
}
BENCHMARK(BM_NavigationUpdate)->Unit(benchmark::kMicrosecond);

void BM_OnboardModelTick(benchmark::State& state) {
  const MidFlight m;
  rocketsim::gnc::OnboardModel model(m.s.truth.environment, m.s.nominal_vehicle, m.s.onboard_model,
                                     m.out.omega_IB_B);
  const rocketsim::gnc::NavState x = m.Nav();
  const auto& d = m.sim.discrete();
  for (auto _ : state) {
    model.Predict(x, d, 0.01);
    model.Correct(m.out.omega_IB_B, m.out.specific_force_imu_B, 0.01);
    benchmark::DoNotOptimize(model.w_pred());
  }
}
BENCHMARK(BM_OnboardModelTick)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
