#include "tb3_fsr/localization/localizer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

namespace tb3_fsr {

namespace {

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, fmt, a, b, c);
  return text;
}

}  // namespace

const char* toString(LocalizationState state) {
  switch (state) {
    case LocalizationState::kOk: return "OK";
    case LocalizationState::kDegraded: return "DEGRADED";
    case LocalizationState::kLost: return "LOST";
  }
  return "?";
}

std::string validate(const LocalizerParams& p) {
  for (const std::string& error : {validate(p.field), validate(p.matcher)})
    if (!error.empty()) return error;
  const auto nonNegative = [](double x) { return x >= 0.0 && std::isfinite(x); };
  const auto positive = [](double x) { return x > 0.0 && std::isfinite(x); };
  const OdometryNoise& a = p.odometry;
  if (!nonNegative(a.alpha1) || !nonNegative(a.alpha2) || !nonNegative(a.alpha3) || !nonNegative(a.alpha4))
    return "odometry alphas must be finite and >= 0";
  if (!nonNegative(p.min_stddev_xy) || !nonNegative(p.min_stddev_yaw))
    return "min_stddev_xy and min_stddev_yaw must be finite and >= 0";
  if (!positive(p.initial_stddev_xy) || !positive(p.initial_stddev_yaw))
    return "initial_stddev_xy and initial_stddev_yaw must be positive";
  if (p.min_returns < 3) return "min_returns must be >= 3";
  if (!(p.min_quality > 0.0 && p.min_quality <= 1.0)) return "min_quality must be in (0, 1]";
  if (!nonNegative(p.min_constraint)) return "min_constraint must be finite and >= 0";
  if (!positive(p.lost_timeout)) return "lost_timeout must be positive";
  if (!nonNegative(p.search.linear) || !nonNegative(p.search.angular))
    return "the search window must be finite and >= 0";
  if (!positive(p.search.step)) return "search step must be positive";
  if (p.search_points < 3) return "search_points must be >= 3";
  if (!positive(p.search_truncation)) return "search_truncation must be positive";
  return {};
}

Localizer::Localizer(const LocalizerParams& params) : params_(params) {
  const std::string error = validate(params_);
  if (!error.empty()) throw std::invalid_argument("localizer: " + error);
}

void Localizer::setMap(const OccupancyGrid& grid) { field_ = DistanceField(grid, params_.field); }

void Localizer::seed(const Pose2D& pose, const Pose2D& odom, double time) {
  if (!isFinite(pose) || !isFinite(odom) || !std::isfinite(time))
    throw std::invalid_argument("localizer: the initial pose, odometry and time must be finite");
  odom_ = odom;
  map_to_odom_ = compose(pose, inverse(odom));
  const double sxy = params_.initial_stddev_xy, syaw = params_.initial_stddev_yaw;
  covariance_ = Eigen::Vector3d(sxy * sxy, sxy * sxy, syaw * syaw).asDiagonal();
  seeded_ = true;
  search_pending_ = true;
  last_match_time_ = time;
  state_ = LocalizationState::kDegraded;
}

void Localizer::predict(const Pose2D& odom) {
  const Pose2D before = pose();
  const Pose2D delta = relative(odom_, odom);  // the motion in the robot's frame
  const double trans = std::hypot(delta.x, delta.y), rot = std::abs(delta.theta);
  const OdometryNoise& a = params_.odometry;
  const double var_rot = a.alpha1 * a.alpha1 * rot + a.alpha2 * a.alpha2 * trans;
  const double var_trans = a.alpha3 * a.alpha3 * trans + a.alpha4 * a.alpha4 * rot;
  const double c = std::cos(before.theta), s = std::sin(before.theta);
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();  // d(pose ⊕ delta) / d(pose)
  F(0, 2) = -s * delta.x - c * delta.y;
  F(1, 2) = c * delta.x - s * delta.y;
  // The translation noise is isotropic in the plane, so turning it into the map frame changes nothing.
  const double mxy = params_.min_stddev_xy, myaw = params_.min_stddev_yaw;
  const Eigen::Vector3d q(var_trans + mxy * mxy, var_trans + mxy * mxy, var_rot + myaw * myaw);
  covariance_ = F * covariance_ * F.transpose();
  covariance_ += q.asDiagonal();
  odom_ = odom;
}

LocalizerUpdate Localizer::update(double time, const Pose2D& odom, const std::vector<Point2D>& points) {
  LocalizerUpdate u;
  if (!std::isfinite(time) || !isFinite(odom))
    throw std::invalid_argument("localizer: the scan time and odometry must be finite");
  if (field_.empty()) {
    u.message = "no map";
    state_ = LocalizationState::kLost;
    return u;
  }
  if (field_.surfaceCells() == 0) {
    u.message = "the map has no occupied cells to match against";
    state_ = LocalizationState::kLost;
    return u;
  }
  if (!seeded_) {
    u.message = "waiting for an initial pose";
    state_ = LocalizationState::kLost;
    return u;
  }
  predict(odom);
  u.returns = static_cast<int>(points.size());
  if (u.returns < params_.min_returns) {
    u.message = format("%.0f usable returns (fewer than %.0f): odometry only", u.returns, params_.min_returns);
    return finish(u, time);
  }

  const Pose2D prediction = pose();
  Pose2D guess = prediction;
  if (search_pending_) {
    const SearchResult s = correlativeSearch(field_, thinned(points, params_.search_points), prediction,
                                             params_.search, params_.search_truncation);
    guess = s.pose;
    u.searched = true;
  }
  const Eigen::Matrix3d prior_information = covariance_.ldlt().solve(Eigen::Matrix3d::Identity());
  const MatchResult m = matchScan(field_, points, guess, prediction, prior_information, params_.matcher);
  u.quality = m.quality;
  u.constraint = m.constraint;
  if (m.quality < params_.min_quality) {
    u.message = format("poor match: %.0f%% of %.0f returns on the map (need %.0f%%): odometry only",
                       100.0 * m.quality, u.returns, 100.0 * params_.min_quality);
    return finish(u, time);
  }
  map_to_odom_ = compose(m.pose, inverse(odom));
  covariance_ = 0.5 * (m.covariance + m.covariance.transpose());
  last_match_time_ = time;
  search_pending_ = false;
  u.corrected = true;
  if (m.constraint < params_.min_constraint)
    u.message = format("weakly constrained (%.1f returns' worth in the weakest direction, need %.0f): "
                       "odometry holds that direction",
                       m.constraint, params_.min_constraint);
  else
    u.message = format("matched %.0f%% of %.0f returns", 100.0 * m.quality, u.returns);
  return finish(u, time);
}

LocalizerUpdate Localizer::finish(LocalizerUpdate u, double time) {
  if (time < last_match_time_) last_match_time_ = time;  // the clock went back (a simulator reset)
  u.time_since_match = time - last_match_time_;
  if (u.corrected) {
    u.state = u.constraint >= params_.min_constraint ? LocalizationState::kOk : LocalizationState::kDegraded;
  } else if (u.time_since_match > params_.lost_timeout) {
    u.state = LocalizationState::kLost;
    u.message = format("lost: no accepted match for %.1f s; ", u.time_since_match) + u.message;
    search_pending_ = true;  // look around the estimate on every scan until a match holds again
  } else {
    u.state = LocalizationState::kDegraded;
  }
  state_ = u.state;
  return u;
}

}  // namespace tb3_fsr
