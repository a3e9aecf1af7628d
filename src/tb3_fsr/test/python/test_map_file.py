"""Saving in map_server format as map_saver does, and the round trip through the core's C++ loader."""
import numpy as np
import pytest
import yaml

from tb3_fsr.map_file import GridMap, MapFileError, load_map, map_pixels, save_map


def sample_map():
    rng = np.random.default_rng(4)
    cells = rng.choice(np.array([-1, 0, 100], dtype=np.int8), size=(7, 11))
    cells[0, 0] = 100  # bottom-left corner occupied, top-left free: shows the flip
    cells[-1, 0] = 0
    return GridMap(cells=cells, resolution=0.05, origin=(-1.25, 0.5, 0.0))


def test_pixels_follow_map_saver():
    # Grid row 0 is the bottom of the map, image row 0 its top; 0..25 free, 65..100 occupied, else unknown.
    cells = np.array([[0, 100, -1, 25], [100, 26, 64, 65]], dtype=np.int8)
    np.testing.assert_array_equal(map_pixels(cells), [[0, 205, 205, 0], [254, 0, 205, 254]])


def test_saved_files(tmp_path):
    grid_map = sample_map()
    yaml_path = save_map(grid_map, str(tmp_path / "sub" / "room"))
    assert yaml_path == str(tmp_path / "sub" / "room.yaml")
    meta = yaml.safe_load(open(yaml_path))
    assert meta == {"image": "room.pgm", "resolution": 0.05, "origin": [-1.25, 0.5, 0.0], "negate": 0,
                    "occupied_thresh": 0.65, "free_thresh": 0.196}
    data = (tmp_path / "sub" / "room.pgm").read_bytes()
    header = data.split(b"\n", 3)
    assert header[0] == b"P5" and header[1].startswith(b"#")
    rest = header[2] + b"\n" + header[3]
    assert rest.startswith(b"11 7\n255\n")
    pixels = np.frombuffer(rest[len(b"11 7\n255\n"):], dtype=np.uint8).reshape(7, 11)
    np.testing.assert_array_equal(pixels, map_pixels(grid_map.cells))
    assert pixels[-1, 0] == 0 and pixels[0, 0] == 254
    assert not list((tmp_path / "sub").glob("*.tmp"))


def test_round_trip_through_the_core_loader(tmp_path):
    grid_map = sample_map()
    loaded = load_map(save_map(grid_map, str(tmp_path / "room")))
    assert loaded.resolution == pytest.approx(0.05)
    assert loaded.origin == pytest.approx((-1.25, 0.5, 0.0))
    np.testing.assert_array_equal(loaded.cells, grid_map.cells)


def test_loader_errors_name_the_field(tmp_path):
    save_map(sample_map(), str(tmp_path / "room"))
    text = (tmp_path / "room.yaml").read_text().replace("resolution: 0.050000", "resolution: -1")
    (tmp_path / "bad.yaml").write_text(text)
    with pytest.raises(MapFileError, match="resolution"):
        load_map(str(tmp_path / "bad.yaml"))


def test_empty_map_is_refused(tmp_path):
    with pytest.raises(ValueError, match="empty"):
        save_map(GridMap(cells=np.zeros((0, 0), dtype=np.int8), resolution=0.05, origin=(0, 0, 0)),
                 str(tmp_path / "x"))
