// The wheel-axle centre's continuous path through a route's vertices (the tracking controller's reference):
// straight lines joined at each vertex by a symmetric pair of clothoids (curvature 0 -> peak -> 0) tangent to
// both segments at the same distance d from the vertex, so heading and curvature are continuous and the robot
// need not stop at a vertex. Each corner gets the largest d that
//   1. leaves the segment's other end its share (half of a segment between two corners, all of a segment that
//      ends at the start or the goal),
//   2. keeps the blend within max_deviation of the vertex (it cuts the corner on the inside), and
//   3. passes the clearance check: the blend sampled every check_spacing, consecutive samples joined by segments
//      that `check` accepts. The controller node's check is the planner's own validity test on its /costmap:
//      every cell touched is free, i.e. outside the inflation, where the plan's segments themselves lie.
// d shrinks by `shrink` until a blend passes. A corner sharper than max_turn, or with no passing blend of at
// least min_blend length, is a cusp: the path ends there at rest (the robot turns on the spot) and the next
// section starts. The lines are parts of the plan's segments, which the planner checked.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "tb3_fsr/control/clothoid_path.h"

namespace tb3_fsr {

// Whether the straight segment a-b is clear.
using SegmentCheck = std::function<bool(const Point2D& a, const Point2D& b)>;

struct BlendParams {
  double max_deviation = 0.10;            // m, the bound without a costmap (the costmap check comes on top)
  double min_blend = 0.03;                // m of clothoid pair; the angular acceleration limit lets a shorter
                                          // one be driven only below about 2 cm/s: as slow as a stop
  double max_turn = 170.0 * M_PI / 180.0; // rad, sharper corners are cusps (their blends are hairpins)
  double check_spacing = 0.01;            // m between the samples of a blend that the check joins
  double shrink = 0.7;                    // factor on d after a failed check
};

std::string validate(const BlendParams& params);

// A symmetric clothoid pair turning by `turn` (0 < |turn| < pi), per metre of its length: the distance from the
// vertex to where it leaves each segment, and how far inside the vertex it passes (at its middle).
struct ClothoidPairShape {
  double offset = 0.0;
  double deviation = 0.0;
};
ClothoidPairShape clothoidPairShape(double turn);

struct BlendedRoute {
  std::vector<ClothoidPath> sections;  // driven one after the other, each from rest to rest
  std::size_t blended = 0;             // corners joined by a clothoid pair
  std::size_t cusps = 0;               // corners where the robot stops and turns on the spot
};

// `route`: the start position followed by the plan's targets (routeFrom); a piece's target is the index, in
// those targets, of the vertex it leads to. Duplicate vertices are dropped. Without `check` only the
// geometric bounds apply.
BlendedRoute blendRoute(const std::vector<Point2D>& route, const BlendParams& params,
                        const SegmentCheck& check = {});

}  // namespace tb3_fsr
