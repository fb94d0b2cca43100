#include "dynamics/earth.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rocketsim::dynamics {
namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("EarthParams: " + what);
}

double CheckedRadius(const EarthParams& p) {
  const bool sphere = p.shape == EarthParams::Shape::Sphere;
  const double r = sphere ? p.sphere_radius_m : p.equatorial_radius_m;
  Require(std::isfinite(r) && r > 0.0,
          std::string(sphere ? "sphere_radius_m" : "equatorial_radius_m") +
              " must be positive and finite, got " + std::to_string(r));
  return r;
}

double CheckedFlattening(const EarthParams& p) {
  if (p.shape == EarthParams::Shape::Sphere) return 0.0;
  Require(std::isfinite(p.flattening) && p.flattening >= 0.0 && p.flattening < 1.0,
          "flattening must be in [0, 1), got " + std::to_string(p.flattening));
  return p.flattening;
}

}  // namespace

Earth::Earth(const EarthParams& params)
    : params_(params),
      a_(CheckedRadius(params)),
      f_(CheckedFlattening(params)),
      geocentric_(a_, f_) {
  Require(std::isfinite(params.rotation_rate_rad_s),
          "rotation_rate_rad_s must be finite, got " + std::to_string(params.rotation_rate_rad_s));
}

Eigen::Vector3d Earth::GeodeticToEcef(double lat_rad, double lon_rad, double h_m) const noexcept {
  // Closed form (no need for GeographicLib's degree interface here):
  // N = a / sqrt(1 - e^2 sin^2 lat) is the prime-vertical radius of curvature.
  const double e2 = f_ * (2.0 - f_);
  const double sl = std::sin(lat_rad), cl = std::cos(lat_rad);
  const double n = a_ / std::sqrt(1.0 - e2 * sl * sl);
  return {(n + h_m) * cl * std::cos(lon_rad), (n + h_m) * cl * std::sin(lon_rad),
          (n * (1.0 - e2) + h_m) * sl};
}

Geodetic Earth::EcefToGeodetic(const Eigen::Vector3d& p_E) const noexcept {
  double lat_deg = 0.0, lon_deg = 0.0, h = 0.0;
  geocentric_.Reverse(p_E.x(), p_E.y(), p_E.z(), lat_deg, lon_deg, h);
  return {lat_deg / kDegPerRad, lon_deg / kDegPerRad, h};
}

Eigen::Matrix3d Earth::R_EN(double lat_rad, double lon_rad) noexcept {
  const double sl = std::sin(lat_rad), cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad), co = std::cos(lon_rad);
  Eigen::Matrix3d r;
  //     north        east   down
  r << -sl * co, -so, -cl * co, -sl * so, co, -cl * so, cl, 0.0, -sl;
  return r;
}

Eigen::Matrix3d Earth::R_IE(double t_s) const noexcept {
  const double th = params_.rotation_rate_rad_s * t_s;
  const double c = std::cos(th), s = std::sin(th);
  Eigen::Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

Eigen::Vector3d Earth::PositionEcefToInertial(const Eigen::Vector3d& p_E,
                                              double t_s) const noexcept {
  return R_IE(t_s) * p_E;
}

Eigen::Vector3d Earth::PositionInertialToEcef(const Eigen::Vector3d& p_I,
                                              double t_s) const noexcept {
  return R_IE(t_s).transpose() * p_I;
}

Eigen::Vector3d Earth::VelocityEcefToInertial(const Eigen::Vector3d& p_E,
                                              const Eigen::Vector3d& v_E,
                                              double t_s) const noexcept {
  // omega_IE has the same components in E and I (it lies along the common z axis).
  return R_IE(t_s) * (v_E + omega_IE_I().cross(p_E));
}

Eigen::Vector3d Earth::VelocityInertialToEcef(const Eigen::Vector3d& p_I,
                                              const Eigen::Vector3d& v_I,
                                              double t_s) const noexcept {
  return R_IE(t_s).transpose() * (v_I - omega_IE_I().cross(p_I));
}

}  // namespace rocketsim::dynamics
