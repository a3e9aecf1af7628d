// The simulated Burger: a disc on unicycle kinematics (seed eq. 2.2, integrated exactly over each step)
// under the Burger's velocity, wheel and acceleration limits (the core's limiters), stopping at contact.
#pragma once

#include "tb3_fsr/common/burger.h"
#include "tb3_fsr/common/kinematics.h"
#include "tb3_fsr/common/limits.h"
#include "tb3_sim2d/world.h"

namespace tb3_sim2d {

using tb3_fsr::Pose2D;
using tb3_fsr::Twist2D;

struct RobotConfig {
  double radius = tb3_fsr::burger::kRadius;
  tb3_fsr::VelocityLimits limits;
  tb3_fsr::AccelerationLimits accel;  // the drive reaches a command through tb3_fsr::limitAcceleration
};

struct Motion {
  Pose2D pose;
  double fraction = 1.0;  // part of the step travelled before contact (1: the whole step)
  bool blocked = false;   // the disc would have entered an obstacle
};

// Moves the disc along the arc of `twist` for dt. When the end pose collides, the robot stops at contact:
// the latest collision-free point of the arc, found by bisection to `tolerance` metres of travel.
// A disc that already collides cannot move (only a collision-free end pose is accepted).
Motion moveUntilContact(const World& world, const Pose2D& pose, const Twist2D& twist, double dt, double radius,
                        double tolerance = 1e-6);

}  // namespace tb3_sim2d
