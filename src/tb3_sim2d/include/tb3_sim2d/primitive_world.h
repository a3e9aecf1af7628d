// A world of exact shapes in metres: walls (segments with a thickness), rectangles with yaw, simple
// polygons and circles. Walls and rectangles are stored as polygons.
#pragma once

#include <vector>

#include "tb3_sim2d/world.h"

namespace tb3_sim2d {

struct Circle {
  Point2D centre;
  double radius = 0.0;
};

// Closed simple polygon; two points make a zero-thickness segment.
struct Polygon {
  std::vector<Point2D> points;
};

// The polygon of a wall from a to b, `thickness` wide and centred on the segment (thickness 0: the
// segment itself).
Polygon wallPolygon(const Point2D& a, const Point2D& b, double thickness);
// The polygon of a width x height rectangle centred on `centre` and turned by `yaw`.
Polygon rectanglePolygon(const Point2D& centre, double width, double height, double yaw);

class PrimitiveWorld : public World {
 public:
  // Throws std::invalid_argument for a non-positive radius, fewer than 2 points or non-finite numbers.
  void addCircle(const Circle& circle);
  void addPolygon(const Polygon& polygon);

  std::size_t size() const { return shapes_.size(); }

  // The shapes' outlines as closed polylines (circles as regular polygons of `circle_sides` sides), for
  // drawing the world (RViz markers).
  std::vector<std::vector<Point2D>> outlines(int circle_sides = 32) const;

  double castRay(const Point2D& origin, double angle, double max_range) const override;
  std::vector<double> castRays(const Point2D& origin, double first_angle, double increment, int count,
                               double max_range) const override;
  bool discCollides(const Point2D& centre, double radius) const override;
  // The box of every shape; the whole plane for a world without shapes.
  Bounds bounds() const override;

 private:
  struct Shape {
    bool is_circle = false;
    std::vector<Point2D> points;  // polygon vertices (empty for a circle)
    Point2D centre;               // circle centre, or the centre of the polygon's bounding circle
    double radius = 0.0;          // circle radius, or the polygon's bounding radius
    bool convex = false;          // polygons: convex (their angular extent comes from the vertices)
  };

  // The directions [lo, lo + width] (rad) in which a ray from `origin` can meet the shape; false when
  // every direction can (the origin lies inside the shape or its extent is unknown).
  static bool angularExtent(const Shape& s, const Point2D& origin, double& lo, double& width);

  static bool contains(const Shape& s, const Point2D& p);
  // Distance along the unit ray from an origin outside the shape to its boundary (+inf on a miss).
  static double rayBoundary(const Shape& s, const Point2D& origin, double dx, double dy);

  std::vector<Shape> shapes_;
};

}  // namespace tb3_sim2d
