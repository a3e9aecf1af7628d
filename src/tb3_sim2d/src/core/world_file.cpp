#include "tb3_sim2d/world_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>

#include "tb3_fsr/common/map_io.h"
#include "tb3_sim2d/bitmap_world.h"
#include "tb3_sim2d/primitive_world.h"

namespace tb3_sim2d {

namespace {

// Reads the values of one YAML file, naming the file and the entry in every error.
class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw WorldLoadError(file_, field, what);
  }

  double number(const YAML::Node& node, const std::string& field) const {
    if (!node) fail(field, "missing");
    double v;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "not a number: '" + YAML::Dump(node) + "'");
    }
    if (!std::isfinite(v)) fail(field, "must be finite");
    return v;
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& field, std::size_t count) const {
    if (!node) fail(field, "missing");
    if (!node.IsSequence() || node.size() != count)
      fail(field, "expected a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(number(node[i], field + "[" + std::to_string(i) + "]"));
    return out;
  }

  Point2D point(const YAML::Node& node, const std::string& field) const {
    const auto v = numbers(node, field, 2);
    return {v[0], v[1]};
  }

  void onlyKeys(const YAML::Node& node, const std::string& field, const std::set<std::string>& keys) const {
    if (!node.IsMap()) fail(field, "expected a mapping");
    for (const auto& kv : node) {
      const auto key = kv.first.as<std::string>();
      if (!keys.count(key)) fail(field, "unknown key '" + key + "'");
    }
  }

  // Calls f(item, "section[i]") for every item of an optional list.
  template <typename F>
  void each(const YAML::Node& root, const std::string& section, F f) const {
    const YAML::Node list = root[section];
    if (!list) return;
    if (!list.IsSequence()) fail(section, "expected a list");
    for (std::size_t i = 0; i < list.size(); ++i) f(list[i], section + "[" + std::to_string(i) + "]");
  }

 private:
  std::string file_;
};

// Adds a shape, turning the core's argument errors into errors naming the entry.
template <typename F>
void add(const Reader& reader, const std::string& field, F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    reader.fail(field, e.what());
  }
}

std::shared_ptr<PrimitiveWorld> primitives(const YAML::Node& root, const Reader& r) {
  r.onlyKeys(root, "", {"name", "start", "wall_thickness", "walls", "rectangles", "polygons", "circles"});
  auto world = std::make_shared<PrimitiveWorld>();
  const double default_thickness = root["wall_thickness"] ? r.number(root["wall_thickness"], "wall_thickness") : 0.1;
  r.each(root, "walls", [&](const YAML::Node& n, const std::string& f) {
    r.onlyKeys(n, f, {"from", "to", "thickness"});
    const double t = n["thickness"] ? r.number(n["thickness"], f + ".thickness") : default_thickness;
    const Point2D a = r.point(n["from"], f + ".from"), b = r.point(n["to"], f + ".to");
    add(r, f, [&] { world->addPolygon(wallPolygon(a, b, t)); });
  });
  r.each(root, "rectangles", [&](const YAML::Node& n, const std::string& f) {
    r.onlyKeys(n, f, {"center", "size", "yaw"});
    const Point2D c = r.point(n["center"], f + ".center");
    const auto size = r.numbers(n["size"], f + ".size", 2);
    const double yaw = n["yaw"] ? r.number(n["yaw"], f + ".yaw") : 0.0;
    add(r, f, [&] { world->addPolygon(rectanglePolygon(c, size[0], size[1], yaw)); });
  });
  r.each(root, "polygons", [&](const YAML::Node& n, const std::string& f) {
    r.onlyKeys(n, f, {"points"});
    const YAML::Node pts = n["points"];
    if (!pts || !pts.IsSequence() || pts.size() < 3) r.fail(f + ".points", "expected a list of at least 3 points");
    Polygon poly;
    for (std::size_t i = 0; i < pts.size(); ++i) poly.points.push_back(r.point(pts[i], f + ".points[" + std::to_string(i) + "]"));
    add(r, f, [&] { world->addPolygon(poly); });
  });
  r.each(root, "circles", [&](const YAML::Node& n, const std::string& f) {
    r.onlyKeys(n, f, {"center", "radius"});
    const Circle c{r.point(n["center"], f + ".center"), r.number(n["radius"], f + ".radius")};
    add(r, f, [&] { world->addCircle(c); });
  });
  if (world->size() == 0) r.fail("", "no obstacles: expected walls, rectangles, polygons or circles");
  return world;
}

}  // namespace

WorldFile loadWorld(const std::string& path, std::size_t max_map_cells) {
  if (!std::ifstream(path).good()) throw WorldLoadError(path, "", "cannot open the world file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw WorldLoadError(path, "", std::string("malformed YAML: ") + e.what());
  }
  if (!root.IsMap()) throw WorldLoadError(path, "", "malformed YAML: expected a mapping");
  const Reader reader(path);

  WorldFile out;
  const auto slash = path.find_last_of('/');
  out.name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  out.name = out.name.substr(0, out.name.find_last_of('.'));
  if (root["name"]) {
    try {
      out.name = root["name"].as<std::string>();
    } catch (const YAML::Exception&) {
      reader.fail("name", "expected a string");
    }
  }
  if (root["start"]) {
    const auto s = reader.numbers(root["start"], "start", 3);
    out.start = tb3_fsr::Pose2D{s[0], s[1], tb3_fsr::normalizeAngle(s[2])};
  }
  if (root["image"]) {
    out.bitmap = true;
    try {
      out.world = std::make_shared<BitmapWorld>(tb3_fsr::loadMap(path, max_map_cells));
    } catch (const std::invalid_argument& e) {
      throw WorldLoadError(path, "origin", e.what());
    }
  } else {
    out.world = primitives(root, reader);
  }
  return out;
}

}  // namespace tb3_sim2d
