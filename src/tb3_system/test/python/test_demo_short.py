"""The demo command in its short CI form (`scripts/demo --short`: one posture-regulation run to a nearer goal,
the same code path as `make demo`): exit status, the printed summary table, and results/<run>/ with the bag,
every figure and a metrics.json whose numbers are those of a successful run."""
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


def test_demo_short(tmp_path):
    needed = [("tb3_sim2d", "sim2d"), ("tb3_fsr", "planner"), ("tb3_fsr", "navigator"),
              ("tb3_fsr", "posture_regulation")]
    missing = [n for n in needed if not built(n)]
    if missing:
        pytest.skip("not built yet: %s" % missing)
    out = tmp_path / "results"
    r = subprocess.run([os.path.join(WS, "scripts", "demo"), "--short", "--out", str(out)],
                       capture_output=True, text=True, timeout=400)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert "mission: SUCCEEDED: goal reached" in r.stdout
    assert "tb3_fsr demo: summary" in r.stdout
    table = r.stdout.split("tb3_fsr demo: summary")[1]
    assert "posture" in table and "True" in table and "err mm" in table
    run = out / "posture"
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
    assert m["wall_time_s"] > 0.0
