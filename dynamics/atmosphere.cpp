#include "dynamics/atmosphere.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace rocketsim::dynamics {
namespace {

// Defining constants of the U.S. Standard Atmosphere 1976.
constexpr double kRStar = 8.31432;           // universal gas constant, J/(mol K) (1976 value)
constexpr double kM0 = 28.9644e-3;           // sea-level mean molar mass, kg/mol
constexpr double kG0 = 9.80665;              // m^2/(s^2 m'), geopotential metre definition
constexpr double kR0 = 6356766.0;            // Earth radius for the geopotential conversion, m
constexpr double kP0 = 101325.0;             // sea-level pressure, Pa
constexpr double kT0 = 288.15;               // sea-level temperature, K
constexpr double kGamma = 1.4;               // ratio of specific heats
constexpr double kGmr = kG0 * kM0 / kRStar;  // hydrostatic constant, K/m'

constexpr double kMinGeometric_m = -5000.0;   // first layer extended down to here, clamped below
constexpr double kVacuumGeometric_m = 1.0e6;  // P = rho = 0 at and above

// Layer b covers H_b <= H < H_{b+1} with T_M = T_b + L_b (H - H_b). The last entry is the top
// of the standard (84.852 km'); above it the isothermal continuation uses L = 0.
constexpr std::size_t kLayers = 8;
constexpr std::array<double, kLayers> kBaseH_m = {0.0,     11000.0, 20000.0, 32000.0,
                                                  47000.0, 51000.0, 71000.0, 84852.0};
constexpr std::array<double, kLayers> kLapse_K_m = {-6.5e-3, 0.0,     1.0e-3,  2.8e-3,
                                                    0.0,     -2.8e-3, -2.0e-3, 0.0};

struct Layer {
  double h_m, lapse_K_m, t_K, p_Pa;
};

// Pressure at H within the layer with base (hb, tb, pb) and lapse l.
double LayerPressure(double hb, double l, double tb, double pb, double h) noexcept {
  const double dh = h - hb;
  if (l == 0.0) return pb * std::exp(-kGmr * dh / tb);
  return pb * std::pow(tb / (tb + l * dh), kGmr / l);
}

// Base temperatures and pressures by integrating upward from sea level.
std::array<Layer, kLayers> BuildLayers() noexcept {
  std::array<Layer, kLayers> layers{};
  layers[0] = {kBaseH_m[0], kLapse_K_m[0], kT0, kP0};
  for (std::size_t b = 1; b < kLayers; ++b) {
    const Layer& below = layers[b - 1];
    const double dh = kBaseH_m[b] - below.h_m;
    layers[b] = {kBaseH_m[b], kLapse_K_m[b], below.t_K + below.lapse_K_m * dh,
                 LayerPressure(below.h_m, below.lapse_K_m, below.t_K, below.p_Pa, kBaseH_m[b])};
  }
  return layers;
}

const std::array<Layer, kLayers>& Layers() noexcept {
  static const std::array<Layer, kLayers> layers = BuildLayers();  // thread-safe init
  return layers;
}

}  // namespace

double GeometricToGeopotential1976(double geometric_altitude_m) noexcept {
  return kR0 * geometric_altitude_m / (kR0 + geometric_altitude_m);
}

AtmosphereState UsStandardAtmosphere1976(double geometric_altitude_m) noexcept {
  if (std::isnan(geometric_altitude_m)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan, nan};
  }
  // Clamp into [-5 km, 1000 km]; the upper clamp only keeps the temperature finite at +inf.
  const double z = std::fmin(std::fmax(geometric_altitude_m, kMinGeometric_m), kVacuumGeometric_m);
  const double h = GeometricToGeopotential1976(z);
  const auto& layers = Layers();
  std::size_t b = kLayers - 1;
  while (b > 0 && h < layers[b].h_m) --b;  // 8 layers: a linear scan is as fast as bisection
  const Layer& L = layers[b];
  const double t = L.t_K + L.lapse_K_m * (h - L.h_m);
  const double p = geometric_altitude_m >= kVacuumGeometric_m
                       ? 0.0
                       : LayerPressure(L.h_m, L.lapse_K_m, L.t_K, L.p_Pa, h);
  return {t, p, p * kM0 / (kRStar * t), std::sqrt(kGamma * kRStar * t / kM0)};
}

}  // namespace rocketsim::dynamics
