// core.Costmap: planning/costmap.h (inflation by an exact distance transform, point and segment checks).
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "profiles.h"
#include "tb3_fsr/planning/costmap.h"

namespace tb3_fsr::python {

void bindCostmap(py::module_& m) {
  py::class_<Costmap>(m, "Costmap", "The planner's costmap: a map's obstacles inflated by inflation_radius.")
      .def(py::init([](const OccupancyGrid& grid, double inflation_radius, bool allow_unknown, double footprint_radius) {
             return Costmap(grid, CostmapParams{inflation_radius, footprint_radius, allow_unknown});
           }),
           py::arg("map"), py::arg("inflation_radius") = CostmapParams{}.inflation_radius,
           py::arg("allow_unknown") = CostmapParams{}.allow_unknown,
           py::arg("footprint_radius") = CostmapParams{}.footprint_radius, py::call_guard<py::gil_scoped_release>(),
           "Inflates the map's obstacles (and unknown cells unless allow_unknown) by inflation_radius (m); a start "
           "within the inflation whose footprint (footprint_radius) is free is still accepted by the planners. "
           "Raises ValueError for a negative radius.")
      .def_static("from_profile",
                  [](const OccupancyGrid& grid, const std::string& profile) {
                    const CostmapParams params = cachedProfile(profile).costmap;
                    py::gil_scoped_release release;
                    return Costmap(grid, params);
                  },
                  py::arg("map"), py::arg("profile") = "default",
                  "The costmap with the profile's parameters (config/planner.yaml and its overlay), as the planner "
                  "node, plan and drive_plan make it.")
      .def("is_free",
           [](const Costmap& c, const py::object& x, const py::object& y) -> py::object {
             const py::tuple xy = py::module_::import("numpy").attr("broadcast_arrays")(x, y);
             const DoubleArray xs = DoubleArray::ensure(xy[0]), ys = DoubleArray::ensure(xy[1]);
             if (!xs || !ys) throw py::value_error("x and y must be numbers or arrays of numbers");
             if (xs.ndim() == 0) return py::bool_(c.isFree(Point2D{*xs.data(), *ys.data()}));
             py::array_t<bool> out(std::vector<py::ssize_t>(xs.shape(), xs.shape() + xs.ndim()));
             for (py::ssize_t i = 0; i < xs.size(); ++i)
               out.mutable_data()[i] = c.isFree(Point2D{xs.data()[i], ys.data()[i]});
             return std::move(out);
           },
           py::arg("x"), py::arg("y"),
           "True where the cell holding (x, y) is free (neither inflated nor an obstacle); False outside the map. "
           "Numbers or numpy arrays (broadcast).")
      .def("segment_free",
           [](const Costmap& c, const std::array<double, 2>& a, const std::array<double, 2>& b) {
             return c.isSegmentFree(point(a), point(b));
           },
           py::arg("a"), py::arg("b"), "True when every cell the segment a-b touches is free.")
      .def_property_readonly(
          "distance",
          [](const Costmap& c) {
            const OccupancyGrid& g = c.grid();
            py::array_t<float> a({g.height, g.width});
            auto w = a.mutable_unchecked<2>();
            for (int y = 0; y < g.height; ++y)
              for (int x = 0; x < g.width; ++x) w(y, x) = static_cast<float>(c.clearance(Cell{x, y}));
            return a;
          },
          "float32 distance field, shape (height, width): m from each cell centre to the nearest obstacle cell "
          "centre (large where there is none).")
      .def_property_readonly(
          "cells",
          [](const Costmap& c) {
            const OccupancyGrid g = c.toOccupancyGrid();
            py::array_t<int8_t> a({g.height, g.width});
            std::copy(g.data.begin(), g.data.end(), a.mutable_data());
            return a;
          },
          "int8 cells as /costmap shows them: 0 free, 99 inflated, 100 obstacle; shape (height, width).")
      .def_property_readonly("map", [](const Costmap& c) { return c.grid(); }, "The map it was made from.")
      .def_property_readonly("resolution", &Costmap::resolution)
      .def_property_readonly("inflation_radius", [](const Costmap& c) { return c.params().inflation_radius; })
      .def_property_readonly("allow_unknown", [](const Costmap& c) { return c.params().allow_unknown; })
      .def_property_readonly("free_cell_count", &Costmap::freeCellCount);
}

}  // namespace tb3_fsr::python
