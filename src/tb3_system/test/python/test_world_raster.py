"""tb3_sim2d's rasterize_world through tb3_system.world_raster: the empty room's cells, the start pose, errors."""
import os

import numpy as np
import pytest
import rospkg

from tb3_fsr.map_file import MapFileError
from tb3_system.world_raster import rasterize_world, world_start

WORLDS = os.path.join(rospkg.RosPack().get_path("tb3_sim2d"), "worlds")


def test_empty_room_cells():
    # Inner faces at +-3 m, walls 0.1 m thick: a cell is obstacle when its centre comes within 0.025 m of a
    # wall. Cell i's centre is at -3.5 + (i + 0.5) * 0.05; cells whose centre lies exactly 0.025 m from a
    # face are left out (a tie).
    grid = rasterize_world(os.path.join(WORLDS, "empty_room.yaml"), 0.05, (-3.5, -3.5), 140, 140)
    assert grid.cells.shape == (140, 140) and grid.resolution == pytest.approx(0.05)
    assert grid.origin == pytest.approx((-3.5, -3.5, 0.0))
    room = np.s_[11:129]                    # centres -2.925 .. 2.925
    assert np.all(grid.cells[room, room] == 0)
    for wall in (8, 131):                   # centres -3.075 and 3.075: inside the walls
        assert np.all(grid.cells[room, wall] == 100)
        assert np.all(grid.cells[wall, room] == 100)
    for outside in (0, 5, 133, 139):        # beyond the walls' outer faces
        assert np.all(grid.cells[room, outside] == 0)
        assert np.all(grid.cells[outside, room] == 0)


def test_start_pose():
    assert world_start(os.path.join(WORLDS, "narrow_corridor.yaml")) == pytest.approx((-3.0, 0.0, 0.0))


def test_errors_are_reported(tmp_path):
    with pytest.raises(MapFileError, match="cannot open"):
        world_start(str(tmp_path / "none.yaml"))
    with pytest.raises(MapFileError, match="RESOLUTION"):
        rasterize_world(os.path.join(WORLDS, "empty_room.yaml"), -1.0, (0.0, 0.0), 10, 10)
