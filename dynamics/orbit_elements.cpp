// Osculating orbital elements <-> inertial state (conventions in orbit_elements.h).
#include "dynamics/orbit_elements.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rocketsim::dynamics {
namespace {

constexpr double kTwoPi = 2.0 * kPi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Maps any finite angle to [0, 2 pi).
double Wrap2Pi(double x) {
  double y = std::fmod(x, kTwoPi);
  if (y < 0.0) y += kTwoPi;
  if (y >= kTwoPi) y = 0.0;  // -tiny + 2 pi rounds to 2 pi
  return y;
}

}  // namespace

OrbitalElements ElementsFromState(const Vec3& r_I_m, const Vec3& v_I_m_s, double mu_m3_s2,
                                  double reference_radius_m) {
  if (!r_I_m.allFinite() || !v_I_m_s.allFinite() || !std::isfinite(mu_m3_s2) ||
      !std::isfinite(reference_radius_m)) {
    throw std::invalid_argument("ElementsFromState: non-finite input");
  }
  if (!(mu_m3_s2 > 0.0)) throw std::invalid_argument("ElementsFromState: mu must be positive");
  if (reference_radius_m < 0.0) {
    throw std::invalid_argument("ElementsFromState: reference radius must not be negative");
  }
  const double r = r_I_m.norm();
  if (!(r > 0.0)) throw std::invalid_argument("ElementsFromState: r = 0");
  const double v2 = v_I_m_s.squaredNorm();
  const double v = std::sqrt(v2);
  const Vec3 h_vec = r_I_m.cross(v_I_m_s);
  const double h = h_vec.norm();
  const double energy = 0.5 * v2 - mu_m3_s2 / r;
  if (!std::isfinite(r) || !std::isfinite(v2) || !std::isfinite(h) || !std::isfinite(energy) ||
      !std::isfinite(r * v)) {
    throw std::invalid_argument("ElementsFromState: state out of floating-point range");
  }

  OrbitalElements el{};
  el.energy_J_kg = energy;
  el.h_m2_s = h;
  el.radial = h <= kRadialTol * r * v;  // also v = 0

  const Vec3 r_hat = r_I_m / r;
  Vec3 w;      // unit normal of the orbit plane (direction of h)
  Vec3 e_vec;  // eccentricity vector (toward perigee)
  if (!el.radial) {
    w = h_vec / h;
    e_vec = v_I_m_s.cross(h_vec) / mu_m3_s2 - r_hat;
    el.e = e_vec.norm();
  } else {
    // Least inclined plane containing r: normal = local geocentric north at r.
    const double rxy = std::hypot(r_I_m.x(), r_I_m.y());
    const double lon = rxy > 0.0 ? std::atan2(r_I_m.y(), r_I_m.x()) : 0.0;
    const double sin_lat = r_I_m.z() / r, cos_lat = rxy / r;
    w = Vec3(-sin_lat * std::cos(lon), -sin_lat * std::sin(lon), cos_lat).normalized();
    e_vec = -r_hat;  // two-body limit of v x h / mu - r_hat as h -> 0
    el.e = 1.0;
  }

  const double sin_i = std::hypot(w.x(), w.y());
  el.i_rad = std::atan2(sin_i, w.z());
  el.equatorial = sin_i < kEquatorialSinTol;
  Vec3 p_hat;  // in-plane reference direction: the ascending node, or +x when equatorial
  if (!el.equatorial) {
    p_hat = Vec3(-w.y(), w.x(), 0.0) / sin_i;  // z x w, normalised
    el.raan_rad = Wrap2Pi(std::atan2(w.x(), -w.y()));
  } else {
    p_hat = (Vec3::UnitX() - w.x() * w).normalized();  // |.| ~ 1 since w ~ +-z
    el.raan_rad = 0.0;
  }
  const Vec3 q_hat = w.cross(p_hat);
  const auto in_plane_angle = [&](const Vec3& u) {
    return Wrap2Pi(std::atan2(u.dot(q_hat), u.dot(p_hat)));
  };

  el.circular = el.e < kCircularEccentricityTol;
  if (el.circular) {
    el.argp_rad = 0.0;
    el.nu_rad = in_plane_angle(r_I_m);  // argument of latitude / true longitude
  } else {
    el.argp_rad = in_plane_angle(e_vec);
    el.nu_rad = el.radial ? kPi : Wrap2Pi(std::atan2(w.dot(e_vec.cross(r_I_m)), e_vec.dot(r_I_m)));
  }

  el.a_m = energy == 0.0 ? kInf : -mu_m3_s2 / (2.0 * energy);
  el.r_perigee_m = el.radial ? 0.0 : (h / mu_m3_s2) * h / (1.0 + el.e);
  el.r_apogee_m = energy < 0.0 ? el.a_m * (1.0 + el.e) : kInf;
  el.perigee_alt_m = el.r_perigee_m - reference_radius_m;
  el.apogee_alt_m = el.r_apogee_m - reference_radius_m;
  return el;
}

void StateFromElements(double a_m, double e, double i_rad, double raan_rad, double argp_rad,
                       double nu_rad, double mu_m3_s2, Vec3* r_I_m, Vec3* v_I_m_s) {
  if (r_I_m == nullptr || v_I_m_s == nullptr) {
    throw std::invalid_argument("StateFromElements: null output");
  }
  if (!std::isfinite(a_m) || !std::isfinite(e) || !std::isfinite(i_rad) ||
      !std::isfinite(raan_rad) || !std::isfinite(argp_rad) || !std::isfinite(nu_rad) ||
      !std::isfinite(mu_m3_s2)) {
    throw std::invalid_argument("StateFromElements: non-finite input");
  }
  if (!(e >= 0.0 && e < 1.0)) {
    throw std::invalid_argument("StateFromElements: elliptic orbits only (0 <= e < 1)");
  }
  if (!(a_m > 0.0)) throw std::invalid_argument("StateFromElements: a must be positive");
  if (!(mu_m3_s2 > 0.0)) throw std::invalid_argument("StateFromElements: mu must be positive");

  const double p = a_m * (1.0 - e) * (1.0 + e);  // semi-latus rectum
  const double c = std::cos(nu_rad), s = std::sin(nu_rad);
  const double r = p / (1.0 + e * c);
  const double vs = std::sqrt(mu_m3_s2 / p);
  const Vec3 r_pf(r * c, r * s, 0.0);
  const Vec3 v_pf(-vs * s, vs * (e + c), 0.0);
  const Mat3 R_IP =
      (Eigen::AngleAxisd(raan_rad, Vec3::UnitZ()) * Eigen::AngleAxisd(i_rad, Vec3::UnitX()) *
       Eigen::AngleAxisd(argp_rad, Vec3::UnitZ()))
          .toRotationMatrix();
  *r_I_m = R_IP * r_pf;
  *v_I_m_s = R_IP * v_pf;
}

}  // namespace rocketsim::dynamics
