// A moving disc (a person, a trolley) that walks its route at constant speed: `loop` goes round the route
// back to its first point, otherwise it goes back and forth. It does not avoid the robot: where its next
// position would overlap the robot it stops at contact and waits.
#pragma once

#include <string>
#include <vector>

#include "tb3_fsr/common/pose.h"

namespace tb3_sim2d {

using tb3_fsr::Point2D;

struct MoverConfig {
  double radius = 0.25;       // m
  double speed = 0.6;         // m/s
  std::vector<Point2D> route;  // at least 2 points, consecutive ones distinct
  bool loop = true;           // true: round the route and back to its first point; false: back and forth
  double start_delay = 0.0;   // s of simulated time standing at the start before walking
};

// Empty when the mover is usable, else what is wrong (radius, speed, route, delay).
std::string validate(const MoverConfig& config);

class Mover {
 public:
  // Starts `phase` metres into its cycle (reduced modulo the cycle length). Throws std::invalid_argument
  // for a configuration validate() refuses.
  explicit Mover(const MoverConfig& config, double phase = 0.0);

  const MoverConfig& config() const { return config_; }
  // One cycle: the closed route for a loop, twice the route for back and forth.
  double cycleLength() const { return cycle_; }
  // Where the mover stands after walking s metres of its cycle from the route's first point.
  Point2D positionAt(double s) const;
  Point2D position() const { return position_; }
  double phase() const { return s_; }

  // Walks for dt at simulated time `time` (standing still before start_delay). The disc never enters the
  // open disc (keep_out, keep_out_radius): it stops at contact, to `tolerance` metres. Returns true when it
  // had to stop for it.
  bool advance(double time, double dt, const Point2D& keep_out, double keep_out_radius, double tolerance = 1e-6);

 private:
  MoverConfig config_;
  std::vector<double> along_;  // cumulative length of the route at each point
  double length_ = 0.0;        // of the open route (a loop adds the closing segment in cycle_)
  double cycle_ = 0.0;
  double s_ = 0.0;
  Point2D position_;
};

}  // namespace tb3_sim2d
