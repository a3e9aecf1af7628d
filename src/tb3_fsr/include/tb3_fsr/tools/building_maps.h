// Seeded maps of buildings for the planner benchmark, generated at run time (never committed): office
// floors (a grid of corridors, rows of rooms with doors, open-plan areas with desks) and warehouses
// (long double racks with narrow aisles, cross aisles, an open dock with pallets). Origin (0, 0) at the
// lower-left corner; values 0 (free) and 100 (occupied).
#pragma once

#include <cstdint>

#include "tb3_fsr/common/occupancy_grid.h"

namespace tb3_fsr {

struct OfficeFloorParams {
  double width = 64.0;   // m
  double height = 36.0;  // m
  double resolution = 0.05;
  uint64_t seed = 1;
};

struct WarehouseParams {
  double width = 60.0;   // m
  double height = 40.0;  // m
  double resolution = 0.05;
  double min_aisle = 0.65;  // m between racks: 0.25 m of free corridor after a 0.2 m inflation
  double max_aisle = 0.95;
  uint64_t seed = 1;
};

// Throws std::invalid_argument for a floor under 20 m x 12 m or a resolution outside (0, 0.2].
OccupancyGrid officeFloorMap(const OfficeFloorParams& params);
// Throws std::invalid_argument for a floor under 20 m x 16 m, a resolution outside (0, 0.2] or aisles
// not 0 < min_aisle <= max_aisle.
OccupancyGrid warehouseMap(const WarehouseParams& params);

}  // namespace tb3_fsr
