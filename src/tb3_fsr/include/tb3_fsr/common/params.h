// Parameters, wherever they come from: a node's private namespace on the parameter server (ros/params.h) or
// the YAML files the launch files load, read without a master (tools/profile.h). One reader per kind of
// value, each naming the resolved parameter (/planner/time_budget) in its error; one loader per parameter
// struct (control/controller_params.h, planning/planner_params.h, ...) reads through them and checks the
// struct with the core's validate(). A parameter set with the wrong type is an error too, never the default.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "tb3_fsr/common/limits.h"

namespace tb3_fsr {

struct ParamError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Where parameters come from. get() leaves `value` alone and returns false when `name` is not set, throws
// ParamError "<resolved name> must be <type>" when it is set with another type.
class ParamSource {
 public:
  virtual ~ParamSource() = default;
  virtual bool get(const std::string& name, std::string& value) const = 0;
  virtual bool get(const std::string& name, bool& value) const = 0;
  virtual bool get(const std::string& name, int& value) const = 0;
  virtual bool get(const std::string& name, double& value) const = 0;  // an integer value is read too
  virtual bool get(const std::string& name, std::vector<std::string>& value) const = 0;
  // The full name for messages: /planner/time_budget, or the file's label and the key.
  virtual std::string resolve(const std::string& name) const = 0;
  // The namespace (or the files) as a whole, for what a struct's validate() says.
  virtual std::string scope() const = 0;
};

// The value of `name`, or `fallback` when it is not set (strings, flags, unchecked numbers).
std::string stringParam(const ParamSource& src, const std::string& name, const std::string& fallback);
bool boolParam(const ParamSource& src, const std::string& name, bool fallback);
// Finite numbers; an integer value is read as a double.
double finiteParam(const ParamSource& src, const std::string& name, double fallback);
// Finite and > 0.
double positiveParam(const ParamSource& src, const std::string& name, double fallback);
// Finite and >= 0.
double nonNegativeParam(const ParamSource& src, const std::string& name, double fallback);
// An integer >= 1 (counts, sizes).
int positiveIntParam(const ParamSource& src, const std::string& name, int fallback);
// An integer >= 0 (counts where 0 switches a feature off).
int nonNegativeIntParam(const ParamSource& src, const std::string& name, int fallback);
// An integer >= 0 (random seeds).
uint32_t seedParam(const ParamSource& src, const std::string& name, uint32_t fallback);
// A list of strings (empty when not set).
std::vector<std::string> stringListParam(const ParamSource& src, const std::string& name);

// Throws ParamError "<scope>: <error>" when `error` (a validate() result) is not empty.
void requireValid(const ParamSource& src, const std::string& error);

// The robot's velocity limits under `ns` (max_linear, max_angular, max_wheel_rim, wheel_separation: the keys
// of config/burger.yaml), defaulting to the Burger constants.
VelocityLimits loadVelocityLimits(const ParamSource& src, const std::string& ns);
// The robot's acceleration limits under `ns` (max_linear_accel, max_angular_accel of config/burger.yaml),
// defaulting to the Burger constants.
AccelerationLimits loadAccelerationLimits(const ParamSource& src, const std::string& ns);

}  // namespace tb3_fsr
