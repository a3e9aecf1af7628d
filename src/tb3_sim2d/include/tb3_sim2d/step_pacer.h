// Paces simulation steps against the wall clock with a real-time factor: step k is due at
// start + k * step / factor. Steps are never skipped: a little late (sleep overshoot, scheduling jitter,
// up to max_lag) the next steps run at once to catch up, so the factor holds on average; later than that
// the schedule restarts from now, so under load the simulation slows down. Factor 0: as fast as possible.
#pragma once

#include <chrono>

namespace tb3_sim2d {

class StepPacer {
 public:
  using Clock = std::chrono::steady_clock;

  // Throws std::invalid_argument for a non-positive step or a negative / non-finite factor.
  StepPacer(double step, double real_time_factor, Clock::time_point start = Clock::now(),
            Clock::duration max_lag = std::chrono::milliseconds(10));

  // The wall time the next step is due; advance() after running it.
  Clock::time_point nextDeadline() const { return next_; }
  // Schedules the following step; `now` after the step ran. Returns true when the simulation fell more
  // than max_lag behind and the schedule restarted from now.
  bool advance(Clock::time_point now = Clock::now());

 private:
  Clock::duration period_;
  Clock::duration max_lag_;
  Clock::time_point next_;
};

}  // namespace tb3_sim2d
