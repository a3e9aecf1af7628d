#include "tb3_sim2d/simulator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "tb3_fsr/common/random.h"

namespace tb3_sim2d {

std::string validate(const SimulatorConfig& config) {
  if (!(config.step > 0.0) || !std::isfinite(config.step)) return "simulator: step must be positive";
  if (!(config.command_timeout > 0.0)) return "simulator: command_timeout must be positive";
  if (!(config.robot.radius > 0.0)) return "simulator: robot radius must be positive";
  if (!(config.contact_margin >= 0.0) || !std::isfinite(config.contact_margin))
    return "simulator: contact_margin must be finite and >= 0";
  if (!(config.mover_release >= config.contact_margin) || !std::isfinite(config.mover_release))
    return "simulator: mover_release must be finite and >= contact_margin";
  if (std::string why = tb3_fsr::validate(config.robot.accel); !why.empty()) return "simulator: " + why;
  if (std::string why = validate(config.laser); !why.empty()) return why;
  return validate(config.odometry);
}

namespace {

std::string point(const Point2D& p) { return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")"; }

}  // namespace

Simulator::Simulator(std::shared_ptr<const World> world, const SimulatorConfig& config, const Pose2D& start,
                     const std::vector<MoverConfig>& movers)
    : world_(world ? std::move(world) : throw std::invalid_argument("simulator: no world")),
      config_(config),
      scene_(world_, movers_),
      laser_(config.laser),
      odometry_(config.odometry),
      start_(start) {
  if (const std::string why = validate(config_); !why.empty()) throw std::invalid_argument(why);
  if (!tb3_fsr::isFinite(start)) throw std::invalid_argument("simulator: the start pose must be finite");
  start_.theta = tb3_fsr::normalizeAngle(start_.theta);
  const Point2D at{start_.x, start_.y};
  if (world_->discCollides(at, config_.robot.radius))
    throw std::invalid_argument("simulator: the start pose " + point(at) + " collides with the world");
  std::mt19937_64 rng(config_.mover_seed);
  for (std::size_t i = 0; i < movers.size(); ++i) {
    const std::string name = "simulator: mover " + std::to_string(i);
    if (const std::string why = validate(movers[i]); !why.empty()) throw std::invalid_argument(name + ": " + why);
    Mover m(movers[i]);
    // A random start is drawn again where it would overlap the robot; a fixed one there is an error.
    for (int tries = 0; config_.mover_random_phase && tries < 100; ++tries) {
      m = Mover(movers[i], tb3_fsr::uniform(rng, 0.0, m.cycleLength()));
      if (tb3_fsr::distance(m.position(), at) >= m.config().radius + config_.robot.radius) break;
    }
    if (tb3_fsr::distance(m.position(), at) < m.config().radius + config_.robot.radius)
      throw std::invalid_argument(name + " at " + point(m.position()) + " overlaps the start pose " + point(at));
    mover_phases_.push_back(m.phase());
    movers_.push_back(m);
  }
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
  // The movers walk first and stop short of the robot where it stands; then the robot moves among them.
  for (Mover& m : movers_) m.advance(time(), dt, {pose_.x, pose_.y}, config_.robot.radius);
  const Twist2D target = commandTimedOut() ? Twist2D{} : command_;
  const Twist2D applied = tb3_fsr::limitAcceleration(target, twist_, dt, config_.robot.accel).twist;
  const Pose2D before = pose_;
  const Motion motion = moveUntilContact(scene_, pose_, applied, dt, config_.robot.radius);
  pose_ = motion.pose;
  // Blocked: the robot stands at contact; the twist that moved it this step is the one it kept.
  twist_ = motion.blocked ? Twist2D{} : applied;
  odometry_.update(before, pose_);
  updateContact(applied.v == 0.0);  // turning on the spot moves no part of the disc
  ++steps_;
  return steps_ % steps_per_scan_ == 0;
}

void Simulator::updateContact(bool at_rest) {
  // Contact at stopping is within the bisection tolerance (1e-6 m), well inside the margin.
  const Point2D at{pose_.x, pose_.y};
  const double reach = config_.robot.radius + config_.contact_margin;
  const bool was = contact_.any();
  contact_.static_world = world_->discCollides(at, reach);
  std::vector<int> movers = scene_.moversTouching(at, reach);
  for (int i : scene_.moversTouching(at, config_.robot.radius + config_.mover_release))
    if (std::find(contact_.movers.begin(), contact_.movers.end(), i) != contact_.movers.end() &&
        std::find(movers.begin(), movers.end(), i) == movers.end())
      movers.push_back(i);  // still pressing on the robot (mover_release)
  std::sort(movers.begin(), movers.end());
  contact_.movers = std::move(movers);
  // Who ran into whom is decided when the contact begins.
  if (!was) contact_.robot_at_rest = at_rest;
  if (!contact_.any()) contact_.robot_at_rest = false;
}

double Simulator::clearance(double max_distance) const {
  const double r = config_.robot.radius;
  return std::max(0.0, world_->clearance({pose_.x, pose_.y}, r + max_distance) - r);
}

std::vector<float> Simulator::scan() { return laser_.scan(scene_, pose_); }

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
  if (scene_.discCollides({pose.x, pose.y}, config_.robot.radius)) return TeleportStatus::kCollides;
  place(pose);
  return TeleportStatus::kDone;
}

void Simulator::place(const Pose2D& pose) {
  pose_ = {pose.x, pose.y, tb3_fsr::normalizeAngle(pose.theta)};
  map_to_odom_ = tb3_fsr::compose(pose_, tb3_fsr::inverse(odometry_.pose()));
  twist_ = {};
  contact_ = {};
  updateContact(true);
}

void Simulator::reset() {
  for (std::size_t i = 0; i < movers_.size(); ++i) movers_[i] = Mover(movers_[i].config(), mover_phases_[i]);
  place(start_);  // the start pose was checked free of the world and of the movers' starts
  command_ = {};
  command_time_.reset();
}

}  // namespace tb3_sim2d
