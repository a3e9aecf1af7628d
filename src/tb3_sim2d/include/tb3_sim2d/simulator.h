// One simulated Burger in a world, stepped at a fixed period: command handling (limits, watchdog,
// rejection of non-finite input), the movers, motion with contact, odometry, the laser schedule, teleport and
// reset. No ROS here: the node translates messages and paces the steps.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tb3_sim2d/laser.h"
#include "tb3_sim2d/mover.h"
#include "tb3_sim2d/odometry.h"
#include "tb3_sim2d/robot.h"
#include "tb3_sim2d/scene.h"
#include "tb3_sim2d/world.h"

namespace tb3_sim2d {

struct SimulatorConfig {
  double step = 0.01;            // s, one integration step (100 Hz)
  double command_timeout = 0.5;  // s without a command -> stop
  double contact_margin = 1e-3;  // m: a disc this close to an obstacle is in contact
  // m: a mover in contact stays in that contact until it is this far from the robot. A mover presses on a
  // robot that moves out of its way and follows it millimetres behind (it walks 6 mm a step, the robot 2 mm):
  // one push, not a new contact, each begun with the robot moving, at every step the gap opens past the margin.
  double mover_release = 0.01;
  RobotConfig robot;
  LaserConfig laser;
  OdometryNoiseConfig odometry;
  uint32_t mover_seed = 1;          // seeds the movers' random start phases
  bool mover_random_phase = false;  // true: each mover starts at a random point of its cycle (seeded)
};

// What the robot touches after a step.
struct Contact {
  bool static_world = false;   // the world's fixed obstacles
  std::vector<int> movers;     // indices of the movers touching it
  bool robot_at_rest = false;  // the footprint stood still (turning on the spot at most) when the contact began:
                               // whatever touches it ran into it
  bool any() const { return static_world || !movers.empty(); }
};

// Empty when valid (laser and odometry included), else what is wrong.
std::string validate(const SimulatorConfig& config);

enum class CommandStatus { kAccepted, kLimited, kRejected };

// The outcome of a teleport: done, or why nothing changed.
enum class TeleportStatus { kDone, kNotFinite, kOutsideWorld, kCollides };
const char* toString(TeleportStatus status);

class Simulator {
 public:
  // Throws std::invalid_argument for a bad configuration or mover, or a start pose that is not finite or
  // collides with the world or a mover (random phases are drawn again until the start is free).
  Simulator(std::shared_ptr<const World> world, const SimulatorConfig& config, const Pose2D& start,
            const std::vector<MoverConfig>& movers = {});
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // A new velocity command at the current time: kLimited when scaled back to the limits (curvature kept),
  // kRejected when not finite (the robot then stops).
  CommandStatus setCommand(const Twist2D& command);

  // Advances one step (the movers walk, then the robot moves); returns true when a laser scan is due at the
  // new time.
  bool step();
  std::vector<float> scan();

  // Moves the robot to `pose` (map frame) keeping odometry continuous: map -> odom changes so that
  // map -> odom -> base_footprint is the new pose. Nothing changes for a pose that is not finite, lies outside
  // the world's bounds (out of the building) or collides with the world or a mover.
  TeleportStatus teleport(const Pose2D& pose);
  // Back to the start pose, stopped, without a command; the movers back where they started.
  void reset();

  double time() const { return static_cast<double>(steps_) * config_.step; }
  uint64_t steps() const { return steps_; }
  const Pose2D& pose() const { return pose_; }  // ground truth, map frame
  const Pose2D& odomPose() const { return odometry_.pose(); }
  const Pose2D& mapToOdom() const { return map_to_odom_; }
  const Twist2D& twist() const { return twist_; }  // the velocity actually applied in the last step
  bool inCollision() const { return contact_.any(); }
  const Contact& contact() const { return contact_; }
  // The footprint's edge to the nearest obstacle of the static world (movers aside), to 1 mm, at most
  // max_distance; 0 in contact.
  double clearance(double max_distance = 2.0) const;
  const std::vector<Mover>& movers() const { return movers_; }
  bool commandTimedOut() const;
  const Pose2D& start() const { return start_; }
  const SimulatorConfig& config() const { return config_; }
  const World& world() const { return *world_; }  // the static world
  const Scene& scene() const { return scene_; }  // the world with the movers where they stand now

 private:
  // Puts the robot at a checked pose, stopped, odometry continuous, its contacts new.
  void place(const Pose2D& pose);
  // Contacts after the robot moved (or was placed); `at_rest`: its footprint did not move.
  void updateContact(bool at_rest);

  std::shared_ptr<const World> world_;
  SimulatorConfig config_;
  std::vector<Mover> movers_;
  std::vector<double> mover_phases_;  // where each mover started (reset)
  Scene scene_;
  Laser laser_;
  Odometry odometry_;
  Pose2D start_;
  Pose2D pose_;
  Pose2D map_to_odom_;
  Twist2D command_;
  Twist2D twist_;
  std::optional<double> command_time_;
  Contact contact_;
  uint64_t steps_ = 0;
  uint64_t steps_per_scan_ = 20;
};

}  // namespace tb3_sim2d
