// The tracking controller's references (issue 15): clothoids, corner blends through the vertices, the speed
// profile and the continuous reference of point B: position, heading, curvature and velocity continuous,
// velocity the derivative of position, the axle's v and omega within the speed, wheel and turn-rate limits and
// their changes within the acceleration limits, no stop between the start and the goal, blends within the
// clearance check; the seed's polyline reference; trapezoidal profiles (turns on the spot).
#include <gtest/gtest.h>

#include <cmath>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/control/blended_route.h"
#include "tb3_fsr/control/continuous_trajectory.h"
#include "tb3_fsr/control/polyline_trajectory.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/tools/stop_counter.h"

using namespace tb3_fsr;

namespace {

constexpr double kHalfTrack = 0.08;  // m, half the Burger's wheel separation

std::vector<Pose2D> targetsOf(const std::vector<Point2D>& v, double goal_yaw) {
  std::vector<Pose2D> out;
  for (std::size_t i = 1; i < v.size(); ++i)
    out.push_back({v[i].x, v[i].y, i + 1 == v.size() ? goal_yaw : std::atan2(v[i].y - v[i - 1].y, v[i].x - v[i - 1].x)});
  return out;
}

// A store-like route: corners of 39, -39, 90 and 101 degrees, segments 1 to 1.5 m.
const std::vector<Point2D> kRoute{{0.0, 0.0}, {1.5, 0.0}, {2.5, 1.2}, {4.0, 1.2}, {4.0, 0.2}, {3.0, -0.3}};

// What an axle that tracks the reference exactly does, sampled every dt: v and omega from the desired pose.
struct AxleMotion {
  std::vector<double> t, v, omega;
};

AxleMotion axleMotion(const OutputTrajectory& traj, double dt) {
  AxleMotion m;
  TrajectorySample prev = traj.sample(0.0);
  for (double t = dt; t <= traj.duration() + dt; t += dt) {
    const TrajectorySample s = traj.sample(t);
    const double dx = s.axle.x - prev.axle.x, dy = s.axle.y - prev.axle.y;
    const double forward = dx * std::cos(0.5 * (s.axle.theta + prev.axle.theta)) +
                           dy * std::sin(0.5 * (s.axle.theta + prev.axle.theta));
    m.t.push_back(t - 0.5 * dt);
    m.v.push_back(forward / dt);
    m.omega.push_back(angleDiff(s.axle.theta, prev.axle.theta) / dt);
    prev = s;
  }
  return m;
}

// Stops of an axle driving the reference exactly (stop_counter.h).
int stops(const AxleMotion& m) {
  StopCounter counter;
  for (std::size_t i = 0; i < m.v.size(); ++i) counter.update(m.t[i], m.v[i]);
  return counter.finish(m.t.back());
}

}  // namespace

TEST(TrapezoidalProfile, TrapezoidAndTriangle) {
  const TrapezoidalProfile p(1.0, 0.2, 0.5);  // ramps 0.4 s over 0.04 m each, cruise 0.92 m / 0.2 m/s
  EXPECT_NEAR(p.duration(), 0.4 + 4.6 + 0.4, 1e-12);
  EXPECT_NEAR(p.position(p.duration()), 1.0, 1e-12);
  EXPECT_NEAR(p.position(0.4), 0.04, 1e-12);
  EXPECT_NEAR(p.speed(2.0), 0.2, 1e-12);
  EXPECT_EQ(p.speed(0.0), 0.0);
  EXPECT_EQ(p.speed(p.duration()), 0.0);
  const TrapezoidalProfile tri(0.02, 0.2, 0.5);  // too short to cruise: peak sqrt(d a) = 0.1 m/s
  EXPECT_NEAR(tri.duration(), 2.0 * 0.1 / 0.5, 1e-12);
  EXPECT_NEAR(tri.position(tri.duration() / 2), 0.01, 1e-12);
  for (const TrapezoidalProfile* q : {&p, &tri}) {
    for (double t = 0.001; t < q->duration(); t += 0.0137) {
      const double h = 1e-6;
      EXPECT_NEAR((q->position(t + h) - q->position(t - h)) / (2 * h), q->speed(t), 1e-5) << t;
    }
  }
  EXPECT_EQ(TrapezoidalProfile(0.0, 0.2, 0.5).duration(), 0.0);
}

