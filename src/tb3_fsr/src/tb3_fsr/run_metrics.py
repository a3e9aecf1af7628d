"""The numbers of one mission run (metrics.json): which plan was driven, how well and how fast.

A run is the last goal of the bag's /navigator/status and the plan the navigator drove it with (matched by
goal id and plan stamp); in a bag without the navigator, the last plan. Fields that need a topic the bag
lacks (ground truth and /collision on a real robot, the controller's status before a controller ran, the
navigator's result, /localization/pose without a localizer) are None, written as null. A goal replanned round
obstacles the map does not have is timed from its first plan; lower_bound_driven_s bounds the time for the path
the robot really drove (ground truth)."""
import math

import numpy as np

from tb3_fsr import core
from tb3_fsr.orientation import yaw_of
from tb3_fsr.planar import normalize_angle

GOAL_REACHED = 3   # tb3_fsr/ControllerStatus
FAILED = 4
FINAL_APPROACH = 2
IDLE = 0
TRACKING_CONTROLLER = "iofl"
# A stop (issue 15): at least STOP_TIME s with the true |v| below STOP_SPEED, counted from the first
# |v| >= MOVING_SPEED until the final approach.
STOP_SPEED = 0.02      # m/s
STOP_TIME = 0.2        # s
MOVING_SPEED = 0.05    # m/s
PLANNER_OK = 0     # tb3_fsr/PlannerStatus
SAFETY_STOPPED = 2  # tb3_fsr/SafetyStatus
RESULTS = {3: "SUCCEEDED", 4: "ABORTED", 5: "PREEMPTED"}  # tb3_fsr/NavigatorStatus end states
LOST = 2           # tb3_fsr/LocalizationStatus


def _stamp_key(stamp):
    return (stamp.secs, stamp.nsecs)


def path_length(path):
    """Length of the polyline through the poses of a nav_msgs/Path, m."""
    p = [(s.pose.position.x, s.pose.position.y) for s in path.poses]
    return float(sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(p, p[1:])))


def plan_goal(path):
    """(x, y, theta) of the last pose of a plan."""
    last = path.poses[-1].pose
    return last.position.x, last.position.y, yaw_of(last.orientation)


class Run:
    """The slice of a BagRecord that belongs to its last goal (or, without the navigator, its last plan)."""

    def __init__(self, rec):
        self.rec = rec
        goals = [s.goal_id for _, s in rec.navigator_status if s.goal_id]
        self.goal_id = goals[-1] if goals else None
        self.goal_status = [(t, s) for t, s in rec.navigator_status if s.goal_id == self.goal_id]
        if self.goal_id is not None:
            stamps = {_stamp_key(s.plan_stamp) for _, s in self.goal_status if not s.plan_stamp.is_zero()}
            plans = [(t, p) for t, p in rec.plans if _stamp_key(p.header.stamp) in stamps and p.poses]
        else:
            plans = rec.plans[-1:] if rec.plans and rec.plans[-1][1].poses else []
        self.plans = plans  # the goal's plans in order: the first, then its replans
        self.plan_time, self.plan = plans[-1] if plans else (None, None)
        plan_key = _stamp_key(self.plan.header.stamp) if self.plan else None
        # Statuses of this plan, matched by its stamp (the controller echoes it in plan_stamp).
        self.status = [(t, s) for t, s in rec.controller_status
                       if plan_key is not None and _stamp_key(s.plan_stamp) == plan_key]
        active = [t for t, s in self.status if s.state != IDLE]
        if active:
            self.arrival = active[0]
        elif self.plan is not None:
            self.arrival = self.plan_time
        else:
            self.arrival = rec.start_time
        # A goal replanned round obstacles started with its first plan.
        if len(plans) > 1:
            first_key = _stamp_key(plans[0][1].header.stamp)
            first = [t for t, s in rec.controller_status if _stamp_key(s.plan_stamp) == first_key and s.state != IDLE]
            self.arrival = first[0] if first else plans[0][0]
        self.reached_at = next((t for t, s in self.status if s.state == GOAL_REACHED), None)
        self.failed = next((s for t, s in self.status if s.state == FAILED), None)
        # When tracking ended: the final approach began, or the plan ended without one.
        self.tracking_end = next((t for t, s in self.status if s.state in (FINAL_APPROACH, GOAL_REACHED, FAILED)),
                                 None)

    def controller(self):
        for _, s in reversed(self.status or self.rec.controller_status):
            if s.controller:
                return s.controller
        for _, r in reversed(self.rec.reference):
            if r.controller:
                return r.controller
        return None

    def outcome(self):
        """(result, simulated s from the goal to it) of the run's goal: (None, None) while it had none."""
        if not self.goal_status:
            return None, None
        end = next(((t, s) for t, s in self.goal_status if s.state in RESULTS), None)
        if end is None:
            return None, None
        return RESULTS[end[1].state], round(end[0] - self.goal_status[0][0], 9)  # stamps: ns

    def planner_status(self):
        """The planner's status for the run's goal (by goal id); without the navigator, the last one published
        before (or with) the plan: the one that produced it."""
        if not self.rec.planner_status:
            return None
        if self.goal_id is not None:
            mine = [s for _, s in self.rec.planner_status if s.goal_id == self.goal_id]
            return mine[-1] if mine else None
        limit = self.plan_time if self.plan is not None else math.inf
        before = [s for t, s in self.rec.planner_status if t <= limit + 1e-6]
        return (before or [self.rec.planner_status[-1][1]])[-1]


