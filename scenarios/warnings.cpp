#include "scenarios/warnings.h"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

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
  return w;
}

}  // namespace rocketsim::scenarios
