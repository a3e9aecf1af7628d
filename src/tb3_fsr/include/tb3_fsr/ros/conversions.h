// Conversions between ROS messages and the core's plain types (used by nodes only).
#pragma once

#include <cstddef>
#include <string>

#include <geometry_msgs/Point.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Pose2D.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>

#include "tb3_fsr/common/occupancy_grid.h"
#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

double yawOf(const geometry_msgs::Quaternion& q);
geometry_msgs::Quaternion quaternionFromYaw(double yaw);

// The rule for every orientation a node takes from a message (goals, make_plan start and goal, /initialpose,
// plan poses, map origins): finite, with a norm in [kMinQuaternionNorm, kMaxQuaternionNorm]; such a
// quaternion is normalised. An all-zero or badly scaled one is a sender's bug, not a rotation: refused.
constexpr double kMinQuaternionNorm = 0.9;
constexpr double kMaxQuaternionNorm = 1.1;

// Empty when q passes the rule, else why not (names the quaternion and its norm).
std::string quaternionError(const geometry_msgs::Quaternion& q);

// A planar pose from a message's pose: empty with `pose` set when the position is finite and the
// orientation passes quaternionError; else why not, `pose` untouched.
std::string poseFromMsg(const geometry_msgs::Pose& msg, Pose2D& pose);

// tf's own transforms (normalised by tf2); messages from other nodes go through poseFromMsg.
Pose2D toPose2D(const geometry_msgs::Pose& pose);
Pose2D toPose2D(const geometry_msgs::Transform& transform);
geometry_msgs::Pose toPoseMsg(const Pose2D& pose);
geometry_msgs::Pose2D toPose2DMsg(const Pose2D& pose);
geometry_msgs::Point toPointMsg(const Point2D& point);

// A grid from a map message: empty with `grid` set when gridError accepts it (at most max_cells cells, data
// of width * height values, finite resolution > 0) and its origin passes poseFromMsg; else why not, `grid`
// untouched.
std::string gridFromMsg(const nav_msgs::OccupancyGrid& msg, std::size_t max_cells, OccupancyGrid& grid);
// Fills info and data; the caller sets the header.
nav_msgs::OccupancyGrid toMsg(const OccupancyGrid& grid);

}  // namespace tb3_fsr
