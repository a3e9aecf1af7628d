#include "tb3_fsr/common/path.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tb3_fsr {

std::vector<Pose2D> planPoses(const std::vector<Point2D>& vertices, double start_yaw, double goal_yaw) {
  std::vector<Pose2D> plan;
  plan.reserve(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    double yaw = start_yaw;
    if (i + 1 == vertices.size()) {
      yaw = goal_yaw;
    } else if (i > 0) {
      yaw = std::atan2(vertices[i].y - vertices[i - 1].y, vertices[i].x - vertices[i - 1].x);
    }
    plan.push_back({vertices[i].x, vertices[i].y, normalizeAngle(yaw)});
  }
  return plan;
}

std::vector<Pose2D> planTargets(const std::vector<Pose2D>& plan) {
  if (plan.size() <= 1) return plan;
  return std::vector<Pose2D>(plan.begin() + 1, plan.end());
}

std::vector<Point2D> routeFrom(const Pose2D& start, const std::vector<Pose2D>& targets) {
  std::vector<Point2D> route{position(start)};
  for (const Pose2D& t : targets) route.push_back(position(t));
  return route;
}

double pathLength(const std::vector<Point2D>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += distance(path[i - 1], path[i]);
  return length;
}

namespace {

struct Projection {
  double distance = std::numeric_limits<double>::infinity();  // from p to the nearest point
  std::size_t segment = 0;  // that point lies on the segment from vertex `segment` to the next
  double along = 0.0;       // m from vertex `segment`
};

// Over the segments first .. last (clamped to the polyline).
Projection nearestPoint(const Point2D& p, const std::vector<Point2D>& polyline, std::size_t first = 0,
                        std::size_t last = std::numeric_limits<std::size_t>::max()) {
  Projection best;
  if (polyline.empty()) return best;
  first = std::min(first, polyline.size() - 1);
  best = {distance(p, polyline[first]), first, 0.0};
  for (std::size_t i = first + 1; i < polyline.size() && i - 1 <= last; ++i) {
    const Point2D& a = polyline[i - 1];
    const Point2D& b = polyline[i];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double u = len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    const double d = distance(p, Point2D{a.x + u * dx, a.y + u * dy});
    if (d < best.distance) best = {d, i - 1, u * std::sqrt(len2)};
  }
  return best;
}

}  // namespace

double distanceToPolyline(const Point2D& p, const std::vector<Point2D>& polyline) {
  return nearestPoint(p, polyline).distance;
}

namespace {
double lengthFrom(const Projection& n, const std::vector<Point2D>& polyline) {
  double left = -n.along;
  for (std::size_t i = n.segment + 1; i < polyline.size(); ++i) left += distance(polyline[i - 1], polyline[i]);
  return left;
}
}  // namespace

double remainingLength(const Point2D& p, const std::vector<Point2D>& polyline) {
  if (polyline.size() < 2) return 0.0;
  return lengthFrom(nearestPoint(p, polyline), polyline);
}

double remainingLength(const Point2D& p, const std::vector<Point2D>& polyline, std::size_t& segment) {
  if (polyline.size() < 2) return 0.0;
  const Projection n = nearestPoint(p, polyline, segment, segment + 1);
  segment = n.segment;
  return lengthFrom(n, polyline);
}

std::vector<Point2D> remainingPolyline(const Point2D& p, const std::vector<Point2D>& polyline) {
  if (polyline.size() < 2) return polyline;
  const Projection n = nearestPoint(p, polyline);
  const Point2D& a = polyline[n.segment];
  const Point2D& b = polyline[n.segment + 1];
  const double len = distance(a, b);
  const double u = len > 0.0 ? n.along / len : 0.0;
  std::vector<Point2D> out{{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)}};
  out.insert(out.end(), polyline.begin() + static_cast<std::ptrdiff_t>(n.segment) + 1, polyline.end());
  return out;
}

}  // namespace tb3_fsr
