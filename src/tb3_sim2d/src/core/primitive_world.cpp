#include "tb3_sim2d/primitive_world.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tb3_sim2d/geometry.h"

namespace tb3_sim2d {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
bool finite(const Point2D& p) { return std::isfinite(p.x) && std::isfinite(p.y); }
}  // namespace

Polygon wallPolygon(const Point2D& a, const Point2D& b, double thickness) {
  if (!(thickness >= 0.0) || !std::isfinite(thickness))
    throw std::invalid_argument("wall thickness must be a finite number >= 0");
  if (thickness == 0.0) return {{a, b}};
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  if (len == 0.0) throw std::invalid_argument("a wall needs two distinct end points");
  const double nx = -(b.y - a.y) / len * thickness / 2.0, ny = (b.x - a.x) / len * thickness / 2.0;
  return {{{a.x + nx, a.y + ny}, {b.x + nx, b.y + ny}, {b.x - nx, b.y - ny}, {a.x - nx, a.y - ny}}};
}

Polygon rectanglePolygon(const Point2D& c, double width, double height, double yaw) {
  if (!(width > 0.0 && height > 0.0) || !std::isfinite(width) || !std::isfinite(height) || !std::isfinite(yaw))
    throw std::invalid_argument("a rectangle needs a finite positive size and a finite yaw");
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  Polygon poly;
  for (const auto& [u, v] : {std::pair{0.5, 0.5}, {-0.5, 0.5}, {-0.5, -0.5}, {0.5, -0.5}}) {
    const double lx = u * width, ly = v * height;
    poly.points.push_back({c.x + cs * lx - sn * ly, c.y + sn * lx + cs * ly});
  }
  return poly;
}

void PrimitiveWorld::addCircle(const Circle& circle) {
  if (!finite(circle.centre) || !(circle.radius > 0.0) || !std::isfinite(circle.radius))
    throw std::invalid_argument("a circle needs a finite centre and a finite positive radius");
  Shape s;
  s.is_circle = true;
  s.centre = circle.centre;
  s.radius = circle.radius;
  shapes_.push_back(s);
}

void PrimitiveWorld::addPolygon(const Polygon& polygon) {
  if (polygon.points.size() < 2) throw std::invalid_argument("a polygon needs at least 2 points");
  for (const auto& p : polygon.points)
    if (!finite(p)) throw std::invalid_argument("polygon points must be finite");
  Shape s;
  s.points = polygon.points;
  double minx = kInf, miny = kInf, maxx = -kInf, maxy = -kInf;
  for (const auto& p : s.points) {
    minx = std::min(minx, p.x), maxx = std::max(maxx, p.x);
    miny = std::min(miny, p.y), maxy = std::max(maxy, p.y);
  }
  s.centre = {(minx + maxx) / 2.0, (miny + maxy) / 2.0};
  for (const auto& p : s.points) s.radius = std::max(s.radius, tb3_fsr::distance(p, s.centre));
  shapes_.push_back(s);
}

double PrimitiveWorld::rayShape(const Shape& s, const Point2D& o, double dx, double dy) {
  if (s.is_circle) return rayCircle(o, dx, dy, s.centre, s.radius);
  // Cheap rejection with the bounding circle before the edges.
  if (rayCircle(o, dx, dy, s.centre, s.radius) == kInf) return kInf;
  if (s.points.size() >= 3 && pointInPolygon(o, s.points)) return 0.0;
  double best = kInf;
  const std::size_t n = s.points.size();
  const std::size_t edges = n == 2 ? 1 : n;
  for (std::size_t i = 0; i < edges; ++i) best = std::min(best, raySegment(o, dx, dy, s.points[i], s.points[(i + 1) % n]));
  return best;
}

double PrimitiveWorld::castAmong(const std::vector<const Shape*>& shapes, const Point2D& o, double angle,
                                 double max_range) const {
  const double dx = std::cos(angle), dy = std::sin(angle);
  double best = kInf;
  for (const Shape* s : shapes) best = std::min(best, rayShape(*s, o, dx, dy));
  return best <= max_range ? best : kInf;
}

double PrimitiveWorld::castRay(const Point2D& origin, double angle, double max_range) const {
  return castRays(origin, angle, 0.0, 1, max_range).front();
}

std::vector<double> PrimitiveWorld::castRays(const Point2D& origin, double first_angle, double increment,
                                             int count, double max_range) const {
  // Only the shapes that reach within max_range of the origin can be hit by any ray of the fan.
  std::vector<const Shape*> near;
  for (const Shape& s : shapes_)
    if (tb3_fsr::distance(origin, s.centre) - s.radius <= max_range) near.push_back(&s);
  std::vector<double> ranges(count > 0 ? count : 0);
  for (int i = 0; i < count; ++i) ranges[i] = castAmong(near, origin, first_angle + i * increment, max_range);
  return ranges;
}

bool PrimitiveWorld::discCollides(const Point2D& c, double radius) const {
  for (const Shape& s : shapes_) {
    const double d = tb3_fsr::distance(c, s.centre);
    if (d >= s.radius + radius) continue;
    if (s.is_circle) return true;
    if (s.points.size() >= 3 && pointInPolygon(c, s.points)) return true;
    const std::size_t n = s.points.size();
    const std::size_t edges = n == 2 ? 1 : n;
    for (std::size_t i = 0; i < edges; ++i)
      if (pointSegmentDistance(c, s.points[i], s.points[(i + 1) % n]) < radius) return true;
  }
  return false;
}

}  // namespace tb3_sim2d
