// Both world kinds behind one interface: ray casting against analytic distances for walls and circles,
// disc collision, and the world files (our worlds, a map_server bitmap, malformed files).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "tb3_fsr/common/burger.h"
#include "tb3_fsr/common/map_io.h"
#include "tb3_sim2d/bitmap_world.h"
#include "tb3_sim2d/primitive_world.h"
#include "tb3_sim2d/world_file.h"
#include "test_helpers.h"

using namespace tb3_sim2d;
using tb3_sim2d_test::TempDir;

namespace {

constexpr double kRange = 3.5;

// Analytic distance from the origin along angle a to a circle (cx, 0) of radius r; +inf on a miss.
double circleDistance(double cx, double r, double a) {
  const double b = cx * std::cos(a), perp = cx * std::sin(a);
  if (std::abs(perp) > r || b < 0) return INFINITY;
  return b - std::sqrt(r * r - perp * perp);
}

// A 0.05 m grid over [-4, 4]^2: a wall whose face is at x = 2.0 (cells 2.0..2.1, y -2..2) and a disc of
// radius 0.5 around (-2.5, 0) rasterised by cell centres.
tb3_fsr::OccupancyGrid testGrid() {
  tb3_fsr::OccupancyGrid g(160, 160, 0.05, {-4.0, -4.0, 0.0}, tb3_fsr::OccupancyGrid::kFree);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const tb3_fsr::Point2D c = g.cellToWorld({x, y});
      const bool wall = c.x > 2.0 && c.x < 2.1 && std::abs(c.y) < 2.0;
      const bool disc = std::hypot(c.x + 2.5, c.y) < 0.5;
      if (wall || disc) g.at({x, y}) = tb3_fsr::OccupancyGrid::kOccupied;
    }
  return g;
}

}  // namespace

TEST(PrimitiveWorld, RaysAgainstWallAndCircleMatchClosedForm) {
  PrimitiveWorld w;
  w.addPolygon(wallPolygon({2.05, -2.0}, {2.05, 2.0}, 0.1));  // face at x = 2.0
  w.addCircle({{-2.5, 0.0}, 0.5});
  for (double a = -0.7; a <= 0.7; a += 0.05) EXPECT_NEAR(w.castRay({0, 0}, a, kRange), 2.0 / std::cos(a), 1e-9) << a;
  for (double a = -0.19; a <= 0.19; a += 0.01) {
    const double expected = circleDistance(-2.5, 0.5, a + M_PI);
    EXPECT_NEAR(w.castRay({0, 0}, a + M_PI, kRange), expected, 1e-9) << a;
  }
  EXPECT_TRUE(std::isinf(w.castRay({0, 0}, M_PI / 2, kRange)));  // nothing up there
  EXPECT_TRUE(std::isinf(w.castRay({0, 0}, 0.0, 1.5)));          // beyond max range
  EXPECT_EQ(w.castRay({2.05, 0.0}, 0.0, kRange), 0.0);            // inside the wall
  // The fan gives the same answers as single rays.
  const auto fan = w.castRays({0.3, 0.2}, 0.0, 2 * M_PI / 360, 360, kRange);
  for (int i = 0; i < 360; i += 7) {
    const double single = w.castRay({0.3, 0.2}, i * 2 * M_PI / 360, kRange);
    if (std::isinf(single)) EXPECT_TRUE(std::isinf(fan[i])) << i;
    else EXPECT_NEAR(fan[i], single, 1e-9) << i;
  }
}

TEST(PrimitiveWorld, RotatedRectangleAndPolygon) {
  PrimitiveWorld w;
  // A 1 x 1 square turned by 45 degrees centred at (3, 0): its near corner is at x = 3 - sqrt(0.5).
  w.addPolygon(rectanglePolygon({3.0, 0.0}, 1.0, 1.0, M_PI / 4));
  EXPECT_NEAR(w.castRay({0, 0}, 0.0, kRange), 3.0 - std::sqrt(0.5), 1e-9);
  w.addPolygon({{{-1, 2}, {1, 2}, {0, 3}}});
  EXPECT_NEAR(w.castRay({0, 0}, M_PI / 2, kRange), 2.0, 1e-9);
  EXPECT_THROW(w.addCircle({{0, 0}, 0.0}), std::invalid_argument);
  EXPECT_THROW(rectanglePolygon({0, 0}, -1.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(w.addPolygon({{{0, 0}}}), std::invalid_argument);
}

TEST(PrimitiveWorld, OutlinesForDrawing) {
  PrimitiveWorld w;
  w.addPolygon(rectanglePolygon({1.0, 2.0}, 2.0, 1.0, 0.0));
  w.addCircle({{-1.0, 0.0}, 0.5});
  const auto lines = w.outlines(8);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].size(), 4u);
  ASSERT_EQ(lines[1].size(), 8u);
  for (const auto& p : lines[1]) EXPECT_NEAR(std::hypot(p.x + 1.0, p.y), 0.5, 1e-12);
  EXPECT_NEAR(lines[0][0].x, 2.0, 1e-12);
  EXPECT_NEAR(lines[0][0].y, 2.5, 1e-12);
}

