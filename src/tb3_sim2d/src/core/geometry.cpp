#include "tb3_sim2d/geometry.h"

#include <cmath>
#include <limits>

namespace tb3_sim2d {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
inline double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }
}  // namespace

double raySegment(const Point2D& o, double dx, double dy, const Point2D& a, const Point2D& b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double denom = cross(dx, dy, ex, ey);
  if (std::abs(denom) < 1e-15) return kInf;
  const double ax = a.x - o.x, ay = a.y - o.y;
  const double t = cross(ax, ay, ex, ey) / denom;
  const double s = cross(ax, ay, dx, dy) / denom;
  if (t < 0.0 || s < 0.0 || s > 1.0) return kInf;
  return t;
}

double rayCircle(const Point2D& o, double dx, double dy, const Point2D& c, double r) {
  const double ox = o.x - c.x, oy = o.y - c.y;
  const double cc = ox * ox + oy * oy - r * r;
  if (cc <= 0.0) return 0.0;
  const double b = ox * dx + oy * dy;
  if (b >= 0.0) return kInf;  // outside and heading away
  const double disc = b * b - cc;
  if (disc < 0.0) return kInf;
  return -b - std::sqrt(disc);
}

double pointSegmentDistance(const Point2D& p, const Point2D& a, const Point2D& b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double len2 = ex * ex + ey * ey;
  double s = len2 > 0.0 ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / len2 : 0.0;
  s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
  return std::hypot(p.x - (a.x + s * ex), p.y - (a.y + s * ey));
}

bool pointInPolygon(const Point2D& p, const std::vector<Point2D>& pts) {
  bool inside = false;
  const std::size_t n = pts.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point2D& a = pts[i];
    const Point2D& b = pts[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

}  // namespace tb3_sim2d
