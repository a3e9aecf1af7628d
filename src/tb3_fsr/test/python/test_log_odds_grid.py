"""The log-odds grid: a hand-made scan updates exactly the expected cells; bad readings are ignored; the grid
grows without moving cells, and never beyond its maximum extent or cell count; a scan cannot claim a longer
range than the sensor model's."""
import math

import numpy as np
import pytest

from tb3_fsr.log_odds_grid import (FREE, OCCUPIED, UNKNOWN, GridLimitError, LogOddsGrid, LogOddsParams,
                                   beams_from_scan, logit, ray_cells)

# One miss already classifies a cell free, one hit occupied: the classes show single updates.
PARAMS = LogOddsParams(p_hit=0.7, p_miss=0.1, p_min=0.05, p_max=0.97)
SENSOR = (0.05, 0.05, 0.0)  # centre of lattice cell (0, 0) at 0.1 m
RANGE_MIN, RANGE_MAX = 0.12, 0.5

# Eight beams 45 degrees apart: a return, too long, no return, too short, NaN, -inf, zero, a diagonal return.
RANGES = [0.4, 0.6, math.inf, 0.05, math.nan, -math.inf, 0.0, 0.3 * math.sqrt(2.0)]
EXPECTED_FREE = {(0, 0), (1, 0), (2, 0), (3, 0),             # towards the return at +x
                 (0, 1), (0, 2), (0, 3), (0, 4), (0, 5),     # +inf at +y: cleared up to range_max, end included
                 (1, -1), (2, -2)}                           # towards the diagonal return
EXPECTED_HIT = {(4, 0), (3, -3)}


def integrate(grid, ranges, pose=SENSOR, increment=math.pi / 4):
    beams = beams_from_scan(pose, ranges, 0.0, increment, RANGE_MIN, RANGE_MAX)
    grid.integrate(pose[0], pose[1], beams)


def lattice_cells(grid, mask):
    rows, cols = np.nonzero(mask)
    return {(int(c + grid.offset[0]), int(r + grid.offset[1])) for r, c in zip(rows, cols)}


def test_hand_made_scan_updates_exactly_the_expected_cells():
    grid = LogOddsGrid(0.1, PARAMS, grow_margin=0.3)
    integrate(grid, RANGES)
    assert lattice_cells(grid, grid.log_odds != 0.0) == EXPECTED_FREE | EXPECTED_HIT
    assert lattice_cells(grid, np.isclose(grid.log_odds, logit(0.1))) == EXPECTED_FREE
    assert lattice_cells(grid, np.isclose(grid.log_odds, logit(0.7))) == EXPECTED_HIT
    cells = grid.classify()
    assert lattice_cells(grid, cells == FREE) == EXPECTED_FREE
    assert lattice_cells(grid, cells == OCCUPIED) == EXPECTED_HIT
    assert np.count_nonzero(cells == UNKNOWN) == cells.size - len(EXPECTED_FREE) - len(EXPECTED_HIT)


def test_each_cell_updates_once_per_scan_and_a_return_wins():
    grid = LogOddsGrid(0.1, PARAMS)
    # Two beams along +x: one returns in cell 2, the other passes through cell 2 to return in cell 4.
    integrate(grid, [0.25, 0.4], increment=1e-4)
    row = grid.log_odds[grid.world_to_cell(0.05, 0.05)[1]]
    col = grid.world_to_cell(0.05, 0.05)[0]
    np.testing.assert_allclose(row[col:col + 5], [logit(0.1), logit(0.1), logit(0.7), logit(0.1), logit(0.7)],
                               rtol=1e-6)


def test_log_odds_are_clamped():
    grid = LogOddsGrid(0.1, PARAMS)
    for _ in range(20):
        integrate(grid, RANGES)
    assert grid.log_odds.max() == pytest.approx(logit(0.97), rel=1e-6)
    assert grid.log_odds.min() == pytest.approx(logit(0.05), rel=1e-6)


def test_dda_line_cells():
    x, y = ray_cells(np.int64(0), np.int64(0), np.array([3, -2, 0]), np.array([1, -5, 0]))
    assert list(zip(x.tolist(), y.tolist())) == [(0, 0), (1, 0), (2, 1),  # gentle slope, rounded half up
                                                 (0, 0), (0, -1), (-1, -2), (-1, -3), (-2, -4)]  # steep


