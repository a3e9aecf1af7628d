// Exact 2-D primitives shared by the worlds: rays against segments and circles, point-segment distance
// and point-in-polygon.
#pragma once

#include <vector>

#include "tb3_fsr/common/pose.h"

namespace tb3_sim2d {

using tb3_fsr::Point2D;

// Parameter t >= 0 where the ray origin + t (dx, dy) (unit direction) meets segment ab; +inf if it misses.
// Parallel (also collinear) segments count as misses: a polygon's neighbouring edges report the hit.
double raySegment(const Point2D& origin, double dx, double dy, const Point2D& a, const Point2D& b);

// Parameter t >= 0 where the ray enters the circle; 0 when the origin is inside; +inf if it misses.
double rayCircle(const Point2D& origin, double dx, double dy, const Point2D& centre, double radius);

double pointSegmentDistance(const Point2D& p, const Point2D& a, const Point2D& b);

// Even-odd rule on the closed polygon `points` (at least 3 vertices).
bool pointInPolygon(const Point2D& p, const std::vector<Point2D>& points);

}  // namespace tb3_sim2d
