// A planar path of lines and clothoids (curvature linear in arc length), the shape the tracking controller's
// continuous reference gives the wheel-axle centre: heading and curvature are continuous, so omega = v kappa
// changes at a bounded rate and the robot can follow it within its angular acceleration limit.
#pragma once

#include <cstddef>
#include <vector>

#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

// A point of a path by arc length: where, which way, how curved.
struct PathPoint {
  Point2D position;
  double heading = 0.0;    // rad
  double curvature = 0.0;  // 1/m, positive to the left
};

// The end of a clothoid of `length` from `start` whose curvature changes by `sharpness` (1/m^2) per metre
// (10-point Gauss-Legendre quadrature of the Fresnel integrals per quarter turn: exact to rounding).
PathPoint clothoidPoint(const PathPoint& start, double sharpness, double length);

class ClothoidPath {
 public:
  explicit ClothoidPath(const PathPoint& start) : end_(start) {}

  // Appends a piece from the current end; `target` is the index of the route vertex it leads to.
  void addLine(double length, std::size_t target);
  void addClothoid(double length, double end_curvature, std::size_t target);

  double length() const { return length_; }
  const PathPoint& start() const { return pieces_.empty() ? end_ : pieces_.front().start; }
  const PathPoint& end() const { return end_; }
  bool empty() const { return pieces_.empty(); }

  // The point at arc length s (clamped to [0, length]).
  PathPoint at(double s) const;
  // d curvature / ds at s (of the piece that starts there, at a break).
  double sharpness(double s) const;
  std::size_t targetAt(double s) const;
  // Arc lengths where pieces meet, 0 and length included.
  std::vector<double> breaks() const;

 private:
  struct Piece {
    double s0 = 0.0;
    double length = 0.0;
    PathPoint start;
    double sharpness = 0.0;
    std::size_t target = 0;
  };
  void add(double length, double sharpness, std::size_t target);
  std::size_t pieceAt(double s) const;

  std::vector<Piece> pieces_;
  PathPoint end_;
  double length_ = 0.0;
};

}  // namespace tb3_fsr
