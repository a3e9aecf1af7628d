#include "tb3_fsr/planning/shortcut.h"

#include <algorithm>
#include <cmath>

namespace tb3_fsr {

namespace {

// Enough to settle bends within a few millimetres of the obstacle corners.
constexpr int kRelaxRounds = 4;
constexpr int kBisections = 8;

std::vector<Point2D> resample(const std::vector<Point2D>& path, double spacing) {
  if (!(spacing > 0.0)) return path;
  std::vector<Point2D> out{path.front()};
  for (size_t i = 1; i < path.size(); ++i) {
    const Point2D a = path[i - 1], b = path[i];
    const int pieces = std::max<int>(1, static_cast<int>(std::ceil(distance(a, b) / spacing)));
    for (int k = 1; k < pieces; ++k) {
      const double t = static_cast<double>(k) / pieces;
      out.push_back({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t});
    }
    out.push_back(b);  // exact vertices, so the final point is exactly the goal
  }
  return out;
}

// From each kept point, the farthest later point in sight (scanning back from the end), jumping there.
std::vector<Point2D> farthestVisible(const std::vector<Point2D>& path, const MotionCheck& check) {
  std::vector<Point2D> out{path.front()};
  size_t i = 0;
  const size_t last = path.size() - 1;
  while (i < last) {
    size_t j = last;
    // The next point is always reachable: it lies on an already checked segment.
    while (j > i + 1 && !check.isValid(path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

// From each kept point, on to a point in sight whose successor is not (string pulling on a dense route).
// Galloping: strides double while the points ahead are in sight and halve when one is not, so a long
// visible stretch costs a few checks instead of one per point.
std::vector<Point2D> pullForward(const std::vector<Point2D>& path, const MotionCheck& check) {
  std::vector<Point2D> out{path.front()};
  size_t i = 0;
  const size_t last = path.size() - 1;
  while (i < last) {
    size_t j = i + 1, stride = 1;  // path[j] is in sight: it lies on an already checked segment
    while (j < last) {
      const size_t k = std::min(last, j + stride);
      if (check.isValid(path[i], path[k])) {
        j = k;
        stride *= 2;
      } else if (stride > 1) {
        stride /= 2;
      } else {
        break;
      }
    }
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

// Moves each interior vertex toward the chord of its neighbours as far as both its segments stay valid
// (bisection), so that bends left on the route's own points slide onto the obstacle corners.
void relax(std::vector<Point2D>& path, const MotionCheck& check, int rounds) {
  for (int round = 0; round < rounds; ++round) {
    double moved = 0.0;
    for (size_t i = 1; i + 1 < path.size(); ++i) {
      const Point2D a = path[i - 1], p = path[i], b = path[i + 1];
      const double abx = b.x - a.x, aby = b.y - a.y, ab2 = abx * abx + aby * aby;
      const double u = ab2 > 0.0 ? std::clamp(((p.x - a.x) * abx + (p.y - a.y) * aby) / ab2, 0.0, 1.0) : 0.0;
      const Point2D target{a.x + u * abx, a.y + u * aby};
      double lo = 0.0, hi = 1.0;
      for (int k = 0; k < kBisections; ++k) {
        const double mid = 0.5 * (lo + hi);
        const Point2D q{p.x + (target.x - p.x) * mid, p.y + (target.y - p.y) * mid};
        (check.isValid(a, q) && check.isValid(q, b) ? lo : hi) = mid;
      }
      if (lo > 0.0) {
        path[i] = {p.x + (target.x - p.x) * lo, p.y + (target.y - p.y) * lo};
        moved = std::max(moved, distance(p, path[i]));
      }
    }
    if (moved < 1e-3) break;
  }
}

}  // namespace

std::vector<Point2D> shortcutPath(const std::vector<Point2D>& path, const MotionCheck& check, double spacing) {
  if (path.size() <= 2) return path;
  // Coarse first (cheap on the few route vertices), then pulled tight on the resampled route, then the
  // vertices that pulling left in sight of each other removed.
  std::vector<Point2D> out = stringPull(path, check);
  if (!(spacing > 0.0)) return out;
  out = stringPull(resample(out, spacing), check);
  relax(out, check, kRelaxRounds);
  return farthestVisible(out, check);
}

std::vector<Point2D> stringPull(const std::vector<Point2D>& path, const MotionCheck& check) {
  if (path.size() <= 2) return path;
  return farthestVisible(pullForward(path, check), check);
}

}  // namespace tb3_fsr
