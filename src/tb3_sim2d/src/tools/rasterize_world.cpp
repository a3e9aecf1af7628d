// rasterize_world: a world's obstacles as grid cells, through the simulator's own geometry, so that maps
// built in simulation can be compared with the world they came from.
//   rasterize_world WORLD.yaml RESOLUTION ORIGIN_X ORIGIN_Y WIDTH HEIGHT
//     writes one line "width height resolution origin_x origin_y 0", then width*height int8 cells as raw
//     bytes, rows from the bottom up (what tb3_fsr.map_file.parse_dump reads): 100 where an obstacle comes within half a
//     cell of the cell's centre, 0 elsewhere.
//   rasterize_world --start WORLD.yaml
//     writes the start pose the simulator uses by default, "x y yaw" (the world's hint, or the origin).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "tb3_fsr/common/decimal.h"
#include "tb3_sim2d/world_file.h"

namespace {

int usage() {
  std::cerr << "usage: rasterize_world WORLD.yaml RESOLUTION ORIGIN_X ORIGIN_Y WIDTH HEIGHT\n"
               "       rasterize_world --start WORLD.yaml\n";
  return 2;
}

bool parse(const char* text, double& value) { return tb3_fsr::parseDecimal(text, value).empty(); }

}  // namespace

int main(int argc, char** argv) {
  const bool start_only = argc == 3 && std::string(argv[1]) == "--start";
  if (!start_only && argc != 7) return usage();
  tb3_sim2d::WorldFile file;
  try {
    file = tb3_sim2d::loadWorld(argv[start_only ? 2 : 1]);
  } catch (const std::exception& e) {  // WorldLoadError, or MapLoadError for a bitmap world
    std::cerr << "rasterize_world: " << e.what() << "\n";
    return 1;
  }
  if (start_only) {
    const tb3_fsr::Pose2D start = file.start.value_or(tb3_fsr::Pose2D{});
    std::printf("%.9g %.9g %.9g\n", start.x, start.y, start.theta);
    return 0;
  }
  double resolution, ox, oy, w, h;
  if (!parse(argv[2], resolution) || !(resolution > 0.0) || !parse(argv[3], ox) || !parse(argv[4], oy) ||
      !parse(argv[5], w) || !parse(argv[6], h) || w < 1 || h < 1 || w != std::floor(w) || h != std::floor(h)) {
    std::cerr << "rasterize_world: RESOLUTION must be positive, ORIGIN finite, WIDTH and HEIGHT positive integers\n";
    return usage();
  }
  const int width = static_cast<int>(w), height = static_cast<int>(h);
  std::vector<signed char> cells(static_cast<std::size_t>(width) * height, 0);
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      const tb3_fsr::Point2D centre{ox + (col + 0.5) * resolution, oy + (row + 0.5) * resolution};
      if (file.world->discCollides(centre, 0.5 * resolution)) cells[static_cast<std::size_t>(row) * width + col] = 100;
    }
  }
  std::printf("%d %d %.9g %.9g %.9g 0\n", width, height, resolution, ox, oy);
  std::fwrite(cells.data(), 1, cells.size(), stdout);
  return std::fflush(stdout) == 0 ? 0 : 1;
}
