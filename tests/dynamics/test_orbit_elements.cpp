// Osculating orbital elements (dynamics/orbit_elements.h).
// Truth: states built by hand from geometry (circular speed sqrt(mu/r), vis-viva, perigee at
// periapsis e = r v^2 / mu - 1), closed-form values computed by hand below, an independent RK4
// propagation of the two-body problem with Kepler's equation for the time history, and
// conventions derived in the comments (e.g. Rx(pi) Rz(t) Rx(pi) = Rz(-t)). The round trip over
// a grid checks the two functions against each other, including the degenerate conventions.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "dynamics/orbit_elements.h"

namespace rocketsim::dynamics {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMu = 3.986004418e14;  // WGS-84 GM
constexpr double kRe = 6378137.0;       // WGS-84 equatorial radius
constexpr double kDeg = kPi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

// |a - b| as angles (mod 2 pi), in [0, pi].
double AngleDiff(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * kPi)); }

// No NaN anywhere; every angle in its documented range.
void ExpectSane(const OrbitalElements& el) {
  for (double x : {el.a_m, el.e, el.i_rad, el.raan_rad, el.argp_rad, el.nu_rad, el.r_perigee_m,
                   el.r_apogee_m, el.perigee_alt_m, el.apogee_alt_m, el.energy_J_kg, el.h_m2_s}) {
    EXPECT_FALSE(std::isnan(x));
  }
  for (double x : {el.e, el.i_rad, el.raan_rad, el.argp_rad, el.nu_rad, el.r_perigee_m,
                   el.perigee_alt_m, el.energy_J_kg, el.h_m2_s}) {
    EXPECT_TRUE(std::isfinite(x));
  }
  EXPECT_GE(el.i_rad, 0.0);
  EXPECT_LE(el.i_rad, kPi);
  for (double x : {el.raan_rad, el.argp_rad, el.nu_rad}) {
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 2.0 * kPi);
  }
  EXPECT_GE(el.e, 0.0);
  EXPECT_GE(el.r_perigee_m, 0.0);
  if (el.equatorial) {
    EXPECT_EQ(el.raan_rad, 0.0);
  }
  if (el.circular) {
    EXPECT_EQ(el.argp_rad, 0.0);
  }
}

Mat3 Rot(double angle, const Vec3& axis) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

// ---------------------------------------------------------------------------------------------

