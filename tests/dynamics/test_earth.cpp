// Earth: geodetic <-> ECEF, local NED axes, ECEF <-> inertial.
// Truth: WGS-84 defining values (a = 6378137 m, 1/f = 298.257223563, so b = 6356752.314245 m,
// NIMA TR8350.2 Table 3.3), the ellipsoid normal from the gradient of x^2/a^2 + y^2/a^2 + z^2/b^2,
// and finite differences. Tolerances: a few ulp of the quantity (positions ~1e-9 m at 6.4e6 m).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <GeographicLib/Geocentric.hpp>
#include <cmath>
#include <numbers>

#include "dynamics/earth.h"

namespace rocketsim::dynamics {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kA = 6378137.0;
constexpr double kB = 6356752.314245;  // WGS-84 polar semi-axis (TR8350.2), printed to 1e-6 m
constexpr double kOmega = 7.292115e-5;

TEST(EnvironmentEarth, KnownPointsOnTheEllipsoid) {
  const Earth e;
  EXPECT_NEAR(e.polar_radius_m(), kB, 1e-6);
  EXPECT_TRUE(e.GeodeticToEcef(0, 0, 0).isApprox(Eigen::Vector3d(kA, 0, 0), 1e-15));
  EXPECT_LT((e.GeodeticToEcef(0, kPi / 2, 0) - Eigen::Vector3d(0, kA, 0)).norm(), 1e-9);
  EXPECT_LT((e.GeodeticToEcef(0, kPi, 100.0) - Eigen::Vector3d(-kA - 100.0, 0, 0)).norm(), 1e-9);
  EXPECT_LT((e.GeodeticToEcef(kPi / 2, 0.7, 0) - Eigen::Vector3d(0, 0, kB)).norm(), 1e-6);
  EXPECT_LT((e.GeodeticToEcef(-kPi / 2, 0, 10.0) - Eigen::Vector3d(0, 0, -kB - 10.0)).norm(), 1e-6);
  // NESC case 01 start: lat 0, lon 0, h = 9144 m -> x = 2.09556463253e7 ft (reference CSV).
  EXPECT_NEAR(e.GeodeticToEcef(0, 0, 9144.0).x(), 2.09556463253e7 * 0.3048, 1e-4);
}

TEST(EnvironmentEarth, ForwardAgreesWithGeographicLibAndRoundTrips) {
  const Earth e;
  const GeographicLib::Geocentric& ref = GeographicLib::Geocentric::WGS84();
  for (double lat_deg : {-90.0, -89.999999, -60.0, -12.5, 0.0, 0.3, 33.3, 45.0, 80.0, 90.0}) {
    for (double lon_deg : {-180.0, -120.0, -0.5, 0.0, 45.0, 179.9}) {
      for (double h : {-5000.0, 0.0, 9144.0, 1.0e5, 1.0e6}) {
        const double lat = lat_deg * kPi / 180, lon = lon_deg * kPi / 180;
        const Eigen::Vector3d p = e.GeodeticToEcef(lat, lon, h);
        double x, y, z;
        ref.Forward(lat_deg, lon_deg, h, x, y, z);
        EXPECT_LT((p - Eigen::Vector3d(x, y, z)).norm(), 1e-8);
        const Geodetic g = e.EcefToGeodetic(p);
        EXPECT_NEAR(g.lat_rad, lat, 1e-14);
        EXPECT_NEAR(g.alt_m, h, 2e-8);
        if (std::fabs(lat_deg) < 90.0) {  // longitude undefined at the poles
          EXPECT_NEAR(std::remainder(g.lon_rad - lon, 2 * kPi), 0.0, 1e-14);
        }
      }
    }
  }
}

TEST(EnvironmentEarth, NedAxesAreOrthonormalAndDownIsMinusEllipsoidNormal) {
  const Earth e;
  for (double lat : {-1.5, -0.7, 0.0, 0.2, 0.9, 1.55}) {
    for (double lon : {-3.0, -1.0, 0.0, 0.5, 2.5}) {
      const Eigen::Matrix3d r = Earth::R_EN(lat, lon);
      EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-15);
      EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
      // Outward normal of the ellipsoid at the surface point: gradient of the quadric.
      const Eigen::Vector3d p = e.GeodeticToEcef(lat, lon, 0.0);
      const Eigen::Vector3d n =
          Eigen::Vector3d(p.x() / (kA * kA), p.y() / (kA * kA), p.z() / (kB * kB)).normalized();
      EXPECT_LT((r.col(2) + n).norm(), 1e-9);
      // North and east are the directions of increasing latitude and longitude.
      const double d = 1e-7;
      const Eigen::Vector3d dn =
          (e.GeodeticToEcef(lat + d, lon, 0) - e.GeodeticToEcef(lat - d, lon, 0)).normalized();
      const Eigen::Vector3d de =
          (e.GeodeticToEcef(lat, lon + d, 0) - e.GeodeticToEcef(lat, lon - d, 0)).normalized();
      EXPECT_LT((r.col(0) - dn).norm(), 1e-7);
      EXPECT_LT((r.col(1) - de).norm(), 1e-7);
    }
  }
  // At lat 0, lon 0: north = +z, east = +y, down = -x.
  EXPECT_LT((Earth::R_EN(0, 0) * Eigen::Vector3d(1, 2, 3) - Eigen::Vector3d(-3, 2, 1)).norm(),
            1e-15);
}

