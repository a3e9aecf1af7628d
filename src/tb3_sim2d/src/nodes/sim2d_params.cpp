#include "sim2d_params.h"

#include "tb3_fsr/ros/params.h"

namespace tb3_sim2d {

namespace {

using tb3_fsr::finiteParam;
using tb3_fsr::nonNegativeParam;
using tb3_fsr::positiveParam;

RobotConfig loadRobotConfig(const ros::NodeHandle& pnh) {
  RobotConfig c;
  c.radius = positiveParam(pnh, "robot/radius", c.radius);
  c.limits = tb3_fsr::loadVelocityLimits(pnh, "robot");
  c.accel = tb3_fsr::loadAccelerationLimits(pnh, "robot");
  return c;
}

LaserConfig loadLaserConfig(const ros::NodeHandle& pnh) {
  LaserConfig c;
  c.beams = tb3_fsr::positiveIntParam(pnh, "laser/beams", c.beams);
  c.range_min = nonNegativeParam(pnh, "laser/range_min", c.range_min);
  c.range_max = positiveParam(pnh, "laser/range_max", c.range_max);
  c.rate = positiveParam(pnh, "laser/rate", c.rate);
  c.noise_stddev = nonNegativeParam(pnh, "laser/noise_stddev", c.noise_stddev);
  c.seed = tb3_fsr::seedParam(pnh, "laser/seed", c.seed);
  c.mount.x = finiteParam(pnh, "laser/x", c.mount.x);
  c.mount.y = finiteParam(pnh, "laser/y", c.mount.y);
  return c;
}

OdometryNoiseConfig loadOdometryNoiseConfig(const ros::NodeHandle& pnh) {
  OdometryNoiseConfig c;
  c.enabled = tb3_fsr::boolParam(pnh, "odom_noise/enabled", c.enabled);
  c.alpha1 = nonNegativeParam(pnh, "odom_noise/alpha1", c.alpha1);
  c.alpha2 = nonNegativeParam(pnh, "odom_noise/alpha2", c.alpha2);
  c.alpha3 = nonNegativeParam(pnh, "odom_noise/alpha3", c.alpha3);
  c.alpha4 = nonNegativeParam(pnh, "odom_noise/alpha4", c.alpha4);
  c.seed = tb3_fsr::seedParam(pnh, "odom_noise/seed", c.seed);
  return c;
}

}  // namespace

SimulatorConfig loadSimulatorConfig(const ros::NodeHandle& pnh) {
  SimulatorConfig c;
  c.step = positiveParam(pnh, "step", c.step);
  c.command_timeout = positiveParam(pnh, "cmd_vel_timeout", c.command_timeout);
  c.contact_margin = nonNegativeParam(pnh, "contact_margin", c.contact_margin);
  c.mover_release = nonNegativeParam(pnh, "mover_release", c.mover_release);
  c.robot = loadRobotConfig(pnh);
  c.laser = loadLaserConfig(pnh);
  c.odometry = loadOdometryNoiseConfig(pnh);
  c.mover_seed = tb3_fsr::seedParam(pnh, "movers/seed", c.mover_seed);
  c.mover_random_phase = tb3_fsr::boolParam(pnh, "movers/random_phase", c.mover_random_phase);
  tb3_fsr::requireValid(pnh, validate(c));
  return c;
}

}  // namespace tb3_sim2d
