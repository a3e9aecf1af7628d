#include "tb3_fsr/navigation/mover_track.h"

#include <algorithm>
#include <cmath>

#include "tb3_fsr/navigation/path_blockage.h"

namespace tb3_fsr {

namespace {

// The velocity over a track's samples (oldest first), from half a window of them at least (so that one
// period's jitter is no walk); none from fewer.
std::optional<Point2D> velocityOf(const std::deque<std::pair<double, Point2D>>& track, double window) {
  if (track.size() < 2) return std::nullopt;
  const auto& [t0, p0] = track.front();
  const auto& [t1, p1] = track.back();
  const double dt = t1 - t0;
  if (dt < 0.5 * window) return std::nullopt;
  return Point2D{(p1.x - p0.x) / dt, (p1.y - p0.y) / dt};
}

}  // namespace

void MoverTrack::reset() {
  history_.clear();
  robot_.clear();
  walking_time_ = -1e18;
}

void MoverTrack::update(double time, const std::vector<Point2D>& marks, const Point2D& robot) {
  const Point2D* nearest = nullptr;
  double best = params_.radius;
  for (const Point2D& m : marks) {
    const double d = distance(m, robot);
    if (d <= best) best = d, nearest = &m;
  }
  while (!history_.empty() && time - history_.front().first > params_.window) history_.pop_front();
  robot_.emplace_back(time, robot);
  while (time - robot_.front().first > params_.window) robot_.pop_front();
  if (!nearest) return;
  // The visible side of one mover: the marks round the nearest one, their centre its estimate.
  const Point2D centre = *centreOfMarksWithin(marks, *nearest, params_.cluster);
  if (!history_.empty() && distance(history_.back().second, centre) > params_.max_jump) history_.clear();
  history_.emplace_back(time, centre);
  const std::optional<Point2D> v = velocityOf(history_, params_.window);
  const double speed = v ? std::hypot(v->x, v->y) : 0.0;
  if (v && speed > 0.0 && speed >= params_.min_speed) {
    walking_ = {v->x / speed, v->y / speed};
    walking_time_ = time;
  }
}

std::optional<Point2D> MoverTrack::walking(double time) const {
  if (time - walking_time_ > params_.memory) return std::nullopt;
  return walking_;
}

std::optional<Point2D> MoverTrack::walkingVelocity(double time) const {
  if (history_.empty() || time - history_.back().first > params_.fresh) return std::nullopt;
  const std::optional<Point2D> v = velocityOf(history_, params_.window);
  if (!v || std::hypot(v->x, v->y) < params_.min_speed) return std::nullopt;  // standing
  return v;
}

bool MoverTrack::walksNow(double time) const { return walkingVelocity(time).has_value(); }

std::optional<Point2D> MoverTrack::approaching(double time) const {
  const std::optional<Point2D> mover = walkingVelocity(time);
  if (!mover) return std::nullopt;
  const Point2D robot_velocity = velocityOf(robot_, params_.window).value_or(Point2D{});
  // The mover relative to the robot, now and how it moves: its closest approach within the horizon.
  const Point2D at = history_.back().second, robot = robot_.back().second;
  const Point2D r{at.x - robot.x, at.y - robot.y};
  const Point2D v{mover->x - robot_velocity.x, mover->y - robot_velocity.y};
  const double closing = -(r.x * v.x + r.y * v.y);
  if (closing <= 0.0) return std::nullopt;  // they draw apart
  const double vv = v.x * v.x + v.y * v.y;
  const double t = std::min(params_.horizon, closing / vv);
  if (std::hypot(r.x + t * v.x, r.y + t * v.y) > params_.reach) return std::nullopt;
  return at;
}

}  // namespace tb3_fsr
