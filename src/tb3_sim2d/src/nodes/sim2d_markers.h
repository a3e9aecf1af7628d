// The simulator's RViz markers (there is no URDF to draw the robot): the footprint on /sim/footprint and a
// primitive world's shapes on /sim/world. The caller stamps them.
#pragma once

#include <string>

#include <visualization_msgs/Marker.h>

#include "tb3_sim2d/primitive_world.h"

namespace tb3_sim2d {

// Namespace "footprint", in `frame` (the robot's base frame, frame-locked): the disc of `radius` and a radius
// towards the heading; red while in collision.
visualization_msgs::Marker footprintMarker(const std::string& frame, double radius, bool in_collision);

// Namespace "world", in `frame` (map): every outline of the world as line segments.
visualization_msgs::Marker worldMarker(const std::string& frame, const PrimitiveWorld& world);

}  // namespace tb3_sim2d
