#include "dynamics/gravity.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rocketsim::dynamics {
namespace {

constexpr double kWgs84Flattening = 1.0 / 298.257223563;
constexpr double kWgs84RotationRate_rad_s = 7.292115e-5;

const GravityParams& Validated(const GravityParams& p) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("GravityParams: " + what);
  };
  if (!(std::isfinite(p.gm_m3_s2) && p.gm_m3_s2 > 0.0)) {
    fail("gm_m3_s2 must be positive and finite, got " + std::to_string(p.gm_m3_s2));
  }
  if (!(std::isfinite(p.reference_radius_m) && p.reference_radius_m > 0.0)) {
    fail("reference_radius_m must be positive and finite, got " +
         std::to_string(p.reference_radius_m));
  }
  if (!std::isfinite(p.j2)) fail("j2 must be finite, got " + std::to_string(p.j2));
  return p;
}

GeographicLib::NormalGravity MakeNormal(const GravityParams& p) {
  if (p.model != GravityParams::Model::NormalGravity) return {};
  return GeographicLib::NormalGravity(p.reference_radius_m, p.gm_m3_s2, kWgs84RotationRate_rad_s,
                                      kWgs84Flattening, /*geometricp=*/true);
}

}  // namespace

Gravity::Gravity(const GravityParams& params)
    : params_(Validated(params)), normal_(MakeNormal(params)) {}

Eigen::Vector3d Gravity::GravitationEcef(const Eigen::Vector3d& p_E) const noexcept {
  switch (params_.model) {
    case GravityParams::Model::None:
      return Eigen::Vector3d::Zero();
    case GravityParams::Model::PointMass: {
      const double r2 = p_E.squaredNorm();
      return (-params_.gm_m3_s2 / (r2 * std::sqrt(r2))) * p_E;
    }
    case GravityParams::Model::J2: {
      const double r2 = p_E.squaredNorm();
      const double k = -params_.gm_m3_s2 / (r2 * std::sqrt(r2));
      const double c = 1.5 * params_.j2 * params_.reference_radius_m * params_.reference_radius_m /
                       r2;                       // 1.5 J2 (a/r)^2
      const double s2 = p_E.z() * p_E.z() / r2;  // z^2 / r^2
      const double kxy = k * (1.0 - c * (5.0 * s2 - 1.0));
      const double kz = k * (1.0 - c * (5.0 * s2 - 3.0));
      return {kxy * p_E.x(), kxy * p_E.y(), kz * p_E.z()};
    }
    case GravityParams::Model::NormalGravity:
      break;
  }
  double gx = 0.0, gy = 0.0, gz = 0.0;
  normal_.V0(p_E.x(), p_E.y(), p_E.z(), gx, gy, gz);
  return {gx, gy, gz};
}

double Gravity::PotentialEcef(const Eigen::Vector3d& p_E) const noexcept {
  switch (params_.model) {
    case GravityParams::Model::None:
      return 0.0;
    case GravityParams::Model::PointMass:
      return params_.gm_m3_s2 / p_E.norm();
    case GravityParams::Model::J2: {
      const double r2 = p_E.squaredNorm();
      const double a2_r2 = params_.reference_radius_m * params_.reference_radius_m / r2;
      return params_.gm_m3_s2 / std::sqrt(r2) *
             (1.0 - 0.5 * params_.j2 * a2_r2 * (3.0 * p_E.z() * p_E.z() / r2 - 1.0));
    }
    case GravityParams::Model::NormalGravity:
      break;
  }
  double gx = 0.0, gy = 0.0, gz = 0.0;
  return normal_.V0(p_E.x(), p_E.y(), p_E.z(), gx, gy, gz);
}

}  // namespace rocketsim::dynamics
