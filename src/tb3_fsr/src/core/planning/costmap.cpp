#include "tb3_fsr/planning/costmap.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace tb3_fsr {

namespace {
// Tolerance (in cells) for comparing distances and crossing times: a distance of exactly
// inflation_radius blocks, a segment through a cell corner touches both side cells.
constexpr double kEps = 1e-9;
}  // namespace

Costmap::Costmap(const OccupancyGrid& grid, const CostmapParams& params) : grid_(grid), params_(params) {
  if (const std::string why = gridError(grid, std::numeric_limits<std::size_t>::max()); !why.empty())
    throw std::invalid_argument("costmap: " + why);
  if (!(params.inflation_radius >= 0.0) || !(params.footprint_radius >= 0.0)) {
    throw std::invalid_argument("costmap: inflation and footprint radii must be >= 0");
  }
  const size_t n = grid.data.size();
  lethal_.resize(n);
  for (size_t i = 0; i < n; ++i) lethal_[i] = lethalValue(grid.data[i]) ? 1 : 0;
  clearance_.resize(n);
  blocked_.resize(n);
  const GridWindow all{0, 0, grid.width - 1, grid.height - 1};
  inflate(all, all, std::numeric_limits<double>::infinity());
  labelComponents();
}

bool Costmap::lethalValue(int8_t v) const {
  // map_server's trinary values are 0/100; anything above the midpoint counts as an obstacle.
  return v > 50 || (v < 0 && !params_.allow_unknown);
}

int Costmap::inflationCells() const {
  return static_cast<int>(std::ceil(params_.inflation_radius / grid_.resolution - kEps)) + 1;
}

