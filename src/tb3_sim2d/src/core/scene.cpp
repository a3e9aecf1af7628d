#include "tb3_sim2d/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tb3_sim2d/geometry.h"

namespace tb3_sim2d {

Scene::Scene(std::shared_ptr<const World> static_world, const std::vector<Mover>& movers)
    : static_world_(std::move(static_world)), movers_(movers) {
  if (!static_world_) throw std::invalid_argument("scene: no world");
}

std::vector<int> Scene::moversTouching(const Point2D& centre, double radius) const {
  std::vector<int> out;
  for (std::size_t i = 0; i < movers_.size(); ++i)
    if (tb3_fsr::distance(movers_[i].position(), centre) < movers_[i].config().radius + radius)
      out.push_back(static_cast<int>(i));
  return out;
}

double Scene::moverRay(const Point2D& origin, double dx, double dy, double max_range) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Mover& m : movers_) best = std::min(best, rayCircle(origin, dx, dy, m.position(), m.config().radius));
  return best <= max_range ? best : std::numeric_limits<double>::infinity();
}

double Scene::castRay(const Point2D& origin, double angle, double max_range) const {
  const double wall = static_world_->castRay(origin, angle, max_range);
  return std::min(wall, moverRay(origin, std::cos(angle), std::sin(angle), max_range));
}

std::vector<double> Scene::castRays(const Point2D& origin, double first_angle, double increment, int count,
                                    double max_range) const {
  std::vector<double> ranges = static_world_->castRays(origin, first_angle, increment, count, max_range);
  if (movers_.empty()) return ranges;
  for (int i = 0; i < count; ++i) {
    const double a = first_angle + i * increment;
    ranges[i] = std::min(ranges[i], moverRay(origin, std::cos(a), std::sin(a), max_range));
  }
  return ranges;
}

bool Scene::discCollides(const Point2D& centre, double radius) const {
  return static_world_->discCollides(centre, radius) || !moversTouching(centre, radius).empty();
}

Bounds Scene::bounds() const { return static_world_->bounds(); }  // the movers walk inside the building

}  // namespace tb3_sim2d
