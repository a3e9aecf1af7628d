#include "tb3_fsr/common/params.h"

#include <cmath>
#include <sstream>

namespace tb3_fsr {

namespace {

template <typename T>
[[noreturn]] void reject(const ParamSource& src, const std::string& name, const char* what, const T& value) {
  std::ostringstream out;
  out << src.resolve(name) << " must be " << what << " (got " << value << ")";
  throw ParamError(out.str());
}

}  // namespace

std::string stringParam(const ParamSource& src, const std::string& name, const std::string& fallback) {
  std::string value = fallback;
  src.get(name, value);
  return value;
}

bool boolParam(const ParamSource& src, const std::string& name, bool fallback) {
  bool value = fallback;
  src.get(name, value);
  return value;
}

double finiteParam(const ParamSource& src, const std::string& name, double fallback) {
  double value = fallback;
  src.get(name, value);
  if (!std::isfinite(value)) reject(src, name, "a finite number", value);
  return value;
}

double positiveParam(const ParamSource& src, const std::string& name, double fallback) {
  const double value = finiteParam(src, name, fallback);
  if (!(value > 0.0)) reject(src, name, "a number > 0", value);
  return value;
}

double nonNegativeParam(const ParamSource& src, const std::string& name, double fallback) {
  const double value = finiteParam(src, name, fallback);
  if (!(value >= 0.0)) reject(src, name, "a number >= 0", value);
  return value;
}

int positiveIntParam(const ParamSource& src, const std::string& name, int fallback) {
  int value = fallback;
  src.get(name, value);
  if (value < 1) reject(src, name, "an integer >= 1", value);
  return value;
}

int nonNegativeIntParam(const ParamSource& src, const std::string& name, int fallback) {
  int value = fallback;
  src.get(name, value);
  if (value < 0) reject(src, name, "an integer >= 0", value);
  return value;
}

uint32_t seedParam(const ParamSource& src, const std::string& name, uint32_t fallback) {
  int value = static_cast<int>(fallback);
  src.get(name, value);
  if (value < 0) reject(src, name, "an integer >= 0", value);
  return static_cast<uint32_t>(value);
}

std::vector<std::string> stringListParam(const ParamSource& src, const std::string& name) {
  std::vector<std::string> value;
  src.get(name, value);
  return value;
}

void requireValid(const ParamSource& src, const std::string& error) {
  if (!error.empty()) throw ParamError(src.scope() + ": " + error);
}

VelocityLimits loadVelocityLimits(const ParamSource& src, const std::string& ns) {
  VelocityLimits l;
  const std::string p = ns.empty() ? "" : ns + "/";
  l.max_linear = positiveParam(src, p + "max_linear", l.max_linear);
  l.max_angular = positiveParam(src, p + "max_angular", l.max_angular);
  l.max_wheel_rim = positiveParam(src, p + "max_wheel_rim", l.max_wheel_rim);
  l.half_wheel_separation = positiveParam(src, p + "wheel_separation", 2.0 * l.half_wheel_separation) / 2.0;
  return l;
}

AccelerationLimits loadAccelerationLimits(const ParamSource& src, const std::string& ns) {
  AccelerationLimits l;
  const std::string p = ns.empty() ? "" : ns + "/";
  l.max_linear = positiveParam(src, p + "max_linear_accel", l.max_linear);
  l.max_angular = positiveParam(src, p + "max_angular_accel", l.max_angular);
  return l;
}

}  // namespace tb3_fsr
