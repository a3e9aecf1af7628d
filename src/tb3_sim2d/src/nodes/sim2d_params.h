// The sim2d node's parameter loader: the simulator's configuration from the private namespace
// (config/sim.yaml; the Burger's radius and limits from tb3_fsr/config/burger.yaml under ~robot/). Throws
// tb3_fsr::ParamError naming the parameter.
#pragma once

#include <ros/node_handle.h>

#include "tb3_sim2d/simulator.h"

namespace tb3_sim2d {

SimulatorConfig loadSimulatorConfig(const ros::NodeHandle& pnh);

}  // namespace tb3_sim2d