def _max_or_none(values):
    return float(np.max(values)) if len(values) else None


def rising_edges(states):
    """Number of False -> True changes in a sequence of booleans that starts False."""
    count, before = 0, False
    for now in states:
        count += 1 if now and not before else 0
        before = now
    return count


def driven_lower_bound(gt, burger, begin, end):
    """Lower bound of the time to drive the ground-truth path between `begin` and `end` (None without two poses):
    its length at the top speed plus its heading changes at the top turn rate (tb3_fsr/control/time_bound.h's
    rule, on the path the robot drove rather than the one it was given)."""
    rows = gt[(gt[:, 0] >= begin) & (gt[:, 0] <= end)] if len(gt) else gt
    if len(rows) < 2:
        return None
    length = float(np.sum(np.hypot(np.diff(rows[:, 1]), np.diff(rows[:, 2]))))
    turns = float(np.sum(np.abs([normalize_angle(d) for d in np.diff(rows[:, 3])])))
    return length / burger.max_linear + turns / burger.max_angular


def obstacle_metrics(rec, run, burger):
    """Contacts by kind, replans, recoveries, the collision monitor's stops and the least clearance (issue 14);
    None where the bag lacks the topic (a real robot has no /sim/contact)."""
    m = {}
    in_run = lambda t: run.arrival is None or t >= run.arrival - 1e-9
    if rec.contacts:
        c = [msg for _, msg in rec.contacts]
        m["static_collisions"] = rising_edges(x.static_world for x in c)
        m["mover_collisions"] = rising_edges(len(x.movers) > 0 for x in c)
        # Counted apart: a mover that ran into the robot standing still.
        m["mover_collisions_at_rest"] = rising_edges(len(x.movers) > 0 and x.robot_at_rest for x in c)
    else:
        m["static_collisions"] = m["mover_collisions"] = m["mover_collisions_at_rest"] = None
    last = run.goal_status[-1][1] if run.goal_status else None
    m["replans"] = int(last.replans) if last is not None else None
    m["recoveries"] = int(last.recoveries) if last is not None else None
    states = [s.state for t, s in rec.safety_status if in_run(t)]
    m["safety_stops"] = rising_edges(s == SAFETY_STOPPED for s in states) if rec.safety_status else None
    cl = rec.clearance
    m["min_clearance_m"] = float(np.min(cl[:, 1])) if len(cl) else None
    result, outcome = run.outcome()
    end = run.goal_status[0][0] + outcome if outcome is not None else run.reached_at
    m["lower_bound_driven_s"] = (driven_lower_bound(rec.ground_truth, burger, run.arrival, end)
                                 if end is not None and run.arrival is not None else None)
    return m


