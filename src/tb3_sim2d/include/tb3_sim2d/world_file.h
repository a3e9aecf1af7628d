// Loads a world file: a YAML of primitives (see worlds/*.yaml) or a map_server YAML (it has `image:`),
// which becomes a bitmap world through tb3_fsr's map_server loader. A YAML world may also take its static
// part from a map_server map (`bitmap: MAP.yaml`), extend another world file (`base: OTHER.yaml`: its shapes,
// bitmaps, movers and start, this file's own added on top) and have movers:
//   movers:
//     - {radius: 0.25, speed: 0.6, route: [[x, y], [x, y], ...], loop: true, start_delay: 0.0}
// Paths are relative to the file that names them.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tb3_fsr/common/caps.h"
#include "tb3_fsr/common/file_error.h"
#include "tb3_fsr/common/pose.h"
#include "tb3_sim2d/mover.h"
#include "tb3_sim2d/primitive_world.h"
#include "tb3_sim2d/world.h"

namespace tb3_sim2d {

// Raised for any problem with a world file: names the file and, where there is one, the entry.
class WorldLoadError : public tb3_fsr::FileError {
 public:
  WorldLoadError(const std::string& file, const std::string& entry, const std::string& what)
      : FileError(file, entry, what, "entry") {}
};

struct WorldFile {
  std::string name;
  bool bitmap = false;                            // the static part includes a map_server bitmap
  std::shared_ptr<const World> world;             // the static part: shapes and bitmaps
  std::shared_ptr<const PrimitiveWorld> shapes;   // the shapes alone (drawn in RViz); null without any
  std::vector<std::shared_ptr<const World>> bitmaps;  // the bitmaps alone
  std::vector<MoverConfig> movers;                // each route checked free of the static part for its disc
  std::optional<tb3_fsr::Pose2D> start;           // the file's `start: [x, y, yaw]` hint: a free pose
};

// Throws WorldLoadError (or tb3_fsr::MapLoadError for a bitmap's map_server fields, or a bitmap of more than
// max_map_cells cells).
WorldFile loadWorld(const std::string& path, std::size_t max_map_cells = tb3_fsr::caps::kMaxMapCells);

}  // namespace tb3_sim2d