TEST(PrimitiveWorld, DiscCollision) {
  PrimitiveWorld w;
  w.addPolygon(wallPolygon({2.05, -2.0}, {2.05, 2.0}, 0.1));
  w.addCircle({{-2.5, 0.0}, 0.5});
  w.addPolygon(wallPolygon({0.0, 3.0}, {1.0, 3.0}, 0.0));  // zero-thickness segment
  const double r = tb3_fsr::burger::kRadius;
  EXPECT_FALSE(w.discCollides({2.0 - r - 1e-6, 0.0}, r));
  EXPECT_TRUE(w.discCollides({2.0 - r + 1e-6, 0.0}, r));
  EXPECT_TRUE(w.discCollides({2.05, 1.0}, r));  // centre inside the wall
  EXPECT_FALSE(w.discCollides({-2.0 + r + 1e-6, 0.0}, r));
  EXPECT_TRUE(w.discCollides({-2.0 + r - 1e-6, 0.0}, r));
  EXPECT_TRUE(w.discCollides({0.5, 3.0 - r + 1e-6}, r));
  EXPECT_FALSE(w.discCollides({0.5, 3.0 - r - 1e-6}, r));
  EXPECT_FALSE(w.discCollides({0.0, 0.0}, r));
}

TEST(BitmapWorld, RaysAgainstWallAndCircleWithinOneCell) {
  const BitmapWorld w(testGrid());
  // The wall's face lies on a cell boundary: exact.
  for (double a = -0.7; a <= 0.7; a += 0.05) EXPECT_NEAR(w.castRay({0, 0}, a, kRange), 2.0 / std::cos(a), 1e-9) << a;
  // The rasterised disc (cells whose centre lies inside) lies between the circles of radius r -+ half a
  // cell diagonal, so each hit lies between the analytic distances to those two circles.
  const double h = 0.05 / std::sqrt(2.0);
  for (double a = -0.19; a <= 0.19; a += 0.01) {
    const double hit = w.castRay({0, 0}, a + M_PI, kRange);
    EXPECT_GE(hit, circleDistance(-2.5, 0.5 + h, a + M_PI) - 1e-9) << a;
    EXPECT_LE(hit, circleDistance(-2.5, 0.5 - h, a + M_PI) + 1e-9) << a;
  }
  EXPECT_NEAR(w.castRay({0, 0}, M_PI, kRange), 2.0, 0.05);
  EXPECT_TRUE(std::isinf(w.castRay({0, 0}, M_PI / 2, kRange)));
  // The grid's outside counts as an obstacle: a ray leaving the grid stops at its edge.
  EXPECT_NEAR(w.castRay({0, 3.0}, M_PI / 2, kRange), 1.0, 1e-9);
  EXPECT_EQ(w.castRay({2.05, 0.0}, 0.0, kRange), 0.0);
}

TEST(BitmapWorld, DiscCollisionAndUnknownCells) {
  tb3_fsr::OccupancyGrid g = testGrid();
  g.at(g.worldToCell(0.0, 1.02)) = tb3_fsr::OccupancyGrid::kUnknown;  // cell y 1.0..1.05
  const BitmapWorld w(g);
  const double r = tb3_fsr::burger::kRadius;
  EXPECT_FALSE(w.discCollides({2.0 - r - 1e-6, 0.0}, r));
  EXPECT_TRUE(w.discCollides({2.0 - r + 1e-6, 0.0}, r));
  EXPECT_TRUE(w.discCollides({0.02, 1.0 - r + 1e-6}, r));   // unknown cells are obstacles
  EXPECT_FALSE(w.discCollides({0.02, 1.0 - r - 1e-6}, r));
  EXPECT_TRUE(w.discCollides({-3.95, 0.0}, r));  // touches the outside of the grid
  EXPECT_NEAR(w.castRay({0.02, 0.0}, M_PI / 2, kRange), 1.0, 1e-9);
  tb3_fsr::OccupancyGrid rotated = g;
  rotated.origin.theta = 0.1;
  EXPECT_THROW(BitmapWorld{rotated}, std::invalid_argument);
}

