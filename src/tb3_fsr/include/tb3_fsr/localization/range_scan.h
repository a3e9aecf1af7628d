// A laser scan in plain types (sensor_msgs/LaserScan's fields) and its returns as points in the robot's frame.
#pragma once

#include <vector>

#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

struct RangeScan {
  double angle_min = 0.0;        // rad, first beam in the laser frame
  double angle_increment = 0.0;  // rad
  double range_min = 0.0;        // m
  double range_max = 0.0;        // m
  std::vector<float> ranges;     // m; +-inf, NaN and values outside [range_min, range_max) carry no return
};

struct ScanPoints {
  std::vector<Point2D> points;  // returns in the robot frame (base_footprint)
  int beams = 0;                // beams in the scan
  int returns = 0;              // beams with a valid return (before thinning)
};

// The valid returns of `scan`, taken by a laser at `mount` (laser pose in the robot frame), thinned evenly to
// at most max_points (<= 0: all). Throws std::invalid_argument for non-finite or inconsistent scan fields.
ScanPoints scanPoints(const RangeScan& scan, const Pose2D& mount, int max_points = 0);

// Every stride-th point, stride chosen so that at most max_points remain (all when max_points <= 0).
std::vector<Point2D> thinned(const std::vector<Point2D>& points, int max_points);

}  // namespace tb3_fsr
