#include "tb3_fsr/ros/params.h"

namespace tb3_fsr {

namespace {

// True when `name` is set; throws when it is set with another type than T.
template <typename T>
bool read(const ros::NodeHandle& nh, const std::string& name, T& value, const char* type) {
  if (!nh.hasParam(name)) return false;
  if (!nh.getParam(name, value)) throw ParamError(nh.resolveName(name) + " must be " + type);
  return true;
}

}  // namespace

bool RosParams::get(const std::string& name, std::string& value) const { return read(nh_, name, value, "a string"); }
bool RosParams::get(const std::string& name, bool& value) const { return read(nh_, name, value, "true or false"); }
bool RosParams::get(const std::string& name, int& value) const { return read(nh_, name, value, "an integer"); }
bool RosParams::get(const std::string& name, double& value) const { return read(nh_, name, value, "a number"); }
bool RosParams::get(const std::string& name, std::vector<std::string>& value) const {
  return read(nh_, name, value, "a list of strings");
}

}  // namespace tb3_fsr
