// numpy <-> core types for the bindings: points and poses as float64 arrays of shape (N, 2) and (N, 3),
// single points and poses as any sequence of 2 or 3 numbers.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "tb3_fsr/common/pose.h"

namespace tb3_fsr::python {

namespace py = pybind11;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Rows of an (N, columns) array; raises ValueError naming `what` for another shape.
inline DoubleArray rows(const py::handle& value, py::ssize_t columns, const char* what) {
  DoubleArray a = DoubleArray::ensure(value);
  if (!a || a.ndim() != 2 || a.shape(1) != columns)
    throw py::value_error(std::string(what) + " must be an array of shape (N, " + std::to_string(columns) + ")");
  return a;
}

inline std::vector<Point2D> pointsFrom(const py::handle& value, const char* what) {
  const DoubleArray a = rows(value, 2, what);
  auto r = a.unchecked<2>();
  std::vector<Point2D> out(static_cast<size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[i] = {r(i, 0), r(i, 1)};
  return out;
}

inline std::vector<Pose2D> posesFrom(const py::handle& value, const char* what) {
  const DoubleArray a = rows(value, 3, what);
  auto r = a.unchecked<2>();
  std::vector<Pose2D> out(static_cast<size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[i] = {r(i, 0), r(i, 1), r(i, 2)};
  return out;
}

inline py::array_t<double> toArray(const std::vector<Point2D>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto w = a.mutable_unchecked<2>();
  for (size_t i = 0; i < points.size(); ++i) w(i, 0) = points[i].x, w(i, 1) = points[i].y;
  return a;
}

inline py::array_t<double> toArray(const std::vector<Pose2D>& poses) {
  py::array_t<double> a({static_cast<py::ssize_t>(poses.size()), py::ssize_t{3}});
  auto w = a.mutable_unchecked<2>();
  for (size_t i = 0; i < poses.size(); ++i) w(i, 0) = poses[i].x, w(i, 1) = poses[i].y, w(i, 2) = poses[i].theta;
  return a;
}

inline Point2D point(const std::array<double, 2>& p) { return {p[0], p[1]}; }
inline Pose2D pose(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }
inline py::tuple tuple(const Point2D& p) { return py::make_tuple(p.x, p.y); }
inline py::tuple tuple(const Pose2D& p) { return py::make_tuple(p.x, p.y, p.theta); }

}  // namespace tb3_fsr::python