TEST(OrbitElements, RoundTripOverElementGrid) {
  const std::vector<double> as = {kRe + 200e3, 26560e3, 42164e3};
  const std::vector<double> es = {0.0, 1e-12, 1e-8, 1e-6, 0.01, 0.3, 0.7, 0.95, 0.999};
  const std::vector<double> is = {0.0,        1e-12,       1e-8,        1e-6,
                                  1 * kDeg,   28.5 * kDeg, 90 * kDeg,   98.7 * kDeg,
                                  179 * kDeg, kPi - 1e-8,  kPi - 1e-12, kPi};
  const std::vector<double> raans = {0.0, 45 * kDeg, 200 * kDeg, 359.9 * kDeg};
  const std::vector<double> argps = {0.0, 90 * kDeg, 271 * kDeg};
  const std::vector<double> nus = {0.0, 1 * kDeg, 180 * kDeg, 300 * kDeg};
  int n = 0;
  for (double a : as)
    for (double e : es)
      for (double i : is)
        for (double W : raans)
          for (double w : argps)
            for (double nu : nus) {
              Vec3 r, v;
              StateFromElements(a, e, i, W, w, nu, kMu, &r, &v);
              const OrbitalElements el = ElementsFromState(r, v, kMu, kRe);
              SCOPED_TRACE(testing::Message()
                           << "a " << a << " e " << e << " i " << i / kDeg << " raan " << W / kDeg
                           << " argp " << w / kDeg << " nu " << nu / kDeg);
              ExpectSane(el);
              ++n;
              EXPECT_NEAR(el.a_m, a, 1e-10 * a);
              EXPECT_NEAR(el.e, e, 1e-10);
              EXPECT_NEAR(el.i_rad, i, 1e-14);  // atan2: exact near 0 and pi too
              EXPECT_FALSE(el.radial);
              const bool circ = e < 1e-9, equ = std::sin(i) < 1e-9;
              EXPECT_EQ(el.circular, circ);
              EXPECT_EQ(el.equatorial, equ);
              EXPECT_NEAR(el.r_perigee_m, a * (1 - e), 1e-10 * a);
              EXPECT_NEAR(el.r_apogee_m, a * (1 + e), 1e-10 * a);
              EXPECT_NEAR(el.perigee_alt_m, a * (1 - e) - kRe, 1e-10 * a);
              EXPECT_NEAR(el.energy_J_kg, -kMu / (2 * a), 1e-10 * kMu / (2 * a));
              EXPECT_NEAR(el.h_m2_s, std::sqrt(kMu * a * (1 - e * e)), 1e-10 * std::sqrt(kMu * a));
              // Expected angles under the documented conventions. Equatorial retrograde:
              // Rz(W) Rx(pi) Rz(w) = Rx(pi) Rz(w - W), so (raan, argp) -> (0, w - W).
              const bool retro = i > kPi / 2;
              double W_exp = W, w_exp = w, nu_exp = nu;
              if (equ) {
                W_exp = 0.0;
                w_exp = retro ? w - W : w + W;
              }
              if (circ) {
                nu_exp = w_exp + nu;
                w_exp = 0.0;
              }
              const double tol = 1e-9 + (circ ? 0.0 : 1e-14 / e);  // e-vector direction ~ 1e-16 / e
              EXPECT_LT(AngleDiff(el.raan_rad, W_exp), 1e-9 + (equ ? 0 : 1e-15 / std::sin(i)));
              EXPECT_LT(AngleDiff(el.argp_rad, w_exp), tol + (equ ? 1e-11 : 1e-15 / std::sin(i)));
              EXPECT_LT(AngleDiff(el.nu_rad, nu_exp), tol);
              // The elements returned rebuild the state (position ~1e-9 relative: the circular
              // convention drops e ~ 1e-12 and the equatorial one a tilt of 1e-12 rad).
              Vec3 r2, v2;
              StateFromElements(el.a_m, el.e, el.i_rad, el.raan_rad, el.argp_rad, el.nu_rad, kMu,
                                &r2, &v2);
              EXPECT_LT((r2 - r).norm(), 1e-9 * r.norm());
              EXPECT_LT((v2 - v).norm(), 1e-9 * v.norm());
            }
  EXPECT_EQ(n, 3 * 9 * 12 * 4 * 3 * 4);
}

// Circular orbit 200 km above the equatorial radius: r on +x, v = sqrt(mu/r) on +y rotated by i
// about +x. h = r x v = r v (0, -sin i, cos i), so i is exact, the node is +x (raan 0) and r is at
// the node (argument of latitude 0). Perigee and apogee altitude 200 km.
TEST(OrbitElements, HandBuiltCircular200km) {
  const double r = kRe + 200e3, vc = std::sqrt(kMu / r);
  for (double i_deg : {0.0, 28.5, 51.6, 90.0, 98.7, 135.0, 180.0}) {
    SCOPED_TRACE(i_deg);
    const double i = i_deg * kDeg;
    const OrbitalElements el =
        ElementsFromState(Vec3(r, 0, 0), Vec3(0, vc * std::cos(i), vc * std::sin(i)), kMu, kRe);
    ExpectSane(el);
    EXPECT_TRUE(el.circular);
    EXPECT_LT(el.e, 1e-14);
    EXPECT_NEAR(el.a_m, r, 1e-6);
    EXPECT_NEAR(el.i_rad, i, 1e-15);
    EXPECT_EQ(el.equatorial, i_deg == 0.0 || i_deg == 180.0);
    EXPECT_NEAR(el.perigee_alt_m, 200e3, 1e-3);
    EXPECT_NEAR(el.apogee_alt_m, 200e3, 1e-3);
    EXPECT_EQ(el.raan_rad, 0.0);
    EXPECT_EQ(el.argp_rad, 0.0);
    EXPECT_LT(AngleDiff(el.nu_rad, 0.0), 1e-15);
    EXPECT_NEAR(el.energy_J_kg, -kMu / (2 * r), 1e-6);  // ~3e-14 relative
    EXPECT_NEAR(el.h_m2_s, r * vc, 1e-3);
  }
}

