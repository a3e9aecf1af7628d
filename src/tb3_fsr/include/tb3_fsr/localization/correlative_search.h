// Exhaustive search of a pose window for the pose that best lays a scan on the map (Olson's correlative
// matching, as Cartographer's real-time matcher does): every heading step rotates the returns once, every
// translation on a lattice of `step` (never finer than the map's cells) scores them by nearest-cell lookups.
// It finds the basin of the optimiser from a guess that is decimetres and degrees off (an initial pose, a
// recovery).
#pragma once

#include <vector>

#include "tb3_fsr/common/pose.h"
#include "tb3_fsr/localization/distance_field.h"

namespace tb3_fsr {

struct SearchWindow {
  double linear = 0.5;   // m, half-width in x and y
  double angular = 0.35; // rad, half-width in heading
  // m, the translation step, and the heading step that moves the farthest return as far. The cost goes with
  // its inverse cube, so it is fixed rather than the map's cell: a 2.5 cm map would make a search 8 times
  // slower for a guess that the optimiser refines anyway. The map's cell when that is coarser.
  double step = 0.05;
};

struct SearchResult {
  Pose2D pose;
  double score = 0.0;  // mean over the returns of max(0, 1 - (d / truncation)^2), 1: all on surfaces
  int candidates = 0;  // poses scored
};

// Throws std::invalid_argument for a negative or non-finite window, a non-positive step or truncation, or no
// map.
SearchResult correlativeSearch(const DistanceField& field, const std::vector<Point2D>& points,
                               const Pose2D& centre, const SearchWindow& window, double truncation);

}  // namespace tb3_fsr
