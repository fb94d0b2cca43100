// Seeded random numbers whose output is fully specified.
//
// std::mt19937_64 is specified bit for bit by the C++ standard; the normal
// deviates come from boost::random::normal_distribution (ziggurat), whose output
// is fixed by the Boost headers (unlike std::normal_distribution, which differs
// between standard libraries). So a run is reproducible across compilers for a
// given Boost version.
//
// Streams: one base seed feeds many independent generators through DeriveSeed,
// e.g. DeriveSeed(seed, kind, stream). See imu.h for the stream layout.
#pragma once

#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_01.hpp>
#include <cstdint>
#include <random>

namespace rocketsim::sensors {

/// The splitmix64 output function applied to x (one step of the splitmix64
/// generator whose state is x before the increment): a bijective 64-bit mixer.
/// SplitMix64(0) == 0xe220a8397b1dcdaf.
uint64_t SplitMix64(uint64_t x);

/// Seed of an independent stream identified by (a, b) under a base seed.
/// Deterministic; different (base, a, b) give (with overwhelming probability)
/// unrelated seeds. Used e.g. for Monte Carlo run i: DeriveSeed(campaign, i).
uint64_t DeriveSeed(uint64_t base, uint64_t a, uint64_t b = 0);

/// A random stream: mt19937_64 + Boost normal and uniform deviates.
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  /// Standard normal deviate N(0, 1).
  double Normal() { return normal_(engine_); }
  /// Uniform deviate in [0, 1).
  double Uniform() { return uniform_(engine_); }

  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
  boost::random::normal_distribution<double> normal_{0.0, 1.0};
  boost::random::uniform_01<double> uniform_;
};

}  // namespace rocketsim::sensors
