#include "gnc/guidance.h"

#include <cmath>

namespace rocketsim::gnc {

using dynamics::kPi;

Guidance::Guidance(GuidanceParams p) : p_(std::move(p)) {}

GuidanceCommand Guidance::Update(const FlightState& s) {
  const double t = s.t_s;
  // Active phase: the first whose end is after t; the last one continues past its end.
  int idx = static_cast<int>(p_.phases.size()) - 1;
  for (std::size_t i = 0; i < p_.phases.size(); ++i) {
    if (t < p_.phases[i].end_s) {
      idx = static_cast<int>(i);
      break;
    }
  }
  if (!started_) {
    last_cmd_ = {p_.azimuth_rad, 0.5 * kPi, 0.0};
    if (p_.roll_program) last_cmd_.yaw_rad = p_.roll_program->pad_azimuth_rad;
    started_ = true;
  }
  if (idx != phase_) {
    phase_ = idx;
    phase_start_s_ = (idx > 0) ? p_.phases[static_cast<std::size_t>(idx - 1)].end_s : 0.0;
    phase_start_cmd_ = last_cmd_;
  }

  dynamics::Euler321 cmd = phase_start_cmd_;
  if (idx >= 0) {
    const GuidancePhase& ph = p_.phases[static_cast<std::size_t>(idx)];
    const double dt = t - phase_start_s_;
    switch (ph.type) {
      case GuidancePhase::Type::Vertical:
        cmd = {p_.azimuth_rad, 0.5 * kPi, 0.0};
        if (p_.roll_program) {
          // Rotation about the local vertical (= the body axis while vertical): a roll.
          const RollProgram& r = *p_.roll_program;
          double frac = (t - r.start_s) / std::max(r.end_s - r.start_s, 1e-9);
          frac = std::clamp(frac, 0.0, 1.0);
          double d = std::remainder(p_.azimuth_rad - r.pad_azimuth_rad, 2.0 * kPi);
          cmd.yaw_rad = r.pad_azimuth_rad + frac * d;
        }
        break;
      case GuidancePhase::Type::Kick:
        cmd.yaw_rad = p_.azimuth_rad;
        cmd.pitch_rad = phase_start_cmd_.pitch_rad + ph.pitch_rate_rad_s * dt;
        cmd.roll_rad = 0.0;
        break;
      case GuidancePhase::Type::GravityTurn: {
        // Follow the flight-path angle of the Earth-relative velocity (zero angle of
        // attack in still air), blended in from the attitude held at the phase start.
        const Vec3& v = s.v_ned_m_s;
        const double gamma = std::atan2(-v.z(), std::hypot(v.x(), v.y()));
        const double w = 1.0 - std::exp(-dt / std::max(ph.blend_time_constant_s, 1e-9));
        cmd.yaw_rad = p_.azimuth_rad;
        cmd.pitch_rad = phase_start_cmd_.pitch_rad + w * (gamma - phase_start_cmd_.pitch_rad);
        cmd.roll_rad = 0.0;
        break;
      }
      case GuidancePhase::Type::Table:
        cmd.yaw_rad = ph.yaw_rad ? (*ph.yaw_rad)(t) : p_.azimuth_rad;
        cmd.pitch_rad = ph.pitch_rad ? (*ph.pitch_rad)(t) : phase_start_cmd_.pitch_rad;
        cmd.roll_rad = ph.roll_rad ? (*ph.roll_rad)(t) : 0.0;
        break;
    }
  }
  last_cmd_ = cmd;  // the programme without weaves is what the next phase starts from

  dynamics::Euler321 out = cmd;
  for (const Weave& w : p_.weaves) {
    if (t < w.start_s || t > w.end_s) continue;
    const double a = w.amplitude_rad * std::sin(2.0 * kPi * w.frequency_hz * (t - w.start_s));
    switch (w.axis) {
      case Weave::Axis::Roll:
        out.roll_rad += a;
        break;
      case Weave::Axis::Pitch:
        out.pitch_rad += a;
        break;
      case Weave::Axis::Yaw:
        out.yaw_rad += a;
        break;
    }
  }
  return {out, idx};
}

}  // namespace rocketsim::gnc
