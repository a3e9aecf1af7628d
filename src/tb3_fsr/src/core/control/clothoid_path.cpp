#include "tb3_fsr/control/clothoid_path.h"

#include <algorithm>
#include <cmath>

namespace tb3_fsr {

namespace {

// 10-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kNodes[5] = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244, 0.8650633666889845,
                              0.9739065285171717};
constexpr double kWeights[5] = {0.2955242247147529, 0.2692667143759881, 0.2190863625159820, 0.1494513491505806,
                                0.0666713443086881};

}  // namespace

PathPoint clothoidPoint(const PathPoint& start, double sharpness, double length) {
  auto heading = [&](double u) { return start.heading + start.curvature * u + 0.5 * sharpness * u * u; };
  PathPoint p;
  p.heading = heading(length);
  p.curvature = start.curvature + sharpness * length;
  if (sharpness == 0.0 && start.curvature == 0.0) {
    p.position = {start.position.x + length * std::cos(start.heading),
                  start.position.y + length * std::sin(start.heading)};
    return p;
  }
  // One 10-point rule per quarter turn of heading variation at most (exact to rounding there).
  const double variation = std::abs(start.curvature) * length + 0.5 * std::abs(sharpness) * length * length;
  const int parts = 1 + static_cast<int>(variation / (0.5 * M_PI));
  const double half = 0.5 * length / parts;
  double x = 0.0, y = 0.0;
  for (int k = 0; k < parts; ++k) {
    const double mid = (2 * k + 1) * half;
    for (int i = 0; i < 5; ++i) {
      for (double sign : {-1.0, 1.0}) {
        const double h = heading(mid + sign * half * kNodes[i]);
        x += kWeights[i] * std::cos(h);
        y += kWeights[i] * std::sin(h);
      }
    }
  }
  p.position = {start.position.x + half * x, start.position.y + half * y};
  return p;
}

void ClothoidPath::add(double length, double sharpness, std::size_t target) {
  if (!(length > 0.0)) return;
  Piece p;
  p.s0 = length_;
  p.length = length;
  p.start = end_;
  p.sharpness = sharpness;
  p.target = target;
  pieces_.push_back(p);
  end_ = clothoidPoint(p.start, sharpness, length);
  length_ += length;
}

void ClothoidPath::addLine(double length, std::size_t target) {
  end_.curvature = 0.0;
  add(length, 0.0, target);
}

void ClothoidPath::addClothoid(double length, double end_curvature, std::size_t target) {
  if (!(length > 0.0)) return;
  add(length, (end_curvature - end_.curvature) / length, target);
  end_.curvature = end_curvature;  // exactly, whatever the rounding of sharpness * length
}

std::size_t ClothoidPath::pieceAt(double s) const {
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                                   [](double value, const Piece& p) { return value < p.s0; });
  return it == pieces_.begin() ? 0 : static_cast<std::size_t>(it - pieces_.begin()) - 1;
}

PathPoint ClothoidPath::at(double s) const {
  if (pieces_.empty()) return end_;
  if (s >= length_) return end_;
  const Piece& p = pieces_[pieceAt(std::max(s, 0.0))];
  return clothoidPoint(p.start, p.sharpness, std::clamp(s - p.s0, 0.0, p.length));
}

double ClothoidPath::sharpness(double s) const {
  return pieces_.empty() ? 0.0 : pieces_[pieceAt(std::clamp(s, 0.0, length_))].sharpness;
}

std::size_t ClothoidPath::targetAt(double s) const {
  return pieces_.empty() ? 0 : pieces_[pieceAt(std::clamp(s, 0.0, length_))].target;
}

std::vector<double> ClothoidPath::breaks() const {
  std::vector<double> out;
  for (const Piece& p : pieces_) out.push_back(p.s0);
  out.push_back(length_);
  return out;
}

}  // namespace tb3_fsr
