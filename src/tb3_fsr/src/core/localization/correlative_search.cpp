#include "tb3_fsr/localization/correlative_search.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tb3_fsr {

SearchResult correlativeSearch(const DistanceField& field, const std::vector<Point2D>& points,
                               const Pose2D& centre, const SearchWindow& window, double truncation) {
  if (field.empty()) throw std::invalid_argument("correlative search: no map");
  if (!(window.linear >= 0.0) || !(window.angular >= 0.0) || !std::isfinite(window.linear) ||
      !std::isfinite(window.angular))
    throw std::invalid_argument("correlative search: the window must be finite and >= 0");
  if (!(window.step > 0.0) || !std::isfinite(window.step))
    throw std::invalid_argument("correlative search: the step must be positive");
  if (!(truncation > 0.0) || !std::isfinite(truncation))
    throw std::invalid_argument("correlative search: truncation must be positive");
  if (!isFinite(centre)) throw std::invalid_argument("correlative search: the centre must be finite");

  SearchResult best;
  best.pose = centre;
  if (points.empty()) return best;
  // Steps: `step` (at least a cell) in translation; in heading, the angle that moves the farthest return as far.
  const double step = std::max(window.step, field.resolution());
  double reach = step;
  for (const Point2D& p : points) reach = std::max(reach, std::hypot(p.x, p.y));
  const double angular_step = step / reach;
  const int n_lin = static_cast<int>(std::ceil(window.linear / step));
  const int n_ang = static_cast<int>(std::ceil(window.angular / angular_step));
  const double inv_t2 = 1.0 / (truncation * truncation);

  std::vector<Point2D> rotated(points.size());
  double best_score = -1.0;
  for (int ia = -n_ang; ia <= n_ang; ++ia) {
    const double theta = centre.theta + ia * angular_step;
    const double c = std::cos(theta), s = std::sin(theta);
    for (size_t i = 0; i < points.size(); ++i)
      rotated[i] = {centre.x + c * points[i].x - s * points[i].y, centre.y + s * points[i].x + c * points[i].y};
    for (int iy = -n_lin; iy <= n_lin; ++iy) {
      for (int ix = -n_lin; ix <= n_lin; ++ix) {
        const double dx = ix * step, dy = iy * step;
        double score = 0.0;
        for (const Point2D& q : rotated) {
          const double d = field.nearest(q.x + dx, q.y + dy);
          score += std::max(0.0, 1.0 - d * d * inv_t2);
        }
        ++best.candidates;
        if (score > best_score) {
          best_score = score;
          best.pose = {centre.x + dx, centre.y + dy, normalizeAngle(theta)};
        }
      }
    }
  }
  best.score = best_score / static_cast<double>(points.size());
  return best;
}

}  // namespace tb3_fsr
