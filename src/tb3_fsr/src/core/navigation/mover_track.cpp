#include "tb3_fsr/navigation/mover_track.h"

#include "tb3_fsr/navigation/path_blockage.h"

namespace tb3_fsr {

void MoverTrack::reset() {
  history_.clear();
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
  if (!nearest) return;
  // The visible side of one mover: the marks round the nearest one, their centre its estimate.
  const Point2D centre = *centreOfMarksWithin(marks, *nearest, params_.cluster);
  if (!history_.empty() && distance(history_.back().second, centre) > params_.max_jump) history_.clear();
  history_.emplace_back(time, centre);
  const auto& [t0, p0] = history_.front();
  const double dt = time - t0, moved = distance(p0, centre);
  // Half a window at least, so that one period's jitter is no walk.
  if (dt >= 0.5 * params_.window && moved >= params_.min_speed * dt) {
    walking_ = {(centre.x - p0.x) / moved, (centre.y - p0.y) / moved};
    walking_time_ = time;
  }
}

std::optional<Point2D> MoverTrack::walking(double time) const {
  if (time - walking_time_ > params_.memory) return std::nullopt;
  return walking_;
}

}  // namespace tb3_fsr
