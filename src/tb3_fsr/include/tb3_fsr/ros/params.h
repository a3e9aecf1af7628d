// Node parameters: one reader per kind of value, each naming the resolved parameter (/planner/time_budget) in
// its error. Every node reads its parameters with these, through one loader per parameter struct, and checks
// the struct with the core's validate(); a node's main catches ParamError, logs it with ROS_FATAL and exits 1.
// A parameter that is set with the wrong type is an error too (ros::NodeHandle::param would silently use the
// default).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "tb3_fsr/common/limits.h"

namespace tb3_fsr {

struct ParamError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The value of `name`, or `fallback` when it is not set (strings, flags, unchecked numbers).
std::string stringParam(const ros::NodeHandle& nh, const std::string& name, const std::string& fallback);
bool boolParam(const ros::NodeHandle& nh, const std::string& name, bool fallback);
// Finite numbers; an integer value is read as a double.
double finiteParam(const ros::NodeHandle& nh, const std::string& name, double fallback);
// Finite and > 0.
double positiveParam(const ros::NodeHandle& nh, const std::string& name, double fallback);
// Finite and >= 0.
double nonNegativeParam(const ros::NodeHandle& nh, const std::string& name, double fallback);
// An integer >= 1 (counts, sizes).
int positiveIntParam(const ros::NodeHandle& nh, const std::string& name, int fallback);
// An integer >= 0 (counts where 0 switches a feature off).
int nonNegativeIntParam(const ros::NodeHandle& nh, const std::string& name, int fallback);
// An integer >= 0 (random seeds).
uint32_t seedParam(const ros::NodeHandle& nh, const std::string& name, uint32_t fallback);
// A list of strings (empty when not set).
std::vector<std::string> stringListParam(const ros::NodeHandle& nh, const std::string& name);

// Throws ParamError "<namespace>: <error>" when `error` (a validate() result) is not empty.
void requireValid(const ros::NodeHandle& nh, const std::string& error);

// The robot's velocity limits under `ns` (max_linear, max_angular, max_wheel_rim, wheel_separation: the keys
// of config/burger.yaml), defaulting to the Burger constants.
VelocityLimits loadVelocityLimits(const ros::NodeHandle& nh, const std::string& ns);
// The robot's acceleration limits under `ns` (max_linear_accel, max_angular_accel of config/burger.yaml),
// defaulting to the Burger constants.
AccelerationLimits loadAccelerationLimits(const ros::NodeHandle& nh, const std::string& ns);

}  // namespace tb3_fsr
