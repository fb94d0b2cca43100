#include "montecarlo/campaign_draw.h"

#include <cmath>
#include <limits>

#include "scenarios/loader.h"
#include "sensors/random.h"

namespace rocketsim::montecarlo {

using nlohmann::json;

namespace {

// The evaluation runs' stream and the calibration flights' (disjoint seeds).
constexpr std::uint64_t kRunStream = 0xCA3A16, kCalibrationStream = 0xCA11B8;

RunDraw Draw(const Campaign& c, std::uint64_t stream, long index) {
  // Every draw is made on every run, in this order, so that each quantity's stream does not
  // depend on the others' outcomes.
  sensors::Rng rng(sensors::DeriveSeed(c.seed, stream, static_cast<std::uint64_t>(index)));
  RunDraw d;
  d.seed = rng.engine()() % 2000000001ULL;
  const CampaignFaults& f = c.faults;
  const double u_fault = rng.Uniform(), u_ch = rng.Uniform(), u_sensor = rng.Uniform(),
               u_type = rng.Uniform(), u_size = rng.Uniform(), u_onset = rng.Uniform();
  d.fault = !f.channels.empty() && u_fault < f.probability;
  const double onset_draw = f.onset_s.Draw(u_onset);
  d.reference_start_s = d.fault ? std::max(0.0, onset_draw - 10.0) : onset_draw;
  d.drawn_onset_s = onset_draw;
  if (d.fault) {
    auto pick = [](double u, std::size_t n) {
      return std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)));
    };
    sensors::FaultSpec& s = d.spec;
    s.kind = f.channels[pick(u_ch, f.channels.size())];
    s.sensor_index =
        f.sensor_lo - 1 +
        static_cast<int>(pick(u_sensor, static_cast<std::size_t>(f.sensor_hi - f.sensor_lo + 1)));
    s.type = f.types[pick(u_type, f.types.size())];
    s.onset_s = f.onset_s.Draw(u_onset);
    const bool g = s.kind == sensors::SensorKind::Gyro;
    const double g0_mg = 1e-3 * dynamics::kG0;
    if (s.type == sensors::FaultType::Stuck) {
      d.size = std::numeric_limits<double>::quiet_NaN();  // none: the output holds its last value
    } else if (s.type == sensors::FaultType::Step) {
      d.size = (g ? f.step_gyro_deg_h : f.step_accel_mg).Draw(u_size);
      d.unit = g ? "deg_h" : "mg";
    } else {
      d.size = (g ? f.ramp_gyro_deg_h_per_s : f.ramp_accel_mg_per_s).Draw(u_size);
      d.unit = g ? "deg_h_per_s" : "mg_per_s";
    }
    s.magnitude = s.type == sensors::FaultType::Stuck
                      ? 0.0
                      : d.size * (g ? sensors::kDegPerHourToRadPerS : g0_mg);
  }
  const dynamics::Dispersions& sg = c.dispersion_sigma;
  dynamics::Dispersions& x = d.dispersions;
  x.thrust_scale = sg.thrust_scale * rng.Normal();
  x.isp_scale = sg.isp_scale * rng.Normal();
  x.dry_mass_scale = sg.dry_mass_scale * rng.Normal();
  for (int i = 0; i < 3; ++i) x.cg_offset_m[i] = sg.cg_offset_m[i] * rng.Normal();
  x.aero_axial_scale = sg.aero_axial_scale * rng.Normal();
  x.aero_normal_scale = sg.aero_normal_scale * rng.Normal();
  x.aero_moment_scale = sg.aero_moment_scale * rng.Normal();
  // Relative dispersions stay above -1 (a 0.5 sigma cap makes that a > 2-sigma tail only).
  for (double* v : {&x.thrust_scale, &x.isp_scale, &x.dry_mass_scale, &x.aero_axial_scale,
                    &x.aero_normal_scale, &x.aero_moment_scale}) {
    *v = std::max(*v, -0.9);
  }
  return d;
}

}  // namespace

RunDraw DrawRun(const Campaign& c, long index) { return Draw(c, kRunStream, index); }

RunDraw DrawCalibrationRun(const Campaign& c, long index) {
  RunDraw d = Draw(c, kCalibrationStream, index);
  d.fault = false;
  d.spec = sensors::FaultSpec{};
  d.size = std::numeric_limits<double>::quiet_NaN();
  d.unit.clear();
  return d;
}

flight::Scenario CampaignRunScenario(const Campaign& c, long index, RunDraw* draw, int config) {
  const RunDraw d = DrawRun(c, index);
  if (draw) *draw = d;
  return DrawScenario(c, index, d, config);
}

flight::Scenario DrawScenario(const Campaign& c, long index, const RunDraw& d, int config) {
  flight::Scenario s = c.configs[static_cast<std::size_t>(config < 0 ? c.fly : config)]
                           .scenarios[c.SweepIndex(index)];
  s.name = c.name + "_run" + std::to_string(index);
  s.seed = d.seed;
  s.imu->faults.clear();
  if (d.fault) s.imu->faults.push_back(d.spec);
  if (d.dispersions.any() || c.dispersion_sigma.any()) {
    s.dispersions = d.dispersions;
    s.truth.vehicle = dynamics::ApplyDispersions(s.nominal_vehicle, d.dispersions);
  }
  return s;
}

}  // namespace rocketsim::montecarlo
