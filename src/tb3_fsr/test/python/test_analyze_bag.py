"""analyze_bag on short bags this test records itself with the rosbag API: a unicycle driven through a
three-pose plan at 100 Hz with every mission topic (simulated run, with /run_info), the same without ground
truth, /collision and /run_info (a real robot's bag), a tracking-controller run, runs with the navigator's goal
statuses (reached, and canceled mid-way after a preempted first goal), a run among obstacles (the simulator's
contacts and clearance, the collision monitor's stops, the navigator's replans and recoveries), a localized run,
and unreadable input; each writes metrics.json, the figures and index.html."""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

rosbag = pytest.importorskip("rosbag")
rospy = pytest.importorskip("rospy")
from geometry_msgs.msg import Point, PoseStamped, Twist  # noqa: E402
from nav_msgs.msg import OccupancyGrid, Odometry, Path  # noqa: E402
from sensor_msgs.msg import LaserScan  # noqa: E402
from std_msgs.msg import Bool, Float32, String  # noqa: E402
from visualization_msgs.msg import Marker, MarkerArray  # noqa: E402

msg = pytest.importorskip("tb3_fsr.msg")
from tb3_fsr.burger import load_burger  # noqa: E402
from tb3_fsr.orientation import quaternion_from_yaw  # noqa: E402
from tb3_fsr.planar import normalize_angle  # noqa: E402

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "analyze_bag")
BURGER = load_burger()
DT = 0.01
PLAN = [(0.5, 0.5, 0.0), (1.5, 0.5, 0.0), (1.5, 1.5, math.pi / 2)]  # x, y, yaw (sparse /plan vertices)
T_GOAL = 1.8          # simulated second at which the navigator accepts the goal
T_PLAN = 2.0          # simulated second at which the plan is published and arrives
LOWER_BOUND = 9.25    # what the controller reports as ControllerStatus.lower_bound_time
PLANNING_MS = 12.5


def quat(yaw):
    from geometry_msgs.msg import Quaternion
    return Quaternion(*quaternion_from_yaw(yaw))


def stamp(t):
    return rospy.Time.from_sec(t)


def grid_msg(t, costmap=False):
    g = OccupancyGrid()
    g.header.frame_id, g.header.stamp = "map", stamp(t)
    g.info.resolution, g.info.width, g.info.height = 0.05, 40, 40
    g.info.origin.position.x = g.info.origin.position.y = 0.0
    g.info.origin.orientation.w = 1.0
    data = np.zeros((40, 40), dtype=np.int8)
    data[0, :] = data[-1, :] = data[:, 0] = data[:, -1] = 100   # walls
    data[25:, 20:24] = -1                                      # unknown patch
    if costmap:
        data[data == 0] = 0
        data[1:3, 1:-1] = 60                                    # inflation along the lower wall
    g.data = data.flatten().tolist()
    return g


def pose2d(x, y, th):
    p = msg.ControllerReference().pose
    p.x, p.y, p.theta = x, y, th
    return p


def drive(controller):
    """Turn-then-go unicycle through PLAN within the Burger's limits; yields (t, x, y, th, v, w, wp)."""
    x, y, th = PLAN[0]
    t = T_PLAN
    for wp in range(1, len(PLAN)):
        gx, gy, gth = PLAN[wp]
        while True:
            rho = math.hypot(gx - x, gy - y)
            err = normalize_angle((math.atan2(gy - y, gx - x) if rho > 0.002 else gth) - th)
            if rho <= 0.002 and abs(err) < 0.002:
                break
            w = max(-BURGER.max_angular, min(BURGER.max_angular, 3.0 * err))
            v = min(BURGER.max_linear, 0.8 * rho) if abs(err) < 0.1 and rho > 0.002 else 0.0
            scale = min(1.0, BURGER.max_wheel_rim / max(1e-12, BURGER.wheel_rim_speed(v, w)))
            v, w = v * scale, w * scale
            yield t, x, y, th, v, w, wp
            x += v * DT * math.cos(th)
            y += v * DT * math.sin(th)
            th = normalize_angle(th + w * DT)
            t += DT
    yield t, x, y, th, 0.0, 0.0, len(PLAN) - 1


