#include "sim2d_markers.h"

#include <cmath>

namespace tb3_sim2d {

namespace {

visualization_msgs::Marker lineList(const std::string& ns, const std::string& frame, double width) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.ns = ns;
  m.type = visualization_msgs::Marker::LINE_LIST;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = width;
  m.color.a = 1.0;
  return m;
}

geometry_msgs::Point point(double x, double y) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  return p;
}

}  // namespace

visualization_msgs::Marker footprintMarker(const std::string& frame, double radius, bool in_collision) {
  visualization_msgs::Marker m = lineList("footprint", frame, 0.01);
  m.frame_locked = true;
  m.color.r = in_collision ? 1.0 : 0.1;
  m.color.g = in_collision ? 0.1 : 0.6;
  m.color.b = 0.9;
  const int n = 36;
  for (int i = 0; i < n; ++i) {
    for (int k : {i, i + 1})
      m.points.push_back(point(radius * std::cos(2.0 * M_PI * k / n), radius * std::sin(2.0 * M_PI * k / n)));
  }
  m.points.push_back(point(0.0, 0.0));
  m.points.push_back(point(radius, 0.0));
  return m;
}

visualization_msgs::Marker worldMarker(const std::string& frame, const PrimitiveWorld& world) {
  visualization_msgs::Marker m = lineList("world", frame, 0.02);
  m.color.r = m.color.g = m.color.b = 0.2;
  for (const auto& outline : world.outlines()) {
    const std::size_t n = outline.size();
    for (std::size_t i = 0; i < (n == 2 ? 1 : n); ++i) {
      for (const auto& p : {outline[i], outline[(i + 1) % n]}) m.points.push_back(point(p.x, p.y));
    }
  }
  return m;
}

}  // namespace tb3_sim2d