TEST(ClothoidPath, PiecesJoinWithContinuousHeadingAndCurvature) {
  // A circle of radius 0.5 closes on itself; a clothoid's heading is the integral of its curvature.
  const PathPoint circle = clothoidPoint({{1.0, 2.0}, 0.3, 2.0}, 0.0, M_PI);
  EXPECT_NEAR(circle.position.x, 1.0, 1e-12);
  EXPECT_NEAR(circle.position.y, 2.0, 1e-12);
  ClothoidPath path({{0.0, 0.0}, 0.0, 0.0});
  path.addLine(1.0, 0);
  path.addClothoid(0.4, 3.0, 1);
  path.addClothoid(0.4, 0.0, 1);
  path.addLine(0.5, 2);
  EXPECT_NEAR(path.length(), 2.3, 1e-12);
  EXPECT_NEAR(path.end().heading, 0.5 * 0.4 * 3.0 * 2, 1e-12);
  EXPECT_EQ(path.targetAt(0.5), 0u);
  EXPECT_EQ(path.targetAt(2.0), 2u);
  // Position is the integral of the heading's direction: compare with a fine midpoint sum.
  double x = 0.0, y = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double h = path.at((i + 0.5) * path.length() / n).heading;
    x += std::cos(h) * path.length() / n;
    y += std::sin(h) * path.length() / n;
  }
  EXPECT_NEAR(path.end().position.x, x, 1e-8);
  EXPECT_NEAR(path.end().position.y, y, 1e-8);
  for (double s : path.breaks()) {
    const PathPoint a = path.at(s - 1e-9), b = path.at(s + 1e-9);
    EXPECT_LE(distance(a.position, b.position), 3e-9) << s;
    EXPECT_NEAR(a.heading, b.heading, 1e-8) << s;
    EXPECT_NEAR(a.curvature, b.curvature, 1e-7) << s;
  }
}

TEST(BlendedRoute, CornersBlendTangentToBothSegmentsWithinTheDeviation) {
  std::vector<Point2D> route = kRoute;
  const BlendParams params;
  const BlendedRoute r = blendRoute(route, params);
  ASSERT_EQ(r.sections.size(), 1u);
  EXPECT_EQ(r.blended, 4u);
  EXPECT_EQ(r.cusps, 0u);
  const ClothoidPath& path = r.sections.front();
  EXPECT_NEAR(path.start().position.x, 0.0, 1e-12);
  EXPECT_LE(distance(path.end().position, route.back()), 1e-9);
  EXPECT_NEAR(path.end().heading, std::atan2(-0.5, -1.0), 1e-9);
  EXPECT_EQ(path.end().curvature, 0.0);
  double max_deviation = 0.0;
  for (double s = 0.0; s <= path.length(); s += 0.002)
    max_deviation = std::max(max_deviation, distanceToPolyline(path.at(s).position, route));
  EXPECT_LE(max_deviation, params.max_deviation + 1e-9);
  EXPECT_GT(max_deviation, 0.5 * params.max_deviation);  // the corners are blended, not driven sharp
  // The heading is the integral of the curvature (no jump at any break), the curvature changes at most at
  // the pieces' sharpness (no jump either).
  const double ds = 0.001;
  PathPoint prev = path.at(0.0);
  for (double s = ds; s <= path.length(); s += ds) {
    const PathPoint p = path.at(s);
    // (the trapezoidal rule is exact for a linear curvature; across a break its error is below ds^2 sigma / 8)
    const double sigma = std::max(std::abs(path.sharpness(s)), std::abs(path.sharpness(s - ds)));
    EXPECT_NEAR(angleDiff(p.heading, prev.heading), 0.5 * ds * (p.curvature + prev.curvature),
                1e-9 + 0.25 * ds * ds * sigma) << s;
    EXPECT_LE(std::abs(p.curvature - prev.curvature), ds * sigma + 1e-9) << s;
    prev = p;
  }
}

TEST(BlendedRoute, SharpCornersAndFailedChecksAreCusps) {
  // 175 degrees: beyond max_turn, a stop and a turn on the spot.
  const BlendedRoute hairpin = blendRoute({{0.0, 0.0}, {2.0, 0.0}, {0.0, 0.15}}, BlendParams{});
  EXPECT_EQ(hairpin.sections.size(), 2u);
  EXPECT_EQ(hairpin.cusps, 1u);
  EXPECT_NEAR(hairpin.sections[1].start().position.x, 2.0, 1e-12);
  // A check that refuses every blend: every corner a cusp, the lines still drawn.
  const BlendedRoute refused = blendRoute(kRoute, BlendParams{}, [](const Point2D&, const Point2D&) { return false; });
  EXPECT_EQ(refused.cusps, 4u);
  EXPECT_EQ(refused.sections.size(), 5u);
  // Duplicate vertices are dropped; a straight-through vertex needs no blend.
  const BlendedRoute straight = blendRoute({{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}}, BlendParams{});
  ASSERT_EQ(straight.sections.size(), 1u);
  EXPECT_EQ(straight.blended + straight.cusps, 0u);
  EXPECT_NEAR(straight.sections[0].length(), 2.0, 1e-12);
  EXPECT_EQ(straight.sections[0].targetAt(1.5), 2u);  // the third target (the duplicate's last index)
  EXPECT_TRUE(blendRoute({{1.0, 1.0}}, BlendParams{}).sections.empty());
  BlendParams bad;
  bad.max_turn = M_PI;
  EXPECT_NE(validate(bad), "");
  EXPECT_EQ(validate(BlendParams{}), "");
}

