#include "tb3_fsr/localization/distance_field.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace tb3_fsr {

std::string validate(const DistanceFieldParams& p) {
  if (!(p.surface_depth >= 0.0 && p.surface_depth <= 1.0))
    return "surface_depth must be in [0, 1] (got " + std::to_string(p.surface_depth) + ")";
  if (!(p.max_distance > 0.0) || !std::isfinite(p.max_distance)) return "max_distance must be positive";
  return {};
}

DistanceField::DistanceField(const OccupancyGrid& grid, const DistanceFieldParams& params) {
  if (grid.empty() || grid.data.size() != static_cast<size_t>(grid.width) * grid.height)
    throw std::invalid_argument("distance field: the map is empty or its size does not match its data");
  if (!(grid.resolution > 0.0) || !std::isfinite(grid.resolution))
    throw std::invalid_argument("distance field: the map resolution must be positive");
  if (!std::isfinite(grid.origin.x) || !std::isfinite(grid.origin.y) || std::abs(grid.origin.theta) > 1e-9)
    throw std::invalid_argument("distance field: the map origin must be finite and not rotated");
  const std::string error = validate(params);
  if (!error.empty()) throw std::invalid_argument("distance field: " + error);

  width_ = grid.width;
  height_ = grid.height;
  resolution_ = grid.resolution;
  origin_x_ = grid.origin.x;
  origin_y_ = grid.origin.y;
  max_distance_ = params.max_distance;

  // Row y of the grid is row y of the images: the transforms do not care which way is up.
  cv::Mat outside(height_, width_, CV_8U), inside(height_, width_, CV_8U);
  const size_t n = grid.data.size();
  for (size_t i = 0; i < n; ++i) {
    const int8_t v = grid.data[i];
    const bool obstacle = v >= params.occupied_threshold || (v < 0 && params.unknown_is_obstacle);
    outside.data[i] = obstacle ? 0 : 255;
    inside.data[i] = obstacle ? 255 : 0;
  }
  // Cell-centre distances (in cells) to the nearest obstacle cell, and from obstacle cells to the nearest
  // other one: the surface lies half a cell from a centre at the face, surface_depth further in.
  cv::Mat to_surface, to_free;
  cv::distanceTransform(outside, to_surface, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  cv::distanceTransform(inside, to_free, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const float* out = to_surface.ptr<float>(0);
  const float* in = to_free.ptr<float>(0);
  values_.resize(n);
  surface_cells_ = 0;
  for (size_t i = 0; i < n; ++i) {
    surface_cells_ += inside.data[i] && in[i] <= 1.0f ? 1 : 0;
    const double cells = (inside.data[i] ? -(in[i] - 0.5) : (out[i] - 0.5)) + params.surface_depth;
    values_[i] = static_cast<float>(std::clamp(cells * resolution_, -max_distance_, max_distance_));
  }
}

double DistanceField::cellValue(int cx, int cy) const {
  cx = std::clamp(cx, 0, width_ - 1);
  cy = std::clamp(cy, 0, height_ - 1);
  return values_[static_cast<size_t>(cy) * width_ + cx];
}

bool DistanceField::contains(double x, double y) const {
  const double gx = (x - origin_x_) / resolution_, gy = (y - origin_y_) / resolution_;
  return !empty() && gx >= 0.0 && gy >= 0.0 && gx < width_ && gy < height_;
}

FieldSample DistanceField::sample(double x, double y) const {
  if (!contains(x, y)) return {max_distance_, 0.0, 0.0};
  const double gx = (x - origin_x_) / resolution_, gy = (y - origin_y_) / resolution_;
  // Between the centres of cells (ix, iy) and (ix + 1, iy + 1).
  const double u = gx - 0.5, v = gy - 0.5;
  const int ix = static_cast<int>(std::floor(u)), iy = static_cast<int>(std::floor(v));
  const double fu = u - ix, fv = v - iy;
  const double v00 = cellValue(ix, iy), v10 = cellValue(ix + 1, iy);
  const double v01 = cellValue(ix, iy + 1), v11 = cellValue(ix + 1, iy + 1);
  FieldSample s;
  s.value = (v00 * (1.0 - fu) + v10 * fu) * (1.0 - fv) + (v01 * (1.0 - fu) + v11 * fu) * fv;
  s.dx = ((v10 - v00) * (1.0 - fv) + (v11 - v01) * fv) / resolution_;
  s.dy = ((v01 - v00) * (1.0 - fu) + (v11 - v10) * fu) / resolution_;
  return s;
}

double DistanceField::nearest(double x, double y) const {
  if (!contains(x, y)) return max_distance_;
  const double gx = (x - origin_x_) / resolution_, gy = (y - origin_y_) / resolution_;
  return values_[static_cast<size_t>(gy) * width_ + static_cast<size_t>(gx)];
}

}  // namespace tb3_fsr
