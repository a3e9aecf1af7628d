// What the navigator does about obstacles that are not on the map (ROS-free; the node checks the path, plans,
// drives and reports each result back):
//
//   DRIVING ──path blocked ahead by a still obstacle──> replan from the robot's pose; the new plan replaces the
//      │                                                 old one while the robot keeps moving
//      ├──blocked by a moving one within mover_stop_distance (one farther ahead is driven towards: it walks
//      │  on), one close ahead by the path, or one walking into the robot as it moves on (yield before it
//      │  comes into the robot)
//      │      ──> WAITING (stopped) ──none of these left (a mover that walked on beside the path, or along it
//      │                                  beyond mover_stop_distance, is driven on by)──> replan, drive on
//      │                                  ├──blocked_wait──────────> replan round it (no way round yet: wait
//      │                                  │                           again, up to mover_waits times;
//      │                                  │                           after mover_waits plans round it without
//      │                                  │                           progress: a recovery)
//      │                                  └──a mover standing against the robot for contact_wait (it waits
//      │                                       for the robot)──> step aside from it, replan (no recovery used
//      │                                       up); one that walks past is waited for
//      └──no plan round it / stuck (the controller's no progress, the collision monitor's stop for too long)
//              ──> RECOVERING: stop, clear the obstacle layer round the robot, back off (rotate in place when
//                  the way back is blocked; step aside, off its line, from a mover next to the robot), let fresh
//                  scans mark what is there, replan
//                  ──after max_recoveries without a plan──> abort "blocked at (x, y): no path around the obstacle"
//
// The count of recoveries starts again once the robot has made progress_reset metres of progress.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tb3_fsr/common/kinematics.h"
#include "tb3_fsr/common/pose.h"
#include "tb3_fsr/navigation/path_blockage.h"

namespace tb3_fsr {

struct BlockageParams {
  double blocked_wait = 5.0;       // s a moving obstacle in the way is waited for before planning round it
  double mover_stop_distance = 0.6; // m along the path: a moving obstacle on it farther ahead is driven towards
                                    // (it walks on: a crossing is over before the robot gets there), waited for
                                    // this close
  int mover_waits = 3;             // waits for a moving obstacle without a way round it before recovering;
                                   // also plans round one, each blocked by it again at once (no
                                   // progress_reset of progress): the next wait that runs out recovers
  double contact_wait = 1.0;       // s a mover stands against the waiting robot before it steps aside (at
                                   // most mover_waits times before progress; no recovery is used up)
  int max_recoveries = 3;          // recoveries without a plan before the goal is aborted
  double clear_radius = 1.0;       // m of obstacle layer forgotten round the robot in a recovery
  double back_off_distance = 0.15; // m driven backwards in a recovery
  double back_off_speed = 0.1;     // m/s
  double step_aside = 0.4;         // m sideways, off the line of a mover next to the robot
  double step_aside_speed = 0.2;   // m/s: out of the mover's way before it walks on into the robot again
  double rotate_speed = 1.0;       // rad/s of the half turn on the spot when backing off is not possible
  double settle_time = 0.6;        // s after a manoeuvre for fresh scans (5 Hz) to mark what is there
  double safety_stop_limit = 5.0;  // s held by the collision monitor while driving: stuck
  double progress_reset = 1.0;     // m of progress along the plan that start the recovery count again
  double replan_interval = 1.0;    // s: a still obstacle ahead is replanned round at most this often
  double stale_radius = 0.5;       // m round marks that stayed a whole blocked_wait (a box's edge taken for a
                                   // mover): marks close ahead there are not yielded to again for the goal
};

// Empty when usable, else what is wrong.
std::string validate(const BlockageParams& params);

// The line a step aside leaves (a unit vector): the way the mover walked when it was seen walking, else the
// line from its marks next to the robot (centred on `mover`) through the robot.
Point2D stepAsideLine(const Point2D& robot, const Point2D& mover, const std::optional<Point2D>& walking);

// Where stepping aside takes the robot at `robot`: to `step_aside` m left (side +1) or right (-1) of `line`
// through `mover` (a step of step_aside at least, of twice that at most: from the other side it crosses the line
// first), and never towards the mover: at least about 20 degrees away from it (straight across brushes a mover
// that touches the robot just ahead of abeam; the collision monitor, and the mover, stop that). The node checks
// that the footprint there is free.
Point2D stepAsideTarget(const Point2D& robot, const Point2D& mover, const Point2D& line, int side, double step_aside);

// The side of the mover's line (through `mover` along `line`) the robot stands on: +1 left, -1 right, 0 on it.
// However close: a robot near a mover's way that crosses in front of it is followed.
int sideOfLine(const Point2D& robot, const Point2D& mover, const Point2D& line);

// A motion on the spot (while the controller is stopped): drive `twist` for `duration` s, then `then` for
// `then_duration` s.
struct Manoeuvre {
  Twist2D twist;
  double duration = 0.0;
  Twist2D then;
  double then_duration = 0.0;
};

struct BlockageAction {
  bool stop = false;            // hand the controller an empty plan (before anything else)
  bool replan = false;          // plan from the robot's pose and report the result with planResult()
  bool clear_obstacles = false; // forget the obstacle layer within clear_radius of the robot
  bool manoeuvre = false;       // drive `motion`, then report manoeuvreDone()
  Manoeuvre motion;
  bool abort = false;           // end the goal ABORTED with `reason`
  std::string reason;           // why (for the status message); empty: nothing to say
};

class BlockageHandler {
 public:
  enum class Phase { kDriving, kWaiting, kReplanning, kManoeuvring, kSettling, kAborted };

