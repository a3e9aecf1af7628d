// tb3_sim2d.core: the simulator's ROS-free core for Python: core.World.load(yaml), step(v, omega), scan().
// A module of its own because tb3_sim2d depends on tb3_fsr (tb3_fsr.core cannot link the simulator); it
// raises tb3_fsr.core.MapLoadError for a bitmap world's map fields. docs/python.md describes it.
#include <array>
#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "tb3_fsr/common/map_io.h"
#include "tb3_fsr/python/file_error.h"
#include "tb3_sim2d/simulator.h"
#include "tb3_sim2d/world_file.h"

namespace py = pybind11;
using tb3_fsr::Pose2D;

namespace {

// A world file and one simulated Burger in it.
class SimWorld {
 public:
  SimWorld(tb3_sim2d::WorldFile file, const tb3_sim2d::SimulatorConfig& config, const Pose2D& start)
      : file_(std::move(file)), sim_(file_.world, config, start) {}
  const tb3_sim2d::WorldFile& file() const { return file_; }
  tb3_sim2d::Simulator& sim() { return sim_; }
  const tb3_sim2d::Simulator& sim() const { return sim_; }

 private:
  tb3_sim2d::WorldFile file_;
  tb3_sim2d::Simulator sim_;
};

py::tuple tuple(const Pose2D& p) { return py::make_tuple(p.x, p.y, p.theta); }

const char* commandStatus(tb3_sim2d::CommandStatus s) {
  switch (s) {
    case tb3_sim2d::CommandStatus::kAccepted: return "accepted";
    case tb3_sim2d::CommandStatus::kLimited: return "limited";
    case tb3_sim2d::CommandStatus::kRejected: return "rejected";
  }
  return "unknown";
}

std::unique_ptr<SimWorld> load(const std::string& path, const std::optional<std::array<double, 3>>& start,
                               double step, double laser_noise, uint32_t seed) {
  tb3_sim2d::WorldFile file;
  {
    py::gil_scoped_release release;
    file = tb3_sim2d::loadWorld(path);
  }
  tb3_sim2d::SimulatorConfig config;
  config.step = step;
  config.laser.noise_stddev = laser_noise;
  config.laser.seed = seed;
  if (const std::string why = tb3_sim2d::validate(config); !why.empty()) throw py::value_error(why);
  const Pose2D from = start ? Pose2D{(*start)[0], (*start)[1], (*start)[2]} : file.start.value_or(Pose2D{});
  return std::make_unique<SimWorld>(std::move(file), config, from);  // ValueError for a colliding start
}

}  // namespace

