"""demo.launch read with roslaunch's own loader (nothing is started). The recording rule (issue 11 item 12):
a sent mission records by default, unbounded since it ends; without one nothing is recorded unless asked, and
then in at most four 1 GB splits (goals from RViz have no end). The simulator's lockstep node (item 8)."""
import os

import pytest

roslaunch = pytest.importorskip("roslaunch")
from roslaunch.config import ROSLaunchConfig  # noqa: E402
from roslaunch.xmlloader import XmlLoader  # noqa: E402

DEMO = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", "..", "..", "launch", "demo.launch"))
LIMITS = "--split --size=1024 --max-splits=4"


def nodes(*args):
    config = ROSLaunchConfig()
    XmlLoader().load(DEMO, config, argv=["roslaunch"] + list(args), verbose=False)
    return {n.name: n for n in config.nodes}


def test_sent_mission_records_whole_run():
    n = nodes()
    assert "mission_runner" in n and "recorder" in n
    assert LIMITS not in n["recorder"].args and "--split" not in n["recorder"].args
    assert "-O" in n["recorder"].args


def test_no_mission_records_nothing_by_default():
    n = nodes("send_goal:=false")
    assert "mission_runner" not in n
    assert "recorder" not in n


def test_no_mission_with_record_is_split_and_capped():
    n = nodes("send_goal:=false", "record:=true")
    assert n["recorder"].args.startswith(LIMITS + " -O ")
    # An explicit record:=false with a mission still wins.
    assert "recorder" not in nodes("record:=false")


def test_simulator_waits_for_the_controller_unless_told_not_to():
    # Issue 11 item 8: the controller is the simulator's lockstep node, at any rate (rate 0: as fast as it answers),
    # through the collision monitor between it and /cmd_vel (issue 14), which answers for it once its commands
    # went out. The recorder too, when there is one: the bag then misses nothing however fast the simulation runs.
    for args, expected, controller in (((), ["/collision_monitor", "/recorder"], "/posture_regulation"),
                                       (("controller:=iofl", "rate:=0", "record:=false"), ["/collision_monitor"],
                                        "/io_linearization"),
                                       (("lockstep:=false",), [], "/posture_regulation")):
        config = ROSLaunchConfig()
        XmlLoader().load(DEMO, config, argv=["roslaunch"] + list(args), verbose=False)
        assert config.params["/sim2d/lockstep_nodes"].value == expected, args
        assert config.params["/collision_monitor/lockstep_upstream"].value == controller, args


def params(*args):
    config = ROSLaunchConfig()
    XmlLoader().load(DEMO, config, argv=["roslaunch"] + list(args), verbose=False)
    return {k: p.value for k, p in config.params.items()}


def test_report_profile_is_one_switch_away():
    """profile:=report loads the seed's configuration over the defaults and makes its mission the default."""
    d, r = params("controller:=iofl"), params("controller:=iofl", "profile:=report")
    assert d["/planner/connections"] == 8 and d["/planner/shortcut"] is True
    assert r["/planner/connections"] == 1 and r["/planner/shortcut"] is False
    assert r["/planner/roadmap_link_radius"] == 0.0 and r["/planner/tree_size"] == 50
    assert d["/io_linearization/reference"] == "continuous" and d["/io_linearization/gains/b"] == 0.08
    assert r["/io_linearization/reference"] == "polyline" and r["/io_linearization/gains/b"] == 0.2
    assert r["/io_linearization/switch_radius"] == 0.2 and r["/io_linearization/final_gains/k1"] == 0.8
    assert r["/run_info/profile"] == "report" and r["/run_info/start"] == [-6.0, 6.0, 0.0]
    assert r["/run_info/goal"] == [0.0, 0.0, 0.0] and d["/run_info/goal"] == [6.3, -6.3, 1.5708]
    p = params("controller:=posture", "profile:=report")
    assert p["/posture_regulation/turn_first"] is False and p["/posture_regulation/gains/k1"] == 0.2
    assert p["/posture_regulation/final_approach_timeout"] == 400.0
    # The demo runs the simulator's tolerances; the mission still comes from the arguments.
    assert p["/posture_regulation/goal_tolerance/position"] == 0.005
    assert params("profile:=report", "goal_x:=1.5")["/run_info/goal"][0] == 1.5
