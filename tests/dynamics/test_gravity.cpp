// Gravitation models against the NESC case-01 data, WGS-84 published values and derived bounds.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "dynamics/earth.h"
#include "dynamics/gravity.h"
#include "nesc_csv.h"

namespace rocketsim::dynamics {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGM = 3.986004418e14;
constexpr double kA = 6378137.0;
constexpr double kJ2 = 1.08262982e-3;
constexpr double kOmega = 7.292115e-5;

Gravity MakeGravity(GravityParams::Model m) {
  GravityParams p;
  p.model = m;
  return Gravity(p);
}

// Independent J2 potential V = GM/r [1 - J2 (a/r)^2 P2(z/r)], P2(s) = (3 s^2 - 1) / 2.
double J2Potential(const Eigen::Vector3d& p) {
  const double r = p.norm(), s = p.z() / r;
  return kGM / r * (1.0 - kJ2 * std::pow(kA / r, 2) * 0.5 * (3 * s * s - 1));
}

// Zonal term n of the potential: -GM/r Jn (a/r)^n Pn(z/r), for n = 4, 6.
double ZonalPotential(const Eigen::Vector3d& p, int n, double jn) {
  const double r = p.norm(), s = p.z() / r, s2 = s * s;
  const double pn = n == 4 ? (35 * s2 * s2 - 30 * s2 + 3) / 8
                           : (231 * s2 * s2 * s2 - 315 * s2 * s2 + 105 * s2 - 5) / 16;
  return -kGM / r * jn * std::pow(kA / r, n) * pn;
}

template <typename F>
Eigen::Vector3d CentralGradient(F f, const Eigen::Vector3d& p, double h) {
  Eigen::Vector3d g;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[i] = h;
    g[i] = (f(p + d) - f(p - d)) / (2 * h);
  }
  return g;
}

// Test points: a grid of geodetic positions from the surface to 1000 km.
std::vector<Eigen::Vector3d> SamplePoints() {
  const Earth e;
  std::vector<Eigen::Vector3d> pts;
  for (double lat_deg : {-90.0, -63.0, -30.0, 0.0, 10.0, 35.26, 54.0, 75.0, 90.0})
    for (double lon_deg : {-150.0, 0.0, 80.0})
      for (double h : {0.0, 9144.0, 1.0e5, 1.0e6})
        pts.push_back(e.GeodeticToEcef(lat_deg * kPi / 180, lon_deg * kPi / 180, h));
  return pts;
}

TEST(EnvironmentGravity, J2EquatorialSurfaceCheckValue) {
  // NESC case.yaml: at r = a on the equator |g| = GM/a^2 (1 + 1.5 J2) = 9.814197 m/s^2 (7 figures).
  const Eigen::Vector3d g = MakeGravity(GravityParams::Model::J2).GravitationEcef({kA, 0, 0});
  EXPECT_NEAR(g.norm(), 9.814197, 5e-7);
  EXPECT_NEAR(g.x(), -kGM / (kA * kA) * (1 + 1.5 * kJ2), 1e-14);
  EXPECT_EQ(g.y(), 0.0);
  EXPECT_EQ(g.z(), 0.0);
  // At the pole (z bracket 5 - 3 = 2): g_z = -GM/b^2 (1 - 3 J2 (a/b)^2).
  const double b = 6356752.314245;
  const Eigen::Vector3d gp = MakeGravity(GravityParams::Model::J2).GravitationEcef({0, 0, b});
  EXPECT_NEAR(gp.z(), -kGM / (b * b) * (1 - 3 * kJ2 * (kA / b) * (kA / b)), 1e-13);
}

TEST(EnvironmentGravity, PointMassIsGmOverRSquaredTowardTheCentre) {
  const Gravity g = MakeGravity(GravityParams::Model::PointMass);
  for (const Eigen::Vector3d& p : SamplePoints()) {
    const Eigen::Vector3d a = g.GravitationEcef(p);
    EXPECT_NEAR(a.norm() / (kGM / p.squaredNorm()), 1.0, 1e-14);
    EXPECT_NEAR(a.normalized().dot(-p.normalized()), 1.0, 1e-15);
  }
}

