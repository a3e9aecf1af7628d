// Plans as the controllers read them (docs/architecture.md, the /plan rule): sparse vertices, pose 0 the start, every
// intermediate pose carrying the yaw of the segment arriving at it, the last the goal yaw.
#pragma once

#include <vector>

#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

// The /plan rule: the plan through the route's sparse vertices. Pose 0 is the start with start_yaw, every
// intermediate pose carries the yaw of the segment arriving at it (the robot arrives heading that way and
// turns on the spot towards the next), the last the goal yaw; yaws normalised to (-pi, pi]. Empty for no vertex.
std::vector<Pose2D> planPoses(const std::vector<Point2D>& vertices, double start_yaw, double goal_yaw);

// The poses a controller drives to: every pose but the start (pose 0), or the only pose of a one-pose plan.
std::vector<Pose2D> planTargets(const std::vector<Pose2D>& plan);

// Positions of `start` followed by the targets: the route the wheel-axle centre is meant to follow.
std::vector<Point2D> routeFrom(const Pose2D& start, const std::vector<Pose2D>& targets);

// Sum of the segment lengths (m): of a planned path, a route, any polyline.
double pathLength(const std::vector<Point2D>& path);

// Distance from p to the nearest point of the polyline (to the point itself for a single vertex).
double distanceToPolyline(const Point2D& p, const std::vector<Point2D>& polyline);

// Length along the polyline from its point nearest to p to its end: what is left to drive.
double remainingLength(const Point2D& p, const std::vector<Point2D>& polyline);
// The same, following a robot along the route: the nearest point of segment `segment` (index of its first
// vertex) or the next one only, and `segment` moves on to where that point lies. A route that doubles back on
// itself or passes close to itself later (a tree's dead end, unshortcut) would otherwise snap to that other
// leg, whose length left does not fall as the robot drives on.
double remainingLength(const Point2D& p, const std::vector<Point2D>& polyline, std::size_t& segment);

// The polyline from its point nearest to p to its end (empty for an empty polyline).
std::vector<Point2D> remainingPolyline(const Point2D& p, const std::vector<Point2D>& polyline);

// Segments shorter than this have no direction: no turn is made or counted for them.
constexpr double kMinSegmentLength = 1e-6;

}  // namespace tb3_fsr