def max_rates(rows):
    """rows (t, v, omega) -> (largest |dv/dt|, largest |domega/dt|) between consecutive samples with
    increasing t, or (None, None) without two such samples."""
    if len(rows) < 2:
        return None, None
    # Stamps are integer nanoseconds: differences rounded to them do not depend on the absolute time.
    dt = np.round(np.diff(rows[:, 0]), 9)
    keep = dt > 0.0
    if not np.any(keep):
        return None, None
    rates = np.abs(np.diff(rows[:, 1:], axis=0))[keep] / dt[keep, None]
    return float(rates[:, 0].max()), float(rates[:, 1].max())


MAX_TRUTH_GAP = 0.05  # s: a recorder that fell behind dropped samples; no error is made up across the gap


def localization_errors(rec):
    """(stamps s, position errors m, heading errors rad) of every /localization/pose against the ground truth at
    its stamp, interpolated between the two truth samples around it when they are at most MAX_TRUTH_GAP apart
    (other estimates are left out), or None without any."""
    loc, gt = rec.localization, rec.ground_truth
    if not len(loc) or len(gt) < 2:
        return None
    after = np.clip(np.searchsorted(gt[:, 0], loc[:, 0]), 1, len(gt) - 1)
    inside = (loc[:, 0] >= gt[0, 0]) & (loc[:, 0] <= gt[-1, 0]) & \
        (gt[after, 0] - gt[after - 1, 0] <= MAX_TRUTH_GAP)
    if not np.any(inside):
        return None
    t = loc[inside, 0]
    x, y = np.interp(t, gt[:, 0], gt[:, 1]), np.interp(t, gt[:, 0], gt[:, 2])
    theta = np.interp(t, gt[:, 0], np.unwrap(gt[:, 3]))
    position = np.hypot(loc[inside, 1] - x, loc[inside, 2] - y)
    heading = np.abs(np.angle(np.exp(1j * (loc[inside, 3] - theta))))
    return t, position, heading


def convergence_time(errors, position_tol=0.02, heading_tol=math.radians(1.0), hold=1.0):
    """Seconds from the first estimate to the first one from which the errors (localization_errors) stay within
    the tolerances for `hold` seconds (or to the end); None when that never happens."""
    t, position, heading = errors
    ok = (position <= position_tol) & (heading <= heading_tol)
    for i in np.nonzero(ok)[0]:
        bad = np.nonzero(~ok[i:])[0]
        end = t[i + bad[0] - 1] if len(bad) else t[-1]
        if len(bad) == 0 or end - t[i] >= hold:
            return float(t[i] - t[0])
    return None


def _rms(values):
    return float(np.sqrt(np.mean(np.square(values))))


def count_stops(twist, start, end):
    """Stops in rows (t, v, omega) from start to end (None: the last sample): intervals of >= STOP_TIME s with
    |v| < STOP_SPEED after the first |v| >= MOVING_SPEED; one still open at the end counts when it has lasted
    that long by then (a robot standing still before its final approach). None without samples."""
    rows = twist[(twist[:, 0] >= start) & ((twist[:, 0] <= end) if end is not None else True)]
    if not len(rows):
        return None
    moving = np.nonzero(np.abs(rows[:, 1]) >= MOVING_SPEED)[0]
    if not len(moving):
        return 0
    stops, since = 0, None
    for t, v in rows[moving[0]:, :2]:
        if abs(v) < STOP_SPEED:
            since = t if since is None else since
        else:
            if since is not None and t - since >= STOP_TIME - 1e-9:
                stops += 1
            since = None
    last = rows[-1, 0] if end is None else end
    if since is not None and last - since >= STOP_TIME - 1e-9:
        stops += 1
    return stops


def max_b_error(run):
    """Largest |y - y_d| of the tracking controller while it tracked (None for the posture controller)."""
    if run.controller() != TRACKING_CONTROLLER:
        return None
    end = run.tracking_end if run.tracking_end is not None else float("inf")
    errors = [r.b_error for t, r in run.rec.reference if run.arrival - 1e-9 <= t < end]
    return float(max(errors)) if errors else None


