// Osculating (two-body, Keplerian) orbital elements of an inertial state, and the inverse.
//
// Frame: the simulation's inertial frame I (dynamics/earth.h): Earth-centred, z along the Earth's
// spin axis, x through the Greenwich meridian at t = 0. So the inclination is relative to the
// equator and the RAAN is measured from the inertial x axis at t = 0, NOT from the vernal equinox
// (I is not a J2000/GCRF frame; add the Greenwich sidereal angle at the epoch to get the usual
// RAAN). SI units: m, m/s, rad, m^3/s^2.
//
// Conventions (all angles in the orbit plane are measured about the angular momentum direction
// w = h/|h|, i.e. in the direction of motion):
//   i     = atan2(|w_xy|, w_z), in [0, pi]; i > pi/2 is retrograde.
//   raan  = angle from +x to the ascending node n = z x w, in [0, 2 pi).
//   argp  = angle from the node to the eccentricity vector, in [0, 2 pi).
//   nu    = angle from the eccentricity vector to r, in [0, 2 pi).
// Degenerate cases (tolerances below; the flags say which angles carry no information):
//   equatorial (sin i < kEquatorialSinTol): raan = 0 and the node is replaced by +x (projected on
//     the orbit plane): argp is then the longitude of perigee from +x, measured in the direction
//     of motion -- counter-clockwise seen from +z for i ~ 0, clockwise for i ~ pi (for i = pi,
//     StateFromElements(raan = R, argp = W) equals raan = 0, argp = W - R).
//   circular (e < kCircularEccentricityTol): argp = 0 and nu is the argument of latitude (angle
//     from the node to r); circular and equatorial: nu is the true longitude (from +x, in the
//     direction of motion). The e returned is the computed one (not forced to 0), so rebuilding the
//     state from (a, e, i, raan, 0, nu) is off by at most ~e r (~7 mm in LEO at the tolerance).
//   radial (|h| <= kRadialTol |r| |v|, including v = 0): no orbit plane. e = 1 exactly (the
//     degenerate conic), r_perigee = 0, nu = pi, and the plane is taken as the least inclined
//     plane containing r: w = local geocentric north at r, so i = |geocentric latitude of r| and r
//     is at argument of latitude pi/2 (north) or 3 pi/2 (south); the eccentricity vector is -r/|r|
//     (exact two-body limit), so argp = that argument of latitude + pi (mod 2 pi). A radial state
//     on the equator is equatorial (i = 0, raan = 0, argp = longitude of r + pi). r along +-z
//     gives i = pi/2. For a bound radial state r_apogee = 2 a (the highest point it reaches).
//   a = -mu / (2 energy): +inf when energy == 0 (parabola), negative for a hyperbola. The bound /
//     unbound split is made on the sign of the energy (consistent with a), not on e; near e = 1
//     the two can disagree by rounding.
//   r_perigee = h^2 / (mu (1 + e)) (well conditioned for every conic), r_apogee = a (1 + e) when
//     energy < 0, +inf otherwise.
// No NaN is produced for any finite input with r != 0 (circular, equatorial, polar, retrograde,
// radial, nearly parabolic, hyperbolic); acos/asin are avoided in favour of atan2.
//
// Free functions, allocation-free, thread-safe.
#pragma once

#include "dynamics/math.h"

namespace rocketsim::dynamics {

// e below this: circular (argp undefined). Absolute: r_apogee - r_perigee < 2e-9 a (~14 mm LEO).
inline constexpr double kCircularEccentricityTol = 1e-9;
// sin(i) below this: equatorial (raan undefined); i within ~1e-9 rad of 0 or pi.
inline constexpr double kEquatorialSinTol = 1e-9;
// |r x v| <= this * |r| |v|: radial (angle between r and v within 1e-12 rad of 0 or pi).
inline constexpr double kRadialTol = 1e-12;

struct OrbitalElements {
  double a_m;       // semi-major axis = -mu / (2 energy); negative for a hyperbola, +inf parabola
  double e;         // eccentricity |e_vec|; exactly 1 for a radial state
  double i_rad;     // inclination to the equator, [0, pi]
  double raan_rad;  // RAAN from the inertial x axis (not the equinox), [0, 2 pi); 0 if equatorial
  double argp_rad;  // argument of perigee, [0, 2 pi); 0 if circular; from +x if equatorial
  double nu_rad;    // true anomaly, [0, 2 pi); circular: argument of latitude (from the node);
                    // circular equatorial: true longitude (from +x); radial: pi
  double r_perigee_m;  // h^2 / (mu (1 + e)); 0 for a radial state
  double r_apogee_m;   // a (1 + e) if energy < 0, +inf otherwise
  // Radii minus the reference_radius_m passed in (normally the WGS-84 equatorial radius,
  // 6378137 m, of the Earth in use): heights above a sphere of that radius, not geodetic heights.
  double perigee_alt_m;
  double apogee_alt_m;  // +inf when r_apogee is
  double energy_J_kg;   // specific orbital energy v^2/2 - mu/r (J/kg = m^2/s^2)
  double h_m2_s;        // |r x v| (the computed value, also when radial)
  bool circular;        // e < kCircularEccentricityTol: argp undefined (set to 0)
  bool equatorial;      // sin(i) < kEquatorialSinTol: raan undefined (set to 0)
  bool radial;          // |h| <= kRadialTol |r| |v|: no orbit plane; e = 1, plane chosen as above
};

// Osculating elements of the inertial state (r_I_m, v_I_m_s) about a point mass mu_m3_s2.
// Throws std::invalid_argument if r = 0, if any input is not finite, if mu is not positive, if
// the reference radius is negative, or if |r|, |v|^2, |h| or the energy overflow a double.
OrbitalElements ElementsFromState(const Vec3& r_I_m, const Vec3& v_I_m_s, double mu_m3_s2,
                                  double reference_radius_m);

// Inverse: the inertial state of the elliptic orbit with these elements (perifocal state rotated
// by Rz(raan) Rx(i) Rz(argp)). Any finite angles are accepted (i outside [0, pi] too).
// Throws std::invalid_argument unless 0 <= e < 1, a > 0, mu > 0, all inputs are finite and both
// output pointers are non-null.
void StateFromElements(double a_m, double e, double i_rad, double raan_rad, double argp_rad,
                       double nu_rad, double mu_m3_s2, Vec3* r_I_m, Vec3* v_I_m_s);

}  // namespace rocketsim::dynamics
