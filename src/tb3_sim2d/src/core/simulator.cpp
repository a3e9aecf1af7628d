#include "tb3_sim2d/simulator.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tb3_sim2d {

std::string validate(const SimulatorConfig& config) {
  if (!(config.step > 0.0) || !std::isfinite(config.step)) return "simulator: step must be positive";
  if (!(config.command_timeout > 0.0)) return "simulator: command_timeout must be positive";
  if (!(config.robot.radius > 0.0)) return "simulator: robot radius must be positive";
  if (std::string why = validate(config.laser); !why.empty()) return why;
  return validate(config.odometry);
}

Simulator::Simulator(std::shared_ptr<const World> world, const SimulatorConfig& config, const Pose2D& start)
    : world_(std::move(world)), config_(config), laser_(config.laser), odometry_(config.odometry), start_(start) {
  if (!world_) throw std::invalid_argument("simulator: no world");
  if (const std::string why = validate(config_); !why.empty()) throw std::invalid_argument(why);
  if (!tb3_fsr::isFinite(start)) throw std::invalid_argument("simulator: the start pose must be finite");
  start_.theta = tb3_fsr::normalizeAngle(start_.theta);
  if (world_->discCollides({start_.x, start_.y}, config_.robot.radius))
    throw std::invalid_argument("simulator: the start pose (" + std::to_string(start_.x) + ", " +
                                std::to_string(start_.y) + ") collides with the world");
  steps_per_scan_ = std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(1.0 / (config_.laser.rate * config_.step))));
  pose_ = start_;
  map_to_odom_ = start_;
}

CommandStatus Simulator::setCommand(const Twist2D& command) {
  command_time_ = time();
  const tb3_fsr::LimitedTwist limited = tb3_fsr::limitTwist(command, config_.robot.limits);
  command_ = limited.twist;  // zero for a non-finite command
  if (!tb3_fsr::isFinite(command)) return CommandStatus::kRejected;
  return limited.limited ? CommandStatus::kLimited : CommandStatus::kAccepted;
}

bool Simulator::commandTimedOut() const {
  // A small epsilon keeps "exactly timeout seconds later" on the stopping side despite rounding.
  return !command_time_ || time() - *command_time_ >= config_.command_timeout - 1e-9;
}

bool Simulator::step() {
  const double dt = config_.step;
  const Twist2D target = commandTimedOut() ? Twist2D{} : command_;
  const Twist2D applied = accelerationLimited(target, twist_, config_.robot, dt);
  const Pose2D before = pose_;
  const Motion motion = moveUntilContact(*world_, pose_, applied, dt, config_.robot.radius);
  pose_ = motion.pose;
  // Blocked: the robot stands at contact; the twist that moved it this step is the one it kept.
  twist_ = motion.blocked ? Twist2D{} : applied;
  odometry_.update(before, pose_);
  in_collision_ =
      motion.blocked || world_->discCollides({pose_.x, pose_.y}, config_.robot.radius + config_.contact_margin);
  ++steps_;
  return steps_ % steps_per_scan_ == 0;
}

std::vector<float> Simulator::scan() { return laser_.scan(*world_, pose_); }

const char* toString(TeleportStatus status) {
  switch (status) {
    case TeleportStatus::kDone: return "done";
    case TeleportStatus::kNotFinite: return "not finite";
    case TeleportStatus::kOutsideWorld: return "outside the world";
    case TeleportStatus::kCollides: return "in collision";
  }
  return "unknown";
}

TeleportStatus Simulator::teleport(const Pose2D& pose) {
  if (!tb3_fsr::isFinite(pose)) return TeleportStatus::kNotFinite;
  if (!world_->bounds().contains({pose.x, pose.y})) return TeleportStatus::kOutsideWorld;
  if (world_->discCollides({pose.x, pose.y}, config_.robot.radius)) return TeleportStatus::kCollides;
  place(pose);
  return TeleportStatus::kDone;
}

void Simulator::place(const Pose2D& pose) {
  pose_ = {pose.x, pose.y, tb3_fsr::normalizeAngle(pose.theta)};
  map_to_odom_ = tb3_fsr::compose(pose_, tb3_fsr::inverse(odometry_.pose()));
  twist_ = {};
  in_collision_ = world_->discCollides({pose_.x, pose_.y}, config_.robot.radius + config_.contact_margin);
}

void Simulator::reset() {
  place(start_);  // checked by the constructor
  command_ = {};
  command_time_.reset();
}

}  // namespace tb3_sim2d