def lower_bound_time(run):
    """The time-to-goal lower bound of the plan (core.lower_bound_time, the controllers' own) from the robot's
    true pose when the plan arrived; without ground truth (a real robot) the one the controller reported (from
    its odometry); None without a plan."""
    gt = run.rec.ground_truth
    if run.plan is not None and len(gt):
        i = max(int(np.searchsorted(gt[:, 0], run.arrival, side="right")) - 1, 0)
        plan = [(p.pose.position.x, p.pose.position.y, yaw_of(p.pose.orientation)) for p in run.plan.poses]
        return core.lower_bound_time(tuple(gt[i, 1:4]), plan)
    bounds = [s.lower_bound_time for _, s in run.status if s.lower_bound_time > 0.0]
    return float(bounds[0]) if bounds else None


def compute_metrics(rec, burger, wall_time_s=None):
    """Flat dict of the run's metrics (see module docstring)."""
    run = Run(rec)
    status = run.planner_status()
    m = {"bag": rec.path, "controller": run.controller()}
    # What ran (/run_info): the profile, the mission and the planner's and controller's parameters.
    info = rec.run_info or {}
    m["profile"] = info.get("profile")
    m["mission"] = {k: info.get(k) for k in ("start", "goal", "world", "map_file")} if info else None
    m["parameters"] = info.get("parameters")
    m["goal_reached"] = run.reached_at is not None
    m["failure"] = run.failed.message if run.failed is not None else None
    m["planner"] = status.planner if status is not None else None
    m["planner_code"] = int(status.code) if status is not None else None
    m["planner_message"] = status.message if status is not None else None
    m["path_length_m"] = path_length(run.plan) if run.plan is not None else None
    m["path_vertices"] = len(run.plan.poses) if run.plan is not None else 0
    m["planning_time_ms"] = float(status.planning_time_ms) if status is not None else None
    m["node_count"] = int(status.node_count) if status is not None else None
    m["time_to_goal_s"] = round(run.reached_at - run.arrival, 9) if run.reached_at is not None else None
    m["result"], m["time_to_outcome_s"] = run.outcome()
    m["lower_bound_time_s"] = lower_bound_time(run)
    # The plan's length at the top speed, and the time to goal against it (issue 15's target: <= 1.10).
    m["length_time_s"] = m["path_length_m"] / burger.max_linear if m["path_length_m"] else None
    m["time_over_length_time"] = (m["time_to_goal_s"] / m["length_time_s"]
                                  if m["time_to_goal_s"] is not None and m["length_time_s"] else None)

    gt = rec.ground_truth
    if run.plan is not None and len(gt):
        gx, gy, gth = plan_goal(run.plan)
        m["final_position_error_m"] = float(math.hypot(gt[-1, 1] - gx, gt[-1, 2] - gy))
        m["final_heading_error_rad"] = abs(normalize_angle(gt[-1, 3] - gth))
    else:
        m["final_position_error_m"] = m["final_heading_error_rad"] = None
    last = run.status[-1][1] if run.status else None
    m["controller_position_error_m"] = float(last.position_error) if last is not None else None
    m["controller_heading_error_rad"] = abs(float(last.heading_error)) if last is not None else None
    m["limited_steps"] = int(last.limited_steps) if last is not None else None
    m["control_steps"] = int(last.steps) if last is not None else None

    v, w = rec.cmd_vel[:, 1], rec.cmd_vel[:, 2]
    m["cmd_vel_count"] = int(len(v))
    m["max_abs_v"] = _max_or_none(np.abs(v))
    m["max_abs_omega"] = _max_or_none(np.abs(w))
    m["max_wheel_speed"] = _max_or_none(burger.wheel_rim_speed(v, w))
    m["cmd_vel_within_limits"] = bool(
        np.all(np.abs(v) <= burger.max_linear + 1e-9) and np.all(np.abs(w) <= burger.max_angular + 1e-9)
        and np.all(burger.wheel_rim_speed(v, w) <= burger.max_wheel_rim + 1e-9)) if len(v) else None

    # Accelerations: of the robot (ground truth twist), and of the commands (/controller/reference: /cmd_vel
    # has no stamp, the reference of every control step carries the command with the step's stamp).
    m["max_linear_accel"], m["max_angular_accel"] = max_rates(rec.ground_truth_twist)
    cmd = np.array([(t, r.command.linear.x, r.command.angular.z) for t, r in rec.reference],
                   dtype=float).reshape(-1, 3)
    m["max_linear_accel_cmd"], m["max_angular_accel_cmd"] = max_rates(cmd)
    errors = localization_errors(rec)
    m["localization_rms_m"] = _rms(errors[1]) if errors else None
    m["localization_max_m"] = float(np.max(errors[1])) if errors else None
    m["localization_rms_rad"] = _rms(errors[2]) if errors else None
    m["localization_max_rad"] = float(np.max(errors[2])) if errors else None
    # From the first estimate to within 2 cm and 1 degree for a second (an initial pose that was off).
    m["localization_converged_s"] = convergence_time(errors) if errors else None
    cpu = [s.cpu_ms for _, s in rec.localization_status]
    m["localization_cpu_ms"] = float(np.median(cpu)) if cpu else None  # median per scan
    # Scans reported LOST once the localizer had matched (before the map and the first scan it is LOST too).
    states = [s.state for _, s in rec.localization_status]
    first = next((i for i, state in enumerate(states) if state != LOST), len(states))
    m["localization_lost"] = sum(1 for state in states[first:] if state == LOST) if states else None

    # Stops of the robot (truth) while it tracked, and the tracking controller's largest B error.
    m["stops"] = (count_stops(rec.ground_truth_twist, run.arrival, run.tracking_end)
                  if len(rec.ground_truth_twist) and run.plan is not None else None)
    m["max_b_error_m"] = max_b_error(run)

    c = rec.collision[:, 1] if len(rec.collision) else None
    m["collisions"] = int(np.sum(np.diff(np.concatenate(([0.0], c))) > 0.5)) if c is not None else None
    m.update(obstacle_metrics(rec, run, burger))
    if m["static_collisions"] is not None:
        m["collisions"] = m["static_collisions"] + m["mover_collisions"]
    m["wall_time_s"] = float(wall_time_s) if wall_time_s is not None else None
    m["sim_duration_s"] = (rec.end_time - rec.start_time) if rec.end_time is not None else None
    return m


