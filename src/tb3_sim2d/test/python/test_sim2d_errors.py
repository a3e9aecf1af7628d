"""sim2d refuses bad input with a clear, specific message and exit status 1 (never a crash or a hang):
missing or malformed worlds, a start pose in collision, bad parameters. Runs the built node against a
private rosmaster; skips when the workspace is not built."""
import os
import subprocess

import pytest

from tb3_fsr.private_master import free_port, private_master

WS = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "..", ".."))
NODE = os.path.join(WS, "devel", "lib", "tb3_sim2d", "sim2d")
WORLDS = os.path.join(WS, "src", "tb3_sim2d", "worlds")


@pytest.fixture(scope="module")
def master():
    if not os.path.exists(NODE):
        pytest.skip("sim2d is not built: %s" % NODE)
    with private_master() as env:
        yield env


def run(env, tmp_path, name, *params):
    out = subprocess.run([NODE, "__name:=" + name] + list(params), env=env, timeout=20,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=tmp_path)
    return out.returncode, out.stdout


def expect_error(env, tmp_path, text, *params):
    """`text` in the node's output; {node} in it stands for the node's resolved name."""
    name = "sim2d_bad_%d" % free_port()
    code, output = run(env, tmp_path, name, *params)
    assert code == 1, output
    assert text.format(node="/" + name) in output, output


def test_missing_world_parameter(master, tmp_path):
    expect_error(master, tmp_path, "parameter {node}/world (a world YAML or a map_server YAML) is required",
                 "_laser/beams:=360")


def test_absent_world_file(master, tmp_path):
    expect_error(master, tmp_path, "cannot open the world file", "_world:=%s/none.yaml" % tmp_path)


def test_malformed_world_names_the_entry(master, tmp_path):
    world = tmp_path / "bad.yaml"
    world.write_text("circles:\n  - {center: [1, 2], radius: -0.5}\n")
    expect_error(master, tmp_path, "entry 'circles[0]'", "_world:=%s" % world)


def test_start_pose_in_collision(master, tmp_path):
    expect_error(master, tmp_path, "collides with the world", "_world:=%s/empty_room.yaml" % WORLDS,
                 "_start_x:=3.0", "_start_y:=0.0")


def test_bad_parameters(master, tmp_path):
    world = "_world:=%s/empty_room.yaml" % WORLDS
    expect_error(master, tmp_path, "{node}/step must be a number > 0 (got -0.01)", world, "_step:=-0.01")
    expect_error(master, tmp_path, "{node}: laser: need 0 <= range_min < range_max", world, "_laser/range_min:=5.0")
    expect_error(master, tmp_path, "{node}/laser/beams must be an integer >= 1 (got 0)", world, "_laser/beams:=0")
    expect_error(master, tmp_path, "{node}/step must be a number", world, "_step:=fast")
    expect_error(master, tmp_path, "{node}/real_time_factor must be a number >= 0", world, "_real_time_factor:=-2.0")
