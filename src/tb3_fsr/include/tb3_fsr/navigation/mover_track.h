// Which way the mover nearest the robot walks, from the moving marks (/costmap/moving) of successive control
// periods. A mover (a person, a trolley) walks on along its way and stands where the robot is in it: stepping
// aside across that way, not across the line from the mover to the robot, lets it pass.
#pragma once

#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

struct MoverTrackParams {
  double radius = 1.5;     // m from the robot: marks farther away are not tracked
  double cluster = 0.6;    // m from the mark nearest the robot: the marks of the same mover
  double max_jump = 0.3;   // m between the estimates of successive updates of one mover (farther: a new one)
  double window = 0.6;     // s of positions the walking direction is taken over
  double min_speed = 0.15; // m/s over the window: slower is standing
  double memory = 10.0;    // s the last walking direction is kept after the mover stopped (it stands waiting)
};

class MoverTrack {
 public:
  explicit MoverTrack(const MoverTrackParams& params = {}) : params_(params) {}

  // The marks of one control period (in a fixed frame) and the robot's position there.
  void update(double time, const std::vector<Point2D>& marks, const Point2D& robot);
  void reset();

  // The unit direction the tracked mover last walked in, within `memory` s before `time`; none when it was
  // not seen walking.
  std::optional<Point2D> walking(double time) const;

 private:
  MoverTrackParams params_;
  std::deque<std::pair<double, Point2D>> history_;  // (time, centre of the mover's marks), oldest first
  Point2D walking_;
  double walking_time_ = -1e18;
};

}  // namespace tb3_fsr
