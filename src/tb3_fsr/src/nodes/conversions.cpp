#include "tb3_fsr/ros/conversions.h"

#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>

namespace tb3_fsr {

double yawOf(const geometry_msgs::Quaternion& q) {
  double roll, pitch, yaw;
  tf2::Matrix3x3(tf2::Quaternion(q.x, q.y, q.z, q.w)).getRPY(roll, pitch, yaw);
  return yaw;
}

geometry_msgs::Quaternion quaternionFromYaw(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw / 2.0);
  q.w = std::cos(yaw / 2.0);
  return q;
}

Pose2D toPose2D(const geometry_msgs::Pose& p) { return {p.position.x, p.position.y, yawOf(p.orientation)}; }

Pose2D toPose2D(const geometry_msgs::Transform& t) {
  return {t.translation.x, t.translation.y, yawOf(t.rotation)};
}

geometry_msgs::Pose toPoseMsg(const Pose2D& p) {
  geometry_msgs::Pose msg;
  msg.position.x = p.x;
  msg.position.y = p.y;
  msg.orientation = quaternionFromYaw(p.theta);
  return msg;
}

geometry_msgs::Pose2D toPose2DMsg(const Pose2D& p) {
  geometry_msgs::Pose2D msg;
  msg.x = p.x;
  msg.y = p.y;
  msg.theta = p.theta;
  return msg;
}

geometry_msgs::Point toPointMsg(const Point2D& p) {
  geometry_msgs::Point msg;
  msg.x = p.x;
  msg.y = p.y;
  return msg;
}

OccupancyGrid fromMsg(const nav_msgs::OccupancyGrid& msg) {
  OccupancyGrid grid;
  grid.width = static_cast<int>(msg.info.width);
  grid.height = static_cast<int>(msg.info.height);
  grid.resolution = msg.info.resolution;
  grid.origin = toPose2D(msg.info.origin);
  grid.data = msg.data;
  return grid;
}

nav_msgs::OccupancyGrid toMsg(const OccupancyGrid& grid) {
  nav_msgs::OccupancyGrid msg;
  msg.info.width = grid.width;
  msg.info.height = grid.height;
  msg.info.resolution = static_cast<float>(grid.resolution);
  msg.info.origin = toPoseMsg(grid.origin);
  msg.data = grid.data;
  return msg;
}

}  // namespace tb3_fsr
