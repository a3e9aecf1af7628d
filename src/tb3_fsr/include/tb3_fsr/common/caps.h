// Size caps on what nodes take from messages and files, so that one bad message or file cannot make a node
// allocate without bound. Defaults of the nodes' ~max_plan_poses / ~max_map_cells (config/caps.yaml, checked
// against these by test_core).
#pragma once

#include <cstddef>

namespace tb3_fsr::caps {

// Poses of a /plan a controller accepts (the planner's sparse routes have tens).
constexpr std::size_t kMaxPlanPoses = 10000;
// Cells of a map (/map, map_server files, bitmap worlds): 4000 x 4000, a 200 m square at 5 cm.
constexpr std::size_t kMaxMapCells = 16000000;

}  // namespace tb3_fsr::caps
