#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tb3_fsr/localization/distance_field.h"

namespace tb3_fsr {
namespace {

// A free 21 x 21 grid of 5 cm cells around the origin with one occupied cell at the centre (its centre at the
// origin).
OccupancyGrid oneCell() {
  OccupancyGrid g(21, 21, 0.05, Pose2D{-0.525, -0.525, 0.0}, OccupancyGrid::kFree);
  g.at({10, 10}) = OccupancyGrid::kOccupied;
  return g;
}

TEST(DistanceField, ScanBuiltMapsHaveTheSurfaceAtTheOccupiedCentres) {
  const DistanceField field(oneCell());
  EXPECT_EQ(field.surfaceCells(), 1);
  EXPECT_NEAR(field.sample(0.0, 0.0).value, 0.0, 1e-6);
  EXPECT_NEAR(field.sample(0.05, 0.0).value, 0.05, 1e-6);
  EXPECT_NEAR(field.sample(0.0, -0.10).value, 0.10, 1e-6);
  EXPECT_NEAR(field.sample(0.15, 0.20).value, std::hypot(0.15, 0.20), 1e-6);  // exact Euclidean between centres
  // Halfway between centres the value interpolates linearly, and the gradient points away from the surface.
  const FieldSample s = field.sample(0.125, 0.0);
  EXPECT_NEAR(s.value, 0.125, 1e-6);
  EXPECT_NEAR(s.dx, 1.0, 1e-6);
  // The gradient is the derivative of the interpolation.
  const double x = 0.137, y = 0.061, h = 1e-6;
  const FieldSample g = field.sample(x, y);
  EXPECT_NEAR(g.dx, (field.sample(x + h, y).value - field.sample(x - h, y).value) / (2 * h), 1e-6);
  EXPECT_NEAR(g.dy, (field.sample(x, y + h).value - field.sample(x, y - h).value) / (2 * h), 1e-6);
  EXPECT_GT(g.dx, 0.0);
  EXPECT_GT(g.dy, 0.0);
  EXPECT_NEAR(field.nearest(0.06, 0.01), 0.05, 1e-6);
}

TEST(DistanceField, RenderedMapsHaveTheSurfaceAtTheCellFaces) {
  DistanceFieldParams params;
  params.surface_depth = 0.0;
  OccupancyGrid g = oneCell();
  for (int y = 0; y < 21; ++y)
    for (int x = 0; x < 10; ++x) g.at({x, y}) = OccupancyGrid::kOccupied;  // a solid half-plane x < -0.025
  for (int y = 0; y < 21; ++y) g.at({10, y}) = OccupancyGrid::kOccupied;  // up to the face at x = 0.025
  const DistanceField field(g, params);
  EXPECT_NEAR(field.sample(0.025, 0.0).value, 0.0, 1e-6);
  EXPECT_NEAR(field.sample(0.125, 0.0).value, 0.10, 1e-6);
  EXPECT_NEAR(field.sample(-0.075, 0.0).value, -0.10, 1e-6);  // signed: behind the surface
  EXPECT_GT(field.sample(-0.04, 0.0).dx, 0.0);                // still pointing out of the obstacle
}

TEST(DistanceField, UnknownSpaceBeyondTheFreeSpaceIsObstacle) {
  // A shelf the mapper saw at a grazing angle: unknown cells with a single occupied one, at x >= 0.275.
  OccupancyGrid g(21, 21, 0.05, Pose2D{-0.525, -0.525, 0.0}, OccupancyGrid::kFree);
  for (int y = 0; y < 21; ++y)
    for (int x = 16; x < 21; ++x) g.at({x, y}) = OccupancyGrid::kUnknown;
  g.at({16, 2}) = OccupancyGrid::kOccupied;
  const DistanceField field(g);
  // Along the whole face, not only next to the occupied cell: the nearest obstacle is the unknown column.
  EXPECT_NEAR(field.sample(0.2, 0.3).value, 0.1, 1e-6);
  EXPECT_NEAR(field.sample(0.2, -0.4).value, 0.1, 1e-6);
  EXPECT_EQ(field.surfaceCells(), 21);  // the face column; the cells behind it touch no free cell
  DistanceFieldParams occupied_only;
  occupied_only.unknown_is_obstacle = false;
  const DistanceField sparse(g, occupied_only);
  EXPECT_NEAR(sparse.sample(0.2, 0.3).value, std::hypot(0.1, 0.7), 1e-6);
  EXPECT_EQ(sparse.surfaceCells(), 1);
}

TEST(DistanceField, ValuesAreClampedAndOutsideIsFar) {
  DistanceFieldParams params;
  params.max_distance = 0.2;
  const DistanceField field(oneCell(), params);
  EXPECT_NEAR(field.sample(0.45, 0.45).value, 0.2, 1e-6);
  const FieldSample outside = field.sample(5.0, 0.0);
  EXPECT_EQ(outside.value, 0.2);
  EXPECT_EQ(outside.dx, 0.0);
  EXPECT_EQ(outside.dy, 0.0);
  EXPECT_EQ(field.nearest(-5.0, 0.0), 0.2);
  EXPECT_TRUE(field.contains(0.5, -0.5));
  EXPECT_FALSE(field.contains(0.53, 0.0));
  EXPECT_FALSE(DistanceField{}.contains(0.0, 0.0));
  EXPECT_EQ(field.sample(std::nan(""), 0.0).value, 0.2);
}

TEST(DistanceField, MapWithoutSurfacesIsFarEverywhere) {
  const OccupancyGrid g(10, 10, 0.05, Pose2D{}, OccupancyGrid::kFree);
  const DistanceField field(g);
  EXPECT_EQ(field.surfaceCells(), 0);
  EXPECT_NEAR(field.sample(0.2, 0.2).value, field.maxDistance(), 1e-6);
}

TEST(DistanceField, RejectsBadMapsAndParameters) {
  EXPECT_THROW(DistanceField(OccupancyGrid{}), std::invalid_argument);
  OccupancyGrid short_data = oneCell();
  short_data.data.pop_back();
  EXPECT_THROW(DistanceField{short_data}, std::invalid_argument);
  OccupancyGrid rotated = oneCell();
  rotated.origin.theta = 0.1;
  EXPECT_THROW(DistanceField{rotated}, std::invalid_argument);
  DistanceFieldParams params;
  params.surface_depth = 1.5;
  EXPECT_THROW(DistanceField(oneCell(), params), std::invalid_argument);
  params = {};
  params.max_distance = 0.0;
  EXPECT_THROW(DistanceField(oneCell(), params), std::invalid_argument);
}

}  // namespace
}  // namespace tb3_fsr
