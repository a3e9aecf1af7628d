#include "tb3_sim2d/step_pacer.h"

#include <cmath>
#include <stdexcept>

namespace tb3_sim2d {

StepPacer::StepPacer(double step, double real_time_factor, Clock::time_point start, Clock::duration max_lag)
    : max_lag_(max_lag), next_(start) {
  if (!(step > 0.0) || !std::isfinite(step)) throw std::invalid_argument("step must be positive");
  if (!(real_time_factor >= 0.0) || !std::isfinite(real_time_factor))
    throw std::invalid_argument("real_time_factor must be finite and >= 0 (0: as fast as possible)");
  period_ = real_time_factor > 0.0
                ? std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(step / real_time_factor))
                : Clock::duration::zero();
}

bool StepPacer::advance(Clock::time_point now) {
  next_ += period_;
  if (period_ != Clock::duration::zero() && now > next_ + max_lag_) {
    next_ = now;
    return true;
  }
  return false;
}

}  // namespace tb3_sim2d
