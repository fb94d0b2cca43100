#include "scenarios/warnings.h"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

#include "dynamics/earth.h"
#include "fdi/glt.h"

namespace rocketsim::scenarios {

namespace {

std::string Num(double v, const char* fmt = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

void FaultWarnings(const flight::Scenario& s, double t_end, std::vector<Warning>* out) {
  if (!s.imu) return;
  for (std::size_t i = 0; i < s.imu->faults.size(); ++i) {
    const auto& f = s.imu->faults[i];
    const std::string key = "imu.faults[" + std::to_string(i) + "]";
    if (f.onset_s >= t_end) {
      out->push_back({key + ".onset_s", "the fault starts at " + Num(f.onset_s) +
                                            " s, at or after the end of the flight (" + Num(t_end) +
                                            " s): it never acts"});
    } else if (f.end_s <= s.truth.initial.t0_s) {
      out->push_back({key + ".end_s", "the fault ends at " + Num(f.end_s) +
                                          " s, before the flight starts (" +
                                          Num(s.truth.initial.t0_s) + " s): it never acts"});
    }
  }
}

void PfaWarning(const flight::Scenario& s, const flight::Scenario::FdiChannelSpec& spec,
                const char* channel, std::vector<Warning>* out) {
  if (!spec.enabled || !s.imu) return;
  const fdi::ChannelConfig& c = spec.config;
  const bool gyro = std::string(channel) == "gyro";
  const int n = static_cast<int>(gyro ? s.imu->gyro_axes.rows() : s.imu->accel_axes.rows());
  const int dof = n - 3;
  if (dof < 1) return;
  const double samples = std::max(0.0, s.duration_s * s.tick_rate_hz - c.settle_ticks);
  const boost::math::chi_squared chi(dof);
  const double threshold = c.threshold ? *c.threshold : fdi::ChiSquareThreshold(dof, c.pfa);
  const double expected =
      ExpectedFalseAlarms(threshold, dof, c.persistence_m, c.persistence_n, samples);
  if (!(expected > 0.1)) return;
  const std::string key = std::string("fdi.") + channel + (c.threshold ? ".threshold" : ".pfa");
  // The pfa that keeps the expectation at 0.1 (single-sample rule; with persistence, less strict).
  const double pfa_ok = samples > 0 ? 0.1 / samples : 1.0;
  std::string msg = (c.threshold ? "threshold " + Num(*c.threshold) + " (pfa " +
                                       Num(cdf(complement(chi, threshold)), "%.2g") + " per sample)"
                                 : "pfa " + Num(c.pfa, "%.2g") + " per sample") +
                    (c.persistence_n > 1 ? " with " + std::to_string(c.persistence_m) + "-of-" +
                                               std::to_string(c.persistence_n) + " persistence"
                                         : "") +
                    " predicts " + Num(expected, "%.3g") +
                    " false alarms per flight on noise alone (" + Num(samples, "%.0f") +
                    " decision samples after settling); each can exclude a healthy sensor";
  if (c.persistence_n <= 1) msg += ". pfa <= " + Num(pfa_ok, "%.2g") + " keeps it under 0.1";
  out->push_back({key, msg});
}

void OutputRateWarning(const flight::Scenario& s, std::vector<Warning>* out) {
  if (!s.output.trajectory) return;
  const double rows = s.duration_s * s.output.trajectory_rate_hz;
  if (rows >= 10.0) return;
  out->push_back({"output.trajectory_rate_hz", Num(s.output.trajectory_rate_hz) + " Hz gives " +
                                                   Num(std::floor(rows) + 1, "%.0f") +
                                                   " trajectory rows over the " +
                                                   Num(s.duration_s) +
                                                   " s flight: staging, manoeuvres and faults fall "
                                                   "between rows (events.csv still has them)"});
}

void BurnWarning(const flight::Scenario& s, double t_end, std::vector<Warning>* out) {
  const auto& stages = s.truth.vehicle.stages;
  double prev_sep = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const auto& st = stages[i];
    const double ign =
        st.ignition_after_separation ? prev_sep + st.ignition_time_s : st.ignition_time_s;
    double burnout = ign;
    if (st.engine) burnout = ign + dynamics::BurnDuration(*st.engine, st.propellant_mass_kg);
    using Sep = dynamics::StageParams::Separation;
    const double sep = st.separation == Sep::AtTime      ? st.separation_time_s
                       : st.separation == Sep::AtBurnout ? burnout + st.separation_time_s
                                                         : std::numeric_limits<double>::infinity();
    // Booster groups burn beside the core: the core's ignition does not wait for them.
    if (!st.boosters) prev_sep = sep;
    if (st.engine && ign < t_end && std::isfinite(burnout) && burnout > t_end + 1e-9) {
      out->push_back(
          {"vehicle.stages[" + std::to_string(i) + "]",
           "stage '" + st.name + "' burns until about " + Num(burnout, "%.1f") +
               " s (nominal: its propellant at its mass flow), after the flight ends at " +
               Num(t_end) + " s: the flight stops mid-burn (raise duration_s to see burnout)"});
      return;
    }
  }
}

// A stage's full mass (all boosters of a group).
double StageMass(const dynamics::StageParams& st) {
  const double one =
      st.mass_table ? st.mass_table->mass_kg.front() : st.dry.mass_kg + st.propellant_mass_kg;
  return one * (st.boosters ? st.boosters->count() : 1);
}

// The ideal (lossless, vacuum) delta-v of stage i burning its propellant with the stages
// above it attached: ve ln(m0 / (m0 - m_prop)), ve = vacuum thrust over mass flow at ignition.
double IdealDeltaV(const std::vector<dynamics::StageParams>& stages, std::size_t i) {
  const auto& st = stages[i];
  if (!st.engine) return 0.0;
  double m0 = 0.0;
  for (std::size_t j = i; j < stages.size(); ++j) m0 += StageMass(stages[j]);
  const double prop = st.propellant_mass_kg * (st.boosters ? st.boosters->count() : 1);
  const double mdot = dynamics::MassFlow(*st.engine, 0.0);
  if (!(mdot > 0.0) || !(m0 > prop)) return 0.0;
  return dynamics::VacuumThrust(*st.engine, 0.0) / mdot * std::log(m0 / (m0 - prop));
}

// The target orbit against the launch site and the propellant (docs/guidance.md, check
// warnings): an inclination below the site's latitude, and a first-order delta-v budget.
void OrbitWarnings(const flight::Scenario& s, std::vector<Warning>* out) {
  if (!s.guidance.enabled || !s.guidance.orbit) return;
  const gnc::OrbitGuidanceParams& p = *s.guidance.orbit;
  const dynamics::Earth earth(s.truth.environment.earth);
  const dynamics::Vec3 site =
      earth.GeodeticToEcef(s.truth.initial.lat_rad, s.truth.initial.lon_rad, s.truth.initial.alt_m);
  const double lat = std::asin(site.z() / site.norm());  // geocentric, as the orbit plane sees it
  if (p.target.inclination_rad) {
    const double i = *p.target.inclination_rad;
    const double reach = std::min(i, dynamics::kPi - i);
    if (std::fabs(lat) > reach + 1e-9) {
      out->push_back(
          {"guidance.orbit.inclination_deg",
           "the target inclination " + Num(i * dynamics::kRadToDeg) +
               " deg is below the launch site's latitude (" +
               Num(std::fabs(lat) * dynamics::kRadToDeg) +
               " deg geocentric): no orbit of that inclination passes over the site; the guidance "
               "flies the closest plane (inclination = the latitude where it starts) and the "
               "run's orbit status reads target_unreachable"});
    }
  }
  const auto& stages = s.truth.vehicle.stages;
  std::size_t guided = stages.size();
  for (std::size_t k = 0; k < stages.size(); ++k) {
    if (stages[k].name == p.stage) guided = k;
  }
  if (guided == stages.size()) return;
  // Available: the guided stage's ideal delta-v. Needed: the target's perigee speed less an
  // upper bound of the speed at the guided stage's ignition (the lower stages' ideal delta-v,
  // no gravity or drag loss, plus the whole of the Earth's rotation at the site), so that the
  // warning never fires on a vehicle that can make the orbit; the real losses (1 to 2 km/s
  // to low orbit) make the shortfall larger than it says.
  const double available = IdealDeltaV(stages, guided);
  double lower = 0.0;
  for (std::size_t k = 0; k < guided; ++k) lower += IdealDeltaV(stages, k);
  const double rotation =
      s.truth.environment.earth.rotation_rate_rad_s * std::hypot(site.x(), site.y());
  const double rp = p.reference_radius_m + p.target.perigee_alt_m;
  const double a = p.reference_radius_m + 0.5 * (p.target.perigee_alt_m + p.target.apogee_alt_m);
  const double v_perigee = std::sqrt(p.mu_m3_s2 * (2.0 / rp - 1.0 / a));
  const double needed = v_perigee - lower - rotation;
  if (available >= needed) return;
  out->push_back(
      {"guidance.orbit",
       "stage '" + p.stage + "' carries " + Num(available, "%.0f") +
           " m/s of ideal delta-v, short of the at least " + Num(needed, "%.0f") +
           " m/s the target needs (perigee speed " + Num(v_perigee, "%.0f") + " m/s less at most " +
           Num(lower + rotation, "%.0f") +
           " m/s at its ignition: the lower stages' ideal delta-v and the Earth's rotation): "
           "the propellant runs out before the cut-off (orbit status propellant_exhausted)"});
}

}  // namespace

double ExpectedFalseAlarms(double threshold, int dof, int m, int n, double n_samples) {
  const boost::math::chi_squared chi(dof);
  const double p = cdf(complement(chi, threshold));
  if (p <= 0.0) return 0.0;
  n = std::max(n, 1);
  m = std::clamp(m, 1, n);
  // P(Binomial(n, p) >= m) = I_p(m, n - m + 1).
  const double p_alarm = m == n && n == 1 ? p : boost::math::ibeta(m, n - m + 1, p);
  return n_samples * p_alarm;
}

std::vector<Warning> ScenarioWarnings(const flight::Scenario& s) {
  std::vector<Warning> w;
  const double t_end = s.truth.initial.t0_s + s.duration_s;
  FaultWarnings(s, t_end, &w);
  PfaWarning(s, s.fdi_gyro, "gyro", &w);
  PfaWarning(s, s.fdi_accel, "accel", &w);
  OutputRateWarning(s, &w);
  BurnWarning(s, t_end, &w);
  OrbitWarnings(s, &w);
  return w;
}

}  // namespace rocketsim::scenarios
