// Wind: velocity of the air relative to the Earth, in local NED components (m/s), as a function
// of altitude (m, the geodetic height used everywhere else). The air-relative velocity of the
// vehicle is v_air = v_E - wind. North/east/down positive: a wind blowing toward the east (a
// "westerly") has a positive east component.
//
// Modes: None (still air), Constant (constant_ned_m_s at every altitude), Table (piecewise
// linear in altitude through (table_alt_m[i], table_ned_m_s[i]), clamped to the end values).
// Lookup is const, allocation-free, noexcept and thread-safe.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "dynamics/table.h"

namespace rocketsim::dynamics {

struct WindParams {
  enum class Mode { None, Constant, Table };
  Mode mode = Mode::None;
  Eigen::Vector3d constant_ned_m_s{0.0, 0.0, 0.0};
  std::vector<double> table_alt_m;             // strictly increasing, >= 1 entry (Table mode)
  std::vector<Eigen::Vector3d> table_ned_m_s;  // one NED vector per altitude
};

class Wind {
 public:
  // Throws std::invalid_argument on a non-finite constant, or (Table mode) a table that breaks
  // the Table1D rules; the message names the rule and the index.
  explicit Wind(const WindParams& params = {});

  Eigen::Vector3d VelocityNed(double alt_m) const noexcept;

 private:
  WindParams::Mode mode_;
  Eigen::Vector3d constant_ned_m_s_;
  std::optional<Table1DVector3> table_;
};

}  // namespace rocketsim::dynamics
