#include "tb3_fsr/navigation/blockage_handler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace tb3_fsr {

namespace {

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

std::string at(const Point2D& p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.2f, %.2f)", p.x, p.y);
  return text;
}

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", s);
  return text;
}

}  // namespace

std::string validate(const BlockageParams& p) {
  if (!(std::isfinite(p.blocked_wait) && p.blocked_wait >= 0.0)) return "blocked_wait must be finite and >= 0";
  if (!(std::isfinite(p.mover_stop_distance) && p.mover_stop_distance >= 0.0))
    return "mover_stop_distance must be finite and >= 0";
  if (p.max_recoveries < 0) return "max_recoveries must be >= 0";
  if (p.mover_waits < 0) return "mover_waits must be >= 0";
  if (!(std::isfinite(p.contact_wait) && p.contact_wait >= 0.0)) return "contact_wait must be finite and >= 0";
  if (!(std::isfinite(p.clear_radius) && p.clear_radius >= 0.0)) return "clear_radius must be finite and >= 0";
  if (!(std::isfinite(p.back_off_distance) && p.back_off_distance >= 0.0))
    return "back_off_distance must be finite and >= 0";
  if (!positive(p.back_off_speed)) return "back_off_speed must be finite and > 0";
  if (!(std::isfinite(p.step_aside) && p.step_aside >= 0.0)) return "step_aside must be finite and >= 0";
  if (!positive(p.step_aside_speed)) return "step_aside_speed must be finite and > 0";
  if (!positive(p.rotate_speed)) return "rotate_speed must be finite and > 0";
  if (!(std::isfinite(p.settle_time) && p.settle_time >= 0.0)) return "settle_time must be finite and >= 0";
  if (!positive(p.safety_stop_limit)) return "safety_stop_limit must be finite and > 0";
  if (!positive(p.progress_reset)) return "progress_reset must be finite and > 0";
  if (!(std::isfinite(p.replan_interval) && p.replan_interval >= 0.0)) return "replan_interval must be finite and >= 0";
  if (!(std::isfinite(p.stale_radius) && p.stale_radius >= 0.0)) return "stale_radius must be finite and >= 0";
  return {};
}

Point2D stepAsideLine(const Point2D& robot, const Point2D& mover, const std::optional<Point2D>& walking) {
  if (walking) return *walking;
  const double d = distance(robot, mover);
  if (!(d > 0.0)) return {1.0, 0.0};
  return {(robot.x - mover.x) / d, (robot.y - mover.y) / d};
}

Point2D stepAsideTarget(const Point2D& robot, const Point2D& mover, const Point2D& line, int side, double step_aside) {
  constexpr double kLean = 0.35;  // the least share of the step that goes away from the mover (about 20 degrees)
  const double s = side > 0 ? 1.0 : -1.0;
  const Point2D across_line{-s * line.y, s * line.x};
  Point2D way = across_line;
  const double d = distance(robot, mover);
  if (d > 0.0) {
    const Point2D away{(robot.x - mover.x) / d, (robot.y - mover.y) / d};
    const double along = way.x * away.x + way.y * away.y;
    if (along < kLean) {
      // Never towards the mover at contact (the drive cannot push into it): along its tangent, leaning away.
      Point2D tangent{way.x - along * away.x, way.y - along * away.y};
      const double n = std::hypot(tangent.x, tangent.y);
      tangent = n > 1e-9 ? Point2D{tangent.x / n, tangent.y / n} : Point2D{-s * away.y, s * away.x};
      const double across = std::sqrt(1.0 - kLean * kLean);
      way = {across * tangent.x + kLean * away.x, across * tangent.y + kLean * away.y};
    }
  }
  // From the other side of the line, the step crosses it first: as far as ends step_aside m off it (twice that
  // at most), or the mover walks on into the robot still in its way.
  const double offset = across_line.x * (robot.x - mover.x) + across_line.y * (robot.y - mover.y);
  const double gain = across_line.x * way.x + across_line.y * way.y;
  double length = step_aside;
  if (gain > 1e-9) length = std::clamp((step_aside - offset) / gain, step_aside, 2.0 * step_aside);
  return {robot.x + length * way.x, robot.y + length * way.y};
}

int sideOfLine(const Point2D& robot, const Point2D& mover, const Point2D& line) {
  const double cross = line.x * (robot.y - mover.y) - line.y * (robot.x - mover.x);
  return cross > 0.0 ? 1 : cross < 0.0 ? -1 : 0;
}

BlockageHandler::BlockageHandler(const BlockageParams& params) : params_(params) {
  if (const std::string why = validate(params); !why.empty()) throw std::invalid_argument("blockage: " + why);
}

void BlockageHandler::reset() {
  phase_ = Phase::kDriving;
  replans_ = recoveries_ = failed_recoveries_ = waits_ = contact_steps_ = plans_round_ = 0;
  last_replan_ = -1e9;
  contact_since_ = -1.0;
  stale_.clear();
  mover_ = false;
  progress_mark_ = -1.0;
}

