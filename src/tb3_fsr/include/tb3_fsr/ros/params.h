// Node parameters: the readers and loaders of common/params.h on a node's namespace of the parameter server.
// A node's main catches ParamError, logs it with ROS_FATAL and exits 1.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "tb3_fsr/common/params.h"

namespace tb3_fsr {

class RosParams final : public ParamSource {
 public:
  explicit RosParams(const ros::NodeHandle& nh) : nh_(nh) {}
  bool get(const std::string& name, std::string& value) const override;
  bool get(const std::string& name, bool& value) const override;
  bool get(const std::string& name, int& value) const override;
  bool get(const std::string& name, double& value) const override;
  bool get(const std::string& name, std::vector<std::string>& value) const override;
  std::string resolve(const std::string& name) const override { return nh_.resolveName(name); }
  std::string scope() const override { return nh_.getNamespace(); }

 private:
  ros::NodeHandle nh_;
};

// The readers with a node handle, for the nodes' own parameters.
inline std::string stringParam(const ros::NodeHandle& nh, const std::string& name, const std::string& fallback) {
  return stringParam(RosParams(nh), name, fallback);
}
inline bool boolParam(const ros::NodeHandle& nh, const std::string& name, bool fallback) {
  return boolParam(RosParams(nh), name, fallback);
}
inline double finiteParam(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  return finiteParam(RosParams(nh), name, fallback);
}
inline double positiveParam(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  return positiveParam(RosParams(nh), name, fallback);
}
inline double nonNegativeParam(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  return nonNegativeParam(RosParams(nh), name, fallback);
}
inline int positiveIntParam(const ros::NodeHandle& nh, const std::string& name, int fallback) {
  return positiveIntParam(RosParams(nh), name, fallback);
}
inline int nonNegativeIntParam(const ros::NodeHandle& nh, const std::string& name, int fallback) {
  return nonNegativeIntParam(RosParams(nh), name, fallback);
}
inline uint32_t seedParam(const ros::NodeHandle& nh, const std::string& name, uint32_t fallback) {
  return seedParam(RosParams(nh), name, fallback);
}
inline std::vector<std::string> stringListParam(const ros::NodeHandle& nh, const std::string& name) {
  return stringListParam(RosParams(nh), name);
}
inline void requireValid(const ros::NodeHandle& nh, const std::string& error) { requireValid(RosParams(nh), error); }
inline VelocityLimits loadVelocityLimits(const ros::NodeHandle& nh, const std::string& ns) {
  return loadVelocityLimits(RosParams(nh), ns);
}
inline AccelerationLimits loadAccelerationLimits(const ros::NodeHandle& nh, const std::string& ns) {
  return loadAccelerationLimits(RosParams(nh), ns);
}

}  // namespace tb3_fsr
