// Stops as issue 15 defines them (and run_metrics.py counts them in metrics.json): intervals of at least
// kStopTime with |v| < kStopSpeed, counted from the first |v| >= kMovingSpeed until the window closes (the final
// approach, or the end of the samples); an interval still open then counts when it has lasted that long.
#pragma once

namespace tb3_fsr {

class StopCounter {
 public:
  static constexpr double kStopSpeed = 0.02;   // m/s
  static constexpr double kStopTime = 0.2;     // s
  static constexpr double kMovingSpeed = 0.05; // m/s

  // One sample of the speed at time t; `open` false closes the window for good (the final approach began).
  void update(double t, double v, bool open = true);
  // Closes the window at time t (the last sample) and returns the count.
  int finish(double t);
  int stops() const { return stops_; }

 private:
  void close(double t);
  bool moving_ = false;
  bool closed_ = false;
  double since_ = -1.0;
  int stops_ = 0;
};

}  // namespace tb3_fsr
