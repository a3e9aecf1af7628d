// map_server work-alike: `rosrun tb3_fsr map_server FILE.yaml` publishes the map latched on /map and
// /map_metadata and serves static_map (nav_msgs/GetMap). What it publishes is what the loader validated: the
// resolution rounded to /map's float32, at most ~max_map_cells cells (config/caps.yaml).
#include <nav_msgs/GetMap.h>
#include <nav_msgs/MapMetaData.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include "tb3_fsr/common/caps.h"
#include "tb3_fsr/common/map_io.h"
#include "tb3_fsr/ros/conversions.h"
#include "tb3_fsr/ros/params.h"

namespace {
constexpr char kLog[] = "map_server";
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "map_server");
  std::vector<std::string> args;
  ros::removeROSArgs(argc, argv, args);
  if (args.size() != 2) {
    ROS_FATAL_NAMED(kLog, "usage: map_server MAP.yaml");
    return 2;
  }
  // Load before contacting the master, so a bad map fails at once and publishes nothing (the compiled cap
  // here, a lower ~max_map_cells once the parameters can be read).
  nav_msgs::OccupancyGrid map;
  try {
    map = tb3_fsr::toMsg(tb3_fsr::loadMap(args[1], tb3_fsr::caps::kMaxMapCells));
  } catch (const tb3_fsr::MapLoadError& e) {
    ROS_FATAL_NAMED(kLog, "%s", e.what());
    return 1;
  }
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    map.header.frame_id = tb3_fsr::stringParam(pnh, "frame_id", "map");
    const int max_map_cells =
        tb3_fsr::positiveIntParam(pnh, "max_map_cells", static_cast<int>(tb3_fsr::caps::kMaxMapCells));
    if (const std::string why = tb3_fsr::cellCountError(map.info.width, map.info.height, max_map_cells);
        !why.empty()) {
      ROS_FATAL_NAMED(kLog, "%s: %s", args[1].c_str(), why.c_str());
      return 1;
    }
  } catch (const tb3_fsr::ParamError& e) {
    ROS_FATAL_NAMED(kLog, "invalid parameter: %s", e.what());
    return 1;
  }
  map.header.stamp = ros::Time::now();
  map.info.map_load_time = map.header.stamp;

  ros::Publisher map_pub = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  ros::Publisher meta_pub = nh.advertise<nav_msgs::MapMetaData>("map_metadata", 1, true);
  ros::ServiceServer service = nh.advertiseService<nav_msgs::GetMap::Request, nav_msgs::GetMap::Response>(
      "static_map", [&map](nav_msgs::GetMap::Request&, nav_msgs::GetMap::Response& res) {
        res.map = map;
        return true;
      });
  meta_pub.publish(map.info);
  map_pub.publish(map);
  ROS_INFO_NAMED(kLog, "%s: %ux%u cells at %.3f m/cell, origin (%.3f, %.3f)", args[1].c_str(), map.info.width,
                 map.info.height, map.info.resolution, map.info.origin.position.x, map.info.origin.position.y);
  ros::spin();
  return 0;
}
