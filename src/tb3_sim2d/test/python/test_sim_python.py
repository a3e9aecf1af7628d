"""tb3_sim2d.core (issue 17): the simulator's core from Python without ROS: worlds, step(v, omega), scan(), the
input rules (limits, non-finite commands, bad files), and a tb3_fsr.core controller driving the simulated robot."""
import math
import os

import numpy as np
import pytest

from tb3_fsr import core
from tb3_sim2d import core as sim

WORLDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "worlds")
EMPTY_ROOM = os.path.join(WORLDS, "empty_room.yaml")  # inner wall faces at x, y = +-3 m


def test_step_moves_the_robot_within_its_limits():
    w = sim.World.load(EMPTY_ROOM)
    assert w.pose == (0.0, 0.0, 0.0) and w.name == "empty_room" and not w.bitmap
    for _ in range(200):
        w.step(0.1, 0.0)
    assert w.time == pytest.approx(2.0)
    assert w.velocity == pytest.approx((0.1, 0.0))
    # Acceleration-limited start, then 0.1 m/s: a little less than 0.2 m, straight ahead.
    assert 0.15 < w.pose[0] < 0.2 and w.pose[1] == pytest.approx(0.0, abs=1e-12)
    assert w.odom_pose == pytest.approx(w.pose)
    assert w.step(5.0, 0.0)[1] == "limited"
    assert w.step(math.nan, 0.0)[1] == "rejected"
    for _ in range(100):
        w.step(math.nan, 0.0)
    assert w.velocity == (0.0, 0.0)  # a rejected command stops the robot
    w.reset()
    assert w.pose == (0.0, 0.0, 0.0)


def test_scan_sees_the_walls():
    w = sim.World.load(EMPTY_ROOM, start=(1.0, 0.5, math.pi / 2))
    ranges = w.scan()
    assert ranges.dtype == np.float32 and ranges.shape == (360,)
    mount = w.laser_mount
    laser = (1.0 - mount[1], 0.5 + mount[0])  # base_scan behind the axle, yaw pi/2
    # Beam 0 looks along the robot's heading (+y): the wall at y = 3.
    assert ranges[0] == pytest.approx(3.0 - laser[1], abs=1e-4)
    assert ranges[0] == pytest.approx(w.cast_ray(laser, math.pi / 2 + w.angle_min, w.range_max), abs=1e-5)
    assert w.collides((2.95, 0.0), 0.105) and not w.collides((0.0, 0.0), 0.105)


def test_bad_input_raises_named_errors(tmp_path):
    with pytest.raises(sim.WorldLoadError) as e:
        sim.World.load(str(tmp_path / "absent.yaml"))
    assert "absent.yaml" in str(e.value) and e.value.file.endswith("absent.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("image: x.pgm\nresolution: -1\norigin: [0, 0, 0]\nnegate: 0\n"
                   "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    with pytest.raises(core.MapLoadError) as e:  # a bitmap world's map fields: the map loader's error
        sim.World.load(str(bad))
    assert e.value.field == "resolution"
    with pytest.raises(ValueError, match="collide"):
        sim.World.load(EMPTY_ROOM, start=(2.95, 0.0, 0.0))


def test_a_core_controller_drives_the_simulated_robot():
    w = sim.World.load(EMPTY_ROOM, start=(-1.0, -1.0, 0.0))
    controller = core.Controller("iofl")
    controller.set_plan(core.plan_poses(np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0]]), 0.0, math.pi / 2),
                        w.pose, w.time)
    while controller.state not in ("GOAL_REACHED", "FAILED") and w.time < 60.0:
        out = controller.step(w.pose, w.velocity, w.time)
        w.step(*out.command)
    assert controller.state == "GOAL_REACHED", controller.message
    assert math.hypot(w.pose[0] - 1.0, w.pose[1] - 1.0) <= 0.01
    assert not w.in_collision
