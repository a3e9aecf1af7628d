// The world as the robot and the laser meet it at one instant: the static world and the movers where they
// stand now.
#pragma once

#include <memory>
#include <vector>

#include "tb3_sim2d/mover.h"
#include "tb3_sim2d/world.h"

namespace tb3_sim2d {

class Scene : public World {
 public:
  // `movers` must outlive the scene (the simulator owns both); throws std::invalid_argument for a null world.
  Scene(std::shared_ptr<const World> static_world, const std::vector<Mover>& movers);

  const World& staticWorld() const { return *static_world_; }
  // Indices of the movers whose disc overlaps the open disc (centre, radius).
  std::vector<int> moversTouching(const Point2D& centre, double radius) const;

  double castRay(const Point2D& origin, double angle, double max_range) const override;
  std::vector<double> castRays(const Point2D& origin, double first_angle, double increment, int count,
                               double max_range) const override;
  bool discCollides(const Point2D& centre, double radius) const override;
  Bounds bounds() const override;

 private:
  // The first mover hit by the unit ray (dx, dy) within max_range, +inf if none.
  double moverRay(const Point2D& origin, double dx, double dy, double max_range) const;

  std::shared_ptr<const World> static_world_;
  const std::vector<Mover>& movers_;
};

}  // namespace tb3_sim2d