  // Throws std::invalid_argument for parameters validate() refuses.
  explicit BlockageHandler(const BlockageParams& params = {});

  // A new goal: counts and phase start again.
  void reset();

  // Each control period while the goal is DRIVING (also while waiting or recovering): the path check, whether
  // the obstacle at the blockage is moving, the collision monitor holding the robot and since when, the
  // robot's pose, the distance left along the plan, and whether the robot can back off.
  struct Situation {
    Blockage blockage;
    bool moving = false;            // a moving obstacle at the blockage
    bool mover_close_ahead = false; // one so close ahead by the path that it may come into the robot: yield
    Point2D mover_ahead_at;         // the nearest of its marks
    bool mover_approaching = false; // one walking into the robot as it moves on, from any side (MoverTrack)
    Point2D mover_approaching_at;   // where it is
    bool safety_stopped = false;
    double safety_stopped_since = 0.0;
    Point2D robot;
    double remaining = 0.0;
    bool can_back_off = false;
    bool mover_near_robot = false;  // moving marks right next to the robot: a mover that ran into it
    Point2D mover_at;               // their centre
    bool mover_walks_past = false;  // that mover walks on (MoverTrack::walksNow): it is not waiting for the robot
    Point2D mover_line;             // the line to step aside from (stepAsideLine)
    double heading = 0.0;           // the robot's yaw
    bool left_free = false;         // step_aside to the left (right) of mover_line is free
    bool right_free = false;
  };
  BlockageAction update(double time, const Situation& s);
  // The result of the replan asked for: `ok` with a plan (the node hands it over), else why not and whether the
  // start itself was occupied.
  BlockageAction planResult(double time, bool ok, const std::string& why, const Situation& s,
                            bool start_occupied = false);
  // The controller gave up (no progress): stuck where it stands.
  BlockageAction stuck(double time, const std::string& why, const Situation& s);
  // The manoeuvre asked for has been driven.
  BlockageAction manoeuvreDone(double time);

  Phase phase() const { return phase_; }
  int replans() const { return replans_; }
  int recoveries() const { return recoveries_; }
  const BlockageParams& params() const { return params_; }

 private:
  BlockageAction recover(double time, const std::string& why, const Situation& s);
  BlockageAction stepAsideFromContact(const Situation& s);
  bool canStepAside(const Situation& s) const;
  // The mover the robot stands for now (how the status names it, and where): one on the path within
  // mover_stop_distance, else, unless a still obstacle blocks the path, one close ahead (not at stale marks) or
  // one walking into the robot. None: the robot drives on.
  struct MoverToWaitFor {
    const char* where;
    Point2D at;
  };
  std::optional<MoverToWaitFor> moverToWaitFor(const Situation& s) const;
  bool stillBlockage(const Situation& s) const;  // the path blocked by an obstacle that does not move
  bool nearStaleMarks(const Point2D& p) const;
  Manoeuvre stepAsideMotion(const Situation& s) const;
  BlockageAction replan(const std::string& why, bool mover = false);

  BlockageParams params_;
  Phase phase_ = Phase::kDriving;
  double since_ = 0.0;            // start of the current wait or settling
  double contact_since_ = -1.0;   // since when a mover stands against the waiting robot (-1: none)
  double last_replan_ = -1e9;     // when the latest replan round a still obstacle was asked for
  // Where waits ran out: marks close ahead within stale_radius of these are not yielded to (a mover walking
  // into the robot still is).
  std::vector<Point2D> stale_;
  int replans_ = 0;
  int waits_ = 0;                 // waits for the current moving obstacle
  bool mover_ = false;            // the replan asked for is one round a moving obstacle
  int recoveries_ = 0;            // in all, for the goal
  int failed_recoveries_ = 0;     // since the last progress
  int contact_steps_ = 0;         // steps aside from a mover against the waiting robot, since the last progress
  int plans_round_ = 0;           // plans round a moving obstacle, since the last progress
  std::string after_manoeuvre_;   // the reason of the replan after the current manoeuvre
  double progress_mark_ = -1.0;   // remaining distance when the counts since the last progress began
  Point2D blocked_at_;            // the latest blockage (the robot's pose when stuck without one)
};

}  // namespace tb3_fsr
