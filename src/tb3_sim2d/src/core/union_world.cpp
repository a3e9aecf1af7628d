#include "tb3_sim2d/union_world.h"

#include <algorithm>
#include <stdexcept>

namespace tb3_sim2d {

UnionWorld::UnionWorld(std::vector<std::shared_ptr<const World>> parts) : parts_(std::move(parts)) {
  if (parts_.empty()) throw std::invalid_argument("union world: no parts");
  for (const auto& p : parts_)
    if (!p) throw std::invalid_argument("union world: null part");
}

double UnionWorld::castRay(const Point2D& origin, double angle, double max_range) const {
  double best = parts_.front()->castRay(origin, angle, max_range);
  for (std::size_t i = 1; i < parts_.size(); ++i) best = std::min(best, parts_[i]->castRay(origin, angle, max_range));
  return best;
}

std::vector<double> UnionWorld::castRays(const Point2D& origin, double first_angle, double increment, int count,
                                         double max_range) const {
  std::vector<double> best = parts_.front()->castRays(origin, first_angle, increment, count, max_range);
  for (std::size_t i = 1; i < parts_.size(); ++i) {
    const std::vector<double> r = parts_[i]->castRays(origin, first_angle, increment, count, max_range);
    for (std::size_t k = 0; k < best.size(); ++k) best[k] = std::min(best[k], r[k]);
  }
  return best;
}

bool UnionWorld::discCollides(const Point2D& centre, double radius) const {
  return std::any_of(parts_.begin(), parts_.end(), [&](const auto& p) { return p->discCollides(centre, radius); });
}

Bounds UnionWorld::bounds() const {
  Bounds b = parts_.front()->bounds();
  for (std::size_t i = 1; i < parts_.size(); ++i) {
    const Bounds p = parts_[i]->bounds();
    b.min = {std::min(b.min.x, p.min.x), std::min(b.min.y, p.min.y)};
    b.max = {std::max(b.max.x, p.max.x), std::max(b.max.y, p.max.y)};
  }
  return b;
}

}  // namespace tb3_sim2d
