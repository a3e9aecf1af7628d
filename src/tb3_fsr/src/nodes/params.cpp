#include "tb3_fsr/ros/params.h"

#include <cmath>
#include <sstream>

namespace tb3_fsr {

namespace {

// True when `name` is set; throws when it is set with another type than T.
template <typename T>
bool read(const ros::NodeHandle& nh, const std::string& name, T& value, const char* type) {
  if (!nh.hasParam(name)) return false;
  if (!nh.getParam(name, value)) throw ParamError(nh.resolveName(name) + " must be " + type);
  return true;
}

template <typename T>
[[noreturn]] void reject(const ros::NodeHandle& nh, const std::string& name, const char* what, const T& value) {
  std::ostringstream out;
  out << nh.resolveName(name) << " must be " << what << " (got " << value << ")";
  throw ParamError(out.str());
}

}  // namespace

std::string stringParam(const ros::NodeHandle& nh, const std::string& name, const std::string& fallback) {
  std::string value = fallback;
  read(nh, name, value, "a string");
  return value;
}

bool boolParam(const ros::NodeHandle& nh, const std::string& name, bool fallback) {
  bool value = fallback;
  read(nh, name, value, "true or false");
  return value;
}

double finiteParam(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  double value = fallback;
  read(nh, name, value, "a number");
  if (!std::isfinite(value)) reject(nh, name, "a finite number", value);
  return value;
}

double positiveParam(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  const double value = finiteParam(nh, name, fallback);
  if (!(value > 0.0)) reject(nh, name, "a number > 0", value);
  return value;
}

double nonNegativeParam(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  const double value = finiteParam(nh, name, fallback);
  if (!(value >= 0.0)) reject(nh, name, "a number >= 0", value);
  return value;
}

int positiveIntParam(const ros::NodeHandle& nh, const std::string& name, int fallback) {
  int value = fallback;
  read(nh, name, value, "an integer");
  if (value < 1) reject(nh, name, "an integer >= 1", value);
  return value;
}

int nonNegativeIntParam(const ros::NodeHandle& nh, const std::string& name, int fallback) {
  int value = fallback;
  read(nh, name, value, "an integer");
  if (value < 0) reject(nh, name, "an integer >= 0", value);
  return value;
}

uint32_t seedParam(const ros::NodeHandle& nh, const std::string& name, uint32_t fallback) {
  int value = static_cast<int>(fallback);
  read(nh, name, value, "an integer");
  if (value < 0) reject(nh, name, "an integer >= 0", value);
  return static_cast<uint32_t>(value);
}

std::vector<std::string> stringListParam(const ros::NodeHandle& nh, const std::string& name) {
  std::vector<std::string> value;
  read(nh, name, value, "a list of strings");
  return value;
}

void requireValid(const ros::NodeHandle& nh, const std::string& error) {
  if (!error.empty()) throw ParamError(nh.getNamespace() + ": " + error);
}

VelocityLimits loadVelocityLimits(const ros::NodeHandle& nh, const std::string& ns) {
  VelocityLimits l;
  const std::string p = ns.empty() ? "" : ns + "/";
  l.max_linear = positiveParam(nh, p + "max_linear", l.max_linear);
  l.max_angular = positiveParam(nh, p + "max_angular", l.max_angular);
  l.max_wheel_rim = positiveParam(nh, p + "max_wheel_rim", l.max_wheel_rim);
  l.half_wheel_separation = positiveParam(nh, p + "wheel_separation", 2.0 * l.half_wheel_separation) / 2.0;
  return l;
}

AccelerationLimits loadAccelerationLimits(const ros::NodeHandle& nh, const std::string& ns) {
  AccelerationLimits l;
  const std::string p = ns.empty() ? "" : ns + "/";
  l.max_linear = positiveParam(nh, p + "max_linear_accel", l.max_linear);
  l.max_angular = positiveParam(nh, p + "max_angular_accel", l.max_angular);
  return l;
}

}  // namespace tb3_fsr
