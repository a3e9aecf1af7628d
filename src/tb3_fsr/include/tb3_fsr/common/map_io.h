// The map_server map format (YAML + image), loaded with map_server's pixel rules. The one loader used by
// the map server node, the planner CLI and the simulator's bitmap worlds.
#pragma once

#include <cstddef>
#include <string>

#include "tb3_fsr/common/caps.h"
#include "tb3_fsr/common/file_error.h"
#include "tb3_fsr/common/occupancy_grid.h"

namespace tb3_fsr {

enum class MapMode { kTrinary, kScale, kRaw };

struct MapMetadata {
  std::string yaml_path;
  std::string image_path;  // resolved against the YAML's folder
  double resolution = 0.0;
  Pose2D origin;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

// Raised for any problem with a map: names the file and, where there is one, the field.
class MapLoadError : public FileError {
 public:
  using FileError::FileError;
};

// Parses and validates the YAML only (required: image, resolution > 0, origin [x, y, yaw], negate,
// occupied_thresh and free_thresh in [0, 1] with free < occupied; optional mode trinary|scale|raw). The
// resolution is rounded to float32, the type /map carries, and must stay finite and > 0 after rounding.
MapMetadata loadMapMetadata(const std::string& yaml_path);

// Converts image pixels to cell values with map_server's rules (image row 0 is the top of the map).
// `pixels` holds `channels` bytes per pixel, rows top to bottom; channels is 1 (grey), 2 (grey + alpha),
// 3 (RGB) or 4 (RGBA).
OccupancyGrid gridFromPixels(const MapMetadata& meta, const unsigned char* pixels, int width, int height,
                             int channels);

// Loads YAML and image (PGM, PNG, or anything OpenCV reads) into a grid; an image of more than max_cells
// pixels is refused.
OccupancyGrid loadMap(const std::string& yaml_path, std::size_t max_cells = caps::kMaxMapCells);

}  // namespace tb3_fsr
