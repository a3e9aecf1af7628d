#include "tb3_fsr/navigation/blockage_handler.h"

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
  if (p.max_recoveries < 0) return "max_recoveries must be >= 0";
  if (p.mover_waits < 0) return "mover_waits must be >= 0";
  if (!(std::isfinite(p.clear_radius) && p.clear_radius >= 0.0)) return "clear_radius must be finite and >= 0";
  if (!(std::isfinite(p.back_off_distance) && p.back_off_distance >= 0.0))
    return "back_off_distance must be finite and >= 0";
  if (!positive(p.back_off_speed)) return "back_off_speed must be finite and > 0";
  if (!positive(p.rotate_speed)) return "rotate_speed must be finite and > 0";
  if (!(std::isfinite(p.settle_time) && p.settle_time >= 0.0)) return "settle_time must be finite and >= 0";
  if (!positive(p.safety_stop_limit)) return "safety_stop_limit must be finite and > 0";
  if (!positive(p.progress_reset)) return "progress_reset must be finite and > 0";
  return {};
}

BlockageHandler::BlockageHandler(const BlockageParams& params) : params_(params) {
  if (const std::string why = validate(params); !why.empty()) throw std::invalid_argument("blockage: " + why);
}

void BlockageHandler::reset() {
  phase_ = Phase::kDriving;
  replans_ = recoveries_ = failed_recoveries_ = waits_ = 0;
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
        failed_recoveries_ = 0;
        progress_mark_ = -1.0;
      }
      if (s.blockage.blocked) {
        blocked_at_ = s.blockage.at;
        if (s.moving) {
          phase_ = Phase::kWaiting;
          since_ = time;
          waits_ = 0;
          BlockageAction a;
          a.stop = true;
          a.reason = "waiting for a moving obstacle at " + at(s.blockage.at);
          return a;
        }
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
      if (!s.blockage.blocked && !s.mover_near_path) return replan("the way is clear again");
      if (s.blockage.blocked) blocked_at_ = s.blockage.at;
      if (time - since_ >= params_.blocked_wait)
        return replan("planning round a moving obstacle that stayed " + seconds(time - since_) + " at " +
                          at(blocked_at_),
                      true);
      return {};
    case Phase::kSettling:
      if (time - since_ >= params_.settle_time)
        return replan("recovery " + std::to_string(failed_recoveries_) + " of " +
                      std::to_string(params_.max_recoveries) + ": replanning");
      return {};
    case Phase::kReplanning:
    case Phase::kManoeuvring:
    case Phase::kAborted:
      return {};
  }
  return {};
}

BlockageAction BlockageHandler::planResult(double time, bool ok, const std::string& why, const Situation& s) {
  if (phase_ != Phase::kReplanning) return {};
  if (!ok && mover_ && waits_ < params_.mover_waits) {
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
  const bool back = s.can_back_off && params_.back_off_distance > 0.0;
  if (back) {
    a.motion = {{-params_.back_off_speed, 0.0}, params_.back_off_distance / params_.back_off_speed};
  } else {
    a.motion = {{0.0, params_.rotate_speed}, M_PI / params_.rotate_speed};
  }
  phase_ = Phase::kManoeuvring;
  a.reason = "recovery " + std::to_string(failed_recoveries_) + " of " + std::to_string(params_.max_recoveries) +
             " (" + why + "): clearing the obstacle layer, " + (back ? "backing off" : "turning on the spot");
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
