// Collision-checked shortcutting of a polyline route. The route is resampled every `spacing` metres,
// then pulled tight: from each kept point, on to the last point still in straight-line sight. Never
// longer than the input's homotopy allows, same endpoints, every segment checked.
#pragma once

#include <vector>

#include "tb3_fsr/planning/motion_check.h"

namespace tb3_fsr {

// spacing <= 0 keeps only the input's vertices as candidates.
std::vector<Point2D> shortcutPath(const std::vector<Point2D>& path, const MotionCheck& check, double spacing);

// Pulls a dense route tight: forward while the next point is in sight, then removes kept points that see
// each other. For routes whose points are close together (a grid path, a resampled route).
std::vector<Point2D> stringPull(const std::vector<Point2D>& path, const MotionCheck& check);

}  // namespace tb3_fsr
