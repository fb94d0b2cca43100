// Gravitation of the Earth in ECEF components, SI units.
//
// Gravitation only: the acceleration due to the Earth's mass, with no centrifugal term (the
// equations of motion are written in the inertial frame; rotation enters through them).
// Positions p_E are Earth-centred, in ECEF components (m); z is the spin axis. Results are in
// the same ECEF components (m/s^2). Rotate to I with Earth::R_IE when needed.
//
// Models (potential V with g = grad V, r = |p|, a = reference radius):
//   PointMass      V = GM / r,                                   g = -GM p / r^3
//   J2             V = GM / r [1 - J2/2 (a/r)^2 (3 z^2/r^2 - 1)]  (NESC check-case formula):
//                  g_x,y = -GM {x,y} / r^3 [1 - 1.5 J2 (a/r)^2 (5 z^2/r^2 - 1)]
//                  g_z   = -GM z / r^3     [1 - 1.5 J2 (a/r)^2 (5 z^2/r^2 - 3)]
//   NormalGravity  gravitational part V0 of the WGS-84 level-ellipsoid normal field
//                  (GeographicLib::NormalGravity::V0, closed form): carries J2 and the higher
//                  even zonal terms implied by the ellipsoid (J4 = -2.371e-6, J6 = 6.08e-9 ...).
//                  Built from gm_m3_s2, reference_radius_m and the WGS-84 flattening and rotation
//                  rate; `j2` is NOT used (the field's own J2 is 1.08262982131e-3). It differs
//                  from J2 by at most ~1.2e-4 m/s^2 at the surface, mostly the J4 term.
// The origin p = 0 is singular (NaN). Evaluation is const, allocation-free, noexcept and
// thread-safe.
#pragma once

#include <Eigen/Core>
#include <GeographicLib/NormalGravity.hpp>

namespace rocketsim::dynamics {

struct GravityParams {
  // None: no gravitation (analytic checks such as the rocket equation in free space).
  enum class Model { None, PointMass, J2, NormalGravity };
  Model model = Model::NormalGravity;
  double gm_m3_s2 = 3.986004418e14;       // WGS-84 GM
  double j2 = 1.08262982e-3;              // WGS-84 / NESC J2 (J2 model only)
  double reference_radius_m = 6378137.0;  // a in the J2 formula; equatorial radius of the field
};

class Gravity {
 public:
  // Throws std::invalid_argument if gm or the reference radius is not positive and finite, or j2
  // is not finite.
  explicit Gravity(const GravityParams& params = {});

  const GravityParams& params() const noexcept { return params_; }

  // Gravitational acceleration at p_E (ECEF components, m), in ECEF components (m/s^2).
  Eigen::Vector3d GravitationEcef(const Eigen::Vector3d& p_E) const noexcept;
  // Gravitational potential V (m^2/s^2, positive, V -> 0 at infinity) of the same model, so that
  // GravitationEcef = grad V. For energy checks.
  double PotentialEcef(const Eigen::Vector3d& p_E) const noexcept;

 private:
  GravityParams params_;
  GeographicLib::NormalGravity normal_;  // constructed only for Model::NormalGravity
};

}  // namespace rocketsim::dynamics
