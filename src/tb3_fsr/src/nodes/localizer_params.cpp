#include "localizer_params.h"

#include <vector>

#include "tb3_fsr/ros/params.h"

namespace tb3_fsr {

LocalizerParams loadLocalizerParams(const ros::NodeHandle& pnh) {
  LocalizerParams p;
  p.field.occupied_threshold = positiveIntParam(pnh, "field/occupied_threshold", p.field.occupied_threshold);
  p.field.unknown_is_obstacle = boolParam(pnh, "field/unknown_is_obstacle", p.field.unknown_is_obstacle);
  p.field.surface_depth = nonNegativeParam(pnh, "field/surface_depth", p.field.surface_depth);
  p.field.max_distance = positiveParam(pnh, "field/max_distance", p.field.max_distance);
  ScanMatcherParams& m = p.matcher;
  m.max_iterations = positiveIntParam(pnh, "matcher/max_iterations", m.max_iterations);
  m.sigma = positiveParam(pnh, "matcher/sigma", m.sigma);
  m.robust_scale = positiveParam(pnh, "matcher/robust_scale", m.robust_scale);
  m.inlier_distance = positiveParam(pnh, "matcher/inlier_distance", m.inlier_distance);
  m.heading_length = positiveParam(pnh, "matcher/heading_length", m.heading_length);
  m.tolerance = positiveParam(pnh, "matcher/tolerance", m.tolerance);
  OdometryNoise& o = p.odometry;
  o.alpha1 = nonNegativeParam(pnh, "odometry/alpha1", o.alpha1);
  o.alpha2 = nonNegativeParam(pnh, "odometry/alpha2", o.alpha2);
  o.alpha3 = nonNegativeParam(pnh, "odometry/alpha3", o.alpha3);
  o.alpha4 = nonNegativeParam(pnh, "odometry/alpha4", o.alpha4);
  p.min_stddev_xy = nonNegativeParam(pnh, "min_stddev_xy", p.min_stddev_xy);
  p.min_stddev_yaw = nonNegativeParam(pnh, "min_stddev_yaw", p.min_stddev_yaw);
  p.initial_stddev_xy = positiveParam(pnh, "initial_stddev_xy", p.initial_stddev_xy);
  p.initial_stddev_yaw = positiveParam(pnh, "initial_stddev_yaw", p.initial_stddev_yaw);
  p.min_returns = positiveIntParam(pnh, "min_returns", p.min_returns);
  p.min_quality = positiveParam(pnh, "min_quality", p.min_quality);
  p.min_constraint = nonNegativeParam(pnh, "min_constraint", p.min_constraint);
  p.lost_timeout = positiveParam(pnh, "lost_timeout", p.lost_timeout);
  p.search.linear = nonNegativeParam(pnh, "search/linear", p.search.linear);
  p.search.angular = nonNegativeParam(pnh, "search/angular", p.search.angular);
  p.search.step = positiveParam(pnh, "search/step", p.search.step);
  p.search_points = positiveIntParam(pnh, "search/points", p.search_points);
  p.search_truncation = positiveParam(pnh, "search/truncation", p.search_truncation);
  requireValid(pnh, validate(p));
  return p;
}

std::optional<Pose2D> loadInitialPose(const ros::NodeHandle& pnh) {
  if (!pnh.hasParam("initial_pose")) return std::nullopt;
  std::vector<double> v;
  if (!pnh.getParam("initial_pose", v) || v.size() != 3 || !isFinite(Pose2D{v[0], v[1], v[2]}))
    throw ParamError(pnh.resolveName("initial_pose") + " must be a list of three finite numbers [x, y, yaw]");
  return Pose2D{v[0], v[1], v[2]};
}

}  // namespace tb3_fsr
