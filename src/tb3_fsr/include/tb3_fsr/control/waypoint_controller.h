// Posture regulation in waypoint mode (seed sections 3.1 and 4.1.1): regulate to one plan vertex after
// another with the book's law. Every intermediate vertex gets theta_des = the direction of the segment arriving
// at it (what /plan carries), so the robot arrives heading that way; it then turns on the spot towards the
// next vertex (the /plan rule of docs/architecture.md: without the turn the law's curved approach strays tens of
// centimetres from long segments) and regulates to it, moving on when rho < switch_tolerance. The last vertex
// is approached the same way; then the final approach regulates the full goal pose (PathController).
// turn_first false is the seed's code: no turn on the spot, the law alone from one vertex to the next.
#pragma once

#include <vector>

#include "tb3_fsr/control/path_controller.h"

namespace tb3_fsr {

struct WaypointParams {
  // Legs between vertices. k1 = 2 (the final approach's is 1): v = k1 rho cos(gamma) brakes into each vertex
  // along an exponential tail of time constant 1 / k1 (config/posture_regulation.yaml).
  PostureGains gains{2.0, 3.0, 2.0};
  double switch_tolerance = 0.02;   // m, rho at which a vertex counts as reached
  bool turn_first = true;           // turn on the spot towards each vertex before regulating to it
};

std::string validate(const WaypointParams& params);

class WaypointPostureController : public PathController {
 public:
  WaypointPostureController(const PathControllerParams& common, const WaypointParams& params);

 protected:
  void startRoute(const Pose2D& pose, const std::vector<Pose2D>& targets) override;
  RouteStep driveRoute(const Pose2D& pose, double dt) override;

 private:
  WaypointParams params_;
  std::vector<Pose2D> legs_;   // target of each leg: vertex position, yaw of the segment arriving at it
  std::size_t leg_ = 0;
  bool turning_ = true;
};

}  // namespace tb3_fsr
