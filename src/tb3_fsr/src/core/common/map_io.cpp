#include "tb3_fsr/common/map_io.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <opencv2/imgcodecs.hpp>

namespace tb3_fsr {

namespace {

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

template <typename T>
T required(const YAML::Node& root, const std::string& file, const std::string& field) {
  const YAML::Node node = root[field];
  if (!node) throw MapLoadError(file, field, "missing");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw MapLoadError(file, field, "invalid value '" + YAML::Dump(node) + "'");
  }
}

}  // namespace

MapMetadata loadMapMetadata(const std::string& yaml_path) {
  if (!std::ifstream(yaml_path).good()) throw MapLoadError(yaml_path, "", "cannot open the map YAML");
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw MapLoadError(yaml_path, "", std::string("malformed YAML: ") + e.what());
  }
  if (!root.IsMap()) throw MapLoadError(yaml_path, "", "malformed YAML: expected a mapping of fields");

  MapMetadata meta;
  meta.yaml_path = yaml_path;
  const auto image = required<std::string>(root, yaml_path, "image");
  if (image.empty()) throw MapLoadError(yaml_path, "image", "empty");
  meta.image_path = image.front() == '/' ? image : folderOf(yaml_path) + "/" + image;

  // nav_msgs/MapMetaData carries a float32: every consumer (map_server's /map, the plan CLI, bitmap worlds)
  // works with the rounded value, so that all build the same grid. Validated after rounding: 1e-300 becomes 0
  // and 1e300 infinity.
  const double resolution = required<double>(root, yaml_path, "resolution");
  meta.resolution = static_cast<float>(resolution);
  if (!(meta.resolution > 0.0) || !std::isfinite(meta.resolution)) {
    std::ostringstream why;
    why << "must be a positive number that a float32 holds (" << resolution << " is " << meta.resolution
        << " as float32)";
    throw MapLoadError(yaml_path, "resolution", why.str());
  }

  const auto origin = required<std::vector<double>>(root, yaml_path, "origin");
  if (origin.size() != 3 || !std::isfinite(origin[0]) || !std::isfinite(origin[1]) || !std::isfinite(origin[2]))
    throw MapLoadError(yaml_path, "origin", "must be [x, y, yaw] with finite numbers");
  meta.origin = {origin[0], origin[1], origin[2]};

  // map_server reads negate as an integer; accept booleans too.
  try {
    meta.negate = required<int>(root, yaml_path, "negate") != 0;
  } catch (const MapLoadError&) {
    meta.negate = required<bool>(root, yaml_path, "negate");
  }

  meta.occupied_thresh = required<double>(root, yaml_path, "occupied_thresh");
  meta.free_thresh = required<double>(root, yaml_path, "free_thresh");
  if (!(meta.occupied_thresh >= 0.0 && meta.occupied_thresh <= 1.0))
    throw MapLoadError(yaml_path, "occupied_thresh", "must lie in [0, 1]");
  if (!(meta.free_thresh >= 0.0 && meta.free_thresh <= 1.0))
    throw MapLoadError(yaml_path, "free_thresh", "must lie in [0, 1]");
  if (!(meta.free_thresh < meta.occupied_thresh))
    throw MapLoadError(yaml_path, "free_thresh", "must be smaller than occupied_thresh");

  if (root["mode"]) {
    const auto mode = required<std::string>(root, yaml_path, "mode");
    if (mode == "trinary") meta.mode = MapMode::kTrinary;
    else if (mode == "scale") meta.mode = MapMode::kScale;
    else if (mode == "raw") meta.mode = MapMode::kRaw;
    else throw MapLoadError(yaml_path, "mode", "must be trinary, scale or raw, not '" + mode + "'");
  }
  return meta;
}

OccupancyGrid gridFromPixels(const MapMetadata& meta, const unsigned char* pixels, int width, int height,
                             int channels) {
  OccupancyGrid grid(width, height, meta.resolution, meta.origin, OccupancyGrid::kUnknown);
  const bool has_alpha = channels == 2 || channels == 4;
  // As map_server: the colour average skips alpha, except in trinary mode where it is averaged in.
  const int avg_channels = (meta.mode == MapMode::kTrinary || !has_alpha) ? channels : channels - 1;
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const unsigned char* p = pixels + (static_cast<size_t>(j) * width + i) * channels;
      int color_sum = 0;
      for (int k = 0; k < avg_channels; ++k) color_sum += p[k];
      double color_avg = static_cast<double>(color_sum) / avg_channels;
      const int alpha = channels == 1 ? 1 : p[channels - 1];  // map_server takes the last channel
      if (meta.negate) color_avg = 255.0 - color_avg;

      unsigned char value;
      if (meta.mode == MapMode::kRaw) {
        value = static_cast<unsigned char>(color_avg);
      } else {
        const double occ = (255.0 - color_avg) / 255.0;
        if (occ > meta.occupied_thresh) value = 100;
        else if (occ < meta.free_thresh) value = 0;
        else if (meta.mode == MapMode::kTrinary || alpha < 1.0) value = 255;  // -1, unknown
        else value = static_cast<unsigned char>(1 + 98 * (occ - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh));
      }
      grid.at({i, height - j - 1}) = static_cast<int8_t>(value);
    }
  }
  return grid;
}

OccupancyGrid loadMap(const std::string& yaml_path, std::size_t max_cells) {
  const MapMetadata meta = loadMapMetadata(yaml_path);
  if (!std::ifstream(meta.image_path).good())
    throw MapLoadError(yaml_path, "image", "cannot open image '" + meta.image_path + "'");
  cv::Mat img;
  try {
    img = cv::imread(meta.image_path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw MapLoadError(yaml_path, "image", "cannot read image '" + meta.image_path + "': " + e.what());
  }
  if (img.empty()) throw MapLoadError(yaml_path, "image", "cannot decode image '" + meta.image_path + "'");
  if (const std::string why = cellCountError(img.cols, img.rows, max_cells); !why.empty())
    throw MapLoadError(yaml_path, "image", "image '" + meta.image_path + "': " + why);
  if (img.depth() != CV_8U) img.convertTo(img, CV_8U, img.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
  // OpenCV stores colour as BGR(A); map_server averages channels, so only alpha's position matters.
  if (!img.isContinuous()) img = img.clone();
  return gridFromPixels(meta, img.data, img.cols, img.rows, img.channels());
}

}  // namespace tb3_fsr
