// Is the rest of the plan still free? The navigator's check of the remaining path against the combined costmap
// (static map and obstacle layer, as /costmap and /costmap_updates carry it) each control period.
#pragma once

#include <optional>
#include <vector>

#include "tb3_fsr/common/occupancy_grid.h"
#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

struct Blockage {
  bool blocked = false;
  double distance = 0.0;  // m along the remaining path from the robot to the first blocked point
  Point2D at;             // the first blocked point
};

struct BlockageCheck {
  double look_ahead = 2.0;    // m of the remaining path checked
  double escape = 0.4;        // m: inflated cells this close to the robot pass (a plan may start in the inflation)
  bool unknown_blocks = true; // unknown cells block (the planner's allow_unknown false)
  // m: an inflated cell blocks only with an obstacle cell (or a blocking unknown one) closer. Less than the
  // planner's inflation_radius, so that a plan keeps its way when fresh marks of an obstacle it passes grow by a
  // cell or two (the planner pulls plans tight to the inflation); infinite: every inflated cell blocks.
  double keep_clearance = 0.15;
  // m: round a moving mark (/costmap/moving) an inflated cell blocks this close to it, the planner's inflation
  // and more: a mover's marks lag where it walks, and it walks into a plan that passes close.
  double mover_clearance = 0.25;
};

// The first point of `route` (the plan's vertices), from its point nearest the robot, within look_ahead that
// lies in a cell the costmap blocks: lethal (Costmap::kLethalValue), inflated (kInflatedValue) closer than
// keep_clearance to an obstacle or mover_clearance to one of the `moving` marks (not within `escape` of the
// robot before the path first reaches a free cell), or unknown. Sampled every half cell, and at the route's end.
Blockage findBlockage(const OccupancyGrid& costmap, const Point2D& robot, const std::vector<Point2D>& route,
                      const BlockageCheck& check, const std::vector<Point2D>& moving = {});

// No obstacle cell (Costmap::kLethalValue), unknown cell or edge of the map within `radius` of `at` (to the
// nearest point of each cell): where a manoeuvre of the robot may end.
bool discFree(const OccupancyGrid& costmap, const Point2D& at, double radius);

// The centre of the marks within `radius` of `around`; none when no mark is.
std::optional<Point2D> centreOfMarksWithin(const std::vector<Point2D>& marks, const Point2D& around, double radius);

struct MoverCheck {
  double mover_radius = 0.5;    // m: a moving mark this close to the blockage, or to the path, is a mover's
  // m: a mover's mark this close in front of the robot, by the path, is waited for. 0: off (the default): a mover
  // walking into the robot is waited for from MoverTrack::approaching, one on the path from the path check, and
  // the collision monitor stops short of one in front; yielding to every mover by the path cost time and saved
  // no contact in the movers bench.
  double yield_distance = 0.0;
  double next_to = 0.455;       // m from the robot's centre: a mover that ran into it
};

// Where the moving marks (/costmap/moving) stand against the robot, the blockage and the rest of the route.
struct MovingMarks {
  bool at_blockage = false;    // one within mover_radius of the blockage
  bool close_ahead = false;    // one in front of the robot (not behind), within yield_distance, by the path
  Point2D nearest_ahead;       // the nearest of those
  bool next_to_robot = false;  // some within next_to of the robot
  Point2D next_to_at;          // their centre
};
MovingMarks findMovingMarks(const std::vector<Point2D>& marks, const Pose2D& robot, const std::vector<Point2D>& route,
                            const Blockage& blockage, const MoverCheck& movers);

}  // namespace tb3_fsr
