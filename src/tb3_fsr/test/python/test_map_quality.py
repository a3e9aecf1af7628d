"""The map quality measures on hand-made grids: perfect, shifted, partial and extra-cell maps."""
import numpy as np
import pytest

from tb3_fsr.map_file import GridMap
from tb3_fsr.map_quality import common_lattice, evaluate, truth_from_mask

RES = 0.1


def room_truth():
    """A 20 x 12 cell room (walls one cell thick) with a 2 x 2 block inside, origin (-1, -0.6)."""
    obstacle = np.zeros((12, 20), dtype=bool)
    obstacle[[0, -1], :] = True
    obstacle[:, [0, -1]] = True
    obstacle[5:7, 12:14] = True
    return truth_from_mask(obstacle, RES, (-1.0, -0.6))


def perfect_built(truth):
    """What an ideal mapper builds: the truth itself."""
    return GridMap(cells=truth.cells.copy(), resolution=RES, origin=truth.origin)


def test_perfect_map_scores_one():
    truth = room_truth()
    quality = evaluate(truth, perfect_built(truth), start_xy=(-0.5, 0.0))
    assert quality.precision == 1.0 and quality.recall == 1.0 and quality.known_free == 1.0
    assert quality.reachable_free == 18 * 10 - 4
    # Every wall cell borders the free room except the four corners; the block has 4 cells.
    assert quality.visible_surface == 2 * 18 + 2 * 10 + 4
    assert quality.false_free == 0
    assert quality.passes()


def test_one_cell_shift_is_tolerated_two_is_not():
    truth = room_truth()
    built = perfect_built(truth)
    one = GridMap(cells=built.cells, resolution=RES, origin=(-1.0 + RES, -0.6, 0.0))
    two = GridMap(cells=built.cells, resolution=RES, origin=(-1.0 + 2 * RES, -0.6, 0.0))
    q1, q2 = evaluate(truth, one, (-0.5, 0.0)), evaluate(truth, two, (-0.5, 0.0))
    assert q1.precision == 1.0 and q1.recall == 1.0
    assert q2.precision < 0.9 and q2.recall < 0.9
    assert q2.false_free > 0


def test_unseen_half_lowers_recall_and_known_free():
    truth = room_truth()
    built = perfect_built(truth)
    cells = built.cells.copy()
    cells[:, 10:] = -1
    quality = evaluate(truth, GridMap(cells=cells, resolution=RES, origin=built.origin), (-0.5, 0.0))
    assert quality.precision == 1.0
    assert quality.recall == pytest.approx(0.5, abs=0.1)
    assert quality.known_free == pytest.approx(0.5, abs=0.1)
    assert not quality.passes()


def test_phantom_obstacles_lower_precision():
    truth = room_truth()
    cells = perfect_built(truth).cells.copy()
    cells[3, 3:7] = 100  # in the open, two cells from any wall
    quality = evaluate(truth, GridMap(cells=cells, resolution=RES, origin=truth.origin), (-0.5, 0.0))
    assert quality.precision == pytest.approx(1.0 - 4.0 / quality.built_occupied)
    assert quality.recall == 1.0


def test_maps_must_share_the_lattice():
    truth = room_truth()
    off = GridMap(cells=truth.cells, resolution=RES, origin=(-1.03, -0.6, 0.0))
    with pytest.raises(ValueError, match="lattice"):
        common_lattice(truth, off)
    with pytest.raises(ValueError, match="resolutions"):
        common_lattice(truth, GridMap(cells=truth.cells, resolution=0.05, origin=truth.origin))
    with pytest.raises(ValueError, match="start"):
        evaluate(truth, perfect_built(truth), start_xy=(-0.95, 0.0))  # inside the left wall
