// The obstacle layer (as costmap_2d's): laser returns mark the cells of obstacles the map does not have,
// beams clear the cells they cross (ray tracing), and the marks form, with the static map, the grid the
// planner's combined costmap is inflated from. Returns on cells that beams crossed shortly before are evidence of
// motion: a blob of marks with enough of it is a moving obstacle. Marks nobody sees again are forgotten
// after a persistence, shorter for moving obstacles, so that a mover's wake clears even where no beam reaches.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tb3_fsr/common/grid_window.h"
#include "tb3_fsr/common/occupancy_grid.h"
#include "tb3_fsr/common/pose.h"
#include "tb3_fsr/planning/costmap.h"

namespace tb3_fsr {

struct ObstacleLayerParams {
  double obstacle_range = 3.0;      // m: returns up to this far mark an obstacle
  double raytrace_range = 3.5;      // m: a beam clears the cells it crosses up to its return or this far
  double persistence = 30.0;        // s: a mark of a still obstacle not seen again for this long is forgotten
  double moving_persistence = 1.0;  // s: the same for the marks of moving obstacles (their wake)
  double moving_window = 1.0;       // s: a return on a cell seen free this recently is a moving obstacle
  double moving_clearance = 0.15;   // m: cells within this of a return are not seen free (range noise, pose error)
  int moving_evidence = 3;          // returns on cells seen free that make a blob a moving obstacle
  double static_margin = 0.15;      // m: returns this close to a mapped obstacle are that obstacle (pose error,
                                    // a map within 0.10 m of the surfaces, and a return's cell)
  // m: marks this close to the robot are cleared at every scan, as costmap_2d's footprint clearing: the robot
  // stands there, so they are something against it (a mover's -inf returns land at range_min, inside the
  // footprint) and would make its own start occupied; the collision monitor guards that contact. 0: none.
  double footprint_clearing = 0.13;
};

// Empty when usable, else what is wrong.
std::string validate(const ObstacleLayerParams& params);

// One laser scan placed in the map: the sensor's pose when it was taken and its beams (REP 117: +inf no return
// within range, -inf closer than range_min, NaN no measurement).
struct PlacedScan {
  double time = 0.0;  // s
  Pose2D sensor;      // the laser in the map frame
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_min = 0.0;
  double range_max = 0.0;
  std::vector<float> ranges;
  std::optional<Point2D> robot;  // the robot (base_footprint) at `time`; none: no footprint clearing
};

class ObstacleLayer {
 public:
  // Marks live on the static costmap's grid; the static map's obstacles and their margin are never marked.
  // Throws std::invalid_argument for an empty costmap or parameters validate() refuses.
  ObstacleLayer(const Costmap& static_costmap, const ObstacleLayerParams& params);

  const ObstacleLayerParams& params() const { return params_; }

  // Clears along the beams, then marks the returns, then forgets the marks older than their persistence at
  // scan.time. Returns the window of cells whose mark changed (empty: none did).
  GridWindow addScan(const PlacedScan& scan);
  // Forgets the marks older than their persistence at `time`.
  GridWindow expire(double time);
  // Forgets the marks within `radius` of `centre` (a recovery: what is really there comes back with the next scan).
  GridWindow clear(const Point2D& centre, double radius);

  bool marked(const Cell& c) const { return grid().contains(c) && state_[grid().index(c)] != kNone; }
  bool moving(const Cell& c) const { return grid().contains(c) && state_[grid().index(c)] == kMoving; }
  std::size_t markedCount() const;
  std::vector<Cell> movingCells() const;
  // The static map with every mark as an occupied cell: the source of the combined costmap.
  const OccupancyGrid& combined() const { return combined_; }

 private:
  enum : uint8_t { kNone = 0, kStill = 1, kMoving = 2 };
  const OccupancyGrid& grid() const { return combined_; }
  // Changes a cell's mark; commit() applies the changes of one update to combined_ and returns the window of
  // the cells whose mark really changed (cleared and marked again in one scan is no change).
  void setMark(int index, uint8_t state);
  GridWindow commit();
  void forget(double time);
  // Unmarks the cells whose centre is within `radius` of `centre` (changes to commit()).
  void unmarkWithin(const Point2D& centre, double radius);
  // Stamps the cells within `cells` (Euclidean, in cells) of cell `index` with the current scan.
  void stampAround(int index, int cells, std::vector<uint32_t>& stamps) const;

  ObstacleLayerParams params_;
  OccupancyGrid static_;
  OccupancyGrid combined_;
  std::vector<uint8_t> near_static_;  // a mapped obstacle or within static_margin of one
  std::vector<uint8_t> state_;
  std::vector<double> marked_at_;
  std::vector<double> crossed_at_;  // last time a beam saw the cell free
  std::vector<uint32_t> guard_;        // the scan that has a return next to the cell: no clearing there
  std::vector<uint32_t> blob_scan_;    // the scan whose blob search reached the cell
  std::vector<uint32_t> evident_;      // the scan whose return on the cell was evidence of motion
  std::vector<uint32_t> near_return_;  // the scan that has a return within moving_clearance: not seen free
  std::vector<uint32_t> touched_;      // the update that last changed the cell
  std::vector<uint8_t> was_marked_;    // the cell's mark before that update
  std::vector<int> touched_list_;
  uint32_t scans_ = 0;
  uint32_t updates_ = 1;
};

}  // namespace tb3_fsr