// GTO, perigee 300 km and apogee 35786 km above R = 6378137 m, inclination 28.5 deg, perigee on +x
// (the node, so raan = argp = 0). By hand (mu = 3.986004418e14):
//   r_p = 6678137 m, r_a = 42164137 m, a = (r_p + r_a)/2 = 24421137 m,
//   e = (r_a - r_p)/(r_a + r_p) = 35486000 / 48842274 = 0.7265427486033922,
//   v_p = sqrt(mu (2/r_p - 1/a)) = 10151.492395978883 m/s, v_a = 1607.8369391221086 m/s,
//   energy = -mu/(2a) = -8160972.230736022 J/kg, h = r_p v_p = 67793056974.80523 m^2/s.
TEST(OrbitElements, GtoFromHandComputedValues) {
  const double i = 28.5 * kDeg;
  const double rp = 6678137.0, ra = 42164137.0, vp = 10151.492395978883, va = 1607.8369391221086;
  struct Case {
    Vec3 r, v;
    double nu;
  };
  const Case cases[] = {
      {Vec3(rp, 0, 0), Vec3(0, vp * std::cos(i), vp * std::sin(i)), 0.0},     // at perigee
      {Vec3(-ra, 0, 0), Vec3(0, -va * std::cos(i), -va * std::sin(i)), kPi},  // at apogee
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.nu);
    const OrbitalElements el = ElementsFromState(c.r, c.v, kMu, kRe);
    ExpectSane(el);
    EXPECT_NEAR(el.a_m, 24421137.0, 1e-4);
    EXPECT_NEAR(el.e, 0.7265427486033922, 1e-13);
    EXPECT_NEAR(el.i_rad, i, 1e-14);
    EXPECT_NEAR(el.r_perigee_m, rp, 1e-4);
    EXPECT_NEAR(el.r_apogee_m, ra, 1e-4);
    EXPECT_NEAR(el.perigee_alt_m, 300e3, 1e-4);
    EXPECT_NEAR(el.apogee_alt_m, 35786e3, 1e-4);
    EXPECT_NEAR(el.energy_J_kg, -8160972.230736022, 1e-6);
    EXPECT_NEAR(el.h_m2_s, 67793056974.80523, 1e-2);
    EXPECT_FALSE(el.circular);
    EXPECT_FALSE(el.equatorial);
    EXPECT_LT(AngleDiff(el.raan_rad, 0.0), 1e-15);
    EXPECT_LT(AngleDiff(el.argp_rad, 0.0), 1e-14);
    EXPECT_LT(AngleDiff(el.nu_rad, c.nu), 1e-14);
  }
  // Same orbit rotated about z by 70 deg: only the RAAN changes, by 70 deg; rotated about the
  // orbit normal by 40 deg: only the argument of perigee changes.
  const Vec3 r0(rp, 0, 0), v0(0, vp * std::cos(i), vp * std::sin(i));
  const OrbitalElements rz = ElementsFromState(Rot(70 * kDeg, Vec3::UnitZ()) * r0,
                                               Rot(70 * kDeg, Vec3::UnitZ()) * v0, kMu, kRe);
  EXPECT_NEAR(rz.raan_rad, 70 * kDeg, 1e-14);
  EXPECT_LT(AngleDiff(rz.argp_rad, 0.0), 1e-14);
  EXPECT_NEAR(rz.i_rad, i, 1e-14);
  const Vec3 n = r0.cross(v0).normalized();
  const OrbitalElements rn =
      ElementsFromState(Rot(40 * kDeg, n) * r0, Rot(40 * kDeg, n) * v0, kMu, kRe);
  EXPECT_NEAR(rn.argp_rad, 40 * kDeg, 1e-14);
  EXPECT_LT(AngleDiff(rn.raan_rad, 0.0), 1e-14);
  EXPECT_LT(AngleDiff(rn.nu_rad, 0.0), 1e-14);
}

