// Fault sizes of campaigns in units of the layout's detectability (faults.size): the min_step
// yardstick against the closed form of a symmetric layout, the log-uniform draws against
// their distribution (Kolmogorov-Smirnov), steps, ramps and stuck outputs in runs.csv's
// fault_size_min_step, physical ranges drawn log-uniformly, and the validation of the keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/non_central_chi_squared.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "input/yaml_reader.h"
#include "montecarlo/campaign.h"
#include "montecarlo/campaign_draw.h"
#include "montecarlo/campaign_file.h"
#include "sensors/imu.h"

namespace {

using rocketsim::input::InputError;
using rocketsim::montecarlo::Campaign;
using rocketsim::montecarlo::DrawRun;
using rocketsim::montecarlo::ParseCampaign;
using rocketsim::montecarlo::RunDraw;
namespace sensors = rocketsim::sensors;

const std::string kHead = R"(name: sizes
scenario: paper_no_fault
set: ["duration_s=40", "navigation.csv=false", "fdi.csv=false"]
runs: 4000
seed: 11
)";
const std::string kFaults = R"(faults:
  probability: 1.0
  channels: [gyro, accel]
  sensors: [1, 6]
  types: [step, ramp, stuck]
  onset_s: [8, 30]
  size: {unit: min_step, distribution: log_uniform, range: [0.3, 30], pfa: 1.0e-6, pd: 0.5, ramp_time_s: 5}
)";
const std::string kTail = R"(configurations:
  - {name: raw, decide: raw}
fly: raw
)";

Campaign Parse(const std::string& faults) {
  return ParseCampaign(kHead + faults + kTail, "sizes.yaml", 0, {});
}

// The per-sample min_step of a 6-sensor layout with H^T H = 2 I (the dodecahedron's):
// Q_jj = 1 - 3/6, lambda with P(chi'^2(3, lambda) > T) = pd, T = chi^2(3) quantile 1 - pfa.
double SymmetricMinStep(double sigma, double pfa, double pd) {
  namespace bm = boost::math;
  const double t = bm::quantile(bm::complement(bm::chi_squared(3), pfa));
  auto f = [&](double lambda) {
    return bm::cdf(bm::complement(bm::non_central_chi_squared(3, lambda), t)) - pd;
  };
  boost::math::tools::eps_tolerance<double> tol(40);
  const auto r = boost::math::tools::bisect(f, 1e-6, 1e4, tol);
  return sigma * std::sqrt(0.5 * (r.first + r.second) / 0.5);
}

TEST(CampaignSizes, MinStepIsTheLayoutsDetectabilityAtTheNoiseSigma) {
  const Campaign c = Parse(kFaults);
  ASSERT_EQ(c.faults.min_step.gyro.size(), 6u);
  ASSERT_EQ(c.faults.min_step.accel.size(), 6u);
  const sensors::SensorErrorParams g = sensors::PaperTable1Gyro(), a = sensors::PaperTable1Accel();
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(c.faults.min_step.gyro[i], SymmetricMinStep(g.noise_sigma, 1e-6, 0.5),
                1e-6 * c.faults.min_step.gyro[i]);
    EXPECT_NEAR(c.faults.min_step.accel[i], SymmetricMinStep(a.noise_sigma, 1e-6, 0.5),
                1e-6 * c.faults.min_step.accel[i]);
  }
}

// ln(size) of the log-uniform draws is uniform on [ln 0.3, ln 30]: the Kolmogorov-Smirnov
// distance of the step and ramp draws stays under its 0.1 % critical value 1.949 / sqrt(n).
// Magnitudes are size x min_step (steps) and size x min_step / ramp_time_s (ramps).
TEST(CampaignSizes, LogUniformDrawsAreUniformInLogAndScaleTheMagnitude) {
  const Campaign c = Parse(kFaults);
  std::vector<double> u;
  long stuck = 0;
  for (long i = 0; i < c.runs; ++i) {
    const RunDraw d = DrawRun(c, i);
    ASSERT_TRUE(d.fault);
    if (d.spec.type == sensors::FaultType::Stuck) {
      EXPECT_TRUE(std::isnan(d.size_min_step));
      ++stuck;
      continue;
    }
    const double m =
        c.faults.min_step.Of(d.spec.kind)[static_cast<std::size_t>(d.spec.sensor_index)];
    const double per = d.spec.type == sensors::FaultType::Ramp ? 5.0 : 1.0;
    EXPECT_NEAR(d.spec.magnitude, d.size_min_step * m / per, 1e-12 * d.spec.magnitude);
    u.push_back(std::log(d.size_min_step / 0.3) / std::log(100.0));
  }
  EXPECT_GT(stuck, 0);
  std::sort(u.begin(), u.end());
  const double n = static_cast<double>(u.size());
  double ks = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    ks = std::max({ks, std::abs(u[i] - i / n), std::abs((i + 1) / n - u[i])});
  }
  EXPECT_LT(ks, 1.949 / std::sqrt(n)) << "n " << n;
  EXPECT_GE(u.front(), 0.0);
  EXPECT_LT(u.back(), 1.0);
}