TEST(EnvironmentGravity, J2IsTheGradientOfTheJ2Potential) {
  // Central differences with h = 1 m: truncation ~ g (h/r)^2 ~ 1e-13, round-off ~ eps V / h ~
  // 1e-8 m/s^2, so a 5e-8 m/s^2 bound catches any error in the formula above J2 * 1e-5.
  const Gravity g = MakeGravity(GravityParams::Model::J2);
  for (const Eigen::Vector3d& p : SamplePoints()) {
    const Eigen::Vector3d fd = CentralGradient(J2Potential, p, 1.0);
    EXPECT_LT((g.GravitationEcef(p) - fd).norm(), 5e-8);
    EXPECT_NEAR(g.PotentialEcef(p), J2Potential(p), 1e-7);
  }
}

TEST(EnvironmentGravity, EveryModelIsTheGradientOfItsOwnPotential) {
  for (auto m : {GravityParams::Model::PointMass, GravityParams::Model::J2,
                 GravityParams::Model::NormalGravity}) {
    const Gravity g = MakeGravity(m);
    for (const Eigen::Vector3d& p : SamplePoints()) {
      const Eigen::Vector3d fd =
          CentralGradient([&](const Eigen::Vector3d& q) { return g.PotentialEcef(q); }, p, 1.0);
      EXPECT_LT((g.GravitationEcef(p) - fd).norm(), 5e-8);
    }
  }
}

TEST(EnvironmentGravity, NormalGravityMinusJ2IsTheHigherZonalTerms) {
  // The WGS-84 normal field's gravitational part is the zonal series with J2 = 1.08262982131e-3,
  // J4 = -2.37091120e-6, J6 = 6.08346499e-9, J8 = -1.4268e-11 (GeographicLib
  // DynamicalFormFactor; J4 matches NIMA TR8350.2's -0.237091120053e-5).
  // (1) Derived bound on |NG - J2|: the J_n term's acceleration is at most (n + 1) |J_n| GM/r^2
  //     (a/r)^n (the radial factor (n + 1) Pn dominates, |Pn| <= 1, attained at the pole), so
  //     |NG - J2| <= [5 |J4| (a/r)^4 + 7 |J6| (a/r)^6 + 9 |J8|] GM/r^2 + 3 |dJ2| GM/r^2,
  //     dJ2 = 1.3e-12 the rounding of the J2 parameter: 1.15e-4 m/s^2 at the surface.
  // (2) Sharper: NG - J2 - (J4 + J6 terms) is the J8 term and beyond, < 9 |J8| g ~ 1.3e-9 m/s^2;
  //     the J4, J6 accelerations come from finite differences of their potentials (error < 1e-10).
  const Gravity ng = MakeGravity(GravityParams::Model::NormalGravity);
  const Gravity j2 = MakeGravity(GravityParams::Model::J2);
  constexpr double kJ4 = -2.37091120053396e-06, kJ6 = 6.08346498882103e-09, kJ8 = -1.4268e-11;
  double max_diff_surface = 0.0;
  for (const Eigen::Vector3d& p : SamplePoints()) {
    const double r = p.norm(), g0 = kGM / (r * r), q = kA / r;
    const Eigen::Vector3d diff = ng.GravitationEcef(p) - j2.GravitationEcef(p);
    const double bound =
        g0 * (5 * std::fabs(kJ4) * std::pow(q, 4) + 7 * std::fabs(kJ6) * std::pow(q, 6) +
              9 * std::fabs(kJ8) + 3 * 1.3e-12);
    EXPECT_LE(diff.norm(), bound);
    EXPECT_LT(bound, 1.2e-4);
    if (r < kA + 10.0) max_diff_surface = std::max(max_diff_surface, diff.norm());
    const Eigen::Vector3d j46 =
        CentralGradient([](const Eigen::Vector3d& x) { return ZonalPotential(x, 4, kJ4); }, p,
                        1.0) +
        CentralGradient([](const Eigen::Vector3d& x) { return ZonalPotential(x, 6, kJ6); }, p, 1.0);
    EXPECT_LT((diff - j46).norm(), 2e-9) << p.transpose();
  }
  // The difference is real (J4 is present), not a silent fallback to J2: at the pole it is
  // 5 |J4| GM/b^2 = 1.17e-4 m/s^2.
  EXPECT_GT(max_diff_surface, 1.0e-4);
}

TEST(EnvironmentGravity, NormalGravityReproducesWgs84SurfaceGravity) {
  // WGS-84 normal gravity on the ellipsoid (NIMA TR8350.2 Table 3.4): gamma_e = 9.7803253359,
  // gamma_p = 9.8321849378 m/s^2 (gravitation + centrifugal, printed to 1e-10).
  const Gravity ng = MakeGravity(GravityParams::Model::NormalGravity);
  auto total = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(ng.GravitationEcef(p) +
                           kOmega * kOmega * Eigen::Vector3d(p.x(), p.y(), 0));
  };
  EXPECT_NEAR(total({kA, 0, 0}).norm(), 9.7803253359, 1e-9);
  EXPECT_NEAR(total({0, 0, 6356752.314245}).norm(), 9.8321849378, 1e-9);
}

