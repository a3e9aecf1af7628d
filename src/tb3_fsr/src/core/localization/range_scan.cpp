#include "tb3_fsr/localization/range_scan.h"

#include <cmath>
#include <stdexcept>

namespace tb3_fsr {

std::vector<Point2D> thinned(const std::vector<Point2D>& points, int max_points) {
  if (max_points <= 0 || points.size() <= static_cast<size_t>(max_points)) return points;
  std::vector<Point2D> out;
  out.reserve(max_points);
  // Evenly spread over the scan: index floor(k * n / max_points).
  for (int k = 0; k < max_points; ++k) out.push_back(points[static_cast<size_t>(k) * points.size() / max_points]);
  return out;
}

ScanPoints scanPoints(const RangeScan& scan, const Pose2D& mount, int max_points) {
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment) || !std::isfinite(scan.range_max) ||
      !(scan.range_min >= 0.0) || !(scan.range_max > scan.range_min))
    throw std::invalid_argument("scan: angles must be finite and 0 <= range_min < range_max");
  if (!isFinite(mount)) throw std::invalid_argument("scan: the laser mount pose must be finite");
  ScanPoints out;
  out.beams = static_cast<int>(scan.ranges.size());
  std::vector<Point2D> points;
  points.reserve(scan.ranges.size());
  const double c = std::cos(mount.theta), s = std::sin(mount.theta);
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!(r >= scan.range_min && r < scan.range_max)) continue;  // false for NaN and +-inf too
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double lx = r * std::cos(a), ly = r * std::sin(a);
    points.push_back({mount.x + c * lx - s * ly, mount.y + s * lx + c * ly});
  }
  out.returns = static_cast<int>(points.size());
  out.points = thinned(points, max_points);
  return out;
}

}  // namespace tb3_fsr
