#include "tb3_fsr/control/blended_route.h"

#include <algorithm>

#include "tb3_fsr/common/path.h"

namespace tb3_fsr {

std::string validate(const BlendParams& p) {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(p.max_deviation)) return "blend max_deviation must be finite and > 0";
  if (!positive(p.min_blend)) return "blend min_blend must be finite and > 0";
  if (!positive(p.max_turn) || p.max_turn >= M_PI) return "blend max_turn must be in (0, pi)";
  if (!positive(p.check_spacing)) return "blend check_spacing must be finite and > 0";
  if (!(p.shrink > 0.0 && p.shrink < 1.0)) return "blend shrink must be in (0, 1)";
  return {};
}

ClothoidPairShape clothoidPairShape(double turn) {
  const double a = std::abs(turn);
  // First half of a pair of unit length: the curvature rises from 0 to 2 a over 0.5 m (sharpness 4 a).
  const PathPoint middle = clothoidPoint({{0.0, 0.0}, 0.0, 0.0}, 4.0 * a, 0.5);
  // The vertex lies on the first segment where the pair's axis of symmetry (normal to it at the middle) meets it.
  return {middle.position.x + middle.position.y * std::tan(0.5 * a), middle.position.y / std::cos(0.5 * a)};
}

namespace {

// The two clothoids of the pair of `length` that turns by `turn`, appended to `path`.
void addPair(ClothoidPath& path, double turn, double length, std::size_t first_target, std::size_t second_target) {
  const double peak = 2.0 * turn / length;
  path.addClothoid(0.5 * length, peak, first_target);
  path.addClothoid(0.5 * length, 0.0, second_target);
}

bool pairClear(const Point2D& vertex, double heading, double turn, double offset, double length,
               const BlendParams& p, const SegmentCheck& check) {
  if (!check) return true;
  ClothoidPath pair({{vertex.x - offset * std::cos(heading), vertex.y - offset * std::sin(heading)}, heading, 0.0});
  addPair(pair, turn, length, 0, 0);
  const int n = std::max(2, static_cast<int>(std::ceil(length / p.check_spacing)));
  Point2D prev = pair.start().position;
  for (int i = 1; i <= n; ++i) {
    const Point2D next = pair.at(length * i / n).position;
    if (!check(prev, next)) return false;
    prev = next;
  }
  return true;
}

}  // namespace

BlendedRoute blendRoute(const std::vector<Point2D>& route, const BlendParams& p, const SegmentCheck& check) {
  // Distinct vertices, each with the route index of its last duplicate (the vertex is reached there).
  std::vector<Point2D> v;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < route.size(); ++i) {
    if (!v.empty() && distance(v.back(), route[i]) < kMinSegmentLength) {
      index.back() = i;
      continue;
    }
    v.push_back(route[i]);
    index.push_back(i);
  }
  BlendedRoute out;
  const std::size_t n = v.size();
  if (n < 2) return out;
  // The target (index in the plan's targets, route index - 1) of distinct vertex k.
  auto target = [&](std::size_t k) { return index[k] == 0 ? 0 : index[k] - 1; };

  std::vector<double> len(n - 1), dir(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    len[i] = distance(v[i], v[i + 1]);
    dir[i] = std::atan2(v[i + 1].y - v[i].y, v[i + 1].x - v[i].x);
  }
  // Per interior vertex: the offset d of its blend (0: straight through or a cusp) and the pair's length.
  std::vector<double> offset(n, 0.0), length(n, 0.0), turn(n, 0.0);
  std::vector<char> cusp(n, 0);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    turn[k] = angleDiff(dir[k], dir[k - 1]);
    if (std::abs(turn[k]) < 1e-9) continue;
    if (std::abs(turn[k]) > p.max_turn) {
      cusp[k] = 1;
      continue;
    }
    const ClothoidPairShape shape = clothoidPairShape(turn[k]);
    const double share_in = k == 1 ? len[0] : 0.5 * len[k - 1];
    const double share_out = k + 2 == n ? len[k] : 0.5 * len[k];
    for (double d = std::min({share_in, share_out, p.max_deviation * shape.offset / shape.deviation});
         d / shape.offset >= p.min_blend; d *= p.shrink) {
      if (pairClear(v[k], dir[k - 1], turn[k], d, d / shape.offset, p, check)) {
        offset[k] = d;
        length[k] = d / shape.offset;
        break;
      }
    }
    if (offset[k] == 0.0) cusp[k] = 1;
  }

  ClothoidPath path({v[0], dir[0], 0.0});
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::size_t k = i + 1;  // the vertex this segment ends at
    path.addLine(std::max(0.0, len[i] - offset[i] - offset[k]), target(k));
    if (k + 1 == n) break;
    if (cusp[k]) {
      ++out.cusps;
      out.sections.push_back(path);
      path = ClothoidPath({v[k], dir[k], 0.0});
    } else if (offset[k] > 0.0) {
      ++out.blended;
      addPair(path, turn[k], length[k], target(k), target(k + 1));
    }
  }
  out.sections.push_back(path);
  return out;
}

}  // namespace tb3_fsr
