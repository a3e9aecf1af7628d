// One simulated Burger in a world, stepped at a fixed period: command handling (limits, watchdog,
// rejection of non-finite input), motion with contact, odometry, the laser schedule, teleport and reset.
// No ROS here: the node translates messages and paces the steps.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tb3_sim2d/laser.h"
#include "tb3_sim2d/odometry.h"
#include "tb3_sim2d/robot.h"
#include "tb3_sim2d/world.h"

namespace tb3_sim2d {

struct SimulatorConfig {
  double step = 0.01;            // s, one integration step (100 Hz)
  double command_timeout = 0.5;  // s without a command -> stop
  double contact_margin = 1e-3;  // m: a disc this close to an obstacle is in contact
  RobotConfig robot;
  LaserConfig laser;
  OdometryNoiseConfig odometry;
};

// Empty when valid (laser and odometry included), else what is wrong.
std::string validate(const SimulatorConfig& config);

enum class CommandStatus { kAccepted, kLimited, kRejected };

// The outcome of a teleport: done, or why nothing changed.
enum class TeleportStatus { kDone, kNotFinite, kOutsideWorld, kCollides };
const char* toString(TeleportStatus status);

class Simulator {
 public:
  // Throws std::invalid_argument for a bad configuration or a start pose that is not finite or collides.
  Simulator(std::shared_ptr<const World> world, const SimulatorConfig& config, const Pose2D& start);

  // A new velocity command at the current time: kLimited when scaled back to the limits (curvature kept),
  // kRejected when not finite (the robot then stops).
  CommandStatus setCommand(const Twist2D& command);

  // Advances one step; returns true when a laser scan is due at the new time.
  bool step();
  std::vector<float> scan();

  // Moves the robot to `pose` (map frame) keeping odometry continuous: map -> odom changes so that
  // map -> odom -> base_footprint is the new pose. Nothing changes for a pose that is not finite, lies outside
  // the world's bounds (out of the building) or collides.
  TeleportStatus teleport(const Pose2D& pose);
  // Back to the start pose, stopped, without a command.
  void reset();

  double time() const { return static_cast<double>(steps_) * config_.step; }
  uint64_t steps() const { return steps_; }
  const Pose2D& pose() const { return pose_; }  // ground truth, map frame
  const Pose2D& odomPose() const { return odometry_.pose(); }
  const Pose2D& mapToOdom() const { return map_to_odom_; }
  const Twist2D& twist() const { return twist_; }  // the velocity actually applied in the last step
  bool inCollision() const { return in_collision_; }
  bool commandTimedOut() const;
  const Pose2D& start() const { return start_; }
  const SimulatorConfig& config() const { return config_; }
  const World& world() const { return *world_; }

 private:
  // Puts the robot at a checked pose, stopped, odometry continuous.
  void place(const Pose2D& pose);

  std::shared_ptr<const World> world_;
  SimulatorConfig config_;
  Laser laser_;
  Odometry odometry_;
  Pose2D start_;
  Pose2D pose_;
  Pose2D map_to_odom_;
  Twist2D command_;
  Twist2D twist_;
  std::optional<double> command_time_;
  bool in_collision_ = false;
  uint64_t steps_ = 0;
  uint64_t steps_per_scan_ = 20;
};

}  // namespace tb3_sim2d
