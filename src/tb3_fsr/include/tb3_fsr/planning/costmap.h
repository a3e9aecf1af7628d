// The planner's costmap: an occupancy grid whose obstacles are inflated isotropically by an exact
// Euclidean distance transform, with point and segment checks that miss no cell a segment crosses. An
// update of a window of cells (the obstacle layer's marks) re-inflates only around that window.
#pragma once

#include <cstdint>
#include <vector>

#include "tb3_fsr/common/burger.h"
#include "tb3_fsr/common/grid_window.h"
#include "tb3_fsr/common/occupancy_grid.h"
#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

struct CostmapParams {
  double inflation_radius = 0.20;          // m: robot radius plus discretisation and tracking margins
  double footprint_radius = burger::kRadius;  // m: a start this far from every obstacle is accepted
  bool allow_unknown = false;              // unknown cells block (and inflate) unless this is set
};

class Costmap {
 public:
  // Cell values of toOccupancyGrid() (the /costmap shown in RViz).
  static constexpr int8_t kFreeValue = 0;
  static constexpr int8_t kInflatedValue = 99;  // within inflation_radius of an obstacle
  static constexpr int8_t kLethalValue = 100;   // an obstacle (or unknown, when unknown blocks)

  Costmap() = default;
  // Throws std::invalid_argument for a grid whose size, resolution or data do not agree, or for a
  // negative radius.
  Costmap(const OccupancyGrid& grid, const CostmapParams& params);

  bool empty() const { return grid_.empty(); }
  const OccupancyGrid& grid() const { return grid_; }
  const CostmapParams& params() const { return params_; }
  double resolution() const { return grid_.resolution; }

  bool contains(const Point2D& p) const { return grid_.containsWorld(p.x, p.y); }
  Cell cellOf(const Point2D& p) const { return grid_.worldToCell(p.x, p.y); }
  // False outside the map.
  bool isFree(const Cell& c) const { return grid_.contains(c) && blocked_[grid_.index(c)] == 0; }
  bool isFree(const Point2D& p) const { return isFree(cellOf(p)); }
  // The obstacle itself (occupied, or unknown when unknown blocks).
  bool isLethal(const Cell& c) const { return !grid_.contains(c) || lethal_[grid_.index(c)] != 0; }
  bool isUnknown(const Point2D& p) const;
  // Distance (m) from the cell centre to the nearest obstacle cell centre (large where none). Around a window
  // that update() changed, distances beyond clearanceHorizon() are stored as that horizon.
  double clearance(const Cell& c) const { return grid_.contains(c) ? clearance_[grid_.index(c)] : 0.0; }
  // The robot's footprint at p touches no obstacle (the relaxed test for a start inside the inflation).
  bool isFootprintFree(const Point2D& p) const;

  // Every cell the closed segment a-b touches is free (through a cell corner, both side cells count).
  bool isSegmentFree(const Point2D& a, const Point2D& b) const;
  // As isSegmentFree, but a segment leaving a start in the inflated zone may cross inflated cells whose
  // footprint is free until it first reaches a free cell; from there on every cell must be free.
  bool isEscapeSegmentFree(const Point2D& start, const Point2D& b) const;

  // 4-connected component of free cells (-1 for blocked or outside). Two points in different
  // components cannot be joined by any path of free segments.
  int component(const Cell& c) const { return grid_.contains(c) ? component_[grid_.index(c)] : -1; }
  // Components of the free cells a start reaches through footprint-free cells (its own when free).
  std::vector<int> startComponents(const Point2D& start) const;

  // Lower-left and upper-right corners of the free cells' bounding box (the sampling region).
  Point2D freeMin() const { return free_min_; }
  Point2D freeMax() const { return free_max_; }
  size_t freeCellCount() const { return free_count_; }

  // The /costmap value of a cell (kFreeValue, kInflatedValue, kLethalValue or unknown); the cell must be in the map.
  int8_t value(const Cell& c) const;
  OccupancyGrid toOccupancyGrid() const;

  // Takes the occupancy of the cells in `changed` from `grid` (the same geometry as this costmap's; the cells
  // outside the window are not read) and re-inflates around them. Returns the window whose values may have
  // changed (`changed` grown by the inflation radius). Throws std::invalid_argument for another geometry.
  GridWindow update(const OccupancyGrid& grid, const GridWindow& changed);
  // After update(), clearance() is exact up to this distance (m): beyond the inflation radius by a cell.
  double clearanceHorizon() const { return inflationCells() * grid_.resolution; }

 private:
  template <typename CellTest, typename EndTest>
  bool traverse(const Point2D& a, const Point2D& b, CellTest&& test, EndTest&& end_test) const;
  void labelComponents();
  bool lethalValue(int8_t v) const;
  int inflationCells() const;
  // Distance transform of the lethal cells of `source` into clearance_ and blocked_ of the cells in `target`
  // (inside `source`); distances beyond `cap` (m) are stored as cap.
  void inflate(const GridWindow& source, const GridWindow& target, double cap);

  OccupancyGrid grid_;
  CostmapParams params_;
  std::vector<uint8_t> blocked_;  // inflated or lethal
  std::vector<uint8_t> lethal_;
  std::vector<float> clearance_;
  std::vector<int> component_;
  Point2D free_min_, free_max_;
  size_t free_count_ = 0;
};

}  // namespace tb3_fsr