TEST(BlendedRoute, BlendsStayInTheCostmapsFreeCells) {
  // A left turn at (2, 2) with an obstacle cell inside the corner, 0.24 m from both segments (free: the
  // inflation is 0.2 m). A blend that may pass 0.25 m inside the vertex reaches the inflation; checked
  // against the costmap it shrinks until every cell it touches is free.
  OccupancyGrid grid(200, 200, 0.02, {0.0, 0.0, 0.0}, OccupancyGrid::kFree);
  grid.at(grid.worldToCell(2.0 - 0.24, 2.0 + 0.24)) = OccupancyGrid::kOccupied;
  const Costmap costmap(grid, CostmapParams{});
  const std::vector<Point2D> route{{0.5, 2.0}, {2.0, 2.0}, {2.0, 3.5}};
  for (std::size_t i = 0; i + 1 < route.size(); ++i) ASSERT_TRUE(costmap.isSegmentFree(route[i], route[i + 1]));
  BlendParams params;
  params.max_deviation = 0.25;
  auto leaves = [&](const ClothoidPath& path) {
    for (double s = 0.0; s <= path.length(); s += 0.002)
      if (!costmap.isFree(path.at(s).position)) return true;
    return false;
  };
  const BlendedRoute unchecked = blendRoute(route, params);
  ASSERT_EQ(unchecked.blended, 1u);
  EXPECT_TRUE(leaves(unchecked.sections[0]));
  const BlendedRoute checked =
      blendRoute(route, params, [&](const Point2D& a, const Point2D& b) { return costmap.isSegmentFree(a, b); });
  ASSERT_EQ(checked.sections.size(), 1u);
  EXPECT_EQ(checked.blended, 1u);
  EXPECT_FALSE(leaves(checked.sections[0]));
  EXPECT_GT(checked.sections[0].length(), unchecked.sections[0].length());  // a smaller cut: a longer path
}

TEST(ContinuousTrajectory, ContinuousWithinTheLimitsAndNeverStops) {
  const double b = 0.08, dt = 0.002;
  const TrajectoryLimits limits;
  const Pose2D start{0.0, 0.0, 0.4};  // the start turn: 0.4 rad on the spot
  const ContinuousTrajectory traj(start, targetsOf(kRoute, -2.0), b, limits, kHalfTrack, BlendParams{});
  EXPECT_EQ(traj.pieceCount(), 2u);  // the turn, then one section through every vertex
  const TrajectorySample first = traj.sample(0.0);
  EXPECT_NEAR(first.position.x, b * std::cos(0.4), 1e-12);
  EXPECT_NEAR(first.position.y, b * std::sin(0.4), 1e-12);
  const TrajectorySample last = traj.sample(traj.duration());
  EXPECT_LE(distance(position(last.axle), kRoute.back()), 1e-9);
  EXPECT_NEAR(last.axle.theta, std::atan2(-0.5, -1.0), 1e-9);  // the goal yaw is the final approach's
  EXPECT_EQ(last.velocity.x, 0.0);
  EXPECT_EQ(traj.targetAt(0.0), 0u);
  EXPECT_EQ(traj.targetAt(traj.duration()), kRoute.size() - 2);

  TrajectorySample prev = first;
  for (double t = dt; t <= traj.duration(); t += dt) {
    const TrajectorySample s = traj.sample(t);
    // y_d and y_d_dot continuous, y_d_dot the derivative of y_d; B b ahead of the desired axle pose.
    EXPECT_LE(distance(prev.position, s.position), 0.23 * dt) << t;
    EXPECT_LE(distance(prev.velocity, s.velocity), 5.0 * dt) << t;  // B's acceleration within 5 m/s^2
    const TrajectorySample ahead = traj.sample(t + 1e-6), behind = traj.sample(t - 1e-6);
    EXPECT_NEAR((ahead.position.x - behind.position.x) / 2e-6, s.velocity.x, 1e-4) << t;
    EXPECT_NEAR((ahead.position.y - behind.position.y) / 2e-6, s.velocity.y, 1e-4) << t;
    EXPECT_NEAR(s.position.x, s.axle.x + b * std::cos(s.axle.theta), 1e-9);
    EXPECT_NEAR(s.position.y, s.axle.y + b * std::sin(s.axle.theta), 1e-9);
    prev = s;
  }
  // The axle's commands within the reference's limits, their changes within its accelerations.
  const AxleMotion m = axleMotion(traj, dt);
  const double tol = 1e-3;
  for (std::size_t i = 0; i < m.v.size(); ++i) {
    EXPECT_LE(std::abs(m.v[i]), limits.max_speed + tol) << m.t[i];
    EXPECT_LE(std::abs(m.omega[i]), limits.max_turn_rate + tol) << m.t[i];
    EXPECT_LE(std::abs(m.v[i]) + kHalfTrack * std::abs(m.omega[i]), limits.max_wheel_rim + tol) << m.t[i];
    EXPECT_GE(m.v[i], -tol) << m.t[i];  // forward only
    if (i == 0) continue;
    EXPECT_LE(std::abs(m.v[i] - m.v[i - 1]) / dt, limits.max_acceleration * 1.05 + 0.05) << m.t[i];
    EXPECT_LE(std::abs(m.omega[i] - m.omega[i - 1]) / dt, limits.max_turn_acceleration * 1.05 + 0.05) << m.t[i];
  }
  EXPECT_EQ(stops(m), 0);
  // Faster than rest-to-rest: the 6.8 m route at about 0.2 m/s, far below a stop at each of the four vertices.
  EXPECT_LT(traj.duration(), 6.8 / 0.2 + 3.0);
}