# Columns of the summary table: (field, heading, format).
SUMMARY = (("profile", "profile", "%s"), ("controller", "controller", "%s"), ("goal_reached", "goal", "%s"),
           ("result", "result", "%s"),
           ("path_length_m", "path m", "%.2f"), ("planning_time_ms", "plan ms", "%.1f"),
           ("time_to_goal_s", "time s", "%.1f"), ("lower_bound_time_s", "bound s", "%.1f"),
           ("time_over_length_time", "t/(L/vmax)", "%.3f"), ("stops", "stops", "%d"),
           ("max_b_error_m", "B err mm", None),
           ("final_position_error_m", "err mm", None), ("final_heading_error_rad", "err deg", None),
           ("max_abs_v", "|v| max", "%.3f"), ("max_abs_omega", "|w| max", "%.2f"),
           ("max_wheel_speed", "wheel max", "%.4f"), ("max_linear_accel", "acc max", "%.2f"),
           ("max_angular_accel", "ang.acc max", "%.2f"), ("collisions", "coll.", "%d"),
           ("replans", "repl.", "%d"), ("min_clearance_m", "clear m", "%.3f"),
           ("localization_rms_m", "loc rms mm", None), ("localization_max_m", "loc max mm", None),
           ("wall_time_s", "wall s", "%.1f"))


def _cell(m, key, fmt):
    value = m.get(key)
    if value is None:
        return "-"
    if key in ("final_position_error_m", "max_b_error_m", "localization_rms_m", "localization_max_m"):
        return "%.2f" % (1000.0 * value)
    if key == "final_heading_error_rad":
        return "%.3f" % math.degrees(value)
    return fmt % value


def summary_table(rows, names=None):
    """Plain-text table, one line per metrics dict (names: first column labels, e.g. run folders)."""
    head = ["run"] if names else []
    head += [h for _, h, _ in SUMMARY]
    body = []
    for i, m in enumerate(rows):
        body.append(([names[i]] if names else []) + [_cell(m, k, f) for k, _, f in SUMMARY])
    widths = [max(len(r[c]) for r in [head] + body) for c in range(len(head))]
    fmt = lambda r: "  ".join(s.rjust(w) for s, w in zip(r, widths))
    return "\n".join([fmt(head), fmt(["-" * w for w in widths])] + [fmt(r) for r in body])
