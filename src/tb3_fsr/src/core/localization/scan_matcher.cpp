#include "tb3_fsr/localization/scan_matcher.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace tb3_fsr {

namespace {

bool positive(double value) { return value > 0.0 && std::isfinite(value); }

// Half the cost (Cauchy-weighted scan term plus prior) at `pose`; with H and g also the Gauss-Newton
// normal equations of the scan term alone (iteratively reweighted) and the inlier count.
struct ScanTerm {
  double cost = 0.0;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  int inliers = 0;
};

ScanTerm evaluateScan(const DistanceField& field, const std::vector<Point2D>& points, const Pose2D& pose,
                      const ScanMatcherParams& params, bool derivatives) {
  ScanTerm t;
  const double c2 = params.robust_scale * params.robust_scale;
  const double inv_s2 = 1.0 / (params.sigma * params.sigma);
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const Point2D& p : points) {
    const double qx = c * p.x - s * p.y, qy = s * p.x + c * p.y;
    const FieldSample f = field.sample(pose.x + qx, pose.y + qy);
    const double r2 = f.value * f.value;
    t.cost += 0.5 * c2 * std::log1p(r2 / c2) * inv_s2;
    if (!derivatives) continue;
    t.inliers += std::abs(f.value) < params.inlier_distance ? 1 : 0;
    const double w = inv_s2 / (1.0 + r2 / c2);
    const Eigen::Vector3d J(f.dx, f.dy, -f.dx * qy + f.dy * qx);
    t.H.noalias() += w * J * J.transpose();
    t.g.noalias() += w * f.value * J;
  }
  return t;
}

Eigen::Vector3d priorError(const Pose2D& pose, const Pose2D& mean) {
  return {pose.x - mean.x, pose.y - mean.y, angleDiff(pose.theta, mean.theta)};
}

}  // namespace

std::string validate(const ScanMatcherParams& p) {
  if (p.max_iterations < 1) return "max_iterations must be >= 1";
  if (!positive(p.sigma)) return "sigma must be positive";
  if (!positive(p.robust_scale)) return "robust_scale must be positive";
  if (!positive(p.inlier_distance)) return "inlier_distance must be positive";
  if (!positive(p.heading_length)) return "heading_length must be positive";
  if (!positive(p.tolerance)) return "tolerance must be positive";
  return {};
}

MatchResult matchScan(const DistanceField& field, const std::vector<Point2D>& points, const Pose2D& guess,
                      const Pose2D& prior_mean, const Eigen::Matrix3d& prior_information,
                      const ScanMatcherParams& params) {
  const std::string error = validate(params);
  if (!error.empty()) throw std::invalid_argument("scan matcher: " + error);
  if (field.empty()) throw std::invalid_argument("scan matcher: no map");
  if (!isFinite(guess) || !isFinite(prior_mean) || !prior_information.allFinite())
    throw std::invalid_argument("scan matcher: the guess and the prior must be finite");

  const auto total = [&](const ScanTerm& t, const Pose2D& pose) {
    const Eigen::Vector3d e = priorError(pose, prior_mean);
    return t.cost + 0.5 * e.dot(prior_information * e);
  };

  MatchResult result;
  result.points = static_cast<int>(points.size());
  Pose2D x{guess.x, guess.y, normalizeAngle(guess.theta)};
  ScanTerm term = evaluateScan(field, points, x, params, true);
  double cost = total(term, x);
  double lambda = 1e-4;  // Levenberg-Marquardt damping, relative to the diagonal
  for (int it = 0; it < params.max_iterations; ++it) {
    result.iterations = it + 1;
    const Eigen::Matrix3d H = term.H + prior_information;
    const Eigen::Vector3d g = term.g + prior_information * priorError(x, prior_mean);
    Eigen::Matrix3d A = H;
    A.diagonal() += lambda * H.diagonal() + Eigen::Vector3d::Constant(1e-9);
    const Eigen::Vector3d step = -A.ldlt().solve(g);
    if (!step.allFinite()) break;
    const Pose2D candidate{x.x + step.x(), x.y + step.y(), normalizeAngle(x.theta + step.z())};
    const double candidate_cost = total(evaluateScan(field, points, candidate, params, false), candidate);
    if (candidate_cost <= cost) {
      x = candidate;
      term = evaluateScan(field, points, x, params, true);
      cost = total(term, x);
      lambda = std::max(lambda * 0.1, 1e-9);
      if (step.head<2>().norm() < params.tolerance && std::abs(step.z()) < params.tolerance) {
        result.converged = true;
        break;
      }
    } else {
      lambda *= 10.0;
      if (lambda > 1e6) {  // no descent left: a minimum up to the field's resolution
        result.converged = true;
        break;
      }
    }
  }

  result.pose = x;
  result.information = term.H;
  result.inliers = term.inliers;
  result.quality = points.empty() ? 0.0 : static_cast<double>(term.inliers) / points.size();
  Eigen::Matrix3d posterior = term.H + prior_information;
  posterior.diagonal() += Eigen::Vector3d::Constant(1e-12);
  result.covariance = posterior.inverse();
  const Eigen::Vector3d scale(1.0, 1.0, 1.0 / params.heading_length);
  const Eigen::Matrix3d scaled = scale.asDiagonal() * term.H * scale.asDiagonal();
  result.constraint =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scaled, Eigen::EigenvaluesOnly).eigenvalues()(0) *
      params.sigma * params.sigma;
  return result;
}

}  // namespace tb3_fsr
