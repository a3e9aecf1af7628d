"""tb3_fsr.core (issue 17) against the C++ tools it binds: core.plan gives the `plan` CLI's paths (to 1e-9 m) and
statuses for the same map, query, seed and parameters; core.simulate drives the demo route as drive_plan's C++
closed loop does, to the goal within 5 mm / 1 deg; maps, costmap and parameter errors as the C++ side has them."""
import json
import math
import os
import subprocess

import numpy as np
import pytest

from tb3_fsr import core
from tb3_fsr.map_file import GridMap, save_map

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", "..", "..", ".."))
BOOKSTORE = os.path.join(REPO, "maps", "bookstore.yaml")
BAD_RESOLUTION = os.path.join(HERE, "..", "data", "bad_resolution.yaml")
DEMO_START, DEMO_GOAL = (-6.5, 6.3, 0.0), (6.3, -6.3, math.pi / 2)  # launch/demo.launch, profile default
QUERIES = [(DEMO_START[:2], DEMO_GOAL[:2]), ((-6.0, 6.0), (0.0, 0.0)), ((-4.0, -4.0), (5.0, -3.0))]


def tool(name):
    from catkin.find_in_workspaces import find_in_workspaces
    found = find_in_workspaces(["libexec"], project="tb3_fsr", path=name)
    assert found, "%s is not built" % name
    return found[0]


def cli_plan(map_file, queries, tmp_path, *options):
    path = tmp_path / "queries.txt"
    path.write_text("".join("%r %r %r %r\n" % (s[0], s[1], g[0], g[1]) for s, g in queries))
    r = subprocess.run([tool("plan"), "--map", map_file, "--queries", str(path)] + [str(o) for o in options],
                       capture_output=True, timeout=120)
    return [json.loads(line) for line in r.stdout.splitlines()], r.stderr.decode()


@pytest.fixture(scope="module")
def bookstore():
    return core.Costmap(core.load_map(BOOKSTORE))


@pytest.mark.parametrize("profile, seed, options, params", [
    ("default", 1, [], {}),
    ("default", 5, ["--connections", 3, "--no-shortcut"], {"connections": 3, "shortcut": False}),
    ("default", 3, ["--seed-growth", "--connections", 1, "--link-radius", 0],
     {"seed_growth": True, "connections": 1, "roadmap_link_radius": 0.0}),
    ("report", 2, ["--seed-growth"], {}),  # the report profile is the seed's growth already
])
def test_plan_gives_the_cli_paths(bookstore, tmp_path, profile, seed, options, params):
    expected, _ = cli_plan(BOOKSTORE, QUERIES, tmp_path, "--profile", profile, "--seed", seed, *options)
    costmap = core.Costmap.from_profile(core.load_map(BOOKSTORE), profile)  # what the CLI plans on
    for (start, goal), want in zip(QUERIES, expected):
        got = core.plan(costmap, start, goal, seed=seed, profile=profile, **params)
        assert got.status == want["status"] == "ok", got.message
        assert got.path.shape == (len(want["path"]), 2)
        np.testing.assert_allclose(got.path, np.array(want["path"]), rtol=0, atol=1e-9)
        assert got.length == pytest.approx(want["length"], abs=1e-6)
        assert got.nodes == want["nodes"]
        assert tuple(got.path[0]) == tuple(start) and tuple(got.path[-1]) == tuple(goal)


def test_trees_and_connections_for_plotting(bookstore):
    r = core.plan(bookstore, DEMO_START[:2], DEMO_GOAL[:2])
    assert r.start_tree.shape[1:] == (2, 2) and len(r.start_tree) > 0 and len(r.goal_tree) > 0
    assert r.connections.shape[1:] == (2, 2) and len(r.connections) >= 1
    assert len(r.route) >= len(r.path) and r.lengths[-1] == pytest.approx(r.length, rel=1e-9)
    assert r.time_ms > 0.0


