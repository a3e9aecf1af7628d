// Loads a world file: a YAML of primitives (see worlds/*.yaml) or a map_server YAML (it has `image:`),
// which becomes a bitmap world through tb3_fsr's map_server loader.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "tb3_fsr/pose.h"
#include "tb3_sim2d/world.h"

namespace tb3_sim2d {

// Raised for any problem with a world file: names the file and, where there is one, the entry.
class WorldLoadError : public std::runtime_error {
 public:
  WorldLoadError(const std::string& file, const std::string& field, const std::string& what);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  std::string field_;
};

struct WorldFile {
  std::string name;
  bool bitmap = false;
  std::shared_ptr<const World> world;
  std::optional<tb3_fsr::Pose2D> start;  // the file's `start: [x, y, yaw]` hint: a free pose
};

// Throws WorldLoadError (or tb3_fsr::MapLoadError for a bitmap's map_server fields).
WorldFile loadWorld(const std::string& path);

}  // namespace tb3_sim2d
