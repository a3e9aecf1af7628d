// Several static worlds as one: a bitmap floor plan with boxes drawn on top, a world file extending another.
#pragma once

#include <memory>
#include <vector>

#include "tb3_sim2d/world.h"

namespace tb3_sim2d {

class UnionWorld : public World {
 public:
  // Throws std::invalid_argument for an empty list or a null part.
  explicit UnionWorld(std::vector<std::shared_ptr<const World>> parts);

  const std::vector<std::shared_ptr<const World>>& parts() const { return parts_; }

  double castRay(const Point2D& origin, double angle, double max_range) const override;
  std::vector<double> castRays(const Point2D& origin, double first_angle, double increment, int count,
                               double max_range) const override;
  bool discCollides(const Point2D& centre, double radius) const override;
  Bounds bounds() const override;

 private:
  std::vector<std::shared_ptr<const World>> parts_;
};

}  // namespace tb3_sim2d