def test_growth_keeps_every_cell_in_place():
    grid = LogOddsGrid(0.1, PARAMS, grow_margin=0.5)
    integrate(grid, RANGES)
    before = grid.classify()
    before_cells = {k: lattice_cells(grid, before == k) for k in (FREE, OCCUPIED)}
    width, height = grid.width, grid.height
    integrate(grid, [0.4] + [math.nan] * 7, pose=(-10.05, 7.95, 0.0))
    assert grid.width > width and grid.height > height
    after = grid.classify()
    assert lattice_cells(grid, after == OCCUPIED) == before_cells[OCCUPIED] | {(-97, 79)}
    assert before_cells[FREE] <= lattice_cells(grid, after == FREE)
    # The origin stays on the lattice, so cells of any two grids line up.
    assert grid.origin[0] / 0.1 == pytest.approx(round(grid.origin[0] / 0.1))
    assert grid.world_to_cell(0.45, 0.05)[0] + grid.offset[0] == 4


def test_surface_points_are_the_mean_returns_of_occupied_cells():
    grid = LogOddsGrid(0.1, PARAMS)
    integrate(grid, [0.41, 0.43], increment=1e-6)  # both end in cell (4, 0)
    points = grid.surface_points(-1, -1, 1, 1)
    assert points.shape == (1, 2)
    np.testing.assert_allclose(points[0], [0.05 + 0.42, 0.05], atol=1e-6)
    assert grid.surface_points(5, 5, 6, 6).shape == (0, 2)


def test_scan_without_usable_beams_changes_nothing():
    grid = LogOddsGrid(0.1, PARAMS)
    integrate(grid, [math.nan, 0.0, -math.inf, 0.6])
    assert grid.log_odds.size == 0


@pytest.mark.parametrize("field, value", [("p_hit", 0.4), ("p_miss", 0.6), ("p_min", 0.0), ("p_max", 1.0),
                                          ("free_thresh", 0.7)])
def test_bad_parameters_are_refused(field, value):
    params = LogOddsParams(**{field: value})
    with pytest.raises(ValueError):
        LogOddsGrid(0.05, params)


def test_bad_resolution_is_refused():
    with pytest.raises(ValueError, match="resolution"):
        LogOddsGrid(0.0)


def test_beams_in_the_sensor_frame_moved_to_the_pose_match_beams_at_the_pose():
    pose = (1.3, -0.7, 2.1)
    local = beams_from_scan((0.0, 0.0, 0.0), RANGES, 0.0, math.pi / 4, RANGE_MIN, RANGE_MAX)
    direct = beams_from_scan(pose, RANGES, 0.0, math.pi / 4, RANGE_MIN, RANGE_MAX)
    moved = local.moved(pose)
    np.testing.assert_allclose(moved.end_x, direct.end_x, atol=1e-12)
    np.testing.assert_allclose(moved.end_y, direct.end_y, atol=1e-12)
    np.testing.assert_array_equal(moved.hit, direct.hit)
    np.testing.assert_allclose(local.returns(), [[0.4, 0.0], [0.3, -0.3]], atol=1e-12)


def test_range_max_is_capped_by_the_sensor_models_range():
    # A scan claiming range_max 60 m: no-return beams clear only to the model's 3.5 m, a 10 m return is dropped.
    beams = beams_from_scan((0.0, 0.0, 0.0), [math.inf, 10.0, 2.0], 0.0, math.pi / 2, 0.12, 60.0, max_range=3.5)
    np.testing.assert_allclose(np.hypot(beams.end_x, beams.end_y), [3.5, 2.0], atol=1e-12)
    np.testing.assert_array_equal(beams.hit, [False, True])


def test_growth_beyond_the_maximum_extent_is_refused_and_changes_nothing():
    grid = LogOddsGrid(0.1, PARAMS, grow_margin=2.0, max_extent=10.0)
    integrate(grid, RANGES)
    assert grid.width * grid.resolution <= 10.0 + 1e-9 and grid.height * grid.resolution <= 10.0 + 1e-9
    before = (grid.offset.copy(), grid.log_odds.copy())
    for far in ((12.0, 0.05), (1e300, 0.0), (-1e4, 1e4)):
        with pytest.raises(GridLimitError, match="max_extent 10.0 m"):
            integrate(grid, RANGES, pose=(far[0], far[1], 0.0))
        np.testing.assert_array_equal(grid.offset, before[0])
        np.testing.assert_array_equal(grid.log_odds, before[1])
    # Close to the limit the grid still grows, without its margin, as far as the scan needs.
    integrate(grid, RANGES, pose=(7.05, 0.05, 0.0))
    assert (74, 0) in lattice_cells(grid, grid.classify() == OCCUPIED)
    assert 9.0 < grid.width * grid.resolution <= 10.0 + 1e-9


def test_growth_beyond_the_cell_cap_is_refused():
    grid = LogOddsGrid(0.1, PARAMS, grow_margin=0.0, max_cells=50)
    integrate(grid, RANGES)  # 8 x 9 cells
    with pytest.raises(GridLimitError, match="max_map_cells 50"):
        integrate(grid, RANGES, pose=(2.05, 0.05, 0.0))

