#include "tb3_sim2d/primitive_world.h"

#include <algorithm>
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
  // Convex when every turn along the boundary goes the same way.
  int sign = 0;
  s.convex = true;
  const std::size_t n = s.points.size();
  for (std::size_t i = 0; i < n && s.convex; ++i) {
    const Point2D& a = s.points[i];
    const Point2D& b = s.points[(i + 1) % n];
    const Point2D& c = s.points[(i + 2) % n];
    const double turn = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    const int t = turn > 1e-12 ? 1 : (turn < -1e-12 ? -1 : 0);
    if (t != 0 && sign != 0 && t != sign) s.convex = false;
    if (t != 0) sign = t;
  }
  shapes_.push_back(s);
}

Bounds PrimitiveWorld::bounds() const {
  if (shapes_.empty()) return {};
  Bounds b{{kInf, kInf}, {-kInf, -kInf}};
  auto add = [&b](double x, double y) {
    b.min = {std::min(b.min.x, x), std::min(b.min.y, y)};
    b.max = {std::max(b.max.x, x), std::max(b.max.y, y)};
  };
  for (const Shape& s : shapes_) {
    if (s.is_circle) {
      add(s.centre.x - s.radius, s.centre.y - s.radius);
      add(s.centre.x + s.radius, s.centre.y + s.radius);
    }
    for (const Point2D& p : s.points) add(p.x, p.y);
  }
  return b;
}

std::vector<std::vector<Point2D>> PrimitiveWorld::outlines(int circle_sides) const {
  std::vector<std::vector<Point2D>> out;
  for (const Shape& s : shapes_) {
    if (!s.is_circle) {
      out.push_back(s.points);
      continue;
    }
    std::vector<Point2D> ring;
    for (int i = 0; i < circle_sides; ++i) {
      const double a = 2.0 * M_PI * i / circle_sides;
      ring.push_back({s.centre.x + s.radius * std::cos(a), s.centre.y + s.radius * std::sin(a)});
    }
    out.push_back(ring);
  }
  return out;
}

bool PrimitiveWorld::contains(const Shape& s, const Point2D& p) {
  if (s.is_circle) return tb3_fsr::distance(p, s.centre) <= s.radius;
  return s.points.size() >= 3 && tb3_fsr::distance(p, s.centre) <= s.radius && pointInPolygon(p, s.points);
}

double PrimitiveWorld::rayBoundary(const Shape& s, const Point2D& o, double dx, double dy) {
  if (s.is_circle) return rayCircle(o, dx, dy, s.centre, s.radius);
  double best = kInf;
  const std::size_t n = s.points.size();
  const std::size_t edges = n == 2 ? 1 : n;
  for (std::size_t i = 0; i < edges; ++i) best = std::min(best, raySegment(o, dx, dy, s.points[i], s.points[(i + 1) % n]));
  return best;
}

bool PrimitiveWorld::angularExtent(const Shape& s, const Point2D& o, double& lo, double& width) {
  const double d = tb3_fsr::distance(o, s.centre);
  if (d <= s.radius) {
    // Inside the bounding circle: a convex polygon not containing the origin still spans less than a
    // half turn, bounded by its vertices' directions.
    if (s.is_circle || !s.convex || contains(s, o)) return false;
    const double ref = std::atan2(s.points[0].y - o.y, s.points[0].x - o.x);
    double min_rel = 0.0, max_rel = 0.0;
    for (const auto& p : s.points) {
      const double rel = tb3_fsr::normalizeAngle(std::atan2(p.y - o.y, p.x - o.x) - ref);
      min_rel = std::min(min_rel, rel), max_rel = std::max(max_rel, rel);
    }
    lo = ref + min_rel;
    width = max_rel - min_rel;
    return width < M_PI;
  }
  const double half = std::asin(s.radius / d);
  lo = std::atan2(s.centre.y - o.y, s.centre.x - o.x) - half;
  width = 2.0 * half;
  return true;
}

double PrimitiveWorld::castRay(const Point2D& origin, double angle, double max_range) const {
  const double dx = std::cos(angle), dy = std::sin(angle);
  double best = kInf;
  for (const Shape& s : shapes_) {
    if (contains(s, origin)) return 0.0;
    // Cheap rejection with the bounding circle before the edges.
    if (!s.is_circle && rayCircle(origin, dx, dy, s.centre, s.radius) == kInf) continue;
    best = std::min(best, rayBoundary(s, origin, dx, dy));
  }
  return best <= max_range ? best : kInf;
}

std::vector<double> PrimitiveWorld::castRays(const Point2D& origin, double first_angle, double increment,
                                             int count, double max_range) const {
  if (count <= 0) return {};
  if (!(increment > 0.0)) return World::castRays(origin, first_angle, increment, count, max_range);
  // Each shape within max_range is tested only by the beams inside its angular extent: bin the shapes
  // by beam (counting pass, then filling pass).
  constexpr double kPad = 1e-9;
  const double two_pi = 2.0 * M_PI;
  const int turns = static_cast<int>(std::ceil(count * increment / two_pi)) + 1;
  std::vector<const Shape*> near;
  for (const Shape& s : shapes_) {
    if (contains(s, origin)) return std::vector<double>(count, 0.0);  // every beam starts in an obstacle
    if (tb3_fsr::distance(origin, s.centre) - s.radius <= max_range) near.push_back(&s);
  }
  std::vector<int> start(count + 1, 0);
  auto visit = [&](auto&& emit) {
    for (std::size_t j = 0; j < near.size(); ++j) {
      double lo, width;
      if (!angularExtent(*near[j], origin, lo, width)) {
        for (int k = 0; k < count; ++k) emit(k, j);
        continue;
      }
      // Beam k looks at first_angle + k * increment; find the k whose direction falls in the extent,
      // over every turn the fan covers.
      double rel = std::fmod(lo - first_angle - kPad, two_pi);
      if (rel < 0.0) rel += two_pi;
      const double w = width + 2.0 * kPad;
      for (int m = -1; m < turns; ++m) {
        const int k0 = std::max(0, static_cast<int>(std::ceil((rel + m * two_pi) / increment)));
        const int k1 = std::min(count - 1, static_cast<int>(std::floor((rel + w + m * two_pi) / increment)));
        for (int k = k0; k <= k1; ++k) emit(k, j);
      }
    }
  };
  visit([&](int k, std::size_t) { ++start[k + 1]; });
  for (int k = 0; k < count; ++k) start[k + 1] += start[k];
  std::vector<const Shape*> binned(start[count]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  visit([&](int k, std::size_t j) { binned[fill[k]++] = near[j]; });

  std::vector<double> ranges(count);
  // The beam direction turns by `increment` from beam to beam (a rotation instead of cos/sin per beam).
  double dx = std::cos(first_angle), dy = std::sin(first_angle);
  const double ci = std::cos(increment), si = std::sin(increment);
  for (int k = 0; k < count; ++k) {
    double best = kInf;
    for (int i = start[k]; i < start[k + 1]; ++i) best = std::min(best, rayBoundary(*binned[i], origin, dx, dy));
    ranges[k] = best <= max_range ? best : kInf;
    const double nx = dx * ci - dy * si;
    dy = dx * si + dy * ci;
    dx = nx;
  }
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
