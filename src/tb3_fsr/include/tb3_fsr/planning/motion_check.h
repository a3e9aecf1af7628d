// The collision test every planner shares: a segment is valid when all cells it crosses are free, except
// that segments leaving a start inside the inflated zone (footprint still free) may escape it.
#pragma once

#include "tb3_fsr/planning/costmap.h"

namespace tb3_fsr {

class MotionCheck {
 public:
  MotionCheck(const Costmap& costmap, const Point2D& start)
      : costmap_(costmap), start_(start), start_escapes_(!costmap.isFree(start)) {}

  const Costmap& costmap() const { return costmap_; }
  bool isStart(const Point2D& p) const { return p.x == start_.x && p.y == start_.y; }
  bool isValid(const Point2D& p) const { return costmap_.isFree(p) || (start_escapes_ && isStart(p)); }
  bool isValid(const Point2D& a, const Point2D& b) const {
    if (start_escapes_) {
      if (isStart(a)) return costmap_.isEscapeSegmentFree(a, b);
      if (isStart(b)) return costmap_.isEscapeSegmentFree(b, a);
    }
    return costmap_.isSegmentFree(a, b);
  }

 private:
  const Costmap& costmap_;
  Point2D start_;
  bool start_escapes_;
};

}  // namespace tb3_fsr
