#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tb3_fsr/common/random.h"
#include "tb3_fsr/planning/nearest_index.h"

namespace tb3_fsr {
namespace {

// The scan in id order that the index must agree with: the first of the nearest.
int scanNearest(const std::vector<Point2D>& points, const Point2D& q) {
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < points.size(); ++i) {
    const double dx = points[i].x - q.x, dy = points[i].y - q.y, d2 = dx * dx + dy * dy;
    if (d2 < best_d2) best_d2 = d2, best = static_cast<int>(i);
  }
  return best;
}

TEST(NearestIndex, EqualsTheScanAsPointsAreAdded) {
  std::mt19937_64 rng(4);
  NearestIndex index;
  std::vector<Point2D> points;
  EXPECT_EQ(index.nearest({0.0, 0.0}), -1);
  for (int n = 0; n < 1500; ++n) {
    // Points on a coarse lattice now and then, so that ties (equal distances, repeated points) occur.
    const Point2D p = n % 3 == 0 ? Point2D{std::floor(uniform(rng, 0.0, 10.0)), std::floor(uniform(rng, 0.0, 10.0))}
                                 : Point2D{uniform(rng, 0.0, 10.0), uniform(rng, 0.0, 10.0)};
    index.add(p);
    points.push_back(p);
    ASSERT_EQ(index.size(), points.size());
    for (int k = 0; k < 4; ++k) {
      // Queries inside the cloud, on the lattice and far outside it.
      const Point2D q = k == 0 ? Point2D{uniform(rng, -5.0, 15.0), uniform(rng, -5.0, 15.0)}
                        : k == 1 ? Point2D{std::floor(uniform(rng, 0.0, 10.0)) + 0.5, std::floor(uniform(rng, 0.0, 10.0))}
                        : k == 2 ? Point2D{uniform(rng, 0.0, 10.0), uniform(rng, 0.0, 10.0)}
                                 : Point2D{uniform(rng, -1e3, 1e3), uniform(rng, -1e3, 1e3)};
      ASSERT_EQ(index.nearest(q), scanNearest(points, q)) << n << " points, query (" << q.x << ", " << q.y << ")";
    }
  }
  EXPECT_EQ(index.point(7).x, points[7].x);
}

}  // namespace
}  // namespace tb3_fsr
