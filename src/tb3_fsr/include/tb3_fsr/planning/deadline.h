// The planners' time limit: a point on the steady clock, checked while they plan.
#pragma once

#include <chrono>

namespace tb3_fsr {

using Deadline = std::chrono::steady_clock::time_point;

// `seconds` after `from`.
inline Deadline deadlineAfter(std::chrono::steady_clock::time_point from, double seconds) {
  return from + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
}

inline bool expired(Deadline deadline) { return std::chrono::steady_clock::now() > deadline; }

// Seconds until the deadline (negative once it has passed).
inline double secondsLeft(Deadline deadline) {
  return std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
}

}  // namespace tb3_fsr
