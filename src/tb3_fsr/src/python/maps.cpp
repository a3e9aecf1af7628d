// core.Map (an occupancy grid, numpy cells), core.load_map (the map_server loader of common/map_io.h) and
// core.MapLoadError.
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "tb3_fsr/common/map_io.h"
#include "tb3_fsr/python/file_error.h"

namespace tb3_fsr::python {

namespace {

using Int8Array = py::array_t<int8_t, py::array::c_style | py::array::forcecast>;

OccupancyGrid gridFrom(const Int8Array& cells, double resolution, const std::array<double, 3>& origin) {
  if (cells.ndim() != 2) throw py::value_error("cells must be an int8 array of shape (height, width)");
  OccupancyGrid grid(static_cast<int>(cells.shape(1)), static_cast<int>(cells.shape(0)), resolution, pose(origin));
  std::copy(cells.data(), cells.data() + cells.size(), grid.data.begin());
  if (const std::string why = gridError(grid, caps::kMaxMapCells); !why.empty()) throw py::value_error(why);
  return grid;
}

}  // namespace

void bindMaps(py::module_& m) {
  // Held for the life of the process (no destructor runs after the interpreter has gone).
  static PyObject* map_load_error = fileErrorClass(
      m, "MapLoadError",
      "A map that cannot be loaded; the message names the file and the field (attributes file, field).").release().ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const MapLoadError& e) {
      setFileError(py::handle(map_load_error), e);
    }
  });

  py::class_<OccupancyGrid>(m, "Map", "An occupancy grid: cells 0 free .. 100 occupied, -1 unknown.")
      .def(py::init(&gridFrom), py::arg("cells"), py::arg("resolution"), py::arg("origin") = std::array<double, 3>{},
           "A map from int8 cells of shape (height, width), row 0 at the bottom; origin (x, y, yaw) of cell (0, 0)'s "
           "lower-left corner. Raises ValueError for an empty grid, too many cells or a bad resolution or origin.")
      .def_property_readonly(
          "cells",
          [](py::object self) {
            auto& g = self.cast<OccupancyGrid&>();
            // A read-only view of the grid's own cells, kept alive by the map.
            py::array_t<int8_t> a({g.height, g.width}, {g.width, 1}, g.data.data(), self);
            py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
            return a;
          },
          "int8 cells, shape (height, width), row 0 at the bottom of the map (read-only view).")
      .def_readonly("width", &OccupancyGrid::width)
      .def_readonly("height", &OccupancyGrid::height)
      .def_readonly("resolution", &OccupancyGrid::resolution, "m per cell")
      .def_property_readonly("origin", [](const OccupancyGrid& g) { return tuple(g.origin); },
                             "(x, y, yaw) of the lower-left corner of cell (0, 0)")
      .def("__repr__", [](const OccupancyGrid& g) {
        return "<tb3_fsr.core.Map " + std::to_string(g.width) + "x" + std::to_string(g.height) + " at " +
               std::to_string(g.resolution) + " m>";
      });

  m.def("load_map", [](const std::string& path) { return loadMap(path); }, py::arg("path"),
        py::call_guard<py::gil_scoped_release>(),
        "Loads a map_server map (YAML + image) with the C++ loader's rules. Raises MapLoadError naming the file "
        "and the field.");
}

}  // namespace tb3_fsr::python
