// Signed distance from any point of the plane to the static map's surfaces, for scan-to-map matching:
// exact Euclidean distance transforms of the occupied and the other cells (OpenCV), sampled with bilinear
// interpolation so that the value and its gradient are continuous for Gauss-Newton.
#pragma once

#include <string>
#include <vector>

#include "tb3_fsr/common/occupancy_grid.h"

namespace tb3_fsr {

struct DistanceFieldParams {
  int occupied_threshold = 50;  // cells >= this are obstacles
  // Unknown cells count as obstacles too, so that the surface is the edge of the known free space: in a map
  // built from scans that is where the laser stopped (a shelf face seen at a grazing angle is a few occupied
  // cells in a row of unknown ones), and a bitmap world's rays stop at unknown cells.
  bool unknown_is_obstacle = true;
  // Where the surface lies inside a surface cell, as a fraction of a cell from its free face: 0.5 (the
  // centre) for maps built from scans, whose occupied cells hold the returns; 0 for a world drawn from the
  // map itself, whose rays stop at the cell's face.
  double surface_depth = 0.5;
  double max_distance = 1.0;  // m, values are clamped to +-max_distance (far points are outliers anyway)
};

// An empty string when the parameters are valid, else what is wrong.
std::string validate(const DistanceFieldParams& params);

struct FieldSample {
  double value = 0.0;  // m, > 0 in front of a surface, < 0 behind it
  double dx = 0.0;     // gradient, per m
  double dy = 0.0;
};

class DistanceField {
 public:
  DistanceField() = default;
  // Throws std::invalid_argument for an empty or inconsistent grid, a rotated origin or bad parameters.
  DistanceField(const OccupancyGrid& grid, const DistanceFieldParams& params = {});

  bool empty() const { return width_ == 0; }
  double resolution() const { return resolution_; }
  double maxDistance() const { return max_distance_; }
  int surfaceCells() const { return surface_cells_; }  // obstacle cells that touch a non-obstacle cell

  // The point lies on the map's grid.
  bool contains(double x, double y) const;
  // Bilinear interpolation between cell centres; outside the grid: max_distance and a zero gradient.
  FieldSample sample(double x, double y) const;
  // The value at the nearest cell centre (the correlative search's cheap lookup).
  double nearest(double x, double y) const;

 private:
  double cellValue(int cx, int cy) const;

  int width_ = 0, height_ = 0;
  double resolution_ = 0.05;
  double origin_x_ = 0.0, origin_y_ = 0.0;
  double max_distance_ = 1.0;
  int surface_cells_ = 0;
  std::vector<float> values_;  // m, row-major like the grid
};

}  // namespace tb3_fsr
