"""Every rospy node stops at the start on a bad parameter with one FATAL line naming the resolved parameter
and exit status 1 (tb3_fsr.params), instead of running on and failing later. Each node runs against a private
rosmaster with the bad value on its command line."""
import os
import shutil
import subprocess

import pytest

from tb3_fsr.private_master import free_port, private_master

SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts")


@pytest.fixture(scope="module")
def master():
    if shutil.which("rosmaster") is None:
        pytest.skip("no rosmaster on PATH (source devel/setup.bash)")
    with private_master() as env:
        yield env


@pytest.mark.parametrize("node, params, message", [
    ("route_driver", ["_route:=unused.yaml", "_rate:=-1"], "{node}/rate must be a number > 0 (got -1)"),
    ("route_driver", [], "{node}/route is required (a route YAML)"),
    ("route_driver", ["_route:=unused.yaml", "_robot/max_linear:=fast"],
     "{node}/robot/max_linear must be a number (got 'fast')"),
    ("mapper", ["_scan_matching:=true", "_matcher/min_inliers:=0.5"],
     "{node}/matcher/min_inliers must be an integer (got 0.5)"),
    ("mapper", ["_p_hit:=0.3"], "{node}: need p_miss < 0.5 < p_hit"),
    ("mapper", ["_initial_pose:=[0, 0]"], "{node}/initial_pose must be a list of 3 finite numbers (got [0, 0])"),
    ("mission_runner", ["_goal_y:=1.0", "_goal_yaw:=0"], "{node}/goal_x is required (a number)"),
    ("mission_runner", ["_goal_x:=1", "_goal_y:=1", "_goal_yaw:=.nan"],
     "{node}/goal_yaw must be a finite number (got nan)"),
    ("map_odom_publisher", ["_odom_frame:=7"], "{node}/odom_frame must be a string (got 7)"),
    ("mission_markers", ["_rate:=0"], "{node}/rate must be a number > 0 (got 0)"),
    ("run_info", ["_nodes:=/planner"], "{node}/nodes must be a list of strings (got '/planner')"),
])
def test_bad_parameter_is_fatal(master, tmp_path, node, params, message):
    name = "/%s_bad_%d" % (node, free_port())
    out = subprocess.run(["/usr/bin/python3", os.path.join(SCRIPTS, node), "__name:=" + name[1:]] + params,
                         env=master, cwd=tmp_path, timeout=30, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True)
    assert out.returncode == 1, out.stdout
    fatal = [line for line in out.stdout.splitlines() if "FATAL" in line]
    assert len(fatal) == 1, out.stdout
    assert "invalid parameter: " + message.format(node=name) in fatal[0], out.stdout
    assert "Traceback" not in out.stdout, out.stdout
