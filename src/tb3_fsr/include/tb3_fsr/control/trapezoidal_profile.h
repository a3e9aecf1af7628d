// A rest-to-rest trapezoidal speed profile over a distance (metres along a line or radians along an arc):
// accelerate at a_max, cruise at v_max, brake at a_max; a triangle when the distance is too short to cruise.
#pragma once

namespace tb3_fsr {

class TrapezoidalProfile {
 public:
  TrapezoidalProfile() = default;
  // distance >= 0, max_speed > 0, max_acceleration > 0.
  TrapezoidalProfile(double distance, double max_speed, double max_acceleration);

  double duration() const { return duration_; }
  double distance() const { return distance_; }
  // Distance covered and speed at time t (clamped to [0, duration]).
  double position(double t) const;
  double speed(double t) const;

 private:
  double distance_ = 0.0;
  double peak_speed_ = 0.0;
  double acceleration_ = 1.0;
  double ramp_time_ = 0.0;  // time to reach peak_speed_
  double duration_ = 0.0;
};

}  // namespace tb3_fsr