// Two-body motion integrated by a fixed-step RK4 written here (independent of the library): the
// elements stay constant to 1e-9 (relative) over one orbit, and the true anomaly follows Kepler's
// equation M = E - e sin E, tan(nu/2) = sqrt((1+e)/(1-e)) tan(E/2), with M = n t.
TEST(OrbitElements, ConstantAlongRk4KeplerOrbit) {
  const double a = 7000e3, e = 0.1, i = 51.6 * kDeg, W = 30 * kDeg, w = 60 * kDeg, nu0 = 0.0;
  // Initial state at perigee, by hand: r_p = a(1-e) along the perigee direction, v_p =
  // sqrt(mu (1+e) / (a (1-e))) along the in-plane normal; P = Rz(W) Rx(i) Rz(w).
  const Mat3 P = Rot(W, Vec3::UnitZ()) * Rot(i, Vec3::UnitX()) * Rot(w, Vec3::UnitZ());
  Vec3 r = P * Vec3(a * (1 - e), 0, 0);
  Vec3 v = P * Vec3(0, std::sqrt(kMu * (1 + e) / (a * (1 - e))), 0);
  const OrbitalElements el0 = ElementsFromState(r, v, kMu, kRe);
  EXPECT_NEAR(el0.a_m, a, 1e-6);
  EXPECT_NEAR(el0.e, e, 1e-14);
  EXPECT_NEAR(el0.i_rad, i, 1e-14);
  EXPECT_NEAR(el0.raan_rad, W, 1e-14);
  EXPECT_NEAR(el0.argp_rad, w, 1e-13);
  EXPECT_LT(AngleDiff(el0.nu_rad, nu0), 1e-13);

  const double T = 2 * kPi * std::sqrt(a * a * a / kMu), n_mean = 2 * kPi / T;
  const int steps = 20000;
  const double dt = T / steps;
  const auto acc = [](const Vec3& p) { return Vec3(-kMu * p / std::pow(p.norm(), 3)); };
  double max_dnu = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const Vec3 k1r = v, k1v = acc(r);
    const Vec3 k2r = v + 0.5 * dt * k1v, k2v = acc(r + 0.5 * dt * k1r);
    const Vec3 k3r = v + 0.5 * dt * k2v, k3v = acc(r + 0.5 * dt * k2r);
    const Vec3 k4r = v + dt * k3v, k4v = acc(r + dt * k3r);
    r += dt / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (k % 200 != 0) continue;
    const OrbitalElements el = ElementsFromState(r, v, kMu, kRe);
    SCOPED_TRACE(k);
    ExpectSane(el);
    EXPECT_NEAR(el.energy_J_kg, el0.energy_J_kg, 1e-9 * std::abs(el0.energy_J_kg));
    EXPECT_NEAR(el.h_m2_s, el0.h_m2_s, 1e-9 * el0.h_m2_s);
    EXPECT_NEAR(el.a_m, a, 1e-9 * a);
    EXPECT_NEAR(el.e, e, 1e-9 * e);
    EXPECT_NEAR(el.i_rad, i, 1e-9 * i);
    EXPECT_NEAR(el.raan_rad, W, 1e-9 * W);
    EXPECT_NEAR(el.argp_rad, w, 1e-9 * w);
    EXPECT_NEAR(el.r_perigee_m, a * (1 - e), 1e-9 * a);
    EXPECT_NEAR(el.r_apogee_m, a * (1 + e), 1e-9 * a);
    // Kepler's equation by Newton's method.
    const double M = n_mean * k * dt;
    double E = M;
    for (int it = 0; it < 30; ++it) E -= (E - e * std::sin(E) - M) / (1 - e * std::cos(E));
    const double nu =
        2 * std::atan2(std::sqrt(1 + e) * std::sin(E / 2), std::sqrt(1 - e) * std::cos(E / 2));
    max_dnu = std::max(max_dnu, AngleDiff(el.nu_rad, nu));
  }
  EXPECT_LT(max_dnu, 1e-8);
  // Back at perigee after one period.
  const OrbitalElements end = ElementsFromState(r, v, kMu, kRe);
  EXPECT_LT(AngleDiff(end.nu_rad, 0.0), 1e-8);
}

// Polar orbit: h along -y (r on +x, v on +z) -> i = 90 deg exactly, node on +x.
TEST(OrbitElements, PolarOrbit) {
  const double r = 7000e3, v = 1.05 * std::sqrt(kMu / r);  // slightly elliptic, perigee here
  const OrbitalElements el = ElementsFromState(Vec3(r, 0, 0), Vec3(0, 0, v), kMu, kRe);
  ExpectSane(el);
  EXPECT_EQ(el.i_rad, kPi / 2);
  EXPECT_FALSE(el.equatorial);
  EXPECT_FALSE(el.circular);
  EXPECT_NEAR(el.e, 1.05 * 1.05 - 1, 1e-14);  // at perigee e = r v^2 / mu - 1
  EXPECT_LT(AngleDiff(el.raan_rad, 0.0), 1e-15);
  EXPECT_LT(AngleDiff(el.argp_rad, 0.0), 1e-14);
  EXPECT_LT(AngleDiff(el.nu_rad, 0.0), 1e-14);
  // Same orbit through the north pole: r on +z, v on -x -> h = z x (-x) = -y, still i = 90 deg,
  // node +x, argument of perigee 90 deg (perigee over the pole).
  const OrbitalElements np = ElementsFromState(Vec3(0, 0, r), Vec3(-v, 0, 0), kMu, kRe);
  ExpectSane(np);
  EXPECT_EQ(np.i_rad, kPi / 2);
  EXPECT_LT(AngleDiff(np.raan_rad, 0.0), 1e-15);
  EXPECT_NEAR(np.argp_rad, kPi / 2, 1e-14);
  EXPECT_LT(AngleDiff(np.nu_rad, 0.0), 1e-14);
}