TEST(ContinuousTrajectory, CuspsStopAndTurnOnTheSpot) {
  const ContinuousTrajectory traj({0.0, 0.0, 0.0}, targetsOf({{0.0, 0.0}, {2.0, 0.0}, {0.0, 0.15}}, 0.0), 0.08,
                                  TrajectoryLimits{}, kHalfTrack, BlendParams{});
  EXPECT_EQ(traj.pieceCount(), 3u);  // line, turn at the cusp, line
  const AxleMotion m = axleMotion(traj, 0.002);
  EXPECT_EQ(stops(m), 1);
}

TEST(ContinuousTrajectory, DegenerateRoutes) {
  // A one-pose plan at the robot's position: nothing to drive, B stays put (the final approach turns).
  const ContinuousTrajectory none({1.0, 1.0, 0.0}, {{1.0, 1.0, M_PI / 2}}, 0.08, TrajectoryLimits{}, kHalfTrack,
                                  BlendParams{});
  EXPECT_EQ(none.duration(), 0.0);
  EXPECT_EQ(none.pieceCount(), 0u);
  EXPECT_NEAR(none.sample(3.0).position.x, 1.08, 1e-12);
  // A very short hop still starts and ends at rest.
  const ContinuousTrajectory hop({0.0, 0.0, 0.0}, {{0.01, 0.0, 0.0}}, 0.08, TrajectoryLimits{}, kHalfTrack,
                                 BlendParams{});
  EXPECT_NEAR(hop.sample(hop.duration()).axle.x, 0.01, 1e-12);
  EXPECT_EQ(hop.sample(hop.duration()).velocity.x, 0.0);
  EXPECT_FALSE(validate(TrajectoryLimits{0.2, 0.22, 0.0, 2.5, 3.0}).empty());
  EXPECT_TRUE(validate(TrajectoryLimits{}).empty());
}

TEST(PolylineTrajectory, TheSeedsConstantSpeedAlongTheVertices) {
  const std::vector<Point2D> v{{0.0, 0.0}, {1.5, 0.0}, {1.5, 0.9}};
  const PolylineTrajectory traj({0.0, 0.0, 0.0}, targetsOf(v, 0.0), 0.15);
  EXPECT_NEAR(traj.duration(), 2.4 / 0.15, 1e-12);
  for (double t = 0.0; t < traj.duration(); t += 0.05) {
    const TrajectorySample s = traj.sample(t);
    EXPECT_NEAR(std::hypot(s.velocity.x, s.velocity.y), 0.15, 1e-12);
    EXPECT_LE(distanceToPolyline(s.position, v), 1e-12);
    EXPECT_NEAR(s.axle.x, s.position.x, 0.0);  // the desired position is y_d itself
  }
  const TrajectorySample end = traj.sample(traj.duration() + 5.0);
  EXPECT_NEAR(end.position.y, 0.9, 1e-12);
  EXPECT_EQ(end.velocity.y, 0.0);
  EXPECT_EQ(traj.targetAt(1.0), 0u);
  EXPECT_EQ(traj.targetAt(12.0), 1u);
}
