# Parameters of the navigator node (private namespace; launch/navigator.launch loads them).
global_frame: map              # goals are transformed into this frame (tf, latest transform) or refused
robot_frame: base_footprint    # the start of each plan and the feedback pose
tf_timeout: 0.5                # s to wait for a transform
planner_wait: 10.0             # s to wait for /planner/make_plan before a goal aborts "planner unavailable"
feedback_rate: 5.0             # Hz: action feedback and /navigator/status while a goal is active

# Obstacles the map does not have (the planner's obstacle layer, the collision monitor): check, wait, recover.
obstacles:
  enabled: true                # false: no path checks, no recoveries (the goal's plan is driven as it is)
  check_rate: 10.0             # Hz: the remaining plan against /costmap (+ /costmap_updates)
  look_ahead: 2.0              # m of the remaining plan checked
  escape: 0.4                  # m: inflated cells this close to the robot do not block (plans may start there)
  unknown_blocks: true         # as the planner's allow_unknown: false
  keep_clearance: 0.15         # m: inflated cells block only closer than this to an obstacle (plans keep 0.20,
                               # the planner's inflation_radius: marks that grow by a cell or two as more of a
                               # box is seen do not replan a plan past it)
  mover_clearance: 0.25        # m: round a moving mark every inflated cell this close blocks (a mover walks on)
  mover_radius: 0.5            # m: moving marks (/costmap/moving) this close to the blockage make it a mover
  yield_distance: 0.0          # m: a moving mark this close in front and within mover_radius of the path: wait
                               # (0: off; approach_horizon, the path check and the collision monitor do it)
  approach_horizon: 1.5        # s: a mover that, walking on, comes within approach_reach of the robot moving on
  approach_reach: 0.25         # m   (its marks' centre to the robot's) within this is waited for, from any side
  mover_stop_distance: 0.6     # m along the path: a mover on it farther ahead is driven towards (it walks on),
                               # waited for this close
  blocked_wait: 5.0            # s a mover in the way is waited for before planning round it
  mover_waits: 3               # waits again when there is no way round it yet, then a recovery (also after as
                               # many plans round it in a row without progress_reset of progress)
  contact_wait: 1.0            # s a mover stands against the waiting robot before it steps aside (it waits too)
  max_recoveries: 3            # recoveries without a plan before the goal aborts "blocked at (x, y): ..."
  clear_radius: 1.0            # m of the obstacle layer forgotten round the robot in a recovery
  back_off_distance: 0.15      # m driven backwards in a recovery (a half turn on the spot when that is blocked)
  back_off_speed: 0.1          # m/s
  step_aside: 0.4              # m sideways off a mover's line when one ran into the robot (a turn, then a drive)
  step_aside_speed: 0.2        # m/s of that drive: out of the mover's way before it walks on into the robot
  rotate_speed: 1.0            # rad/s
  manoeuvre_clearance: 0.05    # m kept between the footprint and obstacle cells where a back-off or a step ends
  settle_time: 0.6             # s for fresh scans to mark what is there before replanning
  safety_stop_limit: 5.0       # s held by the collision monitor while driving counts as stuck
  progress_reset: 1.0          # m of progress that start the recovery count again
  replan_interval: 1.0         # s: a still obstacle ahead is replanned round at most this often
  stale_radius: 0.5            # m round marks that stayed blocked_wait: not yielded to again there for the goal
