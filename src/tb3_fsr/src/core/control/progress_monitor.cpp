#include "tb3_fsr/control/progress_monitor.h"

namespace tb3_fsr {

bool ProgressMonitor::update(double distance_left, double heading_error, double dt) {
  if (!started_ || distance_left <= distance_left_ - params_.distance ||
      std::abs(heading_error) <= heading_error_ - params_.heading) {
    started_ = true;
    distance_left_ = distance_left;
    heading_error_ = std::abs(heading_error);
    stalled_ = 0.0;
    return false;
  }
  // A larger heading error (a new target to turn towards) is where the next turn starts: turning it down by
  // `heading` is progress, though the error was smaller at the last progress.
  heading_error_ = std::max(heading_error_, std::abs(heading_error));
  stalled_ += dt;
  return stalled_ >= params_.timeout - 1e-9;  // the sum of the steps rounds
}

}  // namespace tb3_fsr