def test_errors_have_the_cli_statuses(tmp_path):
    # Two rooms without a door (no_path), an occupied cell and an unknown cell.
    cells = np.zeros((40, 80), dtype=np.int8)
    cells[0, :] = cells[-1, :] = cells[:, 0] = cells[:, -1] = cells[:, 40] = 100
    cells[20, 20] = 100
    cells[30:35, 60:65] = -1
    save_map(GridMap(cells=cells, resolution=0.05, origin=(0.0, 0.0, 0.0)), str(tmp_path / "rooms"))
    map_file = str(tmp_path / "rooms.yaml")
    queries = [((0.5, 0.5), (1.5, 1.5)),     # ok
               ((1.02, 1.02), (1.5, 1.5)),   # start on the obstacle
               ((0.5, 0.5), (1.02, 1.02)),   # goal on the obstacle
               ((0.5, 0.5), (3.12, 1.62)),   # goal in unknown space
               ((0.5, 0.5), (9.0, 0.5)),     # outside the map
               ((0.5, 0.5), (3.0, 0.5)),     # behind the wall
               ((math.nan, 0.5), (1.5, 1.5))]  # not a number (the CLI refuses the line, core.plan the request)
    expected, _ = cli_plan(map_file, queries, tmp_path)
    costmap = core.Costmap(core.load_map(map_file))
    statuses = [core.plan(costmap, s, g).status for s, g in queries]
    assert statuses == [o["status"] for o in expected]
    assert statuses == ["ok", "start_occupied", "goal_occupied", "goal_occupied", "outside_map", "no_path",
                        "invalid_request"]
    assert set(statuses) <= set(core.PLAN_STATUSES)


def test_parameters_are_checked_with_the_cli_messages(bookstore, tmp_path):
    _, err = cli_plan(BOOKSTORE, QUERIES[:1], tmp_path, "--connections", 0)
    cli_message = err.strip().splitlines()[0].replace("plan: ", "")
    with pytest.raises(ValueError) as e:
        core.plan(bookstore, DEMO_START[:2], DEMO_GOAL[:2], connections=0)
    assert cli_message in str(e.value)
    with pytest.raises(ValueError, match="unknown planner parameter 'conections'"):
        core.plan(bookstore, DEMO_START[:2], DEMO_GOAL[:2], conections=3)
    with pytest.raises(ValueError, match="inflation_radius"):  # a costmap parameter: give it to core.Costmap
        core.plan(bookstore, DEMO_START[:2], DEMO_GOAL[:2], inflation_radius=0.3)
    with pytest.raises(ValueError, match="connections must be an integer"):
        core.plan(bookstore, DEMO_START[:2], DEMO_GOAL[:2], connections=2.5)
    with pytest.raises(ValueError, match="unknown planner"):
        core.plan(bookstore, DEMO_START[:2], DEMO_GOAL[:2], planner="dijkstra")
    with pytest.raises(ValueError, match="no profile 'fast'"):
        core.plan(bookstore, DEMO_START[:2], DEMO_GOAL[:2], profile="fast")
    assert core.plan(bookstore, DEMO_START[:2], DEMO_GOAL[:2], planner="ompl_rrtconnect").ok


def drive_plan(controller, start, goal_yaw, path):
    line = " ".join(repr(v) for v in [start[0], start[1], start[2], goal_yaw] + list(np.ravel(path)))
    r = subprocess.run([tool("drive_plan"), "--controller", controller, "--map", BOOKSTORE], input=line + "\n",
                       capture_output=True, text=True, timeout=120)
    return json.loads(r.stdout)