// Physical ranges may be drawn log-uniformly; their size in min_step is the magnitude over
// min_step (a ramp's rate times ramp_time_s, default 10 s).
TEST(CampaignSizes, PhysicalLogUniformDrawsAndTheirSizeInMinStep) {
  const Campaign c = Parse(R"(faults:
  probability: 1.0
  channels: [gyro]
  sensors: [1, 6]
  types: [step, ramp]
  onset_s: [8, 30]
  step: {gyro_deg_h: [0.01, 1], distribution: log_uniform}
  ramp: {gyro_deg_h_per_s: [0.001, 0.02]}
)");
  std::vector<double> u;
  for (long i = 0; i < 2000; ++i) {
    const RunDraw d = DrawRun(c, i);
    const double m = c.faults.min_step.gyro[static_cast<std::size_t>(d.spec.sensor_index)];
    const bool step = d.spec.type == sensors::FaultType::Step;
    EXPECT_NEAR(d.size_min_step, d.spec.magnitude * (step ? 1.0 : 10.0) / m,
                1e-12 * d.size_min_step);
    EXPECT_EQ(d.unit, step ? "deg_h" : "deg_h_per_s");
    if (step) u.push_back(std::log(d.size / 0.01) / std::log(100.0));
  }
  std::sort(u.begin(), u.end());
  const double n = static_cast<double>(u.size());
  double ks = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i)
    ks = std::max({ks, std::abs(u[i] - i / n), std::abs((i + 1) / n - u[i])});
  EXPECT_LT(ks, 1.949 / std::sqrt(n));
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST(CampaignSizes, BadSizesNameFileLineKeyAndRule) {
  const std::string size_line =
      "  size: {unit: min_step, distribution: log_uniform, range: [0.3, 30], pfa: 1.0e-6, pd: "
      "0.5, ramp_time_s: 5}";
  struct Case {
    std::string faults, key, rule;
    int line;
  };
  const std::vector<Case> cases = {
      {Replace(kFaults, "range: [0.3, 30]", "range: [30, 0.3]"), "faults.size.range[1]",
       "increasing", 12},
      {Replace(kFaults, "range: [0.3, 30]", "range: [0, 30]"), "faults.size.range[0]", "> 0", 12},
      {Replace(kFaults, "range: [0.3, 30]", "range: [0.3]"), "faults.size.range", "", 12},
      {Replace(kFaults, "pd: 0.5", "pd: 1"), "faults.size.pd", "", 12},
      {Replace(kFaults, "unit: min_step", "unit: furlong"), "faults.size.unit", "min_step", 12},
      {kFaults + "  step: {gyro_deg_h: [0.01, 1], accel_mg: [0.01, 1]}\n", "faults.step",
       "not with size.unit min_step", 13},
      {Replace(kFaults, size_line, "  size: {unit: physical, range: [1, 2]}"), "faults.size.range",
       "only with unit min_step", 12},
      {kFaults + "  size_bins_min_step: [1, 0.5, 3]\n", "faults.size_bins_min_step[1]",
       "increasing", 13},
      {Replace(Replace(kFaults, size_line,
                       "  step: {gyro_deg_h: [0, 1], accel_mg: [0.1, 1], distribution: "
                       "log_uniform}"),
               "[step, ramp, stuck]", "[step]"),
       "faults.step.gyro_deg_h", "log_uniform needs low > 0", 12},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.faults);
    try {
      Parse(k.faults);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "sizes.yaml");
      EXPECT_EQ(e.line(), k.line);
      EXPECT_EQ(e.key(), k.key);
      EXPECT_NE(e.rule().find(k.rule), std::string::npos) << e.what();
    }
  }
}

}  // namespace
