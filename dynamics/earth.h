// Earth shape and rotation: geodetic <-> ECEF, local NED axes, ECEF <-> inertial.
//
// Frames (docs/glossary.md):
//   E  ECEF: origin at the Earth's centre, z along the spin axis (north), x through lat 0, lon 0.
//   I  inertial: equal to E at t = 0; E rotates relative to I about z at +omega (eastward).
//   N  local geodetic North-East-Down at a point: x north, y east, z down along minus the outward
//      normal of the ellipsoid (for the sphere, toward the centre).
// Rotation convention: R_AB maps components in B to components in A, v_A = R_AB v_B; R_BA is
// its transpose. Angles in radians, lengths in metres, time in seconds.
//
// All methods are const, allocation-free and do not throw; an Earth may be shared by threads.
#pragma once

#include <Eigen/Core>
#include <GeographicLib/Geocentric.hpp>

namespace rocketsim::dynamics {

struct EarthParams {
  enum class Shape { Wgs84, Sphere };
  Shape shape = Shape::Wgs84;
  // Wgs84: ellipsoid with these two values (defaults = WGS-84).
  double equatorial_radius_m = 6378137.0;
  double flattening = 1.0 / 298.257223563;
  // Sphere: radius (default = IUGG mean Earth radius); the two values above are ignored.
  double sphere_radius_m = 6371008.8;
  // Rotation rate of E relative to I about +z (WGS-84 value); 0 = non-rotating Earth.
  double rotation_rate_rad_s = 7.292115e-5;
};

struct Geodetic {
  double lat_rad;  // geodetic latitude, [-pi/2, pi/2]
  double lon_rad;  // longitude, [-pi, pi]
  double alt_m;    // height above the ellipsoid (sphere) along its normal
};

class Earth {
 public:
  // Throws std::invalid_argument if a radius is not positive and finite, the flattening is not in
  // [0, 1), or the rotation rate is not finite.
  explicit Earth(const EarthParams& params = {});

  const EarthParams& params() const noexcept { return params_; }
  double equatorial_radius_m() const noexcept { return a_; }
  double polar_radius_m() const noexcept { return a_ * (1.0 - f_); }
  double flattening() const noexcept { return f_; }

  // Position of a geodetic point in ECEF components, p_E (m).
  Eigen::Vector3d GeodeticToEcef(double lat_rad, double lon_rad, double h_m) const noexcept;
  Eigen::Vector3d GeodeticToEcef(const Geodetic& g) const noexcept {
    return GeodeticToEcef(g.lat_rad, g.lon_rad, g.alt_m);
  }
  // Geodetic coordinates of an ECEF position (exact inverse, GeographicLib::Geocentric).
  Geodetic EcefToGeodetic(const Eigen::Vector3d& p_E) const noexcept;

  // R_EN: maps local NED components at (lat, lon) to ECEF components. Its columns are the north,
  // east and down unit vectors expressed in E.
  static Eigen::Matrix3d R_EN(double lat_rad, double lon_rad) noexcept;

  // R_IE(t): maps ECEF components to inertial components at time t (rotation about z by +omega t;
  // R_IE(0) = identity).
  Eigen::Matrix3d R_IE(double t_s) const noexcept;
  // Angular velocity of E relative to I; the same components in I and in E: (0, 0, omega).
  Eigen::Vector3d omega_IE_I() const noexcept { return {0.0, 0.0, params_.rotation_rate_rad_s}; }

  // Position transforms at time t: p_I = R_IE(t) p_E and p_E = R_EI(t) p_I.
  Eigen::Vector3d PositionEcefToInertial(const Eigen::Vector3d& p_E, double t_s) const noexcept;
  Eigen::Vector3d PositionInertialToEcef(const Eigen::Vector3d& p_I, double t_s) const noexcept;
  // Velocity transforms (transport theorem). v_E is the Earth-relative velocity in E components,
  // v_I the inertial velocity in I components:
  //   v_I = R_IE (v_E + omega_IE_E x p_E),   v_E = R_EI (v_I - omega_IE_I x p_I).
  Eigen::Vector3d VelocityEcefToInertial(const Eigen::Vector3d& p_E, const Eigen::Vector3d& v_E,
                                         double t_s) const noexcept;
  Eigen::Vector3d VelocityInertialToEcef(const Eigen::Vector3d& p_I, const Eigen::Vector3d& v_I,
                                         double t_s) const noexcept;

 private:
  EarthParams params_;
  double a_;
  double f_;
  GeographicLib::Geocentric geocentric_;
};

}  // namespace rocketsim::dynamics
