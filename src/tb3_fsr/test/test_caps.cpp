// The size caps (config/caps.yaml = caps.h) and the grid checks every map consumer applies.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>

#include "tb3_fsr/common/caps.h"
#include "tb3_fsr/common/occupancy_grid.h"

using namespace tb3_fsr;

TEST(Caps, HeaderMatchesYaml) {
  const YAML::Node caps = YAML::LoadFile(std::string(TB3_FSR_CONFIG_DIR) + "/caps.yaml");
  EXPECT_EQ(caps["max_plan_poses"].as<std::size_t>(), caps::kMaxPlanPoses);
  EXPECT_EQ(caps["max_map_cells"].as<std::size_t>(), caps::kMaxMapCells);
}

TEST(Caps, CellCountsBeyondTheCapOrEmptyAreRefused) {
  EXPECT_EQ(cellCountError(4000, 4000, caps::kMaxMapCells), "");
  EXPECT_EQ(cellCountError(4001, 4000, caps::kMaxMapCells), "4001 x 4000 cells exceed max_map_cells (16000000)");
  // uint32 sizes whose product overflows 32 bits, and one side alone beyond the cap.
  EXPECT_NE(cellCountError(70000, 70000, caps::kMaxMapCells), "");
  EXPECT_NE(cellCountError(std::numeric_limits<uint32_t>::max(), 1, caps::kMaxMapCells), "");
  EXPECT_EQ(cellCountError(0, 10, caps::kMaxMapCells), "empty grid (0 x 10 cells)");
}

TEST(Caps, GridErrorNamesWhatIsWrong) {
  const OccupancyGrid good(4, 3, 0.05, {1.0, 2.0, 0.0}, OccupancyGrid::kFree);
  EXPECT_EQ(gridError(good, 12), "");
  EXPECT_NE(gridError(good, 11).find("exceed max_map_cells (11)"), std::string::npos);
  OccupancyGrid g = good;
  g.data.pop_back();
  EXPECT_EQ(gridError(g, 100), "11 data values for 4 x 3 cells");
  for (double res : {0.0, -0.05, double(NAN), double(INFINITY)}) {
    g = good;
    g.resolution = res;
    EXPECT_NE(gridError(g, 100).find("resolution"), std::string::npos) << res;
  }
  g = good;
  g.origin.y = INFINITY;
  EXPECT_NE(gridError(g, 100).find("origin"), std::string::npos);
  g = good;
  g.width = -4;
  EXPECT_NE(gridError(g, 100), "");
}
