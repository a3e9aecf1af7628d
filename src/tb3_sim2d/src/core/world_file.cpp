#include "tb3_sim2d/world_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

#include "tb3_fsr/common/map_io.h"
#include "tb3_sim2d/bitmap_world.h"
#include "tb3_sim2d/primitive_world.h"
#include "tb3_sim2d/union_world.h"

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

  bool flag(const YAML::Node& node, const std::string& field) const {
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(field, "not true or false: '" + YAML::Dump(node) + "'");
    }
  }

  std::string text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "expected a string");
    return node.as<std::string>();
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

// Adds the file's shapes to `world`; returns how many it had.
std::size_t addShapes(const YAML::Node& root, const Reader& r, PrimitiveWorld& world) {
  const std::size_t before = world.size();
  const double default_thickness = root["wall_thickness"] ? r.number(root["wall_thickness"], "wall_thickness") : 0.1;
  r.each(root, "walls", [&](const YAML::Node& n, const std::string& f) {
    r.onlyKeys(n, f, {"from", "to", "thickness"});
    const double t = n["thickness"] ? r.number(n["thickness"], f + ".thickness") : default_thickness;
    const Point2D a = r.point(n["from"], f + ".from"), b = r.point(n["to"], f + ".to");
    add(r, f, [&] { world.addPolygon(wallPolygon(a, b, t)); });
  });
  r.each(root, "rectangles", [&](const YAML::Node& n, const std::string& f) {
    r.onlyKeys(n, f, {"center", "size", "yaw"});
    const Point2D c = r.point(n["center"], f + ".center");
    const auto size = r.numbers(n["size"], f + ".size", 2);
    const double yaw = n["yaw"] ? r.number(n["yaw"], f + ".yaw") : 0.0;
    add(r, f, [&] { world.addPolygon(rectanglePolygon(c, size[0], size[1], yaw)); });
  });
  r.each(root, "polygons", [&](const YAML::Node& n, const std::string& f) {
    r.onlyKeys(n, f, {"points"});
    const YAML::Node pts = n["points"];
    if (!pts || !pts.IsSequence() || pts.size() < 3) r.fail(f + ".points", "expected a list of at least 3 points");
    Polygon poly;
    for (std::size_t i = 0; i < pts.size(); ++i) poly.points.push_back(r.point(pts[i], f + ".points[" + std::to_string(i) + "]"));
    add(r, f, [&] { world.addPolygon(poly); });
  });
  r.each(root, "circles", [&](const YAML::Node& n, const std::string& f) {
    r.onlyKeys(n, f, {"center", "radius"});
    const Circle c{r.point(n["center"], f + ".center"), r.number(n["radius"], f + ".radius")};
    add(r, f, [&] { world.addCircle(c); });
  });
  return world.size() - before;
}

MoverConfig mover(const YAML::Node& n, const std::string& f, const Reader& r) {
  r.onlyKeys(n, f, {"radius", "speed", "route", "loop", "start_delay"});
  MoverConfig m;
  m.radius = r.number(n["radius"], f + ".radius");
  m.speed = r.number(n["speed"], f + ".speed");
  const YAML::Node route = n["route"];
  if (!route || !route.IsSequence() || route.size() < 2) r.fail(f + ".route", "expected a list of at least 2 points");
  for (std::size_t i = 0; i < route.size(); ++i)
    m.route.push_back(r.point(route[i], f + ".route[" + std::to_string(i) + "]"));
  if (n["loop"]) m.loop = r.flag(n["loop"], f + ".loop");
  if (n["start_delay"]) m.start_delay = r.number(n["start_delay"], f + ".start_delay");
  if (const std::string why = validate(m); !why.empty()) r.fail(f, why);
  return m;
}

