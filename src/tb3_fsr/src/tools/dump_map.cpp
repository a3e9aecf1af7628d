// dump_map FILE.yaml: loads a map with the core's map_server loader and writes it to stdout for tools in
// other languages (the Python mapping tools), so every reader applies the same rules. Output: one line
// "width height resolution origin_x origin_y origin_yaw", then width*height int8 cells (0 free, 100
// occupied, -1 unknown) as raw bytes, rows from the bottom of the map up.
#include <cstdio>
#include <iostream>

#include "tb3_fsr/common/map_io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: dump_map MAP.yaml\n";
    return 2;
  }
  tb3_fsr::OccupancyGrid grid;
  try {
    grid = tb3_fsr::loadMap(argv[1]);
  } catch (const tb3_fsr::MapLoadError& e) {
    std::cerr << "dump_map: " << e.what() << "\n";
    return 1;
  }
  std::printf("%d %d %.9g %.9g %.9g %.9g\n", grid.width, grid.height, grid.resolution, grid.origin.x,
              grid.origin.y, grid.origin.theta);
  std::fwrite(grid.data.data(), 1, grid.data.size(), stdout);
  return std::fflush(stdout) == 0 ? 0 : 1;
}