TEST(WorldFile, LoadsAMapServerBitmap) {
  TempDir dir;
  // 40 x 20 pixels at 0.1 m, origin (-2, -1): black column 30 (x 1.0..1.1), grey (unknown) pixel block.
  std::vector<unsigned char> px(40 * 20, 254);
  for (int row = 0; row < 20; ++row) px[row * 40 + 30] = 0;
  px[5 * 40 + 10] = 205;
  dir.writePgm("room.pgm", 40, px);
  const std::string yaml = dir.write("room.yaml",
                                     "image: room.pgm\nresolution: 0.1\norigin: [-2.0, -1.0, 0.0]\nnegate: 0\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const WorldFile f = loadWorld(yaml);
  EXPECT_TRUE(f.bitmap);
  EXPECT_FALSE(f.start.has_value());
  const double res = 0.1f;  // the map's resolution as /map carries it (float32), 1.5e-9 m above 0.1
  const double wall_x = -2.0 + 30 * res;
  EXPECT_NEAR(f.world->castRay({0.0, 0.05}, 0.0, kRange), wall_x, 1e-9);
  for (double a = -0.5; a <= 0.5; a += 0.1)
    EXPECT_NEAR(f.world->castRay({0.0, 0.05}, a, kRange), wall_x / std::cos(a), 1e-9);
  // Pixel (row 5, column 10) is the cell x -1.0..-0.9, y 0.4..0.5 (rows count from the top).
  EXPECT_NEAR(f.world->castRay({-0.95, 0.0}, M_PI / 2, kRange), -1.0 + 14 * res, 1e-9);
  // The world ends with the grid.
  const Bounds b = f.world->bounds();
  EXPECT_EQ(b.min.x, -2.0);
  EXPECT_EQ(b.min.y, -1.0);
  EXPECT_NEAR(b.max.x, -2.0 + 40 * res, 1e-12);
  EXPECT_NEAR(b.max.y, -1.0 + 20 * res, 1e-12);
  // A bitmap beyond the cell cap is refused (800 cells).
  EXPECT_THROW(loadWorld(yaml, 799), tb3_fsr::MapLoadError);
}

TEST(PrimitiveWorld, BoundsHoldEveryShape) {
  PrimitiveWorld w;
  EXPECT_TRUE(w.bounds().contains({1e300, -1e300}));  // no shapes: the whole plane
  w.addPolygon(wallPolygon({-3.0, 0.0}, {3.0, 0.0}, 0.2));
  w.addCircle({{1.0, 4.0}, 0.5});
  const Bounds b = w.bounds();
  EXPECT_DOUBLE_EQ(b.min.x, -3.0);
  EXPECT_DOUBLE_EQ(b.min.y, -0.1);
  EXPECT_DOUBLE_EQ(b.max.x, 3.0);
  EXPECT_DOUBLE_EQ(b.max.y, 4.5);
  EXPECT_TRUE(b.contains({0.0, 2.0}));
  EXPECT_FALSE(b.contains({50.0, 50.0}));
}

TEST(WorldFile, LoadsOurWorldsWithFreeStarts) {
  for (const char* name : {"bookstore", "empty_room", "narrow_corridor"}) {
    const WorldFile f = loadWorld(std::string(TB3_SIM2D_WORLDS_DIR) + "/" + name + ".yaml");
    EXPECT_EQ(f.name, name);
    EXPECT_FALSE(f.bitmap);
    ASSERT_TRUE(f.start.has_value()) << name;
    EXPECT_FALSE(f.world->discCollides({f.start->x, f.start->y}, tb3_fsr::burger::kRadius + 0.3)) << name;
  }
  const WorldFile room = loadWorld(std::string(TB3_SIM2D_WORLDS_DIR) + "/empty_room.yaml");
  for (double a = 0.0; a < 2 * M_PI; a += 0.3) {
    const double expected = 3.0 / std::max(std::abs(std::cos(a)), std::abs(std::sin(a)));
    EXPECT_NEAR(room.world->castRay({0, 0}, a, 10.0), expected, 1e-9) << a;
  }
}

TEST(WorldFile, ScanFansAgreeWithSingleRays) {
  // castRays bins the shapes by beam; every beam must match the brute-force single ray, including
  // fans that start anywhere and wrap past a full turn.
  const WorldFile f = loadWorld(std::string(TB3_SIM2D_WORLDS_DIR) + "/bookstore.yaml");
  const double inc = 2 * M_PI / 360;
  for (const auto& p : std::vector<tb3_fsr::Point2D>{{0, 0}, {-5.0, 4.0}, {5.0, -1.0}, {1.5, 6.8}, {-7.3, 0.0}}) {
    for (double first : {0.0, 2.5, -3.0}) {
      const auto fan = f.world->castRays(p, first, inc, 400, kRange);
      for (int i = 0; i < 400; ++i) {
        const double single = f.world->castRay(p, first + i * inc, kRange);
        if (std::isinf(single)) EXPECT_TRUE(std::isinf(fan[i])) << p.x << " " << p.y << " beam " << i;
        else EXPECT_NEAR(fan[i], single, 1e-9) << p.x << " " << p.y << " beam " << i;
      }
    }
  }
}

TEST(WorldFile, NarrowCorridorIsPassableAndNarrow) {
  const WorldFile f = loadWorld(std::string(TB3_SIM2D_WORLDS_DIR) + "/narrow_corridor.yaml");
  const double r = tb3_fsr::burger::kRadius;
  // Along the corridor's centre line, from the left room round the bend into the bottom room.
  for (double x = -3.0; x <= 2.4; x += 0.05) EXPECT_FALSE(f.world->discCollides({x, 0.0}, r)) << x;
  for (double y = 0.0; y >= -5.0; y -= 0.05) EXPECT_FALSE(f.world->discCollides({2.4, y}, r)) << y;
  EXPECT_NEAR(f.world->castRay({0.0, 0.0}, M_PI / 2, kRange), 0.2, 1e-9);
  EXPECT_NEAR(f.world->castRay({0.0, 0.0}, -M_PI / 2, kRange), 0.2, 1e-9);
  EXPECT_NEAR(f.world->castRay({2.4, -2.0}, 0.0, kRange), 0.2, 1e-9);
  EXPECT_TRUE(f.world->discCollides({0.0, 0.2 - r + 0.01}, r));
}

TEST(WorldFile, BookstoreMatchesTheGmappingMap) {
  const std::string gmapping = std::string(TB3_SHARED_MAPS_DIR) + "/bookstore_gmapping.yaml";
  if (!std::ifstream(gmapping).good()) GTEST_SKIP() << "absent: " << gmapping;
  const WorldFile model = loadWorld(std::string(TB3_SIM2D_WORLDS_DIR) + "/bookstore.yaml");
  const WorldFile real = loadWorld(gmapping);
  ASSERT_TRUE(real.bitmap);
  // Scans from a few free poses agree: the model's surfaces lie where gmapping saw them (most beams within
  // 0.15 m; legs, gmapping's slightly bent walls and unmodelled small objects make the rest).
  int compared = 0, close = 0;
  for (const auto& p : std::vector<tb3_fsr::Point2D>{{0, 0}, {-3.5, -2.5}, {3.5, -3.0}, {-5.0, 6.0}, {5.5, 1.0}}) {
    ASSERT_FALSE(model.world->discCollides(p, tb3_fsr::burger::kRadius));
    ASSERT_FALSE(real.world->discCollides(p, tb3_fsr::burger::kRadius));
    const auto a = model.world->castRays(p, 0.0, 2 * M_PI / 360, 360, kRange);
    const auto b = real.world->castRays(p, 0.0, 2 * M_PI / 360, 360, kRange);
    for (int i = 0; i < 360; ++i) {
      if (std::isinf(a[i]) && std::isinf(b[i])) continue;
      ++compared;
      if (std::isfinite(a[i]) && std::isfinite(b[i]) && std::abs(a[i] - b[i]) < 0.15) ++close;
    }
  }
  ASSERT_GT(compared, 500);
  EXPECT_GT(static_cast<double>(close) / compared, 0.8) << close << " of " << compared;
}

namespace {
void expectError(const TempDir& dir, const std::string& text, const std::string& field) {
  const std::string path = dir.write("bad.yaml", text);
  try {
    loadWorld(path);
    FAIL() << "no error for " << text;
  } catch (const WorldLoadError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(WorldFile, ClearErrorsForBadFiles) {
  TempDir dir;
  expectError(dir, "walls: [{from: [0, 0], to: [1, 0]}]\nbogus: 1\n", "");
  expectError(dir, "circles: [{center: [0, 0], radius: -1}]\n", "circles[0]");
  expectError(dir, "circles: [{center: [0], radius: 1}]\n", "circles[0].center");
  expectError(dir, "rectangles: [{center: [0, 0], size: [1, x]}]\n", "rectangles[0].size[1]");
  expectError(dir, "polygons: [{points: [[0, 0], [1, 1]]}]\n", "polygons[0].points");
  expectError(dir, "walls: [{from: [0, 0], to: [1, 0], thick: 1}]\n", "walls[0]");
  expectError(dir, "walls: [{from: [0, 0], to: [0, 0]}]\n", "walls[0]");
  expectError(dir, "start: [0, 0]\ncircles: [{center: [0, 0], radius: 1}]\n", "start");
  expectError(dir, "name: empty\n", "");
  expectError(dir, "walls: [unclosed\n", "");
  EXPECT_THROW(loadWorld(dir.path() + "/missing.yaml"), WorldLoadError);
  const std::string bad_map = dir.write("map.yaml", "image: none.pgm\nresolution: -1\n");
  EXPECT_THROW(loadWorld(bad_map), tb3_fsr::MapLoadError);
}
