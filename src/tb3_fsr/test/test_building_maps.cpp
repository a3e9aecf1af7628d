#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <stdexcept>

#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/tools/building_maps.h"

namespace tb3_fsr {
namespace {

// Share of the free cells in the largest free component of the inflated map.
double largestComponentShare(const Costmap& costmap) {
  std::map<int, size_t> sizes;
  const OccupancyGrid& g = costmap.grid();
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      if (costmap.isFree(Cell{x, y})) ++sizes[costmap.component(Cell{x, y})];
    }
  }
  size_t largest = 0;
  for (const auto& [label, size] : sizes) largest = std::max(largest, size);
  return static_cast<double>(largest) / costmap.freeCellCount();
}

void expectWalledAndSeeded(const OccupancyGrid& a, const OccupancyGrid& same_seed, const OccupancyGrid& other_seed) {
  EXPECT_EQ(a.data, same_seed.data);
  EXPECT_NE(a.data, other_seed.data);
  for (int x = 0; x < a.width; ++x) {
    EXPECT_EQ(a.at({x, 0}), OccupancyGrid::kOccupied);
    EXPECT_EQ(a.at({x, a.height - 1}), OccupancyGrid::kOccupied);
  }
  for (int y = 0; y < a.height; ++y) {
    EXPECT_EQ(a.at({0, y}), OccupancyGrid::kOccupied);
    EXPECT_EQ(a.at({a.width - 1, y}), OccupancyGrid::kOccupied);
  }
  EXPECT_TRUE(std::all_of(a.data.begin(), a.data.end(), [](int8_t v) { return v == 0 || v == 100; }));
}

TEST(BuildingMaps, OfficeFloorIsSeededAndItsRoomsOpenOntoTheCorridors) {
  const OfficeFloorParams p{50.0, 30.0, 0.05, 3};
  const OccupancyGrid g = officeFloorMap(p);
  EXPECT_EQ(g.width, 1000);
  EXPECT_EQ(g.height, 600);
  EXPECT_EQ(g.resolution, 0.05);
  expectWalledAndSeeded(g, officeFloorMap(p), officeFloorMap({50.0, 30.0, 0.05, 4}));
  const Costmap costmap(g, CostmapParams{});
  // Walls everywhere, yet nearly all the floor is one free region: the doors are wide enough.
  const double occupied = std::count(g.data.begin(), g.data.end(), OccupancyGrid::kOccupied) / static_cast<double>(g.data.size());
  EXPECT_GT(occupied, 0.05);
  EXPECT_GT(largestComponentShare(costmap), 0.9);
}

TEST(BuildingMaps, WarehouseAislesAreNarrowAtEitherResolution) {
  for (double resolution : {0.05, 0.03}) {
    const WarehouseParams p{40.0, 24.0, resolution, 0.65, 0.95, 5};
    const OccupancyGrid g = warehouseMap(p);
    EXPECT_EQ(g.width, static_cast<int>(std::lround(40.0 / resolution)));
    WarehouseParams other = p;
    other.seed = 6;
    expectWalledAndSeeded(g, warehouseMap(p), warehouseMap(other));
    const Costmap costmap(g, CostmapParams{});
    EXPECT_GT(largestComponentShare(costmap), 0.9);
    // Free cells in the aisles: at most half the widest aisle from a rack.
    size_t narrow = 0;
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        if (costmap.isFree(Cell{x, y}) && costmap.clearance(Cell{x, y}) <= p.max_aisle / 2 + resolution) ++narrow;
      }
    }
    EXPECT_GT(narrow * resolution * resolution, 20.0) << resolution;  // m2 of aisle floor
  }
}

TEST(BuildingMaps, RejectsFloorsTooSmallAndBadResolutions) {
  EXPECT_THROW(officeFloorMap({10.0, 30.0, 0.05, 1}), std::invalid_argument);
  EXPECT_THROW(officeFloorMap({50.0, 30.0, 0.0, 1}), std::invalid_argument);
  EXPECT_THROW(warehouseMap({40.0, 10.0, 0.05, 0.65, 0.95, 1}), std::invalid_argument);
  EXPECT_THROW(warehouseMap({40.0, 24.0, 0.05, 0.95, 0.65, 1}), std::invalid_argument);
  EXPECT_THROW(warehouseMap({40.0, 24.0, 0.3, 0.65, 0.95, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace tb3_fsr