TEST(EnvironmentEarth, InertialRotationIsAboutZAtOmega) {
  const Earth e;
  EXPECT_EQ(e.R_IE(0.0), Eigen::Matrix3d::Identity());
  EXPECT_EQ(e.omega_IE_I(), Eigen::Vector3d(0, 0, kOmega));
  // A quarter turn: the point of ECEF +x has moved to inertial +y (Earth turns eastward).
  const double t_quarter = kPi / 2 / kOmega;
  EXPECT_LT((e.R_IE(t_quarter) * Eigen::Vector3d(kA, 0, 0) - Eigen::Vector3d(0, kA, 0)).norm(),
            1e-8);
  // dR_IE/dt = [omega_IE_I x] R_IE (central difference).
  const double t = 1234.5, dt = 1e-3;
  const Eigen::Matrix3d rdot = (e.R_IE(t + dt) - e.R_IE(t - dt)) / (2 * dt);
  Eigen::Matrix3d wx;
  wx << 0, -kOmega, 0, kOmega, 0, 0, 0, 0, 0;
  EXPECT_LT((rdot - wx * e.R_IE(t)).norm(), 1e-13);
  const Eigen::Matrix3d r = e.R_IE(5000.0);
  EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  // Non-rotating Earth.
  EarthParams still;
  still.rotation_rate_rad_s = 0.0;
  EXPECT_EQ(Earth(still).R_IE(1e5), Eigen::Matrix3d::Identity());
}

TEST(EnvironmentEarth, PositionAndVelocityTransformsBetweenIAndE) {
  const Earth e;
  const Eigen::Vector3d p_E = e.GeodeticToEcef(0.5, -1.2, 3000.0);
  const double t = 777.0;
  const Eigen::Vector3d p_I = e.PositionEcefToInertial(p_E, t);
  EXPECT_LT((e.PositionInertialToEcef(p_I, t) - p_E).norm(), 1e-8);
  EXPECT_NEAR(p_I.norm(), p_E.norm(), 1e-8);
  // A point fixed on the Earth: v_I = omega x p_I, and back to v_E = 0.
  const Eigen::Vector3d v_I = e.VelocityEcefToInertial(p_E, Eigen::Vector3d::Zero(), t);
  EXPECT_LT((v_I - e.omega_IE_I().cross(p_I)).norm(), 1e-10);
  EXPECT_LT(e.VelocityInertialToEcef(p_I, v_I, t).norm(), 1e-10);
  // |v_I| = omega * distance from the spin axis (465.1 m/s at the equator for h = 0).
  EXPECT_NEAR(
      e.VelocityEcefToInertial(Eigen::Vector3d(kA, 0, 0), Eigen::Vector3d::Zero(), 0.0).norm(),
      kOmega * kA, 1e-9);
  // A moving point: v_I equals the time derivative of p_I(t) = R_IE(t) (p0 + v_E t).
  const Eigen::Vector3d p0(6.0e6, 1.0e6, 2.0e6), v_E(100.0, -250.0, 30.0);
  const double dt = 1e-3;
  const Eigen::Vector3d fd = (e.PositionEcefToInertial(p0 + v_E * (t + dt), t + dt) -
                              e.PositionEcefToInertial(p0 + v_E * (t - dt), t - dt)) /
                             (2 * dt);
  const Eigen::Vector3d v_I2 = e.VelocityEcefToInertial(p0 + v_E * t, v_E, t);
  EXPECT_LT((fd - v_I2).norm(), 1e-6);
  EXPECT_LT(
      (e.VelocityInertialToEcef(e.PositionEcefToInertial(p0 + v_E * t, t), v_I2, t) - v_E).norm(),
      1e-10);
}

TEST(EnvironmentEarth, SphereShape) {
  EarthParams p;
  p.shape = EarthParams::Shape::Sphere;
  const Earth s(p);
  EXPECT_EQ(s.equatorial_radius_m(), 6371008.8);
  EXPECT_EQ(s.flattening(), 0.0);
  const double lat = 0.6, lon = 2.0, h = 1000.0, r = 6371008.8 + h;
  const Eigen::Vector3d expected(r * std::cos(lat) * std::cos(lon),
                                 r * std::cos(lat) * std::sin(lon), r * std::sin(lat));
  EXPECT_LT((s.GeodeticToEcef(lat, lon, h) - expected).norm(), 1e-8);
  const Geodetic g = s.EcefToGeodetic(expected);
  EXPECT_NEAR(g.lat_rad, lat, 1e-14);
  EXPECT_NEAR(g.alt_m, h, 1e-8);
  p.sphere_radius_m = 1000.0;
  EXPECT_LT((Earth(p).GeodeticToEcef(0, 0, 0) - Eigen::Vector3d(1000, 0, 0)).norm(), 1e-12);
}

TEST(EnvironmentEarth, InvalidParamsAreRejected) {
  EarthParams p;
  p.flattening = 1.0;
  EXPECT_THROW(Earth{p}, std::invalid_argument);
  p = {};
  p.equatorial_radius_m = -1.0;
  EXPECT_THROW(Earth{p}, std::invalid_argument);
  p = {};
  p.shape = EarthParams::Shape::Sphere;
  p.sphere_radius_m = 0.0;
  EXPECT_THROW(Earth{p}, std::invalid_argument);
  p = {};
  p.rotation_rate_rad_s = std::nan("");
  EXPECT_THROW(Earth{p}, std::invalid_argument);
}

}  // namespace
}  // namespace rocketsim::dynamics