// Retrograde equatorial ellipse: r on +x, v on -y. h = x x (-y) = -z, i = 180 deg, raan 0 and
// angles measured in the direction of motion (clockwise seen from +z). Perigee on +x: argp = 0.
// Rotated about z by +50 deg (counter-clockwise), the perigee is 50 deg counter-clockwise of +x,
// i.e. argp = 360 - 50 = 310 deg in the direction of motion.
TEST(OrbitElements, RetrogradeEquatorial) {
  const double r = 7000e3, v = 1.1 * std::sqrt(kMu / r);
  const OrbitalElements el = ElementsFromState(Vec3(r, 0, 0), Vec3(0, -v, 0), kMu, kRe);
  ExpectSane(el);
  EXPECT_EQ(el.i_rad, kPi);
  EXPECT_TRUE(el.equatorial);
  EXPECT_FALSE(el.circular);
  EXPECT_EQ(el.raan_rad, 0.0);
  EXPECT_NEAR(el.e, 1.1 * 1.1 - 1, 1e-14);
  EXPECT_LT(AngleDiff(el.argp_rad, 0.0), 1e-14);
  EXPECT_LT(AngleDiff(el.nu_rad, 0.0), 1e-14);
  const Mat3 Rz = Rot(50 * kDeg, Vec3::UnitZ());
  const OrbitalElements el2 = ElementsFromState(Rz * Vec3(r, 0, 0), Rz * Vec3(0, -v, 0), kMu, kRe);
  ExpectSane(el2);
  EXPECT_EQ(el2.raan_rad, 0.0);
  EXPECT_NEAR(el2.argp_rad, 310 * kDeg, 1e-13);
  EXPECT_LT(AngleDiff(el2.nu_rad, 0.0), 1e-13);
}

// Circular equatorial: r at longitude 30 deg, v perpendicular in the plane. Prograde: true
// longitude 30 deg; retrograde (v reversed): i = 180 deg and the longitude measured in the
// direction of motion, 360 - 30 = 330 deg.
TEST(OrbitElements, CircularEquatorial) {
  const double r = kRe + 400e3, vc = std::sqrt(kMu / r), l = 30 * kDeg;
  const Vec3 rv(r * std::cos(l), r * std::sin(l), 0), t(-std::sin(l), std::cos(l), 0);
  const OrbitalElements pro = ElementsFromState(rv, vc * t, kMu, kRe);
  ExpectSane(pro);
  EXPECT_TRUE(pro.circular);
  EXPECT_TRUE(pro.equatorial);
  EXPECT_EQ(pro.i_rad, 0.0);
  EXPECT_EQ(pro.raan_rad, 0.0);
  EXPECT_EQ(pro.argp_rad, 0.0);
  EXPECT_NEAR(pro.nu_rad, l, 1e-14);
  EXPECT_NEAR(pro.a_m, r, 1e-6);
  EXPECT_NEAR(pro.apogee_alt_m, 400e3, 1e-3);
  const OrbitalElements ret = ElementsFromState(rv, -vc * t, kMu, kRe);
  ExpectSane(ret);
  EXPECT_TRUE(ret.circular);
  EXPECT_TRUE(ret.equatorial);
  EXPECT_EQ(ret.i_rad, kPi);
  EXPECT_EQ(ret.raan_rad, 0.0);
  EXPECT_EQ(ret.argp_rad, 0.0);
  EXPECT_NEAR(ret.nu_rad, 2 * kPi - l, 1e-14);
  EXPECT_NEAR(ret.perigee_alt_m, 400e3, 1e-3);
}

