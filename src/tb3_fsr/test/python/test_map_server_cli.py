"""The map server refuses a bad map with one clear line naming the file and the field, and a non-zero
exit, before it ever contacts a master (none runs here); among them resolutions that /map's float32 cannot
carry."""
import os
import subprocess

import pytest

DATA = os.path.join(os.path.dirname(__file__), "..", "data")


def run_map_server(*args):
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:1")  # nothing listens there
    return subprocess.run(["rosrun", "tb3_fsr", "map_server", *args], capture_output=True, text=True,
                          timeout=20, env=env)


@pytest.mark.parametrize("name, content, field", [
    ("bad_resolution.yaml", None, "resolution"),
    ("missing_image.yaml", "image: nothing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.196\n", "image"),
    ("bad_thresh.yaml", "image: small_map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                        "occupied_thresh: 2\nfree_thresh: 0.196\n", "occupied_thresh"),
    # Positive doubles that /map's float32 resolution cannot carry (0 and infinity once rounded).
    ("tiny_resolution.yaml", "image: small_map.pgm\nresolution: 1e-300\norigin: [0, 0, 0]\nnegate: 0\n"
                             "occupied_thresh: 0.65\nfree_thresh: 0.196\n", "resolution"),
    ("huge_resolution.yaml", "image: small_map.pgm\nresolution: 1e300\norigin: [0, 0, 0]\nnegate: 0\n"
                             "occupied_thresh: 0.65\nfree_thresh: 0.196\n", "resolution"),
])
def test_bad_map_exits_with_named_field(tmp_path, name, content, field):
    if content is None:
        path = os.path.abspath(os.path.join(DATA, name))
    else:
        os.symlink(os.path.abspath(os.path.join(DATA, "small_map.pgm")), tmp_path / "small_map.pgm")
        path = str(tmp_path / name)
        with open(path, "w") as f:
            f.write(content)
    result = run_map_server(path)
    assert result.returncode == 1
    lines = [line for line in result.stderr.splitlines() if "FATAL" in line]
    assert len(lines) == 1, result.stderr
    assert path in lines[0] and "'%s'" % field in lines[0]


def test_usage_without_file():
    result = run_map_server()
    assert result.returncode == 2
    assert "usage" in result.stderr
