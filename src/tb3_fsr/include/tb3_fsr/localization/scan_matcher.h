// Scan-to-map matching by optimisation (as hector_slam and Cartographer's Ceres matcher do): the robot pose
// that puts the scan's returns on the map's surfaces, minimising the Cauchy-weighted squared signed distances
// of the returns plus a Gaussian prior (the odometry prediction), by Levenberg-Marquardt on the
// bilinearly interpolated distance field. The prior keeps directions the scan cannot observe (a corridor's
// axis) where odometry puts them.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "tb3_fsr/common/pose.h"
#include "tb3_fsr/localization/distance_field.h"

namespace tb3_fsr {

struct ScanMatcherParams {
  int max_iterations = 20;
  double sigma = 0.03;            // m, spread of a return about the surface: sensor noise plus map error
  double robust_scale = 0.05;     // m, Cauchy kernel: a return this far off counts half
  double inlier_distance = 0.05;  // m, returns within this of a surface count as matched (match quality)
  double heading_length = 1.0;    // m, converts heading into distance when comparing directions' constraint
  double tolerance = 1e-5;        // m (and rad): a smaller step ends the iterations
};

struct MatchResult {
  Pose2D pose;                        // robot pose in the map frame
  Eigen::Matrix3d information;        // of the scan term alone, (x, y, theta)
  Eigen::Matrix3d covariance;         // posterior: inverse of scan information plus prior information
  int points = 0;
  int inliers = 0;                    // points within inlier_distance of a surface at `pose`
  double quality = 0.0;               // inliers / points (0 without points)
  // The weakest direction's constraint in returns' worth: smallest eigenvalue of the scan information
  // (heading scaled by heading_length) times sigma^2. A return on a surface constrains its normal by 1.
  double constraint = 0.0;
  int iterations = 0;
  bool converged = false;
};

// An empty string when the parameters are valid, else what is wrong.
std::string validate(const ScanMatcherParams& params);

// Refines `guess` (map frame) for `points` (robot frame). prior_mean and prior_information (x, y, theta;
// zero: no prior) describe what the pose is known to be without the scan. Throws std::invalid_argument for
// invalid parameters, no map or non-finite input.
MatchResult matchScan(const DistanceField& field, const std::vector<Point2D>& points, const Pose2D& guess,
                      const Pose2D& prior_mean, const Eigen::Matrix3d& prior_information,
                      const ScanMatcherParams& params);

}  // namespace tb3_fsr
