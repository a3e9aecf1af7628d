// The one query interface of every simulated world (primitive shapes or a bitmap): ray casting for the
// laser and disc collision for the robot's footprint.
#pragma once

#include <limits>
#include <vector>

#include "tb3_fsr/common/pose.h"

namespace tb3_sim2d {

using tb3_fsr::Point2D;

// An axis-aligned box, closed; the default holds the whole plane.
struct Bounds {
  Point2D min{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  Point2D max{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  bool contains(const Point2D& p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
};

class World {
 public:
  virtual ~World() = default;

  // Distance from `origin` along the direction `angle` (rad, world frame) to the first obstacle surface;
  // +inf when nothing is hit within max_range; 0 when the origin lies inside an obstacle.
  virtual double castRay(const Point2D& origin, double angle, double max_range) const = 0;

  // A fan of `count` rays starting at first_angle, `increment` apart. Worlds override it to share work
  // between the rays of one scan.
  virtual std::vector<double> castRays(const Point2D& origin, double first_angle, double increment, int count,
                                       double max_range) const;

  // True when the open disc (centre, radius) overlaps an obstacle (touching at exactly `radius` is free).
  virtual bool discCollides(const Point2D& centre, double radius) const = 0;

  // Distance from `p` to the nearest obstacle (0 inside one), to `tolerance` (from below), `max_distance`
  // when none is nearer: bisection on discCollides, so every world has it.
  double clearance(const Point2D& p, double max_distance, double tolerance = 1e-3) const;

  // The box that holds the world (every obstacle; a bitmap's grid): beyond it lies no building, only the
  // empty plane, and no pose there is meant to be simulated.
  virtual Bounds bounds() const = 0;
};

}  // namespace tb3_sim2d