// Radial states (h = 0): e = 1, r_perigee = 0, nu = pi, least-inclined plane through r
// (i = |geocentric latitude|), r at argument of latitude 90 deg (north) / 270 deg (south).
// Bound: a = -mu/(2 energy), r_apogee = 2a (for v = 0: a = r/2, r_apogee = r).
TEST(OrbitElements, RadialStates) {
  const double r = kRe + 100e3;
  struct Case {
    double lat_deg, lon_deg, v;  // v > 0 outward, < 0 inward
  };
  const double v_esc = std::sqrt(2 * kMu / r);
  for (const Case& c :
       {Case{30, 45, 3000}, Case{-30, 200, -2000}, Case{0, 80, 1000}, Case{0, 0, 0},
        Case{90, 0, 500}, Case{-90, 0, 0}, Case{10, 10, 2 * v_esc}, Case{45, -120, v_esc}}) {
    SCOPED_TRACE(testing::Message() << c.lat_deg << " " << c.lon_deg << " " << c.v);
    const double la = c.lat_deg * kDeg, lo = c.lon_deg * kDeg;
    const Vec3 u(std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la));
    const OrbitalElements el = ElementsFromState(r * u, c.v * u, kMu, kRe);
    ExpectSane(el);
    EXPECT_TRUE(el.radial);
    EXPECT_FALSE(el.circular);
    EXPECT_EQ(el.e, 1.0);
    EXPECT_EQ(el.r_perigee_m, 0.0);
    EXPECT_EQ(el.perigee_alt_m, -kRe);
    EXPECT_EQ(el.nu_rad, kPi);
    EXPECT_NEAR(el.i_rad, std::abs(la), 1e-14);
    EXPECT_EQ(el.equatorial, c.lat_deg == 0.0);
    const double energy = 0.5 * c.v * c.v - kMu / r;
    EXPECT_NEAR(el.energy_J_kg, energy, 1e-9 * kMu / r);
    if (el.energy_J_kg < 0) {
      // (the escape-speed case may land here with a huge a: compare with the energy returned)
      EXPECT_NEAR(el.a_m, -kMu / (2 * el.energy_J_kg), 1e-12 * el.a_m);
      EXPECT_NEAR(el.r_apogee_m, 2 * el.a_m, 1e-12 * el.a_m);
      if (c.v == 0) {
        EXPECT_NEAR(el.r_apogee_m, r, 1e-6);
      }
    } else {
      EXPECT_EQ(el.r_apogee_m, kInf);
      EXPECT_EQ(el.apogee_alt_m, kInf);
      EXPECT_TRUE(el.a_m < 0 || el.a_m == kInf);  // the escape case may round either way
    }
    if (std::abs(c.lat_deg) != 90 && c.lat_deg != 0) {
      const double u_lat = c.lat_deg > 0 ? kPi / 2 : 3 * kPi / 2;  // argument of latitude of r
      EXPECT_LT(AngleDiff(el.argp_rad, u_lat + kPi), 1e-14);
      EXPECT_LT(AngleDiff(el.raan_rad, lo + (c.lat_deg > 0 ? -kPi / 2 : kPi / 2)), 1e-14);
    }
    if (c.lat_deg == 0) {
      EXPECT_LT(AngleDiff(el.argp_rad, lo + kPi), 1e-14);  // from +x
    }
  }
  // Nearly radial (flight path angle 1e-13 rad from vertical) is classified radial; 1e-6 is not,
  // and then gives e just below 1 and the same plane.
  const Vec3 u(std::cos(30 * kDeg), 0, std::sin(30 * kDeg));
  const Vec3 east(0, 1, 0);
  const OrbitalElements near = ElementsFromState(r * u, 3000 * (u + 1e-13 * east), kMu, kRe);
  EXPECT_TRUE(near.radial);
  const OrbitalElements off = ElementsFromState(r * u, 3000 * (u + 1e-6 * east), kMu, kRe);
  ExpectSane(off);
  EXPECT_FALSE(off.radial);
  EXPECT_LT(off.e, 1.0);
  EXPECT_GT(off.e, 1.0 - 1e-9);
  EXPECT_LT(AngleDiff(off.nu_rad, kPi), 1e-5);
}

