"""The driver's route file and follower: loading with clear errors, turn-then-go commands within the
Burger's wheel limits, and a simulated unicycle that reaches every waypoint."""
import math

import pytest

from tb3_fsr.route_following import FollowerParams, RouteError, RouteFollower, load_route


def write(tmp_path, text):
    path = tmp_path / "route.yaml"
    path.write_text(text)
    return str(path)


def test_loads_waypoints(tmp_path):
    assert load_route(write(tmp_path, "waypoints:\n  - [0, 0]\n  - [1.5, -2]\n")) == [(0.0, 0.0), (1.5, -2.0)]


@pytest.mark.parametrize("text, message", [
    ("waypoints: [", "malformed YAML"),
    ("points: []\n", "'waypoints' missing"),
    ("waypoints: []\n", "non-empty"),
    ("waypoints:\n  - [0, 0]\n  - [1]\n", "entry 1"),
    ("waypoints:\n  - [0, .nan]\n", "entry 0"),
    ("waypoints:\n  - [true, 0]\n", "entry 0"),
])
def test_bad_route_files_name_the_problem(tmp_path, text, message):
    path = write(tmp_path, text)
    with pytest.raises(RouteError) as error:
        load_route(path)
    assert path in str(error.value) and message in str(error.value)


def test_missing_route_file(tmp_path):
    with pytest.raises(RouteError, match="cannot read"):
        load_route(str(tmp_path / "none.yaml"))


def test_turns_on_the_spot_then_drives():
    follower = RouteFollower([(0.0, 2.0)])
    v, omega = follower.command((0.0, 0.0, 0.0))  # target 90 degrees to the left
    assert v == 0.0 and omega == pytest.approx(1.5)
    v, omega = follower.command((0.0, 0.0, math.pi / 2 - 0.1))
    assert omega == pytest.approx(0.25)
    assert v == pytest.approx(min(0.22, 0.2272 - 0.25 * 0.08))


def test_commands_stay_within_the_wheel_limit():
    params = FollowerParams()
    follower = RouteFollower([(3.0, 1.0)], params)
    for yaw in [i * 0.05 for i in range(-60, 61)]:
        v, omega = follower.command((0.0, 0.0, yaw))
        assert abs(omega) <= params.max_angular + 1e-12
        assert 0.0 <= v <= params.max_linear
        assert v + abs(omega) * params.wheel_separation / 2 <= params.max_wheel_rim + 1e-12


def test_drives_a_unicycle_through_every_waypoint():
    waypoints = [(1.0, 0.0), (1.0, 1.0), (-0.5, 0.5), (0.0, -1.0)]
    follower = RouteFollower(waypoints)
    pose, dt, closest = (0.0, 0.0, 0.0), 0.05, [math.inf] * len(waypoints)
    for _ in range(4000):
        if follower.done:
            break
        v, omega = follower.command(pose)
        closest = [min(c, math.hypot(x - pose[0], y - pose[1])) for c, (x, y) in zip(closest, waypoints)]
        pose = (pose[0] + v * dt * math.cos(pose[2]), pose[1] + v * dt * math.sin(pose[2]), pose[2] + omega * dt)
    assert follower.done
    assert follower.command(pose) == (0.0, 0.0)
    assert max(closest) <= 0.1


def test_skip_moves_on():
    follower = RouteFollower([(5.0, 0.0), (0.0, 0.0)])
    follower.skip()
    assert follower.target == (0.0, 0.0)
    follower.skip()
    assert follower.done


def test_bad_follower_parameters():
    with pytest.raises(ValueError, match="tolerance"):
        RouteFollower([(0.0, 0.0)], FollowerParams(tolerance=0.0))
    with pytest.raises(ValueError):
        RouteFollower([])
