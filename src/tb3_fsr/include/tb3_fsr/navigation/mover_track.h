// Which way the mover nearest the robot walks, from the moving marks (/costmap/moving) of successive control
// periods. A mover (a person, a trolley) walks on along its way and stands where the robot is in it: stepping
// aside across that way, not across the line from the mover to the robot, lets it pass. And whether it walks
// into the robot as the robot moves on (from the robot's positions of the same updates): a robot that stops
// first is at least not the one that runs into it, from whichever side it comes.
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
  double horizon = 1.5;    // s both walks are carried on ahead (approaching()): a mover that closes slowly
                           // (from behind, at a slant) is still yielded to before it arrives
  double reach = 0.25;     // m between the robot's centre and the mover's marks' centre that is a contact
  double fresh = 0.5;      // s: an older sighting of the mover says nothing about it now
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

  // Whether the tracked mover, freshly seen, walks now (at min_speed over the window): one that walks past the
  // robot is not waiting for it to step aside.
  bool walksNow(double time) const;

  // Where the tracked mover is (its marks' centre) when, walking on as it walks, it comes within `reach` of
  // the robot moving on as it moves within `horizon` s (both straight on, over the window); none otherwise.
  std::optional<Point2D> approaching(double time) const;

 private:
  // The tracked mover's velocity over the window when it was seen within `fresh` and walks; none otherwise.
  std::optional<Point2D> walkingVelocity(double time) const;

  MoverTrackParams params_;
  std::deque<std::pair<double, Point2D>> history_;  // (time, centre of the mover's marks), oldest first
  std::deque<std::pair<double, Point2D>> robot_;    // (time, the robot's position), oldest first
  Point2D walking_;
  double walking_time_ = -1e18;
};

}  // namespace tb3_fsr
