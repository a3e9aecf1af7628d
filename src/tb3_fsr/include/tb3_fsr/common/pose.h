// Planar poses and angle helpers (REP 103: SI units, angles in radians).
#pragma once

#include <cmath>

namespace tb3_fsr {

// Normalises an angle to (-pi, pi].
double normalizeAngle(double angle);

// Shortest signed difference a - b, normalised to (-pi, pi].
inline double angleDiff(double a, double b) { return normalizeAngle(a - b); }

struct Point2D {
  double x = 0.0;
  double y = 0.0;
};

struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

// The one planar distance. Not std::hypot: its care for overflow is never needed on map coordinates and cost
// 6 % of a BiRRT plan (tree growth, roadmap edges and A* call this in their inner loops).
inline double distance(const Point2D& a, const Point2D& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return std::sqrt(dx * dx + dy * dy);
}
inline double distance(const Pose2D& a, const Pose2D& b) { return distance(Point2D{a.x, a.y}, Point2D{b.x, b.y}); }
inline Point2D position(const Pose2D& p) { return {p.x, p.y}; }

// a ⊕ b: the pose b, given in the frame of a, expressed in a's parent frame.
Pose2D compose(const Pose2D& a, const Pose2D& b);
// The inverse transform of p.
Pose2D inverse(const Pose2D& p);
// The pose p expressed in the frame of `frame` (inverse(frame) ⊕ p).
Pose2D relative(const Pose2D& frame, const Pose2D& p);

bool isFinite(const Pose2D& p);

}  // namespace tb3_fsr