// Where along its cycle a mover's disc first meets the static world, if it does (checked every 2 cm).
std::optional<Point2D> moverObstruction(const MoverConfig& config, const World& world) {
  const Mover m(config);
  const int samples = static_cast<int>(std::ceil(m.cycleLength() / std::min(0.02, 0.25 * config.radius)));
  for (int k = 0; k <= samples; ++k) {
    const Point2D p = m.positionAt(m.cycleLength() * k / samples);
    if (world.discCollides(p, config.radius)) return p;
  }
  return std::nullopt;
}

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

std::string resolve(const std::string& relative_to_file, const std::string& path) {
  return !path.empty() && path[0] == '/' ? path : directoryOf(relative_to_file) + "/" + path;
}

// A world file and the files that named it (base chains), to refuse a file that includes itself.
WorldFile load(const std::string& path, std::vector<std::string> chain, std::size_t max_map_cells) {
  if (!std::ifstream(path).good()) throw WorldLoadError(path, "", "cannot open the world file");
  char canonical[4096];
  const std::string id = realpath(path.c_str(), canonical) ? canonical : path;
  if (std::find(chain.begin(), chain.end(), id) != chain.end())
    throw WorldLoadError(path, "base", "the world extends itself (a cycle of base: files)");
  chain.push_back(id);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw WorldLoadError(path, "", std::string("malformed YAML: ") + e.what());
  }
  if (!root.IsMap()) throw WorldLoadError(path, "", "malformed YAML: expected a mapping");
  const Reader reader(path);

  WorldFile out;
  if (root["image"]) {
    out.bitmap = true;
    try {
      out.world = std::make_shared<BitmapWorld>(tb3_fsr::loadMap(path, max_map_cells));
    } catch (const std::invalid_argument& e) {
      throw WorldLoadError(path, "origin", e.what());
    }
    out.bitmaps.push_back(out.world);
  } else {
    reader.onlyKeys(root, "", {"name", "start", "wall_thickness", "walls", "rectangles", "polygons", "circles",
                               "movers", "bitmap", "base"});
    if (root["base"]) out = load(resolve(path, reader.text(root["base"], "base")), chain, max_map_cells);
    if (root["bitmap"]) {
      const std::string map = resolve(path, reader.text(root["bitmap"], "bitmap"));
      if (!std::ifstream(map).good()) reader.fail("bitmap", "cannot open the map '" + map + "'");
      try {
        out.bitmaps.push_back(std::make_shared<BitmapWorld>(tb3_fsr::loadMap(map, max_map_cells)));
      } catch (const std::invalid_argument& e) {
        throw WorldLoadError(map, "origin", e.what());
      }
      out.bitmap = true;
    }
    auto shapes = out.shapes ? std::make_shared<PrimitiveWorld>(*out.shapes) : std::make_shared<PrimitiveWorld>();
    addShapes(root, reader, *shapes);
    if (shapes->size() > 0) out.shapes = shapes;
    std::vector<std::shared_ptr<const World>> parts = out.bitmaps;
    if (out.shapes) parts.push_back(out.shapes);
    if (parts.empty()) reader.fail("", "no obstacles: expected walls, rectangles, polygons, circles, bitmap or base");
    out.world = parts.size() == 1 ? parts.front() : std::make_shared<UnionWorld>(parts);
    const std::size_t inherited = out.movers.size();
    reader.each(root, "movers", [&](const YAML::Node& n, const std::string& f) { out.movers.push_back(mover(n, f, reader)); });
    // Every route, the base's too, must be free of this file's static part.
    for (std::size_t i = 0; i < out.movers.size(); ++i) {
      if (const auto p = moverObstruction(out.movers[i], *out.world)) {
        const std::string entry = i < inherited ? "movers (base) [" + std::to_string(i) + "].route"
                                                : "movers[" + std::to_string(i - inherited) + "].route";
        reader.fail(entry, "the mover's disc meets an obstacle at (" + std::to_string(p->x) + ", " +
                               std::to_string(p->y) + ")");
      }
    }
  }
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
  return out;
}

}  // namespace

WorldFile loadWorld(const std::string& path, std::size_t max_map_cells) { return load(path, {}, max_map_cells); }

}  // namespace tb3_sim2d
