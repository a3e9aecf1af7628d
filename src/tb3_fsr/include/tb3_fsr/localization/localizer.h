// Localization against a static map: the pose of the robot in the map frame, tracked from scan to scan.
// Odometry predicts (its pose delta, with a covariance grown by the differential model's alphas), a
// correlative search finds the basin after an initial pose or when lost, and the scan matcher refines with
// the prediction as its prior. The estimate is kept as map -> odom, so that odometry carries it between
// scans exactly as the controllers compose it.
//
// State after each update: OK (the scan matched and constrains every direction), DEGRADED (the scan did not
// match, or left a direction to odometry: a corridor, too few returns), LOST (no accepted match for
// lost_timeout, no initial pose, or no map). A LOST localizer searches around its estimate on every scan.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tb3_fsr/common/occupancy_grid.h"
#include "tb3_fsr/common/pose.h"
#include "tb3_fsr/localization/correlative_search.h"
#include "tb3_fsr/localization/distance_field.h"
#include "tb3_fsr/localization/range_scan.h"
#include "tb3_fsr/localization/scan_matcher.h"

namespace tb3_fsr {

// Values of tb3_fsr/LocalizationStatus.state.
enum class LocalizationState : uint8_t { kOk = 0, kDegraded = 1, kLost = 2 };
const char* toString(LocalizationState state);

// Standard deviations of the odometry's error, as the simulator's noise model and amcl's differential
// model: rotation from rotation (rad per sqrt(rad)), rotation from translation (rad per sqrt(m)),
// translation from translation (m per sqrt(m)), translation from rotation (m per sqrt(rad)).
struct OdometryNoise {
  double alpha1 = 0.04, alpha2 = 0.02, alpha3 = 0.04, alpha4 = 0.01;
};

struct LocalizerParams {
  DistanceFieldParams field;
  ScanMatcherParams matcher;
  OdometryNoise odometry;
  double min_stddev_xy = 0.002;   // m, added per update: the map's own error keeps the estimate humble
  double min_stddev_yaw = 0.002;  // rad
  double initial_stddev_xy = 0.3;   // m, uncertainty of an initial pose
  double initial_stddev_yaw = 0.2;  // rad
  int min_returns = 30;           // fewer usable returns: no match (DEGRADED)
  double min_quality = 0.5;       // fraction of matched returns below which a match is rejected
  double min_constraint = 15.0;   // returns' worth in the weakest direction below which the state is DEGRADED
  double lost_timeout = 2.0;      // s without an accepted match -> LOST
  SearchWindow search;            // around an initial pose, and around the estimate while LOST
  int search_points = 90;         // returns scored per candidate of the search
  double search_truncation = 0.1; // m, distance at which a return stops counting in the search
};

// An empty string when the parameters (field and matcher included) are valid, else what is wrong.
std::string validate(const LocalizerParams& params);

struct LocalizerUpdate {
  LocalizationState state = LocalizationState::kLost;
  bool corrected = false;  // the scan moved the estimate (an accepted match)
  bool searched = false;   // a correlative search ran before the match
  int returns = 0;         // returns used
  double quality = 0.0;    // fraction of them on the map's surfaces
  double constraint = 0.0; // returns' worth in the weakest direction
  double time_since_match = 0.0;  // s
  std::string message;
};

class Localizer {
 public:
  // Throws std::invalid_argument for bad parameters.
  explicit Localizer(const LocalizerParams& params = {});

  // A new static map (throws std::invalid_argument for a bad grid). The estimate is kept.
  void setMap(const OccupancyGrid& grid);
  bool hasMap() const { return !field_.empty(); }
  const DistanceField& field() const { return field_; }

  // The robot is at `pose` (map frame) while odometry reads `odom`, at `time` (s): the estimate restarts
  // there with the initial uncertainty and the next scan searches around it. Throws for non-finite input.
  void seed(const Pose2D& pose, const Pose2D& odom, double time);
  bool seeded() const { return seeded_; }

  // One scan: `points` (robot frame) taken at `time` while odometry read `odom`. Before a seed or a map the
  // state is LOST and nothing moves.
  LocalizerUpdate update(double time, const Pose2D& odom, const std::vector<Point2D>& points);

  const Pose2D& mapToOdom() const { return map_to_odom_; }
  // The robot in the map frame at the last update (or seed).
  Pose2D pose() const { return compose(map_to_odom_, odom_); }
  // (x, y, theta) covariance of pose().
  const Eigen::Matrix3d& covariance() const { return covariance_; }
  LocalizationState state() const { return state_; }
  const LocalizerParams& params() const { return params_; }

 private:
  void predict(const Pose2D& odom);
  LocalizerUpdate finish(LocalizerUpdate u, double time);

  LocalizerParams params_;
  DistanceField field_;
  bool seeded_ = false;
  bool search_pending_ = false;
  Pose2D map_to_odom_;
  Pose2D odom_;  // odometry at the last update
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
  double last_match_time_ = 0.0;
  LocalizationState state_ = LocalizationState::kLost;
};

}  // namespace tb3_fsr
