"""compare_connections on the bookstore map with a few seeds: both path sets planned and driven to the goal,
the figure and both tables written, and the paired comparison consistent with the per-seed plans."""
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


def test_few_seeds_both_settings(tmp_path, tools):
    out, docs = tmp_path / "out", tmp_path / "docs"
    k = planner_connections()
    r = run("--map", MAP, "--seeds", "3", "--out", str(out), "--docs", str(docs))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "path length [m]" in r.stdout and "time to goal [s]" in r.stdout and "paired by seed" in r.stdout
    for folder in (out, docs):
        assert (folder / "connections.png").stat().st_size > 20000
        assert "| time to goal [s] | %d |" % k in (folder / "connections.md").read_text()
    sets = json.loads((out / "connections.json").read_text())
    assert [s["connections"] for s in sets] == [1, k]
    for s in sets:
        assert s["seeds"] == [1, 2, 3]
        assert all(p["status"] == "ok" and p["length"] > 15.0 for p in s["plans"])
        assert len(s["drives"]) == 3
        for p, d in zip(s["plans"], s["drives"]):
            assert d["reached"] and d["limits_held"]
            assert d["final_position_error"] <= 0.005
            # The drive takes at least the bound, which needs at least length / top speed.
            assert d["time"] >= d["lower_bound"] >= p["length"] / 0.22 - 1e-6


def test_bad_arguments(tmp_path):
    r = run("--map", str(tmp_path / "absent.yaml"), "--out", str(tmp_path))
    assert r.returncode == 2 and "no such map" in r.stderr
    r = run("--map", MAP, "--connections", "1", "--out", str(tmp_path))
    assert r.returncode == 2 and "--connections" in r.stderr
