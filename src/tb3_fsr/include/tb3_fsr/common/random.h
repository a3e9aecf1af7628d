// Uniform random numbers that every standard library gives alike: mt19937_64's output sequence is fixed by the
// standard, and the conversion to [0, 1) is done here (std::uniform_real_distribution's is not specified).
// Seeded by the caller; the planners, the benchmarks and the random maps draw with these.
#pragma once

#include <random>

namespace tb3_fsr {

// In [0, 1): the top 53 bits of one draw.
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// In [lo, hi).
inline double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + uniform01(rng) * (hi - lo); }

}  // namespace tb3_fsr