TEST(EnvironmentGravity, GravityIsAlongTheEllipsoidNormal) {
  // On the level ellipsoid, normal gravitation + centrifugal is exactly along the down axis of
  // NED (GeographicLib closed form: to rounding). For J2 it deviates by the missing J4 term,
  // at most |J4| max|cos(phi) P4'(sin(phi))| ~ 2.37e-6 * 2.7 = 6.4e-6 rad.
  const Earth e;
  const Gravity ng = MakeGravity(GravityParams::Model::NormalGravity);
  const Gravity j2 = MakeGravity(GravityParams::Model::J2);
  for (double lat_deg : {-89.0, -45.0, -20.0, 0.0, 15.0, 45.0, 60.0, 89.0}) {
    for (double lon_deg : {0.0, 100.0, -70.0}) {
      const double lat = lat_deg * kPi / 180, lon = lon_deg * kPi / 180;
      const Eigen::Vector3d p = e.GeodeticToEcef(lat, lon, 0.0);
      const Eigen::Vector3d down = Earth::R_EN(lat, lon).col(2);
      const Eigen::Vector3d cf = kOmega * kOmega * Eigen::Vector3d(p.x(), p.y(), 0);
      const Eigen::Vector3d gn = ng.GravitationEcef(p) + cf;
      const Eigen::Vector3d gj = j2.GravitationEcef(p) + cf;
      EXPECT_LT(gn.normalized().cross(down).norm(), 1e-12) << lat_deg;
      EXPECT_LT(gj.normalized().cross(down).norm(), 7e-6) << lat_deg;
      EXPECT_GT(gj.dot(down), 9.77);  // and it points down, with a plausible magnitude
      EXPECT_LT(gj.norm(), 9.84);
    }
  }
}

TEST(EnvironmentGravity, J2MatchesNescLocalGravityAlongCase01) {
  // localGravity_ft_s2 = |gravitation| along each reference sim's own trajectory (case 01, J2,
  // GM = 3.986004418e14, J2 = 1.08262982e-3). Position from its lat/lon/alt columns (all sims
  // have them). Sims 03-06 agree with us (and so with each other) to <= 7e-12 relative: bound
  // 1e-10 (their 12 printed figures). Sims 01 and 02 deviate by 2.9e-7 and 8.9e-7 (their own
  // constants or unit factors; e.g. GM 1.407644311e16 ft^3/s^2 converted with the exact foot
  // is 1e-7 high, case.yaml): bound 1e-6 for those two.
  const Earth e;
  const Gravity j2 = MakeGravity(GravityParams::Model::J2);
  for (int sim = 1; sim <= 6; ++sim) {
    char file[32];
    std::snprintf(file, sizeof file, "Atmos_01_sim_%02d.csv", sim);
    const test::CsvColumns csv = test::ReadCsv(test::NescPath("01", file));  // throws if missing
    const auto& lat = csv.Col("latitude_deg");
    const auto& lon = csv.Col("longitude_deg");
    const auto& alt = csv.Col("altitudeMsl_ft");
    const auto& g = csv.Col("localGravity_ft_s2");
    double max_rel = 0.0;
    for (std::size_t i = 0; i < csv.rows; ++i) {
      const Eigen::Vector3d p =
          e.GeodeticToEcef(lat[i] * kPi / 180, lon[i] * kPi / 180, alt[i] * 0.3048);
      max_rel = std::max(max_rel, std::fabs(g[i] * 0.3048 / j2.GravitationEcef(p).norm() - 1.0));
    }
    std::printf("  %s: max rel err |g| %.2e\n", file, max_rel);
    EXPECT_LT(max_rel, sim <= 2 ? 1e-6 : 1e-10) << file;
  }
}

TEST(EnvironmentGravity, InvalidParamsAreRejected) {
  GravityParams p;
  p.gm_m3_s2 = 0.0;
  EXPECT_THROW(Gravity{p}, std::invalid_argument);
  p = {};
  p.reference_radius_m = std::nan("");
  EXPECT_THROW(Gravity{p}, std::invalid_argument);
  p = {};
  p.j2 = INFINITY;
  EXPECT_THROW(Gravity{p}, std::invalid_argument);
}

}  // namespace
}  // namespace rocketsim::dynamics
