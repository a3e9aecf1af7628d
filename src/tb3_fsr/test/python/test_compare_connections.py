"""compare_connections on the bookstore map with a few seeds: every K with every link radius planned and driven
to the goal by both controllers, the figure, the study (connections.md: what was run and the table) and the
JSON written; the seed's setting (K=1, R=0) first; bad arguments refused."""
import json
import os
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
WS = os.path.normpath(os.path.join(HERE, "..", "..", "..", ".."))
SCRIPT = os.path.join(WS, "src", "tb3_fsr", "scripts", "compare_connections")
MAP = os.path.join(WS, "maps", "bookstore.yaml")


def planner_connections():
    """K of the planner node's config: compare_connections' default must be the same setting."""
    import yaml
    with open(os.path.join(WS, "src", "tb3_fsr", "config", "planner.yaml")) as f:
        return int(yaml.safe_load(f)["connections"])


def built(name):
    from catkin.find_in_workspaces import find_in_workspaces
    return bool(find_in_workspaces(["libexec"], project="tb3_fsr", path=name))


@pytest.fixture
def tools():
    missing = [n for n in ("plan", "drive_plan") if not built(n)]
    if missing:
        pytest.skip("not built yet: %s" % missing)


def run(*args):
    return subprocess.run([sys.executable, SCRIPT] + list(args), capture_output=True, text=True, timeout=300)


def planner_link_radius():
    import yaml
    with open(os.path.join(WS, "src", "tb3_fsr", "config", "planner.yaml")) as f:
        return float(yaml.safe_load(f)["roadmap_link_radius"])


def test_few_seeds_every_setting(tmp_path, tools):
    out, docs = tmp_path / "out", tmp_path / "docs"
    k = planner_connections()
    r = run("--map", MAP, "--seeds", "2", "--connections", "1", str(k), "--out", str(out), "--docs", str(docs))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "path length [m]" in r.stdout and "time to goal, iofl [s]" in r.stdout
    radius = planner_link_radius()
    for folder in (out, docs):
        assert (folder / "connections.png").stat().st_size > 20000
        study = (folder / "connections.md").read_text()
        assert study.startswith("# Single versus multiple connection")
        assert "--connections 1 %d" % k in study  # the exact command
        assert "| K=1, R=0 m | 2/2 |" in study and "| K=%d, R=%g m | 2/2 |" % (k, radius) in study
    sets = json.loads((out / "connections.json").read_text())["sets"]
    assert [(s["connections"], s["link_radius"]) for s in sets] == [(1, 0.0), (1, radius), (k, 0.0), (k, radius)]
    for s in sets:
        assert s["seeds"] == [1, 2]
        assert all(p["status"] == "ok" and p["length"] > 15.0 for p in s["plans"])
        for controller in ("posture", "iofl"):
            assert len(s["drives"][controller]) == 2
            for p, d in zip(s["plans"], s["drives"][controller]):
                assert d["reached"] and d["limits_held"], (controller, d)
                assert d["final_position_error"] <= 0.005
                # The drive takes at least the length at the top speed.
                assert d["time"] >= p["length"] / 0.22 - 1e-6
    # K=1 on the seed's roadmap is the seed's planner: the same seed with more connections is never longer.
    for a, b in zip(sets[0]["plans"], sets[2]["plans"]):
        assert b["length"] <= a["length"] + 1e-9


def test_bad_arguments(tmp_path):
    r = run("--map", str(tmp_path / "absent.yaml"), "--out", str(tmp_path))
    assert r.returncode == 2 and "no such map" in r.stderr
    r = run("--map", MAP, "--connections", "0", "--out", str(tmp_path))
    assert r.returncode == 2 and "--connections" in r.stderr
    r = run("--map", MAP, "--link-radius", "-1", "--out", str(tmp_path))
    assert r.returncode == 2 and "--link-radius" in r.stderr
