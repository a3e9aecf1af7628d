// Synthetic worlds of line segments for the localization tests: exact laser scans by ray casting, and the map
// a scan-built mapper would make of them (the cells the surfaces pass through are occupied).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "tb3_fsr/common/occupancy_grid.h"
#include "tb3_fsr/common/pose.h"
#include "tb3_fsr/localization/range_scan.h"

namespace tb3_fsr {
namespace test {

struct Segment {
  Point2D a, b;
};

struct SegmentWorld {
  std::vector<Segment> segments;

  void box(double x0, double y0, double x1, double y1) {
    segments.push_back({{x0, y0}, {x1, y0}});
    segments.push_back({{x1, y0}, {x1, y1}});
    segments.push_back({{x1, y1}, {x0, y1}});
    segments.push_back({{x0, y1}, {x0, y0}});
  }

  // Distance along the ray to the nearest segment, +inf on a miss.
  double castRay(const Point2D& o, double angle) const {
    const double dx = std::cos(angle), dy = std::sin(angle);
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& s : segments) {
      const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y;
      const double den = dx * ey - dy * ex;
      if (std::abs(den) < 1e-12) continue;
      const double wx = s.a.x - o.x, wy = s.a.y - o.y;
      const double t = (wx * ey - wy * ex) / den;  // along the ray
      const double u = (wx * dy - wy * dx) / den;  // along the segment
      if (t > 1e-9 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    return best;
  }

  // The map of the area [x0, x1] x [y0, y1]: free, with the cells every segment passes through occupied. A
  // segment on a cell boundary marks the cells on one side only, half a cell off: the tests' worlds put their
  // segments through cell centres (coordinates on a 5 cm lattice, origin at a half cell).
  OccupancyGrid rasterize(double x0, double y0, double x1, double y1, double resolution = 0.05) const {
    OccupancyGrid g(static_cast<int>(std::ceil((x1 - x0) / resolution)),
                    static_cast<int>(std::ceil((y1 - y0) / resolution)), resolution, Pose2D{x0, y0, 0.0},
                    OccupancyGrid::kFree);
    for (const Segment& s : segments) {
      const double length = distance(s.a, s.b);
      const int n = static_cast<int>(std::ceil(length / (resolution * 0.1)));
      for (int i = 0; i <= n; ++i) {
        const double f = static_cast<double>(i) / n;
        const Cell c = g.worldToCell(s.a.x + f * (s.b.x - s.a.x), s.a.y + f * (s.b.y - s.a.y));
        if (g.contains(c)) g.at(c) = OccupancyGrid::kOccupied;
      }
    }
    return g;
  }
};

// The LDS-01 as the simulator has it: 360 beams from angle 0, 0.12-3.5 m, laser 3.2 cm behind the axle.
inline Pose2D laserMount() { return {-0.032, 0.0, 0.0}; }

inline RangeScan scanAt(const SegmentWorld& world, const Pose2D& robot, double noise_stddev = 0.0,
                        std::mt19937* rng = nullptr, double range_max = 3.5) {
  RangeScan scan;
  scan.angle_min = 0.0;
  scan.angle_increment = 2.0 * M_PI / 360.0;
  scan.range_min = 0.12;
  scan.range_max = range_max;
  const Pose2D laser = compose(robot, laserMount());
  std::normal_distribution<double> noise(0.0, noise_stddev > 0.0 ? noise_stddev : 1.0);
  for (int i = 0; i < 360; ++i) {
    double r = world.castRay({laser.x, laser.y}, laser.theta + i * scan.angle_increment);
    if (r > range_max) r = std::numeric_limits<double>::infinity();
    if (std::isfinite(r) && noise_stddev > 0.0 && rng) r = std::clamp(r + noise(*rng), scan.range_min, range_max);
    scan.ranges.push_back(static_cast<float>(r));
  }
  return scan;
}

// A 6 x 4 m room with a shelf and a pillar box: every direction constrained.
inline SegmentWorld room() {
  SegmentWorld w;
  w.box(-3.0, -2.0, 3.0, 2.0);
  w.box(-1.5, 0.6, -0.3, 1.1);
  w.box(1.2, -1.2, 1.6, -0.8);
  return w;
}

// A 12 m long, 1.2 m wide corridor without features: its axis is unobservable within the laser's range.
inline SegmentWorld corridor() {
  SegmentWorld w;
  w.segments.push_back({{-6.0, -0.6}, {6.0, -0.6}});
  w.segments.push_back({{-6.0, 0.6}, {6.0, 0.6}});
  return w;
}

}  // namespace test
}  // namespace tb3_fsr
