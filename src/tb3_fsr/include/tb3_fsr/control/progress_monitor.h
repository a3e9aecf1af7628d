// No progress along a route (issue 11 item 6): a robot pushing against an obstacle, or a drive that does not
// answer, keeps a controller TRACKING for ever. Progress is the distance left along the plan falling by
// `distance` or the heading error falling by `heading` (a turn on the spot; from its largest value since the
// last progress, so that the turn towards a new target counts); without either for `timeout` seconds of
// controller time the route has failed.
#pragma once

#include <cmath>

namespace tb3_fsr {

struct ProgressParams {
  double timeout = 10.0;             // s
  double distance = 0.01;            // m
  double heading = M_PI / 180.0;     // rad
};

class ProgressMonitor {
 public:
  explicit ProgressMonitor(const ProgressParams& params = {}) : params_(params) {}

  // A new route: the next update() sets the reference values, the clock at zero.
  void start() { started_ = false; }
  // One step of dt seconds; true once there has been no progress for the timeout.
  bool update(double distance_left, double heading_error, double dt);
  // Seconds since the last progress.
  double stalled() const { return stalled_; }

 private:
  ProgressParams params_;
  double distance_left_ = 0.0;  // at the last progress
  double heading_error_ = 0.0;  // |.| at the last progress
  double stalled_ = 0.0;
  bool started_ = false;
};

}  // namespace tb3_fsr
