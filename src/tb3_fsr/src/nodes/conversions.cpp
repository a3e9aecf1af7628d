#include "tb3_fsr/ros/conversions.h"

#include <cmath>
#include <sstream>
#include <utility>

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

std::string quaternionError(const geometry_msgs::Quaternion& q) {
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (norm >= kMinQuaternionNorm && norm <= kMaxQuaternionNorm) return "";  // false for NaN
  std::ostringstream why;
  why.precision(6);
  why << "orientation quaternion (x " << q.x << ", y " << q.y << ", z " << q.z << ", w " << q.w << ") has norm "
      << norm << ", not in [" << kMinQuaternionNorm << ", " << kMaxQuaternionNorm << "]";
  return why.str();
}

std::string poseFromMsg(const geometry_msgs::Pose& msg, Pose2D& pose) {
  if (!std::isfinite(msg.position.x) || !std::isfinite(msg.position.y)) {
    std::ostringstream why;
    why << "position (" << msg.position.x << ", " << msg.position.y << ") is not finite";
    return why.str();
  }
  if (std::string why = quaternionError(msg.orientation); !why.empty()) return why;
  // yawOf normalises through tf2 (its rotation matrix divides by the squared norm).
  pose = {msg.position.x, msg.position.y, yawOf(msg.orientation)};
  return "";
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

std::string gridFromMsg(const nav_msgs::OccupancyGrid& msg, std::size_t max_cells, OccupancyGrid& grid) {
  // The cap first: width and height become ints only below it.
  if (std::string why = cellCountError(msg.info.width, msg.info.height, max_cells); !why.empty()) return why;
  Pose2D origin;
  if (std::string why = poseFromMsg(msg.info.origin, origin); !why.empty()) return "origin: " + why;
  OccupancyGrid g;
  g.width = static_cast<int>(msg.info.width);
  g.height = static_cast<int>(msg.info.height);
  g.resolution = msg.info.resolution;
  g.origin = origin;
  g.data = msg.data;
  if (std::string why = gridError(g, max_cells); !why.empty()) return why;
  grid = std::move(g);
  return "";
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
