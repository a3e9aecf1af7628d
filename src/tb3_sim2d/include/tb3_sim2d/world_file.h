// Loads a world file: a YAML of primitives (see worlds/*.yaml) or a map_server YAML (it has `image:`),
// which becomes a bitmap world through tb3_fsr's map_server loader.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "tb3_fsr/common/caps.h"
#include "tb3_fsr/common/file_error.h"
#include "tb3_fsr/common/pose.h"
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
  bool bitmap = false;
  std::shared_ptr<const World> world;
  std::optional<tb3_fsr::Pose2D> start;  // the file's `start: [x, y, yaw]` hint: a free pose
};

// Throws WorldLoadError (or tb3_fsr::MapLoadError for a bitmap's map_server fields, or a bitmap of more than
// max_map_cells cells).
WorldFile loadWorld(const std::string& path, std::size_t max_map_cells = tb3_fsr::caps::kMaxMapCells);

}  // namespace tb3_sim2d
