// Seeded uniform random numbers that are the same with every standard library: mt19937_64's output
// sequence is fixed by the standard, and the conversion to [0, 1) is done here (std's distributions are
// implementation-defined).
#pragma once

#include <cstdint>
#include <random>

namespace tb3_fsr {

class UniformRandom {
 public:
  explicit UniformRandom(uint64_t seed) : rng_(seed) {}
  // In [0, 1), 53 random bits.
  double unit() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  // In [lo, hi).
  double uniform(double lo, double hi) { return lo + unit() * (hi - lo); }
  // Bernoulli trial with probability p.
  bool chance(double p) { return unit() < p; }

 private:
  std::mt19937_64 rng_;
};

}  // namespace tb3_fsr