void Costmap::inflate(const GridWindow& source, const GridWindow& target, double cap) {
  const int w = source.width(), h = source.height();
  cv::Mat in(h, w, CV_8U);
  for (int y = 0; y < h; ++y) {
    const uint8_t* lethal = &lethal_[grid_.index({source.min_x, source.min_y + y})];
    uint8_t* row = in.ptr<uint8_t>(y);
    for (int x = 0; x < w; ++x) row[x] = lethal[x] ? 0 : 255;
  }
  // Exact Euclidean distance (in cells) from every cell centre to the nearest lethal cell centre.
  cv::Mat dist;
  cv::distanceTransform(in, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const double radius_cells = params_.inflation_radius / grid_.resolution;
  for (int y = target.min_y; y <= target.max_y; ++y) {
    const float* d = dist.ptr<float>(y - source.min_y) - source.min_x;
    for (int x = target.min_x; x <= target.max_x; ++x) {
      const size_t i = static_cast<size_t>(grid_.index({x, y}));
      clearance_[i] = static_cast<float>(std::min<double>(d[x] * grid_.resolution, cap));
      blocked_[i] = (lethal_[i] || d[x] <= radius_cells + kEps) ? 1 : 0;
    }
  }
}

GridWindow Costmap::update(const OccupancyGrid& grid, const GridWindow& changed) {
  if (grid.width != grid_.width || grid.height != grid_.height || grid.resolution != grid_.resolution ||
      grid.origin.x != grid_.origin.x || grid.origin.y != grid_.origin.y || grid.data.size() != grid_.data.size())
    throw std::invalid_argument("costmap update: the grid's geometry differs from the costmap's");
  const GridWindow window = changed.grown(0, grid_.width, grid_.height);
  if (window.empty()) return {};
  for (int y = window.min_y; y <= window.max_y; ++y) {
    for (int x = window.min_x; x <= window.max_x; ++x) {
      const int i = grid_.index({x, y});
      grid_.data[i] = grid.data[i];
      lethal_[i] = lethalValue(grid.data[i]) ? 1 : 0;
    }
  }
  // A cell's inflation can change only within the inflation radius of a changed cell; its distance up to the
  // horizon needs the lethal cells up to the horizon around it.
  const int reach = inflationCells();
  const GridWindow affected = window.grown(reach, grid_.width, grid_.height);
  inflate(affected.grown(reach, grid_.width, grid_.height), affected, clearanceHorizon());
  labelComponents();
  return affected;
}

void Costmap::labelComponents() {
  // OpenCV's labelling (4-connected, as the planners move between free cells) runs after every obstacle-layer
  // update: a queue-based flood fill of the whole grid cost the planner node tens of ms per scan at 2.5 cm.
  const int w = grid_.width, h = grid_.height;
  const cv::Mat blocked(h, w, CV_8U, blocked_.data());
  cv::Mat free_mask = blocked == 0;
  component_.resize(blocked_.size());
  cv::Mat labels(h, w, CV_32S, component_.data());  // written in place: the size and type already match
  cv::connectedComponents(free_mask, labels, 4, CV_32S);
  labels -= 1;  // OpenCV's label 0 is the background (blocked): -1 here, the components count from 0
  free_count_ = static_cast<size_t>(cv::countNonZero(free_mask));
  if (free_count_ == 0) {
    free_min_ = free_max_ = {grid_.origin.x, grid_.origin.y};
    return;
  }
  const cv::Rect box = cv::boundingRect(free_mask);
  free_min_ = {grid_.origin.x + box.x * grid_.resolution, grid_.origin.y + box.y * grid_.resolution};
  free_max_ = {grid_.origin.x + (box.x + box.width) * grid_.resolution,
               grid_.origin.y + (box.y + box.height) * grid_.resolution};
}

bool Costmap::isUnknown(const Point2D& p) const {
  const Cell c = cellOf(p);
  return grid_.contains(c) && grid_.at(c) < 0;
}

bool Costmap::isFootprintFree(const Point2D& p) const {
  const Cell c = cellOf(p);
  return grid_.contains(c) && !isLethal(c) && clearance(c) >= params_.footprint_radius;
}

// Visits, in order from a to b, every cell the segment touches (a supercover traversal): at a cell
// corner both side cells are visited before the diagonal one. Cells outside the map fail; test(index)
// decides for the others, and the walk stops at the first failure. The cell index is stepped along with
// the cell, and only the coordinate that moves is bounds-checked. The end cell must pass end_test (a
// necessary condition of test) before the walk, so that a blocked end (an extension into an obstacle, a
// shortcut across one) fails at once.
template <typename CellTest, typename EndTest>
bool Costmap::traverse(const Point2D& a, const Point2D& b, CellTest&& test, EndTest&& end_test) const {
  const double ux = (a.x - grid_.origin.x) / grid_.resolution, uy = (a.y - grid_.origin.y) / grid_.resolution;
  const double vx = (b.x - grid_.origin.x) / grid_.resolution, vy = (b.y - grid_.origin.y) / grid_.resolution;
  Cell c{static_cast<int>(std::floor(ux)), static_cast<int>(std::floor(uy))};
  const Cell end{static_cast<int>(std::floor(vx)), static_cast<int>(std::floor(vy))};
  if (!grid_.contains(c) || !grid_.contains(end) || !end_test(grid_.index(end))) return false;
  const auto w = static_cast<unsigned>(grid_.width), h = static_cast<unsigned>(grid_.height);
  const auto inX = [w](int x) { return static_cast<unsigned>(x) < w; };
  const auto inY = [h](int y) { return static_cast<unsigned>(y) < h; };
  ptrdiff_t i = static_cast<ptrdiff_t>(c.y) * grid_.width + c.x;
  if (!test(i)) return false;
  const double dx = vx - ux, dy = vy - uy;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const ptrdiff_t di = sx, dj = sy * static_cast<ptrdiff_t>(grid_.width);
  const double inf = std::numeric_limits<double>::infinity();
  // Parameter t in [0, 1] along the segment at which the next vertical / horizontal cell boundary is crossed.
  const double t_dx = dx != 0.0 ? std::abs(1.0 / dx) : inf;
  const double t_dy = dy != 0.0 ? std::abs(1.0 / dy) : inf;
  double t_x = dx != 0.0 ? ((sx > 0 ? std::floor(ux) + 1.0 - ux : ux - std::floor(ux)) * t_dx) : inf;
  double t_y = dy != 0.0 ? ((sy > 0 ? std::floor(uy) + 1.0 - uy : uy - std::floor(uy)) * t_dy) : inf;
  // One step per cell boundary between the end cells (two at a corner), which also bounds the walk when
  // floating-point ties blur the order of the crossings.
  for (int left = std::abs(end.x - c.x) + std::abs(end.y - c.y); left > 0; --left) {
    if (std::min(t_x, t_y) > 1.0) break;  // b lies exactly on a boundary already reached
    const double gap = t_x - t_y;
    if (gap < -kEps) {
      c.x += sx;
      if (!inX(c.x)) return false;
      i += di;
      t_x += t_dx;
    } else if (gap > kEps) {
      c.y += sy;
      if (!inY(c.y)) return false;
      i += dj;
      t_y += t_dy;
    } else {
      // Through a corner: both side cells are touched.
      if (!inX(c.x + sx) || !inY(c.y + sy) || !test(i + di) || !test(i + dj)) return false;
      c.x += sx, c.y += sy;
      i += di + dj;
      t_x += t_dx, t_y += t_dy;
      --left;
    }
    if (!test(i)) return false;
  }
  return true;
}

bool Costmap::isSegmentFree(const Point2D& a, const Point2D& b) const {
  const auto free = [this](ptrdiff_t i) { return blocked_[i] == 0; };
  return traverse(a, b, free, free);
}

bool Costmap::isEscapeSegmentFree(const Point2D& start, const Point2D& b) const {
  const auto escapable = [this](ptrdiff_t i) { return lethal_[i] == 0 && clearance_[i] >= params_.footprint_radius; };
  bool escaping = true;
  return traverse(
      start, b,
      [this, &escaping, &escapable](ptrdiff_t i) {
        if (blocked_[i] == 0) {
          escaping = false;
          return true;
        }
        return escaping && escapable(i);
      },
      [this, &escapable](ptrdiff_t i) { return blocked_[i] == 0 || escapable(i); });
}

std::vector<int> Costmap::startComponents(const Point2D& start) const {
  const Cell s = cellOf(start);
  if (isFree(s)) return {component(s)};
  std::vector<int> found;
  if (!isFootprintFree(start)) return found;
  // Flood the footprint-free inflated cells around the start (the zone can be at most the inflation
  // radius deep) and collect the free components they touch.
  const int reach = static_cast<int>(std::ceil(params_.inflation_radius / grid_.resolution)) + 1;
  std::vector<Cell> queue{s};
  std::vector<uint8_t> seen(static_cast<size_t>((2 * reach + 1) * (2 * reach + 1)), 0);
  auto seenAt = [&](const Cell& c) -> uint8_t& { return seen[(c.y - s.y + reach) * (2 * reach + 1) + c.x - s.x + reach]; };
  seenAt(s) = 1;
  for (size_t q = 0; q < queue.size(); ++q) {
    const Cell c = queue[q];
    const Cell neighbours[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
    for (const Cell& nb : neighbours) {
      if (std::abs(nb.x - s.x) > reach || std::abs(nb.y - s.y) > reach || !grid_.contains(nb) || seenAt(nb)) continue;
      seenAt(nb) = 1;
      if (isFree(nb)) {
        if (std::find(found.begin(), found.end(), component(nb)) == found.end()) found.push_back(component(nb));
      } else if (!isLethal(nb) && clearance(nb) >= params_.footprint_radius) {
        queue.push_back(nb);
      }
    }
  }
  return found;
}

int8_t Costmap::value(const Cell& c) const {
  const int i = grid_.index(c);
  const bool unknown = grid_.data[i] < 0;
  if (lethal_[i]) return unknown ? OccupancyGrid::kUnknown : kLethalValue;
  if (blocked_[i]) return kInflatedValue;
  return unknown ? OccupancyGrid::kUnknown : kFreeValue;
}

OccupancyGrid Costmap::toOccupancyGrid() const {
  OccupancyGrid out = grid_;
  for (int y = 0; y < grid_.height; ++y)
    for (int x = 0; x < grid_.width; ++x) out.data[grid_.index({x, y})] = value({x, y});
  return out;
}

}  // namespace tb3_fsr
