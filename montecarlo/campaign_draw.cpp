#include "montecarlo/campaign_draw.h"

#include <cmath>
#include <limits>

#include "fdi/design.h"
#include "scenarios/loader.h"
#include "sensors/random.h"

namespace rocketsim::montecarlo {

using nlohmann::json;

double SizeRange::Draw(double u) const {
  if (distribution == Distribution::LogUniform) return lo * std::pow(hi / lo, u);
  return lo + (hi - lo) * u;
}

void FillYardstick(const sensors::ImuConfig& imu, MinStepYardstick* y) {
  auto one = [&](const sensors::MatN3& axes, const sensors::SensorErrorParams& p) {
    const double sigma = p.noise_density_per_sqrt_s ? sensors::NoiseSigmaFromDensity(
                                                          *p.noise_density_per_sqrt_s, imu.rate_hz)
                                                    : p.noise_sigma;
    std::vector<double> out;
    if (!(sigma > 0.0)) return out;
    fdi::DesignInput in;
    in.H = axes;
    in.noise_sigma = sigma;
    in.pfa = y->pfa;
    in.pd = y->pd;
    in.max_isolations = 0;  // the full set only
    in.mc_samples = 1;      // its isolation probabilities are not used
    // The table kept alive: a range-for over a member of a temporary's element would read
    // freed memory.
    const std::vector<fdi::SetDesign> table = fdi::DesignTable(in);
    for (const fdi::SensorDesign& r : table.front().rows) out.push_back(r.min_step);
    return out;
  };
  y->gyro = one(imu.gyro_axes, imu.gyro);
  y->accel = one(imu.accel_axes, imu.accel);
}

namespace {

// The faulty sensor's min_step (SI), NaN without one.
double MinStepOf(const Campaign& c, const sensors::FaultSpec& s) {
  const std::vector<double>& m = c.faults.min_step.Of(s.kind);
  const auto i = static_cast<std::size_t>(s.sensor_index);
  return i < m.size() ? m[i] : std::numeric_limits<double>::quiet_NaN();
}

// The drawn fault's size: its magnitude (SI), d->size in d->unit and d->size_min_step.
void DrawSize(const Campaign& c, double u_size, RunDraw* d) {
  const CampaignFaults& f = c.faults;
  sensors::FaultSpec& s = d->spec;
  if (s.type == sensors::FaultType::Stuck) {
    d->size = std::numeric_limits<double>::quiet_NaN();  // none: the output holds its last value
    s.magnitude = 0.0;
    return;
  }
  const bool g = s.kind == sensors::SensorKind::Gyro, step = s.type == sensors::FaultType::Step;
  const double to_si = g ? sensors::kDegPerHourToRadPerS : 1e-3 * dynamics::kG0;
  d->unit = std::string(g ? "deg_h" : "mg") + (step ? "" : "_per_s");
  // A ramp's size in min_step is the step it reaches ramp_time_s after the onset.
  const double per_time = step ? 1.0 : f.min_step.ramp_time_s;
  const double min_step = MinStepOf(c, s);
  if (f.size_in_min_step) {
    d->size_min_step = f.size_min_step.Draw(u_size);
    s.magnitude = d->size_min_step * min_step / per_time;
    d->size = s.magnitude / to_si;
    return;
  }
  d->size = (step ? (g ? f.step_gyro_deg_h : f.step_accel_mg)
                  : (g ? f.ramp_gyro_deg_h_per_s : f.ramp_accel_mg_per_s))
                .Draw(u_size);
  s.magnitude = d->size * to_si;
  d->size_min_step = s.magnitude * per_time / min_step;  // NaN without a yardstick
}

}  // namespace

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
    DrawSize(c, u_size, &d);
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
  d.size_min_step = std::numeric_limits<double>::quiet_NaN();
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