RUN_INFO = {"profile": "report", "controller": "posture", "world": "w.yaml", "map_file": "m.yaml",
            "start": [0.5, 0.5, 0.0], "goal": [1.5, 1.5, 1.5708],
            "parameters": {"planner": {"connections": 1, "shortcut": False}, "posture_regulation": {"turn_first": False}}}


def nav_status(goal_id, state, t, plan_stamp=None, replans=0, recoveries=0):
    s = msg.NavigatorStatus(goal_id=goal_id, state=state, message=str(state), replans=replans, recoveries=recoveries)
    s.header.stamp = stamp(t)
    if plan_stamp is not None:
        s.plan_stamp = plan_stamp
    return s


# Among obstacles: (t, static, movers, robot at rest) of /sim/contact, on change as the simulator sends it (a mover
# runs into the robot standing still, later the robot touches a wall), and the collision monitor's states.
CONTACTS = ((0.0, False, [], False), (2.5, False, [1], True), (2.6, False, [], False), (3.0, True, [], False),
            (3.05, False, [], False))
SAFETY = ((1.0, 0), (2.0, 2), (2.2, 0), (2.4, 1), (2.5, 2), (2.7, 0))
LEAST_CLEARANCE = 0.08


def write_obstacle_topics(bag):
    for t, static, movers, at_rest in CONTACTS:
        c = msg.Contact(static_world=static, movers=movers, robot_at_rest=at_rest)
        c.kind = (msg.Contact.STATIC if static else 0) | (msg.Contact.MOVER if movers else 0)
        c.header.stamp = stamp(t)
        bag.write("/sim/contact", c, stamp(t))
    for t, state in SAFETY:
        s = msg.SafetyStatus(state=state)
        s.header.stamp = stamp(t)
        bag.write("/safety/status", s, stamp(t))
    for k in range(60):
        t = 0.1 * k
        bag.write("/sim/clearance", Float32(data=LEAST_CLEARANCE if k == 31 else 0.5), stamp(t))


