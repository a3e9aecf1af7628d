#include "tb3_fsr/tools/building_maps.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "tb3_fsr/common/random.h"

namespace tb3_fsr {

namespace {

constexpr double kOuterWall = 0.2;  // m
constexpr double kWall = 0.15;      // m, inner walls
constexpr double kDoorMargin = 0.3;  // m, from a door to the room's corner

struct Rect {
  double x0, y0, x1, y1;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

// Sets the cells whose centres lie in [x0, x1) x [y0, y1).
void paint(OccupancyGrid& g, const Rect& r, int8_t value) {
  const double res = g.resolution;
  const int cx0 = std::max(0, static_cast<int>(std::ceil(r.x0 / res - 0.5)));
  const int cy0 = std::max(0, static_cast<int>(std::ceil(r.y0 / res - 0.5)));
  const int cx1 = std::min(g.width, static_cast<int>(std::ceil(r.x1 / res - 0.5)));
  const int cy1 = std::min(g.height, static_cast<int>(std::ceil(r.y1 / res - 0.5)));
  for (int y = cy0; y < cy1; ++y) {
    for (int x = cx0; x < cx1; ++x) g.at({x, y}) = value;
  }
}

void wall(OccupancyGrid& g, const Rect& r) { paint(g, r, OccupancyGrid::kOccupied); }
void carve(OccupancyGrid& g, const Rect& r) { paint(g, r, OccupancyGrid::kFree); }

OccupancyGrid walledFloor(double width, double height, double resolution) {
  const int w = static_cast<int>(std::lround(width / resolution)), h = static_cast<int>(std::lround(height / resolution));
  OccupancyGrid g(w, h, resolution, Pose2D{}, OccupancyGrid::kFree);
  const double W = w * resolution, H = h * resolution;
  wall(g, {0, 0, W, kOuterWall});
  wall(g, {0, H - kOuterWall, W, H});
  wall(g, {0, 0, kOuterWall, H});
  wall(g, {W - kOuterWall, 0, W, H});
  return g;
}

// Up to `count` boxes of the given size range placed at random inside `area` (clipped to it).
void scatterBoxes(OccupancyGrid& g, std::mt19937_64& rng, const Rect& area, int count, double min_side, double max_side) {
  if (area.width() <= min_side || area.height() <= min_side) return;
  for (int k = 0; k < count; ++k) {
    const double w = std::min(uniform(rng, min_side, max_side), area.width());
    const double h = std::min(uniform(rng, min_side, max_side), area.height());
    const double x = uniform(rng, area.x0, area.x1 - w), y = uniform(rng, area.y0, area.y1 - h);
    wall(g, {x, y, x + w, y + h});
  }
}

// Corridor positions along one axis: `count` corridors spread evenly with jitter, as [lo, hi) bands.
std::vector<std::pair<double, double>> corridors(std::mt19937_64& rng, double extent, int count, double jitter,
                                                 double min_width, double max_width) {
  std::vector<std::pair<double, double>> out;
  for (int i = 0; i < count; ++i) {
    const double centre = extent * (i + 0.5) / count + uniform(rng, -jitter, jitter);
    const double half = uniform(rng, min_width, max_width) / 2;
    out.emplace_back(centre - half, centre + half);
  }
  return out;
}

// The intervals between the corridors and the outer walls.
std::vector<std::pair<double, double>> between(const std::vector<std::pair<double, double>>& bands, double extent) {
  std::vector<std::pair<double, double>> out;
  double lo = kOuterWall;
  for (const auto& b : bands) {
    out.emplace_back(lo, b.first);
    lo = b.second;
  }
  out.emplace_back(lo, extent - kOuterWall);
  return out;
}

struct BlockSides {
  bool below, above, left, right;  // a corridor on that side
};

// Desk clusters on a lattice with 1.0-1.4 m gangways; the walls facing corridors get two wide openings each.
void openPlan(OccupancyGrid& g, std::mt19937_64& rng, const Rect& inner) {
  const double cw = 2.8, ch = 1.4, gx = uniform(rng, 1.4, 1.8), gy = uniform(rng, 1.4, 1.8);
  for (double x = inner.x0 + 1.2; x + cw <= inner.x1 - 1.2; x += cw + gx) {
    for (double y = inner.y0 + 1.2; y + ch <= inner.y1 - 1.2; y += ch + gy) {
      if (uniform01(rng) < 0.8) wall(g, {x, y, x + cw, y + ch});
    }
  }
}

// A door of 0.9-1.1 m somewhere along [lo, hi) through the wall strip `strip` (horizontal when along x).
void door(OccupancyGrid& g, std::mt19937_64& rng, double lo, double hi, const Rect& strip, bool along_x, double width = 0.0) {
  const double w = width > 0.0 ? width : uniform(rng, 0.9, 1.1);
  if (hi - lo < w + 2 * kDoorMargin) return;
  const double c = uniform(rng, lo + kDoorMargin + w / 2, hi - kDoorMargin - w / 2);
  // Widened by a cell across the wall so that no sliver of it survives rounding.
  const double e = g.resolution;
  carve(g, along_x ? Rect{c - w / 2, strip.y0 - e, c + w / 2, strip.y1 + e} : Rect{strip.x0 - e, c - w / 2, strip.x1 + e, c + w / 2});
}

void rooms(OccupancyGrid& g, std::mt19937_64& rng, const Rect& block, const Rect& inner, const BlockSides& sides) {
  // Strips of the walls toward the corridors, as drawn by the caller.
  const Rect bottom{block.x0, block.y0, block.x1, block.y0 + kWall}, top{block.x0, block.y1 - kWall, block.x1, block.y1};
  const Rect left{block.x0, block.y0, block.x0 + kWall, block.y1}, right{block.x1 - kWall, block.y0, block.x1, block.y1};
  const bool two_rows = inner.height() >= 11.0;
  const double split = two_rows ? inner.y0 + inner.height() / 2 + uniform(rng, -1.0, 1.0) : inner.y1;
  const Rect split_wall{inner.x0, split - kWall / 2, inner.x1, split + kWall / 2};
  if (two_rows) wall(g, split_wall);
  for (int row = 0; row < (two_rows ? 2 : 1); ++row) {
    const double y0 = row == 0 ? inner.y0 : split + kWall / 2, y1 = row == 0 ? (two_rows ? split - kWall / 2 : inner.y1) : inner.y1;
    const bool faces_below = row == 0 && sides.below, faces_above = (row == 1 || !two_rows) && sides.above;
    double x = inner.x0;
    bool first = true;
    while (x < inner.x1 - 1e-9) {
      double w = uniform(rng, 3.0, 6.0);
      if (inner.x1 - (x + w) < 3.0) w = inner.x1 - x;
      const Rect room{x, y0, x + w, y1};
      const bool last = room.x1 >= inner.x1 - 1e-9;
      if (!last) wall(g, {room.x1 - kWall / 2, y0, room.x1 + kWall / 2, y1});
      // The door to a corridor (or to the room across when the row faces none).
      if (faces_below && (!faces_above || uniform01(rng) < 0.5)) door(g, rng, room.x0, room.x1, bottom, true);
      else if (faces_above) door(g, rng, room.x0, room.x1, top, true);
      else door(g, rng, room.x0, room.x1, split_wall, true);
      if (first && sides.left && uniform01(rng) < 0.5) door(g, rng, y0, y1, left, false);
      if (last && sides.right && uniform01(rng) < 0.5) door(g, rng, y0, y1, right, false);
      if (!last && uniform01(rng) < 0.3) door(g, rng, y0, y1, {room.x1 - kWall / 2, y0, room.x1 + kWall / 2, y1}, false);
      // Furniture inset from the walls, so that the doors and a way round stay open.
      const Rect inset{room.x0 + 0.7, room.y0 + 0.7, room.x1 - 0.7, room.y1 - 0.7};
      scatterBoxes(g, rng, inset, static_cast<int>(uniform(rng, 0.0, 3.99)), 0.5, 1.6);
      x = room.x1;
      first = false;
    }
  }
}

void checkFloor(double width, double height, double resolution, double min_width, double min_height) {
  if (!(width >= min_width) || !(height >= min_height) || !(resolution > 0.0) || resolution > 0.2) {
    throw std::invalid_argument("benchmark map: floor too small or resolution outside (0, 0.2] m");
  }
}

}  // namespace

OccupancyGrid officeFloorMap(const OfficeFloorParams& p) {
  checkFloor(p.width, p.height, p.resolution, 20.0, 12.0);
  OccupancyGrid g = walledFloor(p.width, p.height, p.resolution);
  const double W = g.width * p.resolution, H = g.height * p.resolution;
  std::mt19937_64 rng(p.seed);
  const auto rows = corridors(rng, H, std::max(1, static_cast<int>(H / 16.0)), 1.5, 1.8, 2.4);
  const auto cols = corridors(rng, W, std::max(1, static_cast<int>(W / 22.0)), 3.0, 1.6, 2.2);
  const auto ys = between(rows, H), xs = between(cols, W);
  for (size_t by = 0; by < ys.size(); ++by) {
    for (size_t bx = 0; bx < xs.size(); ++bx) {
      const Rect block{xs[bx].first, ys[by].first, xs[bx].second, ys[by].second};
      const BlockSides sides{by > 0, by + 1 < ys.size(), bx > 0, bx + 1 < xs.size()};
      if (sides.below) wall(g, {block.x0, block.y0, block.x1, block.y0 + kWall});
      if (sides.above) wall(g, {block.x0, block.y1 - kWall, block.x1, block.y1});
      if (sides.left) wall(g, {block.x0, block.y0, block.x0 + kWall, block.y1});
      if (sides.right) wall(g, {block.x1 - kWall, block.y0, block.x1, block.y1});
      const Rect inner{block.x0 + (sides.left ? kWall : 0.0), block.y0 + (sides.below ? kWall : 0.0),
                       block.x1 - (sides.right ? kWall : 0.0), block.y1 - (sides.above ? kWall : 0.0)};
      if (inner.width() >= 8.0 && inner.height() >= 6.0 && uniform01(rng) < 0.25) {
        openPlan(g, rng, inner);
        const Rect strips[4] = {{block.x0, block.y0, block.x1, block.y0 + kWall}, {block.x0, block.y1 - kWall, block.x1, block.y1},
                                {block.x0, block.y0, block.x0 + kWall, block.y1}, {block.x1 - kWall, block.y0, block.x1, block.y1}};
        const bool open[4] = {sides.below, sides.above, sides.left, sides.right};
        for (int s = 0; s < 4; ++s) {
          if (!open[s]) continue;
          const bool along_x = s < 2;
          for (int k = 0; k < 2; ++k) {
            door(g, rng, along_x ? block.x0 : block.y0, along_x ? block.x1 : block.y1, strips[s], along_x, 2.0);
          }
        }
      } else {
        rooms(g, rng, block, inner, sides);
      }
    }
  }
  // Clutter against the corridor walls (cabinets, plants): one box every 8 m or so.
  for (const auto& r : rows) {
    for (double x = kOuterWall + 2.0; x < W - 2.0; x += uniform(rng, 6.0, 10.0)) {
      const bool low = uniform01(rng) < 0.5;
      wall(g, {x, low ? r.first : r.second - 0.4, x + 0.4, low ? r.first + 0.4 : r.second});
    }
  }
  for (const auto& c : cols) {
    for (double y = kOuterWall + 2.0; y < H - 2.0; y += uniform(rng, 6.0, 10.0)) {
      const bool low = uniform01(rng) < 0.5;
      wall(g, {low ? c.first : c.second - 0.4, y, low ? c.first + 0.4 : c.second, y + 0.4});
    }
  }
  return g;
}

OccupancyGrid warehouseMap(const WarehouseParams& p) {
  checkFloor(p.width, p.height, p.resolution, 20.0, 16.0);
  if (!(p.min_aisle > 0.0) || !(p.max_aisle >= p.min_aisle)) {
    throw std::invalid_argument("benchmark map: aisles must satisfy 0 < min_aisle <= max_aisle");
  }
  OccupancyGrid g = walledFloor(p.width, p.height, p.resolution);
  const double W = g.width * p.resolution, H = g.height * p.resolution;
  std::mt19937_64 rng(p.seed);
  constexpr double kRackDepth = 1.1;  // a double rack, back to back
  constexpr double kDock = 6.0;       // m of open floor along the bottom wall
  const Rect racks{2.5, kDock + 1.5, W - 2.5, H - 2.5};
  // Cross aisles at the same x in every row of racks.
  std::vector<std::pair<double, double>> segments;
  for (double x = racks.x0; x < racks.x1;) {
    const double end = std::min(x + uniform(rng, 8.0, 14.0), racks.x1);
    if (end - x >= 3.0) segments.emplace_back(x, end);
    x = end + uniform(rng, 1.2, 2.0);
  }
  for (double y = racks.y0; y + kRackDepth <= racks.y1;) {
    const double aisle = uniform(rng, p.min_aisle, p.max_aisle);
    for (const auto& s : segments) {
      if (uniform01(rng) >= 0.06) wall(g, {s.first, y, s.second, y + kRackDepth});  // now and then a rack is missing
      // A pallet left in the aisle above turns it into two dead ends.
      if (y + kRackDepth + aisle + kRackDepth <= racks.y1 && uniform01(rng) < 0.08) {
        const double x = uniform(rng, s.first + 1.0, s.second - 1.5);
        wall(g, {x, y + kRackDepth, x + 0.5, y + kRackDepth + aisle});
      }
    }
    y += kRackDepth + aisle;
  }
  // Pallets on the dock, pillars along the top aisle.
  scatterBoxes(g, rng, {kOuterWall + 0.8, kOuterWall + 0.8, W - kOuterWall - 0.8, kDock}, static_cast<int>(W * kDock / 18.0), 0.8, 1.3);
  for (double x = 6.0; x < W - 2.0; x += 12.0) wall(g, {x, H - 1.6, x + 0.5, H - 1.1});
  return g;
}

}  // namespace tb3_fsr
