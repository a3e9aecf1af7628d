"""The demo command in its short CI form (`scripts/demo --short`: one posture-regulation run to a nearer goal,
the same code path as `make demo`): exit status, the printed summary table, and results/<run>/ with the bag,
every figure and a metrics.json whose numbers are those of a successful run, within the velocity and
acceleration limits (issue 11 item 14). The same run twice at rate 0 (lockstep, issue 11 item 8): the same
final pose to 1e-9 m and the same metrics.json but for what the wall clock measures, and within 5 mm, 1 deg
and 1 % of the time to goal of the rate-10 run."""
import json
import math
import os
import subprocess

import pytest

from tb3_fsr.burger import load_burger

WS = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", "..", ".."))
FIELDS = ("controller", "goal_reached", "path_length_m", "planning_time_ms", "time_to_goal_s",
          "lower_bound_time_s", "final_position_error_m", "final_heading_error_rad", "max_abs_v",
          "max_abs_omega", "max_wheel_speed", "collisions", "wall_time_s", "result", "time_to_outcome_s")


def built(executable):
    from catkin.find_in_workspaces import find_in_workspaces
    return bool(find_in_workspaces(["libexec"], project=executable[0], path=executable[1]))


# Keys of metrics.json that measure the wall clock (the planner's planning time, the run's wall time), where on
# it the recorder started (the bag's extent) or how long the goal took to become a plan (time_to_outcome_s
# runs from the goal, and the navigator and planner work on the wall clock while the simulation waits only for
# its lockstep nodes: a few steps of difference), and the bag's own path.
WALL_CLOCK_KEYS = ("wall_time_s", "planning_time_ms", "sim_duration_s", "time_to_outcome_s", "bag")


def demo(out, *args):
    needed = [("tb3_sim2d", "sim2d"), ("tb3_fsr", "planner"), ("tb3_fsr", "navigator"),
              ("tb3_fsr", "posture_regulation"), ("tb3_fsr", "bag_recorder")]
    missing = [n for n in needed if not built(n)]
    if missing:
        pytest.skip("not built yet: %s" % missing)
    return subprocess.run([os.path.join(WS, "scripts", "demo"), "--short", "--out", str(out)] + list(args),
                          capture_output=True, text=True, timeout=400)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """The short demo at the default rate 10 and twice at rate 0: {name: (completed process, run folder)}."""
    out = {}
    for name, args in (("rate10", ()), ("rate0_a", ("rate:=0", "--no-figures")),
                       ("rate0_b", ("rate:=0", "--no-figures"))):
        folder = tmp_path_factory.mktemp(name)
        out[name] = (demo(folder, *args), folder / "posture")
    return out


def final_pose(run):
    import rosbag
    from tb3_fsr.orientation import yaw_of
    with rosbag.Bag(str(run / "mission.bag")) as bag:
        for _, m, _ in bag.read_messages(topics=["/base_pose_ground_truth"]):
            last = m.pose.pose
    return last.position.x, last.position.y, yaw_of(last.orientation)


def test_demo_short(runs):
    r, run = runs["rate10"]
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert "mission: SUCCEEDED: goal reached" in r.stdout
    assert "tb3_fsr demo: summary" in r.stdout
    table = r.stdout.split("tb3_fsr demo: summary")[1]
    assert "posture" in table and "True" in table and "err mm" in table
    assert (run / "mission.bag").stat().st_size > 100000
    for fig in ("fig_x", "fig_y", "fig_error", "fig_velocity", "top_view"):
        assert (run / (fig + ".png")).stat().st_size > 5000, fig
    m = json.loads((run / "metrics.json").read_text())
    for key in FIELDS:
        assert key in m, key
    assert m["controller"] == "posture" and m["goal_reached"] is True and m["result"] == "SUCCEEDED"
    assert m["final_position_error_m"] <= 0.005
    assert m["final_heading_error_rad"] <= math.radians(1.0)
    assert m["collisions"] == 0 and m["cmd_vel_within_limits"] is True
    assert m["path_length_m"] > 1.0 and m["planning_time_ms"] > 0.0
    assert 0.0 < m["lower_bound_time_s"] < m["time_to_goal_s"]
    # From the goal (before planning) to the result (after GOAL_REACHED): a little more than the drive.
    assert m["time_to_goal_s"] <= m["time_to_outcome_s"] < m["time_to_goal_s"] + 1.0
    # Within the limits up to the core's tolerance (withinLimits: 1e-9; the limiter's scaling rounds).
    burger = load_burger()
    assert 0.0 < m["max_abs_v"] <= burger.max_linear + 1e-9
    assert m["max_abs_omega"] <= burger.max_angular + 1e-9
    assert m["max_wheel_speed"] <= burger.max_wheel_rim + 1e-9
    # Issue 11 item 14: the robot (ground truth) and the commands within the acceleration limits (the
    # limiter's scaling rounds at 1e-12), and the controllers use them (posture regulation ramps every leg).
    for key, limit in (("max_linear_accel", burger.max_linear_accel), ("max_linear_accel_cmd", burger.max_linear_accel),
                       ("max_angular_accel", burger.max_angular_accel),
                       ("max_angular_accel_cmd", burger.max_angular_accel)):
        assert 0.5 * limit < m[key] <= limit + 1e-6, (key, m[key])
    assert m["wall_time_s"] > 0.0


def test_rate_0_runs_repeat_exactly(runs):
    """Lockstep: the simulator waits for the controller (and the recorder) every step, so two runs are one."""
    for name in ("rate0_a", "rate0_b"):
        r, _ = runs[name]
        assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    (_, a), (_, b) = runs["rate0_a"], runs["rate0_b"]
    pa, pb = final_pose(a), final_pose(b)
    assert math.hypot(pa[0] - pb[0], pa[1] - pb[1]) <= 1e-9 and abs(pa[2] - pb[2]) <= 1e-9, (pa, pb)
    ma, mb = (json.loads((run / "metrics.json").read_text()) for run in (a, b))
    assert ma["goal_reached"] is True and ma["cmd_vel_count"] > 1000
    assert sorted(ma) == sorted(mb)
    differ = {k: (ma[k], mb[k]) for k in ma if k not in WALL_CLOCK_KEYS and ma[k] != mb[k]}
    assert differ == {}


def test_rate_0_matches_rate_10(runs):
    (r0, a), (r10, b) = runs["rate0_a"], runs["rate10"]
    assert r0.returncode == 0 and r10.returncode == 0
    pa, pb = final_pose(a), final_pose(b)
    assert math.hypot(pa[0] - pb[0], pa[1] - pb[1]) <= 0.005, (pa, pb)
    assert abs(math.remainder(pa[2] - pb[2], 2 * math.pi)) <= math.radians(1.0), (pa, pb)
    ta, tb = (json.loads((run / "metrics.json").read_text())["time_to_goal_s"] for run in (a, b))
    assert abs(ta - tb) <= 0.01 * tb, (ta, tb)
