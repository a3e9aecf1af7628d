#include "tb3_fsr/tools/stop_counter.h"

#include <cmath>

namespace tb3_fsr {

void StopCounter::close(double t) {
  if (since_ >= 0.0 && t - since_ >= kStopTime - 1e-9) ++stops_;
  since_ = -1.0;
}

void StopCounter::update(double t, double v, bool open) {
  if (closed_) return;
  if (!open) {
    close(t);
    closed_ = true;
    return;
  }
  if (!moving_) {
    moving_ = std::abs(v) >= kMovingSpeed;
    return;
  }
  if (std::abs(v) < kStopSpeed) {
    if (since_ < 0.0) since_ = t;
  } else {
    close(t);
  }
}

int StopCounter::finish(double t) {
  update(t, 0.0, false);
  return stops_;
}

}  // namespace tb3_fsr