BlockageAction BlockageHandler::replan(const std::string& why, bool mover) {
  phase_ = Phase::kReplanning;
  mover_ = mover;
  BlockageAction a;
  a.replan = true;
  a.reason = why;
  return a;
}

BlockageAction BlockageHandler::update(double time, const Situation& s) {
  switch (phase_) {
    case Phase::kDriving: {
      if (progress_mark_ >= 0.0 && progress_mark_ - s.remaining >= params_.progress_reset) {
        failed_recoveries_ = contact_steps_ = plans_round_ = 0;
        progress_mark_ = -1.0;
      }
      if (const std::optional<MoverToWaitFor> mover = moverToWaitFor(s)) {
        // A mover does not avoid the robot: stopped, the robot is at least not the one running into it.
        blocked_at_ = mover->at;
        phase_ = Phase::kWaiting;
        since_ = time;
        waits_ = 0;
        contact_since_ = -1.0;  // a contact of an earlier wait is no time against this one
        BlockageAction a;
        a.stop = true;
        a.reason = std::string("waiting for a moving obstacle ") + mover->where + at(blocked_at_);
        return a;
      }
      if (stillBlockage(s)) {
        blocked_at_ = s.blockage.at;
        // A fresh plan that is blocked at once (the robot deep in an inflation) is not replanned in a loop: the
        // collision monitor keeps it safe meanwhile.
        if (time - last_replan_ < params_.replan_interval) return {};
        last_replan_ = time;
        char ahead[32];
        std::snprintf(ahead, sizeof ahead, ", %.2f m ahead", s.blockage.distance);
        return replan("replanning round an obstacle at " + at(s.blockage.at) + ahead);
      }
      if (s.safety_stopped && time - s.safety_stopped_since >= params_.safety_stop_limit) {
        blocked_at_ = s.robot;
        return recover(time, "held by the collision monitor for " + seconds(time - s.safety_stopped_since), s);
      }
      return {};
    }
    case Phase::kWaiting:
      // Over once driving would neither wait nor plan round a still obstacle: a mover that walked on beside the
      // path, or on along it farther than mover_stop_distance, is driven on by (waiting out its whole pass costs
      // the time). Marks that stopped moving on the path are waited out, then planned round.
      if (!moverToWaitFor(s) && !stillBlockage(s)) return replan("the way is clear again");
      if (s.blockage.blocked) blocked_at_ = s.blockage.at;
      // A mover does not walk on while the robot stands in its way: waiting for it never ends. One that walks
      // past the robot goes by of itself (a step could take the robot back into its way).
      if (!s.mover_near_robot || s.mover_walks_past) {
        contact_since_ = -1.0;
      } else if (contact_since_ < 0.0) {
        contact_since_ = time;
      } else if (time - contact_since_ >= params_.contact_wait && contact_steps_ < params_.mover_waits &&
                 canStepAside(s)) {
        contact_since_ = -1.0;
        return stepAsideFromContact(s);
      }
      if (time - since_ >= params_.blocked_wait) {
        // Marks that stay are no mover to yield to (a box's edge taken for one): not again there. By place, not
        // by the distance left: the plan round them may be longer than the one before.
        stale_.push_back(blocked_at_);
        // Each plan round it blocked by it again at once (a mover that stands where the robot goes on, waiting
        // for it to clear its way) would wait for ever: move instead.
        if (plans_round_ >= params_.mover_waits && params_.mover_waits > 0) {
          plans_round_ = 0;
          return recover(time, "a moving obstacle in the way of " + std::to_string(params_.mover_waits) +
                                   " plans round it in a row", s);
        }
        return replan("planning round a moving obstacle that stayed " + seconds(time - since_) + " at " +
                          at(blocked_at_),
                      true);
      }
      return {};
    case Phase::kSettling:
      if (time - since_ >= params_.settle_time) return replan(after_manoeuvre_);
      return {};
    case Phase::kReplanning:
    case Phase::kManoeuvring:
    case Phase::kAborted:
      return {};
  }
  return {};
}

BlockageAction BlockageHandler::planResult(double time, bool ok, const std::string& why, const Situation& s,
                                           bool start_occupied) {
  if (phase_ != Phase::kReplanning) return {};
  // A mover against the robot does not walk on while the robot stands in its way: step aside at once.
  if (!ok && mover_ && waits_ < params_.mover_waits && !(start_occupied && s.mover_near_robot)) {
    // No way round the mover (it may stand in a passage, or next to the robot): it moves on, wait again.
    ++waits_;
    phase_ = Phase::kWaiting;
    since_ = time;
    BlockageAction a;
    a.reason = "no way round the moving obstacle yet (" + why + "): waiting again (" + std::to_string(waits_) +
               " of " + std::to_string(params_.mover_waits) + ")";
    return a;
  }
  if (!ok) return recover(time, why, s);
  ++replans_;
  if (mover_) {
    ++plans_round_;
    if (progress_mark_ < 0.0) progress_mark_ = s.remaining;
  }
  phase_ = Phase::kDriving;
  return {};
}

BlockageAction BlockageHandler::stuck(double time, const std::string& why, const Situation& s) {
  if (phase_ != Phase::kDriving && phase_ != Phase::kWaiting) return {};
  blocked_at_ = s.blockage.blocked ? s.blockage.at : s.robot;
  return recover(time, why, s);
}