def write_bag(path, controller="posture", ground_truth=True, collision_at=None, navigator=False, cancel_at=None,
              obstacles=False, localization=False, run_info=True):
    """Records one synthetic run; returns the facts the analysis must recover. With `navigator`, goal "g2" (after
    a goal "g1" it preempted) on /navigator/status, and with `cancel_at` canceled then (an empty plan stops).
    With `obstacles` (and `navigator`), the obstacle topics and a goal that was replanned twice and recovered once.
    With `localization`, a /localization/pose on every scan, alternately 1 and 1.5 cm beside the truth and
    0.01 rad off, and its status. With `run_info` the latched /run_info of demo.launch."""
    facts = {"max_v": 0.0, "max_w": 0.0, "max_rim": 0.0, "accel": (0.0, 0.0), "max_b_error": 0.0}
    plan_stamp = stamp(T_PLAN)
    with rosbag.Bag(path, "w") as bag:
        if run_info:
            import yaml
            bag.write("/run_info", String(data=yaml.safe_dump(RUN_INFO)), stamp(0.1))
        bag.write("/map", grid_msg(0.0), stamp(0.0))
        if obstacles:
            write_obstacle_topics(bag)
        bag.write("/costmap", grid_msg(0.5, costmap=True), stamp(0.5))
        trees = MarkerArray()
        for i, (ns, col) in enumerate((("start_tree", (0.0, 0.6, 0.0)), ("goal_tree", (0.8, 0.0, 0.8)))):
            m = Marker(ns=ns, id=i, type=Marker.LINE_LIST, action=Marker.ADD)
            m.header.frame_id = "map"
            m.pose.orientation.w = 1.0
            m.scale.x = 0.01
            m.color.r, m.color.g, m.color.b, m.color.a = col + (1.0,)
            m.points = [Point(0.5 + 0.1 * k, 0.5 + 0.05 * i, 0) for k in range(8)]
            trees.markers.append(m)
        bag.write("/planner/markers", MarkerArray(markers=[Marker(action=Marker.DELETEALL)]), stamp(1.9))
        bag.write("/planner/markers", trees, stamp(T_PLAN))
        NS = msg.NavigatorStatus
        if navigator:
            # The first goal's plan, then the goal that preempts it (the run's goal).
            first_plan = Path()
            first_plan.header.frame_id, first_plan.header.stamp = "map", stamp(1.0)
            first_plan.poses = [PoseStamped(), PoseStamped()]
            bag.write("/navigator/status", nav_status("g1", NS.DRIVING, 1.0, stamp(1.0)), stamp(1.0))
            bag.write("/plan", first_plan, stamp(1.0))
            bag.write("/navigator/status", nav_status("g1", NS.PREEMPTED, T_GOAL), stamp(T_GOAL))
            bag.write("/navigator/status", nav_status("g2", NS.PLANNING, T_GOAL), stamp(T_GOAL))
        st = msg.PlannerStatus(code=msg.PlannerStatus.OK, message="ok", planner="birrt",
                               planning_time_ms=PLANNING_MS, length=2.0, node_count=57)
        st.header.stamp = plan_stamp
        st.goal_id = "g2" if navigator else ""
        bag.write("/planner/status", st, plan_stamp)
        if navigator:
            bag.write("/navigator/status", nav_status("g2", NS.DRIVING, T_PLAN, plan_stamp), plan_stamp)
        path_msg = Path()
        path_msg.header.frame_id, path_msg.header.stamp = "map", plan_stamp
        for x, y, yaw in PLAN:
            ps = PoseStamped()
            ps.header = path_msg.header
            ps.pose.position.x, ps.pose.position.y, ps.pose.orientation = x, y, quat(yaw)
            path_msg.poses.append(ps)
        bag.write("/plan", path_msg, plan_stamp)

        last = None
        for k, (t, x, y, th, v, w, wp) in enumerate(drive(controller)):
            if cancel_at is not None and t >= cancel_at:
                bag.write("/navigator/status", nav_status("g2", NS.PREEMPTED, t, plan_stamp), stamp(t))
                stop = Path()
                stop.header.frame_id, stop.header.stamp = "map", stamp(t)
                bag.write("/plan", stop, stamp(t))
                facts["outcome"] = t
                break
            final = wp == len(PLAN) - 1 and v == 0.0 and w == 0.0
            gx, gy, gth = PLAN[wp]
            if ground_truth:
                for topic in ("/odom", "/base_pose_ground_truth"):
                    o = Odometry()
                    o.header.stamp, o.header.frame_id = stamp(t), "map" if "truth" in topic else "odom"
                    o.pose.pose.position.x, o.pose.pose.position.y = x, y
                    o.pose.pose.orientation = quat(th)
                    o.twist.twist.linear.x, o.twist.twist.angular.z = v, w
                    bag.write(topic, o, stamp(t))
                if k % 10 == 0 or collision_at is not None:
                    hit = collision_at is not None and collision_at <= t < collision_at + 0.05
                    bag.write("/collision", Bool(data=hit), stamp(t))
            if k % 20 == 0:
                bag.write("/scan", LaserScan(ranges=[1.0] * 360), stamp(t))
                if localization:
                    from geometry_msgs.msg import PoseWithCovarianceStamped
                    side = 0.01 if (k // 20) % 2 == 0 else 0.015
                    lp = PoseWithCovarianceStamped()
                    lp.header.stamp, lp.header.frame_id = stamp(t), "map"
                    lp.pose.pose.position.x = x - side * math.sin(th)
                    lp.pose.pose.position.y = y + side * math.cos(th)
                    lp.pose.pose.orientation = quat(th + 0.01)
                    bag.write("/localization/pose", lp, stamp(t))
                    # LOST on the first scan (no map yet: not counted) and on the fifth.
                    ls = msg.LocalizationStatus(state=msg.LocalizationStatus.LOST if k in (0, 80) else
                                                msg.LocalizationStatus.OK, cpu_ms=2.0 if (k // 20) % 3 == 0 else 0.5)
                    ls.header = lp.header
                    bag.write("/localization/status", ls, stamp(t))
            ref = msg.ControllerReference(controller=controller)
            ref.header.stamp, ref.header.frame_id = stamp(t), "map"
            ref.pose, ref.desired = pose2d(x, y, th), pose2d(gx, gy, gth)
            b = 0.05 if controller == "iofl" else 0.0
            ref.b_point = Point(x + b * math.cos(th), y + b * math.sin(th), 0)
            ref.b_reference = Point(gx, gy, 0) if b == 0.0 else Point(x + 0.06, y + 0.01, 0)
            ref.rho = ref.position_error = math.hypot(gx - x, gy - y)
            ref.heading_error = normalize_angle(th - gth)
            ref.b_error = math.hypot(ref.b_point.x - ref.b_reference.x, ref.b_point.y - ref.b_reference.y)
            ref.command = Twist()
            ref.command.linear.x, ref.command.angular.z = v, w
            bag.write("/controller/reference", ref, stamp(t))
            if not final:
                facts["max_b_error"] = max(facts["max_b_error"], ref.b_error)
                bag.write("/cmd_vel", ref.command, stamp(t))
                facts["max_v"] = max(facts["max_v"], abs(v))
                facts["max_w"] = max(facts["max_w"], abs(w))
                facts["max_rim"] = max(facts["max_rim"], abs(v) + 0.08 * abs(w))
            if k % 50 == 0 or final:
                cs = msg.ControllerStatus(controller=controller, plan_stamp=plan_stamp, waypoint_index=wp,
                                          steps=k, lower_bound_time=LOWER_BOUND)
                cs.state = msg.ControllerStatus.GOAL_REACHED if final else msg.ControllerStatus.TRACKING
                cs.position_error, cs.heading_error = ref.position_error, ref.heading_error
                cs.header.stamp = stamp(t)
                bag.write("/controller/status", cs, stamp(t))
                if final and navigator:
                    bag.write("/navigator/status", nav_status("g2", NS.SUCCEEDED, t, plan_stamp,
                                                              *((2, 1) if obstacles else ())), stamp(t))
                    facts["outcome"] = t
            if last is not None:
                facts["accel"] = (max(facts["accel"][0], abs(v - last[4]) / DT),
                                  max(facts["accel"][1], abs(w - last[5]) / DT))
            last = (t, x, y, th, v, w)
    t, x, y, th = last[:4]
    gx, gy, gth = PLAN[-1]
    facts.update(reached=t, err=math.hypot(x - gx, y - gy), herr=abs(normalize_angle(th - gth)))
    return facts


def analyze(bag, out, *extra):
    return subprocess.run([sys.executable, SCRIPT, bag, "--out", out] + list(extra),
                          capture_output=True, text=True, timeout=120)


def load(out):
    with open(os.path.join(out, "metrics.json")) as f:
        return json.load(f)


def assert_figures(out, names, exts=("png",)):
    for name in names:
        for ext in exts:
            p = os.path.join(out, "%s.%s" % (name, ext))
            assert os.path.getsize(p) > 5000, p
            with open(p, "rb") as f:
                head = f.read(8)
            assert head.startswith(b"\x89PNG" if ext == "png" else b"%PDF"), p


FIGS = ("fig_x", "fig_y", "fig_error", "fig_velocity", "top_view")


def test_simulated_run_writes_every_figure_and_metrics(tmp_path):
    bag = str(tmp_path / "run.bag")
    facts = write_bag(bag, collision_at=3.0)
    out = str(tmp_path / "out")
    r = analyze(bag, out, "--pdf", "--wall-time", "4.5")
    assert r.returncode == 0, r.stderr
    assert "posture" in r.stdout and "err mm" in r.stdout   # the summary table
    assert_figures(out, FIGS, ("png", "pdf"))
    m = load(out)
    assert m["controller"] == "posture" and m["goal_reached"] is True and m["failure"] is None
    assert m["path_length_m"] == pytest.approx(2.0, abs=1e-9)
    assert m["planning_time_ms"] == pytest.approx(PLANNING_MS)
    assert m["planner"] == "birrt" and m["node_count"] == 57 and m["path_vertices"] == 3
    # The first TRACKING status is stamped when the plan arrived (T_PLAN).
    assert m["time_to_goal_s"] == pytest.approx(facts["reached"] - T_PLAN, abs=1e-6)
    assert m["time_to_goal_s"] > m["path_length_m"] / BURGER.max_linear
    # From the true start pose (on PLAN[0], heading along the first segment) by time_bound.h's rule: the route
    # at the top speed plus the turn at the vertex at the top turn rate (the controller's own report aside).
    assert m["lower_bound_time_s"] == pytest.approx(2.0 / BURGER.max_linear + (math.pi / 2) / BURGER.max_angular,
                                                    rel=1e-12)
    assert m["final_position_error_m"] == pytest.approx(facts["err"], abs=1e-9)
    assert m["final_position_error_m"] < 0.005
    assert m["final_heading_error_rad"] == pytest.approx(facts["herr"], abs=1e-9)
    assert m["max_abs_v"] == pytest.approx(facts["max_v"]) and 0.2 < m["max_abs_v"] <= BURGER.max_linear
    assert m["max_abs_omega"] == pytest.approx(facts["max_w"])
    assert m["max_wheel_speed"] == pytest.approx(facts["max_rim"])
    assert m["cmd_vel_within_limits"] is True
    # The synthetic drive steps its commands: the same steps seen in the truth and in the references.
    assert facts["accel"][0] > 5.0 and facts["accel"][1] > 5.0
    for key in ("max_linear_accel", "max_linear_accel_cmd"):
        assert m[key] == pytest.approx(facts["accel"][0], rel=1e-6), key
    for key in ("max_angular_accel", "max_angular_accel_cmd"):
        assert m[key] == pytest.approx(facts["accel"][1], rel=1e-6), key
    assert m["collisions"] == 1
    assert m["wall_time_s"] == pytest.approx(4.5)
    assert sorted(m["figures"]) == sorted("%s.%s" % (f, e) for f in FIGS for e in ("png", "pdf"))
    for key in LOCALIZATION_KEYS:  # no localizer in this run
        assert key in m and m[key] is None, key
    # What ran, from /run_info.
    assert m["profile"] == "report"
    assert m["parameters"] == RUN_INFO["parameters"]
    assert m["mission"]["goal"] == RUN_INFO["goal"] and m["mission"]["world"] == "w.yaml"
    # Stops of the truth: standing at the first vertex (the slow end of its approach and the turn) and the
    # slow approach to the goal, still under 2 cm/s when the goal is reached.
    assert m["stops"] == 2
    assert m["max_b_error_m"] is None  # posture regulation has no point B
    assert m["length_time_s"] == pytest.approx(2.0 / BURGER.max_linear)
    assert m["time_over_length_time"] == pytest.approx(m["time_to_goal_s"] / m["length_time_s"])
    assert_index(out, m)


def assert_index(out, m):
    """index.html: the metrics table and every PNG figure, by relative paths (opens with no server)."""
    with open(os.path.join(out, "index.html")) as f:
        html = f.read()
    assert html.startswith("<!DOCTYPE html>")
    for name in FIGS:
        assert '<img src="%s.png"' % name in html, name
    assert "time_to_goal_s" in html and "http" not in html.split("<body>", 1)[1]


LOCALIZATION_KEYS = ("localization_rms_m", "localization_max_m", "localization_rms_rad", "localization_max_rad",
                     "localization_converged_s", "localization_cpu_ms", "localization_lost")


def test_localized_run_scores_the_estimate_against_the_truth(tmp_path):
    bag = str(tmp_path / "localized.bag")
    write_bag(bag, localization=True)
    out = str(tmp_path / "out")
    r = analyze(bag, out)
    assert r.returncode == 0, r.stderr
    assert "loc rms mm" in r.stdout
    m = load(out)
    # Half the scans 1 cm off, half 1.5 cm (up to one odd scan): rms sqrt((1 + 2.25) / 2) cm.
    assert m["localization_rms_m"] == pytest.approx(math.sqrt(1.625) * 0.01, rel=0.02)
    assert m["localization_max_m"] == pytest.approx(0.015, abs=1e-9)
    assert m["localization_rms_rad"] == pytest.approx(0.01, abs=1e-9)
    assert m["localization_max_rad"] == pytest.approx(0.01, abs=1e-9)
    assert m["localization_cpu_ms"] == pytest.approx(0.5)  # the median: two scans in three take 0.5 ms
    assert m["localization_lost"] == 1
    assert m["localization_converged_s"] == 0.0  # within 2 cm from the start


def test_convergence_time_needs_the_error_to_stay_small():
    from tb3_fsr.run_metrics import convergence_time
    t = np.arange(0.0, 5.0, 0.2)
    position = np.where(t < 1.0, 0.3, 0.01)
    position[(t > 1.9) & (t < 2.1)] = 0.05   # one bad scan at 2.0 s: the hold restarts after it
    heading = np.full_like(t, 0.001)
    assert convergence_time((t, position, heading)) == pytest.approx(2.2)
    assert convergence_time((t, position, np.full_like(t, 0.1))) is None  # heading never within 1 degree
    assert convergence_time((t, np.full_like(t, 0.01), heading)) == 0.0


def test_real_robot_bag_without_ground_truth_gives_nulls(tmp_path):
    bag = str(tmp_path / "robot.bag")
    write_bag(bag, ground_truth=False, run_info=False)
    out = str(tmp_path / "out")
    r = analyze(bag, out)
    assert r.returncode == 0, r.stderr
    assert_figures(out, FIGS)
    m = load(out)
    for key in ("final_position_error_m", "final_heading_error_rad", "collisions", "wall_time_s",
                "max_linear_accel", "max_angular_accel", "profile", "parameters", "mission", "stops"):
        assert m[key] is None, key
    assert m["max_linear_accel_cmd"] > 0.0
    assert m["lower_bound_time_s"] == pytest.approx(LOWER_BOUND)  # without ground truth: the controller's
    assert m["goal_reached"] is True and m["controller_position_error_m"] < 0.005
    assert m["time_to_goal_s"] > 0 and m["max_abs_v"] > 0


def test_tracking_controller_run(tmp_path):
    bag = str(tmp_path / "iofl.bag")
    facts = write_bag(bag, controller="iofl")
    out = str(tmp_path / "out")
    r = analyze(bag, out)
    assert r.returncode == 0, r.stderr
    assert_figures(out, FIGS)
    m = load(out)
    assert m["controller"] == "iofl" and m["collisions"] == 0 and m["goal_reached"] is True
    assert m["max_b_error_m"] == pytest.approx(facts["max_b_error"], abs=1e-12)
    assert_index(out, m)


@pytest.fixture(scope="module")
def navigator_runs(tmp_path_factory):
    """Analysed once for the tests below: name -> (facts, metrics, stdout)."""
    runs = {}
    for name, kwargs in (("reached", {"navigator": True}), ("canceled", {"navigator": True, "cancel_at": 4.0}),
                         ("plain", {}), ("obstacles", {"navigator": True, "obstacles": True})):
        d = tmp_path_factory.mktemp(name)
        bag = str(d / "run.bag")
        facts = write_bag(bag, **kwargs)
        r = analyze(bag, str(d / "out"))
        assert r.returncode == 0, r.stderr
        runs[name] = (facts, load(str(d / "out")), r.stdout)
    return runs


def test_navigator_goal_reached(navigator_runs):
    facts, m, stdout = navigator_runs["reached"]
    assert "SUCCEEDED" in stdout
    assert m["result"] == "SUCCEEDED" and m["goal_reached"] is True
    assert m["time_to_outcome_s"] == pytest.approx(facts["outcome"] - T_GOAL, abs=1e-6)
    # The run is the second goal and its own plan, not the preempted first goal's two-pose plan.
    assert m["path_vertices"] == 3 and m["path_length_m"] == pytest.approx(2.0, abs=1e-9)
    assert m["planning_time_ms"] == pytest.approx(PLANNING_MS)


def test_navigator_goal_canceled_midway(navigator_runs):
    facts, m, _ = navigator_runs["canceled"]
    assert m["result"] == "PREEMPTED" and m["goal_reached"] is False
    assert m["time_to_outcome_s"] == pytest.approx(facts["outcome"] - T_GOAL, abs=1e-6)
    # The stop (an empty plan) is not the run's plan: the canceled goal's plan is.
    assert m["path_vertices"] == 3 and m["time_to_goal_s"] is None


def test_every_key_always_present(navigator_runs):
    keys = [set(m) for _, m, _ in navigator_runs.values()]
    assert all(k == keys[0] for k in keys)
    assert {"result", "time_to_outcome_s"} <= keys[0]
    _, plain, _ = navigator_runs["plain"]
    assert plain["result"] is None and plain["time_to_outcome_s"] is None  # no navigator in this bag


def test_obstacle_metrics(navigator_runs):
    facts, m, _ = navigator_runs["obstacles"]
    assert m["result"] == "SUCCEEDED"
    assert (m["static_collisions"], m["mover_collisions"], m["mover_collisions_at_rest"]) == (1, 1, 1)
    assert m["collisions"] == 2  # their sum
    assert (m["replans"], m["recoveries"]) == (2, 1)
    assert m["safety_stops"] == 2
    assert m["min_clearance_m"] == pytest.approx(LEAST_CLEARANCE)
    # The bound of the path driven: the synthetic drive's straight legs and turns between plan and goal.
    assert 0.0 < m["lower_bound_driven_s"] <= m["time_to_goal_s"]
    assert m["lower_bound_driven_s"] == pytest.approx(2.0 / BURGER.max_linear + (math.pi / 2) / BURGER.max_angular,
                                                      rel=0.05)
    # Without the obstacle topics (a real robot, or a bag from before them): null, and collisions from /collision.
    _, reached, _ = navigator_runs["reached"]
    for key in ("static_collisions", "mover_collisions", "mover_collisions_at_rest", "safety_stops",
                "min_clearance_m"):
        assert reached[key] is None, key
    assert (reached["replans"], reached["recoveries"]) == (0, 0)
    _, plain, _ = navigator_runs["plain"]
    assert plain["replans"] is None and plain["recoveries"] is None


def test_bad_input_is_a_clear_error(tmp_path):
    r = analyze(str(tmp_path / "absent.bag"), str(tmp_path / "out"))
    assert r.returncode == 2 and "no such bag" in r.stderr
    junk = tmp_path / "junk.bag"
    junk.write_text("not a bag\n")
    r = analyze(str(junk), str(tmp_path / "out"))
    assert r.returncode == 2 and "cannot read" in r.stderr
    assert not os.path.exists(tmp_path / "out" / "metrics.json")