// Perpendicular velocity k times circular speed at radius r: r is the periapsis and
// e = k^2 - 1, a = r / (1 - e) = r / (2 - k^2) (negative when k^2 > 2).
TEST(OrbitElements, NearlyParabolicAndHyperbolic) {
  const double r = kRe + 500e3, vc = std::sqrt(kMu / r);
  for (double k2 : {2.0 - 1e-9, 2.0, 2.0 + 1e-9, 4.5, 100.0}) {
    SCOPED_TRACE(k2);
    const OrbitalElements el =
        ElementsFromState(Vec3(0, r, 0), Vec3(-std::sqrt(k2) * vc, 0, 0), kMu, kRe);
    ExpectSane(el);
    EXPECT_NEAR(el.e, k2 - 1, 1e-12 * k2);
    EXPECT_NEAR(el.r_perigee_m, r, 1e-9 * r);
    EXPECT_LT(AngleDiff(el.nu_rad, 0.0), 1e-7);
    EXPECT_EQ(el.i_rad, 0.0);
    EXPECT_TRUE(el.equatorial);
    EXPECT_LT(AngleDiff(el.argp_rad, kPi / 2), 1e-7);  // perigee on +y
    if (el.energy_J_kg < 0) {
      EXPECT_GT(el.a_m, 0);
      EXPECT_TRUE(std::isfinite(el.r_apogee_m));
    } else {
      EXPECT_EQ(el.r_apogee_m, kInf);
      EXPECT_TRUE(el.a_m < 0 || el.a_m == kInf);
    }
    if (k2 == 4.5 || k2 == 100.0) {
      EXPECT_NEAR(el.a_m, r / (2 - k2), 1e-9 * r);
    }
  }
}

TEST(OrbitElements, InvalidInputThrows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Vec3 r(7e6, 0, 0), v(0, 7.5e3, 0);
  EXPECT_THROW(ElementsFromState(Vec3::Zero(), v, kMu, kRe), std::invalid_argument);
  EXPECT_THROW(ElementsFromState(Vec3(nan, 0, 0), v, kMu, kRe), std::invalid_argument);
  EXPECT_THROW(ElementsFromState(r, Vec3(0, kInf, 0), kMu, kRe), std::invalid_argument);
  EXPECT_THROW(ElementsFromState(r, v, nan, kRe), std::invalid_argument);
  EXPECT_THROW(ElementsFromState(r, v, 0.0, kRe), std::invalid_argument);
  EXPECT_THROW(ElementsFromState(r, v, -kMu, kRe), std::invalid_argument);
  EXPECT_THROW(ElementsFromState(r, v, kMu, kInf), std::invalid_argument);
  EXPECT_THROW(ElementsFromState(r, v, kMu, -1.0), std::invalid_argument);
  EXPECT_NO_THROW(ElementsFromState(r, Vec3::Zero(), kMu, 0.0));
  Vec3 ro, vo;
  EXPECT_THROW(StateFromElements(7e6, 1.0, 0, 0, 0, 0, kMu, &ro, &vo), std::invalid_argument);
  EXPECT_THROW(StateFromElements(7e6, 1.5, 0, 0, 0, 0, kMu, &ro, &vo), std::invalid_argument);
  EXPECT_THROW(StateFromElements(7e6, -0.1, 0, 0, 0, 0, kMu, &ro, &vo), std::invalid_argument);
  EXPECT_THROW(StateFromElements(-7e6, 0.1, 0, 0, 0, 0, kMu, &ro, &vo), std::invalid_argument);
  EXPECT_THROW(StateFromElements(7e6, 0.1, nan, 0, 0, 0, kMu, &ro, &vo), std::invalid_argument);
  EXPECT_THROW(StateFromElements(7e6, 0.1, 0, 0, 0, kInf, kMu, &ro, &vo), std::invalid_argument);
  EXPECT_THROW(StateFromElements(7e6, 0.1, 0, 0, 0, 0, 0.0, &ro, &vo), std::invalid_argument);
  EXPECT_THROW(StateFromElements(7e6, 0.1, 0, 0, 0, 0, kMu, nullptr, &vo), std::invalid_argument);
  EXPECT_THROW(StateFromElements(7e6, 0.1, 0, 0, 0, 0, kMu, &ro, nullptr), std::invalid_argument);
  // Perigee state by hand: r_p = a (1 - e) on the perigee direction, v_p = sqrt(mu/p) (1 + e).
  StateFromElements(7e6, 0.1, 0, 0, 0, 0, kMu, &ro, &vo);
  EXPECT_LT((ro - Vec3(6.3e6, 0, 0)).norm(), 1e-8);
  EXPECT_LT((vo - Vec3(0, std::sqrt(kMu / (7e6 * 0.99)) * 1.1, 0)).norm(), 1e-9);
}

}  // namespace
}  // namespace rocketsim::dynamics