BlockageAction BlockageHandler::recover(double, const std::string& why, const Situation& s) {
  BlockageAction a;
  a.stop = true;
  if (failed_recoveries_ >= params_.max_recoveries) {
    phase_ = Phase::kAborted;
    a.abort = true;
    a.reason = "blocked at " + at(blocked_at_) + ": no path around the obstacle (" + std::to_string(failed_recoveries_) +
               " recoveries; " + why + ")";
    return a;
  }
  ++failed_recoveries_;
  ++recoveries_;
  progress_mark_ = s.remaining;
  a.clear_obstacles = true;
  a.manoeuvre = true;
  const bool back = !canStepAside(s) && s.can_back_off && params_.back_off_distance > 0.0;
  std::string how = "turning on the spot";
  if (canStepAside(s)) {
    a.motion = stepAsideMotion(s);
    how = "stepping aside from a mover";
  } else if (back) {
    a.motion = {{-params_.back_off_speed, 0.0}, params_.back_off_distance / params_.back_off_speed, {}, 0.0};
    how = "backing off";
  } else {
    a.motion = {{0.0, params_.rotate_speed}, M_PI / params_.rotate_speed, {}, 0.0};
  }
  phase_ = Phase::kManoeuvring;
  const std::string count =
      "recovery " + std::to_string(failed_recoveries_) + " of " + std::to_string(params_.max_recoveries);
  after_manoeuvre_ = count + ": replanning";
  a.reason = count + " (" + why + "): clearing the obstacle layer, " + how;
  return a;
}

std::optional<BlockageHandler::MoverToWaitFor> BlockageHandler::moverToWaitFor(const Situation& s) const {
  const bool on_path = s.blockage.blocked && s.moving;
  if (on_path && s.blockage.distance <= params_.mover_stop_distance) return MoverToWaitFor{"at ", s.blockage.at};
  // A still obstacle on the path is planned round, not waited for; a mover on it farther ahead is driven towards.
  if (s.blockage.blocked && !on_path) return std::nullopt;
  if (s.mover_close_ahead && !nearStaleMarks(s.mover_ahead_at))
    return MoverToWaitFor{"close ahead at ", s.mover_ahead_at};
  if (s.mover_approaching) return MoverToWaitFor{"coming at the robot at ", s.mover_approaching_at};
  return std::nullopt;
}

bool BlockageHandler::stillBlockage(const Situation& s) const { return s.blockage.blocked && !s.moving; }

bool BlockageHandler::nearStaleMarks(const Point2D& p) const {
  return std::any_of(stale_.begin(), stale_.end(),
                     [&](const Point2D& q) { return distance(p, q) <= params_.stale_radius; });
}

bool BlockageHandler::canStepAside(const Situation& s) const {
  return s.mover_near_robot && (s.left_free || s.right_free) && params_.step_aside > 0.0;
}

Manoeuvre BlockageHandler::stepAsideMotion(const Situation& s) const {
  // Off the mover's way, to the side of it the robot is on when that is free (else the free one); backwards
  // when that needs less turning.
  const int on = sideOfLine(s.robot, s.mover_at, s.mover_line);
  const int side = on > 0 ? (s.left_free ? 1 : -1) : on < 0 ? (s.right_free ? -1 : 1) : (s.left_free ? 1 : -1);
  const Point2D target = stepAsideTarget(s.robot, s.mover_at, s.mover_line, side, params_.step_aside);
  double turn = normalizeAngle(std::atan2(target.y - s.robot.y, target.x - s.robot.x) - s.heading);
  double v = params_.step_aside_speed;
  if (std::abs(turn) > M_PI / 2) {
    turn = normalizeAngle(turn + M_PI);
    v = -v;
  }
  return {{0.0, std::copysign(params_.rotate_speed, turn)}, std::abs(turn) / params_.rotate_speed, {v, 0.0},
          distance(s.robot, target) / params_.step_aside_speed};
}

BlockageAction BlockageHandler::stepAsideFromContact(const Situation& s) {
  // A yield, not a failure: the recoveries left are kept; mover_waits of them before progress at most.
  ++contact_steps_;
  ++recoveries_;
  if (progress_mark_ < 0.0) progress_mark_ = s.remaining;
  blocked_at_ = s.mover_at;
  BlockageAction a;
  a.stop = a.clear_obstacles = a.manoeuvre = true;
  a.motion = stepAsideMotion(s);
  phase_ = Phase::kManoeuvring;
  after_manoeuvre_ = "after stepping aside: replanning";
  a.reason = "a moving obstacle stands against the robot at " + at(s.mover_at) + ": stepping aside (" +
             std::to_string(contact_steps_) + " of " + std::to_string(params_.mover_waits) + ")";
  return a;
}

BlockageAction BlockageHandler::manoeuvreDone(double time) {
  if (phase_ == Phase::kManoeuvring) {
    phase_ = Phase::kSettling;
    since_ = time;
  }
  return {};
}

}  // namespace tb3_fsr
