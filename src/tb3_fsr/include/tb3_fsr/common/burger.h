// TurtleBot3 Burger constants (ROBOTIS e-Manual, seed section 1.1). The same values live in
// config/burger.yaml for nodes and launch files; test_burger checks that both agree.
#pragma once

namespace tb3_fsr {
namespace burger {

constexpr double kRadius = 0.105;           // m, footprint disc (seed fig. 1.2)
constexpr double kWheelSeparation = 0.160;  // m
constexpr double kWheelRadius = 0.033;      // m
constexpr double kMaxLinear = 0.22;         // m/s
constexpr double kMaxAngular = 2.84;        // rad/s
// Rim speed of one wheel when spinning on the spot at kMaxAngular: the wheel limit behind both published
// limits, |v| + (d/2)|omega| <= kMaxWheelRim, so each published limit is reachable alone.
constexpr double kMaxWheelRim = kMaxAngular * kWheelSeparation / 2.0;  // 0.2272 m/s
// Acceleration limits: ROBOTIS turtlebot3_navigation2 burger.yaml, velocity_smoother max_accel [2.5, 0.0, 3.2].
constexpr double kMaxLinearAccel = 2.5;   // m/s^2
constexpr double kMaxAngularAccel = 3.2;  // rad/s^2

}  // namespace burger
}  // namespace tb3_fsr