PYBIND11_MODULE(core, m) {
  m.doc() = "tb3_sim2d's simulator core without ROS: worlds, the Burger's motion with contact, the LDS-01 laser.";
  static PyObject* world_load_error =
      tb3_fsr::python::fileErrorClass(m, "WorldLoadError",
                                      "A world file that cannot be loaded; names the file and the entry (attributes "
                                      "file, field).").release().ptr();
  // A bitmap world's map_server fields raise tb3_fsr.core.MapLoadError, as tb3_fsr.core.load_map does.
  static PyObject* map_load_error = 
      py::object(py::module_::import("tb3_fsr.core").attr("MapLoadError")).release().ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const tb3_sim2d::WorldLoadError& e) {
      tb3_fsr::python::setFileError(py::handle(world_load_error), e);
    } catch (const tb3_fsr::MapLoadError& e) {
      tb3_fsr::python::setFileError(py::handle(map_load_error), e);
    }
  });

  py::class_<SimWorld>(m, "World", "A world (primitives or a map_server bitmap) with one simulated Burger in it.")
      .def_static("load", &load, py::arg("path"), py::arg("start") = py::none(), py::arg("step") = 0.01,
                  py::arg("laser_noise") = 0.0, py::arg("seed") = 1,
                  "Loads a world file (worlds/*.yaml or a map_server YAML) and puts the robot at start (x, y, yaw; "
                  "default the file's start hint, else the origin), at rest. step: s per step(); laser_noise: "
                  "range noise (m, seeded). Raises WorldLoadError / tb3_fsr.core.MapLoadError for a bad file, "
                  "ValueError for a start that collides or a bad configuration.")
      .def("step",
           [](SimWorld& w, double v, double omega) {
             const tb3_sim2d::CommandStatus status = w.sim().setCommand({v, omega});
             const bool scan_due = w.sim().step();
             return py::make_tuple(scan_due, commandStatus(status));
           },
           py::arg("v"), py::arg("omega"),
           "Commands (v m/s, omega rad/s) and advances one step: returns (scan_due, \"accepted\" | \"limited\" | "
           "\"rejected\"). Commands beyond the limits are scaled back (curvature kept), non-finite ones stop the "
           "robot; the drive reaches a command within the acceleration limits; contact stops the robot.")
      .def("scan",
           [](SimWorld& w) {
             const std::vector<float> ranges = w.sim().scan();
             return py::array_t<float>(ranges.size(), ranges.data());
           },
           "One laser scan at the current pose: float32 ranges (m), beam i at angle_min + i * angle_increment in "
           "the laser frame; +inf beyond range_max, -inf closer than range_min (REP 117).")
      .def("teleport", [](SimWorld& w, const std::array<double, 3>& p) {
             return tb3_sim2d::toString(w.sim().teleport({p[0], p[1], p[2]}));
           }, py::arg("pose"), "Moves the robot to pose (x, y, yaw), stopped; returns why not where nothing changed.")
      .def("reset", [](SimWorld& w) { w.sim().reset(); }, "Back to the start pose, stopped.")
      .def("cast_ray",
           [](const SimWorld& w, const std::array<double, 2>& origin, double angle, double max_range) {
             return w.file().world->castRay({origin[0], origin[1]}, angle, max_range);
           },
           py::arg("origin"), py::arg("angle"), py::arg("max_range") = 3.5,
           "Distance from origin along angle (rad, world frame) to the first obstacle; inf if none within max_range.")
      .def("collides",
           [](const SimWorld& w, const std::array<double, 2>& centre, double radius) {
             return w.file().world->discCollides({centre[0], centre[1]}, radius);
           },
           py::arg("centre"), py::arg("radius"), "True when the open disc overlaps an obstacle.")
      .def_property_readonly("pose", [](const SimWorld& w) { return tuple(w.sim().pose()); }, "ground truth (x, y, yaw)")
      .def_property_readonly("odom_pose", [](const SimWorld& w) { return tuple(w.sim().odomPose()); })
      .def_property_readonly("velocity", [](const SimWorld& w) {
        return py::make_tuple(w.sim().twist().v, w.sim().twist().omega);
      }, "(v, omega) applied in the last step")
      .def_property_readonly("time", [](const SimWorld& w) { return w.sim().time(); }, "simulated s")
      .def_property_readonly("in_collision", [](const SimWorld& w) { return w.sim().inCollision(); })
      .def_property_readonly("name", [](const SimWorld& w) { return w.file().name; })
      .def_property_readonly("bitmap", [](const SimWorld& w) { return w.file().bitmap; })
      .def_property_readonly("start", [](const SimWorld& w) { return tuple(w.sim().start()); })
      .def_property_readonly("bounds", [](const SimWorld& w) {
        const tb3_sim2d::Bounds b = w.file().world->bounds();
        return py::make_tuple(py::make_tuple(b.min.x, b.min.y), py::make_tuple(b.max.x, b.max.y));
      }, "((min x, min y), (max x, max y))")
      .def_property_readonly("angle_min", [](const SimWorld& w) { return w.sim().config().laser.angle_min; })
      .def_property_readonly("angle_increment", [](const SimWorld& w) { return w.sim().config().laser.angleIncrement(); })
      .def_property_readonly("range_min", [](const SimWorld& w) { return w.sim().config().laser.range_min; })
      .def_property_readonly("range_max", [](const SimWorld& w) { return w.sim().config().laser.range_max; })
      .def_property_readonly("laser_mount", [](const SimWorld& w) { return tuple(w.sim().config().laser.mount); },
                             "base_scan in base_footprint (x, y, yaw)");
}
