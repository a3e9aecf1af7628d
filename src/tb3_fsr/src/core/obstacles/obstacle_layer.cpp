#include "tb3_fsr/obstacles/obstacle_layer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace tb3_fsr {

namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();

bool nonNegativeFinite(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

std::string validate(const ObstacleLayerParams& p) {
  if (!(std::isfinite(p.obstacle_range) && p.obstacle_range > 0.0)) return "obstacle_range must be finite and > 0";
  if (!(std::isfinite(p.raytrace_range) && p.raytrace_range > 0.0)) return "raytrace_range must be finite and > 0";
  if (!(std::isfinite(p.persistence) && p.persistence > 0.0)) return "persistence must be finite and > 0";
  if (!(std::isfinite(p.moving_persistence) && p.moving_persistence > 0.0))
    return "moving_persistence must be finite and > 0";
  if (!nonNegativeFinite(p.moving_window)) return "moving_window must be finite and >= 0";
  if (!nonNegativeFinite(p.moving_clearance)) return "moving_clearance must be finite and >= 0";
  if (p.moving_evidence < 1) return "moving_evidence must be >= 1";
  if (!nonNegativeFinite(p.static_margin)) return "static_margin must be finite and >= 0";
  if (!nonNegativeFinite(p.footprint_clearing)) return "footprint_clearing must be finite and >= 0";
  return {};
}

ObstacleLayer::ObstacleLayer(const Costmap& static_costmap, const ObstacleLayerParams& params)
    : params_(params), static_(static_costmap.grid()), combined_(static_costmap.grid()) {
  if (static_costmap.empty()) throw std::invalid_argument("obstacle layer: empty costmap");
  if (const std::string why = validate(params); !why.empty()) throw std::invalid_argument("obstacle layer: " + why);
  const std::size_t n = static_.data.size();
  near_static_.assign(n, 0);
  for (int y = 0; y < static_.height; ++y) {
    for (int x = 0; x < static_.width; ++x) {
      const Cell c{x, y};
      near_static_[static_.index(c)] =
          static_costmap.isLethal(c) || static_costmap.clearance(c) <= params.static_margin + 1e-9;
    }
  }
  state_.assign(n, kNone);
  marked_at_.assign(n, kNever);
  crossed_at_.assign(n, kNever);
  guard_.assign(n, 0);
  blob_scan_.assign(n, 0);
  evident_.assign(n, 0);
  near_return_.assign(n, 0);
  touched_.assign(n, 0);
  was_marked_.assign(n, 0);
}

void ObstacleLayer::setMark(int i, uint8_t state) {
  if (state_[i] == state) return;
  if (touched_[i] != updates_) {  // the first change of this update: remember what it was
    touched_[i] = updates_;
    was_marked_[i] = state_[i] != kNone;
    touched_list_.push_back(i);
  }
  state_[i] = state;
}

GridWindow ObstacleLayer::commit() {
  GridWindow changed;
  for (int i : touched_list_) {
    const bool marked = state_[i] != kNone;
    if (marked == (was_marked_[i] != 0)) continue;
    combined_.data[i] = marked ? OccupancyGrid::kOccupied : static_.data[i];
    changed.include(Cell{i % combined_.width, i / combined_.width});
  }
  touched_list_.clear();
  ++updates_;
  return changed;
}

void ObstacleLayer::stampAround(int index, int cells, std::vector<uint32_t>& stamps) const {
  const int w = combined_.width, h = combined_.height, x0 = index % w, y0 = index / w;
  for (int y = std::max(0, y0 - cells); y <= std::min(h - 1, y0 + cells); ++y)
    for (int x = std::max(0, x0 - cells); x <= std::min(w - 1, x0 + cells); ++x)
      if ((x - x0) * (x - x0) + (y - y0) * (y - y0) <= cells * cells) stamps[y * w + x] = scans_;
}

GridWindow ObstacleLayer::addScan(const PlacedScan& scan) {
  const Point2D origin = position(scan.sensor);
  const Cell from = combined_.worldToCell(origin.x, origin.y);
  if (!combined_.contains(from)) return expire(scan.time);  // the sensor is off the map: nothing to place
  ++scans_;
  const auto cellAt = [&](double range, double c, double s) {
    return combined_.worldToCell(origin.x + range * c, origin.y + range * s);
  };
  // Where each beam ends and what it hit (the mapped obstacles' returns too: they guard their neighbours).
  struct Beam {
    Cell end;
    double c, s;
  };
  std::vector<Beam> beams;
  std::vector<int> returns, hits;
  std::vector<uint8_t> deep_free;  // per hit: the cell two cells beyond the return was seen free lately
  for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
    const double r = scan.ranges[b];
    if (std::isnan(r)) continue;
    const double a = scan.sensor.theta + scan.angle_min + static_cast<double>(b) * scan.angle_increment;
    const double c = std::cos(a), s = std::sin(a);
    const bool no_return = r > scan.range_max;  // +inf: nothing within range
    const bool too_close = r < scan.range_min;  // -inf: an obstacle at range_min; nothing to clear
    const double at = too_close ? scan.range_min : r;
    if (!too_close)
      beams.push_back({cellAt(no_return ? params_.raytrace_range : std::min(at, params_.raytrace_range), c, s), c, s});
    if (no_return) continue;
    const Cell cell = cellAt(at, c, s);
    if (!combined_.contains(cell)) continue;
    const int i = combined_.index(cell);
    returns.push_back(i);
    if (at <= params_.obstacle_range && !near_static_[i]) {
      hits.push_back(i);
      const Cell deep = cellAt(at + 2.0 * combined_.resolution, c, s);
      deep_free.push_back(combined_.contains(deep) &&
                          scan.time - crossed_at_[combined_.index(deep)] <= params_.moving_window);
    }
  }
  // Beams clear what they cross, except right next to a return (a beam grazing an obstacle's face crosses its
  // cells). They see free only the cells they cross near the centre (a beam through a cell's corner says nothing
  // of a face in the cell) and beyond moving_clearance of every return (range noise, pose error).
  const int guard_cells = static_cast<int>(std::ceil(params_.moving_clearance / combined_.resolution));
  for (int i : returns) {
    stampAround(i, 1, guard_);
    stampAround(i, guard_cells, near_return_);
  }
  const double res = combined_.resolution;
  std::vector<int> seen_free;
  for (const Beam& beam : beams) {
    cv::LineIterator it(cv::Size(combined_.width, combined_.height), cv::Point(from.x, from.y),
                        cv::Point(beam.end.x, beam.end.y), 8);
    for (int k = 0; k + 1 < it.count; ++k, ++it) {  // the end cell holds the return
      const int i = combined_.index({it.pos().x, it.pos().y});
      if (guard_[i] == scans_) continue;
      setMark(i, kNone);
      if (near_return_[i] == scans_) continue;
      const Point2D centre = combined_.cellToWorld({it.pos().x, it.pos().y});
      const double off = std::abs(beam.c * (centre.y - origin.y) - beam.s * (centre.x - origin.x));
      if (off <= 0.25 * res) seen_free.push_back(i);
    }
  }
  // A return on a cell seen free by an earlier scan not long ago, the space behind it too, is evidence of motion
  // (a face first seen under pose error has its inside never seen); a blob of recent marks with at least
  // moving_evidence such returns (or already moving) is a moving obstacle as a whole, its first sighting too. A
  // mark that is moving stays so while it is seen.
  for (std::size_t k = 0; k < hits.size(); ++k) {
    const int i = hits[k];
    if (deep_free[k] && scan.time - crossed_at_[i] <= params_.moving_window) evident_[i] = scans_;
    marked_at_[i] = scan.time;
    if (state_[i] == kNone) setMark(i, kStill);
  }
  const int w = combined_.width, h = combined_.height;
  std::vector<int> blob;
  for (int start : hits) {
    if (blob_scan_[start] == scans_) continue;
    blob.assign(1, start);
    blob_scan_[start] = scans_;
    int evidence = 0;
    bool moving = false;
    for (std::size_t q = 0; q < blob.size(); ++q) {
      const int i = blob[q];
      moving = moving || state_[i] == kMoving;
      evidence += evident_[i] == scans_ ? 1 : 0;
      const int x = i % w, y = i / w;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int j = ny * w + nx;
          if (state_[j] == kNone || blob_scan_[j] == scans_ || scan.time - marked_at_[j] > params_.moving_persistence)
            continue;
          blob_scan_[j] = scans_;
          blob.push_back(j);
        }
      }
    }
    if (moving || evidence >= params_.moving_evidence)
      for (int i : blob) setMark(i, kMoving);
  }
  for (int i : seen_free) crossed_at_[i] = scan.time;
  if (scan.robot && params_.footprint_clearing > 0.0) unmarkWithin(*scan.robot, params_.footprint_clearing);
  forget(scan.time);
  return commit();
}

