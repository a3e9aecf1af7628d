// Conversions between ROS messages and the core's plain types (used by nodes only).
#pragma once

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

Pose2D toPose2D(const geometry_msgs::Pose& pose);
Pose2D toPose2D(const geometry_msgs::Transform& transform);
geometry_msgs::Pose toPoseMsg(const Pose2D& pose);
geometry_msgs::Pose2D toPose2DMsg(const Pose2D& pose);
geometry_msgs::Point toPointMsg(const Point2D& point);

OccupancyGrid fromMsg(const nav_msgs::OccupancyGrid& msg);
// Fills info and data; the caller sets the header.
nav_msgs::OccupancyGrid toMsg(const OccupancyGrid& grid);

}  // namespace tb3_fsr