@pytest.mark.parametrize("controller", ["posture", "iofl"])
def test_simulate_drives_the_demo_route_as_the_cpp_closed_loop(bookstore, controller):
    route = core.plan(bookstore, DEMO_START[:2], DEMO_GOAL[:2])
    run = core.simulate(route.path, controller, start=DEMO_START, goal_yaw=DEMO_GOAL[2], costmap=bookstore)
    assert run.reached, run.message
    assert run.final_position_error <= 0.005 and abs(run.final_heading_error) <= math.radians(1.0)
    cpp = drive_plan(controller, DEMO_START, DEMO_GOAL[2], route.path)
    assert cpp["reached"]
    assert run.time == pytest.approx(cpp["time"], abs=1e-3)
    assert run.lower_bound_time == pytest.approx(cpp["lower_bound"], abs=1e-3)
    assert run.final_position_error == pytest.approx(cpp["final_position_error"], abs=1e-6)
    n = len(run.t)
    assert run.pose.shape == (n, 3) and run.command.shape == (n, 2) and run.reference.shape == (n, 3)
    assert np.all(np.diff(run.t) > 0) and run.limits_held and run.accel_held
    assert np.max(np.abs(run.command[:, 0])) <= 0.22 + 1e-9
    assert run.lower_bound_time == pytest.approx(
        core.lower_bound_time(DEMO_START, core.plan_poses(route.path, DEMO_START[2], DEMO_GOAL[2])), rel=1e-12)


def test_controller_steps_one_at_a_time():
    controller = core.Controller("posture")
    plan = core.plan_poses(np.array([[0.0, 0.0], [1.0, 0.0]]), 0.0, 0.0)
    controller.set_plan(plan, (0.0, 0.0, 0.0), 0.0)
    out = controller.step((0.0, 0.0, 0.0), (0.0, 0.0), 0.01)
    assert out.state == "TRACKING" and out.publish and 0.0 < out.command[0] <= 0.22
    assert out.desired == pytest.approx((1.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="unknown controller"):
        core.Controller("pid")


def test_maps_and_their_errors():
    m = core.load_map(BOOKSTORE)
    assert m.cells.dtype == np.int8 and m.cells.shape == (m.height, m.width)
    assert m.resolution == pytest.approx(0.025) and len(m.origin) == 3
    with pytest.raises(ValueError):
        m.cells[0, 0] = 0  # a read-only view of the map
    with pytest.raises(core.MapLoadError) as e:
        core.load_map(BAD_RESOLUTION)
    assert e.value.field == "resolution" and e.value.file.endswith("bad_resolution.yaml")
    assert "bad_resolution.yaml" in str(e.value) and "resolution" in str(e.value)
    assert isinstance(e.value, RuntimeError)
    with pytest.raises(ValueError):
        core.Map(np.zeros((0, 3), dtype=np.int8), 0.05)


def test_costmap_queries(bookstore):
    xs, ys = np.meshgrid(np.linspace(-9, 7, 9), np.linspace(-7, 7, 7))
    free = bookstore.is_free(xs, ys)
    assert free.shape == xs.shape and free.dtype == bool
    assert [bookstore.is_free(x, y) for x, y in zip(xs.ravel(), ys.ravel())] == list(free.ravel())
    assert bookstore.is_free(*DEMO_START[:2]) and not bookstore.is_free(100.0, 0.0)
    d = bookstore.distance
    assert d.dtype == np.float32 and d.shape == bookstore.cells.shape
    m = bookstore.map
    i, j = int((DEMO_START[1] - m.origin[1]) / m.resolution), int((DEMO_START[0] - m.origin[0]) / m.resolution)
    assert d[i, j] > bookstore.inflation_radius  # a free cell lies beyond the inflation
    assert bookstore.segment_free(DEMO_START[:2], (-6.0, 6.0))
    assert not bookstore.segment_free(DEMO_START[:2], DEMO_GOAL[:2])
    with pytest.raises(ValueError):
        core.Costmap(m, inflation_radius=-1.0)


def test_the_plan_and_drive_example_runs(tmp_path):
    example = os.path.join(REPO, "examples", "plan_and_drive.py")
    r = subprocess.run(["/usr/bin/python3", example, "--out", str(tmp_path)], capture_output=True, text=True,
                       timeout=120, env=dict(os.environ, MPLBACKEND="Agg"))
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "plan_and_drive.png").stat().st_size > 10000
    assert r.stdout.count("GOAL_REACHED") == 2, r.stdout