void ObstacleLayer::forget(double time) {
  for (std::size_t i = 0; i < state_.size(); ++i) {
    if (state_[i] == kNone) continue;
    const double keep = state_[i] == kMoving ? params_.moving_persistence : params_.persistence;
    if (time - marked_at_[i] > keep) setMark(static_cast<int>(i), kNone);
  }
}

GridWindow ObstacleLayer::expire(double time) {
  forget(time);
  return commit();
}

GridWindow ObstacleLayer::clear(const Point2D& centre, double radius) {
  unmarkWithin(centre, radius);
  return commit();
}

void ObstacleLayer::unmarkWithin(const Point2D& centre, double radius) {
  // The cells of the disc's bounding box (all of them for an infinite radius); NaN unmarks nothing.
  if (!(radius >= 0.0) || !std::isfinite(centre.x) || !std::isfinite(centre.y)) return;
  const auto cellRange = [&](double c, double origin, int n, int& lo, int& hi) {
    const double res = combined_.resolution;
    lo = static_cast<int>(std::clamp(std::floor((c - radius - origin) / res), 0.0, static_cast<double>(n - 1)));
    hi = static_cast<int>(std::clamp(std::floor((c + radius - origin) / res), 0.0, static_cast<double>(n - 1)));
  };
  int x0, x1, y0, y1;
  cellRange(centre.x, combined_.origin.x, combined_.width, x0, x1);
  cellRange(centre.y, combined_.origin.y, combined_.height, y0, y1);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const int i = combined_.index({x, y});
      if (state_[i] != kNone && distance(combined_.cellToWorld({x, y}), centre) <= radius) setMark(i, kNone);
    }
  }
}

std::size_t ObstacleLayer::markedCount() const {
  std::size_t n = 0;
  for (uint8_t s : state_) n += s != kNone;
  return n;
}

std::vector<Cell> ObstacleLayer::movingCells() const {
  std::vector<Cell> out;
  for (std::size_t i = 0; i < state_.size(); ++i)
    if (state_[i] == kMoving) out.push_back({static_cast<int>(i) % combined_.width, static_cast<int>(i) / combined_.width});
  return out;
}

}  // namespace tb3_fsr
