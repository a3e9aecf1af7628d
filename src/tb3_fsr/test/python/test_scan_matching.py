"""The scan matcher on synthetic scans of a room: it recovers the pose from a perturbed guess, refuses what it
cannot match, keeps unobservable directions at the guess, and holds a noisy-odometry run together."""
import math

import numpy as np
import pytest

from synthetic_scans import SegmentWorld, box, loop_trajectory, room_world
from tb3_fsr import planar
from tb3_fsr.log_odds_grid import LogOddsGrid, beams_from_scan
from tb3_fsr.scan_matching import MatcherParams, ScanMatcher

BEAMS = 360
INCREMENT = 2.0 * math.pi / BEAMS
RANGE_MIN, RANGE_MAX = 0.12, 3.5
LOOP = [(-2.0, -1.5), (2.0, -1.5), (2.2, 1.5), (-2.0, 1.5), (-2.2, -1.5), (2.0, -1.5)]


def returns(ranges):
    return beams_from_scan((0.0, 0.0, 0.0), ranges, 0.0, INCREMENT, RANGE_MIN, RANGE_MAX).returns()


def integrate(grid, pose, ranges):
    grid.integrate(pose[0], pose[1], beams_from_scan(pose, ranges, 0.0, INCREMENT, RANGE_MIN, RANGE_MAX))


def surface_near(grid, pose):
    reach = RANGE_MAX + 0.5
    return grid.surface_points(pose[0] - reach, pose[1] - reach, pose[0] + reach, pose[1] + reach)


@pytest.fixture(scope="module")
def room_map():
    """The room mapped from exact poses along the loop, with 1 cm range noise."""
    world, rng = room_world(), np.random.default_rng(7)
    grid = LogOddsGrid(0.05)
    for pose in loop_trajectory(LOOP):
        integrate(grid, pose, world.scan(pose, noise=0.01, rng=rng))
    return world, grid


def test_recovers_the_pose_from_a_perturbed_guess(room_map):
    world, grid = room_map
    rng = np.random.default_rng(3)
    matcher = ScanMatcher()
    errors = []
    for pose in loop_trajectory(LOOP)[::9]:
        guess = (pose[0] + rng.uniform(-0.06, 0.06), pose[1] + rng.uniform(-0.06, 0.06),
                 pose[2] + rng.uniform(-0.05, 0.05))
        result = matcher.match(surface_near(grid, guess), returns(world.scan(pose, noise=0.01, rng=rng)), guess)
        assert result.accepted, result.reason
        errors.append((math.hypot(result.pose[0] - pose[0], result.pose[1] - pose[1]),
                       abs(planar.angle_diff(result.pose[2], pose[2]))))
    errors = np.array(errors)
    assert len(errors) > 40
    assert errors[:, 0].max() < 0.015 and errors[:, 1].max() < 0.005
    assert np.mean(errors[:, 0]) < 0.006


def test_refuses_without_map_or_returns(room_map):
    world, grid = room_map
    matcher = ScanMatcher()
    pose = (0.0, -1.5, 0.0)
    scan = returns(world.scan(pose))
    assert not matcher.match(np.zeros((0, 2)), scan, pose).accepted
    assert matcher.match(surface_near(grid, pose), scan[:10], pose).reason == "too few returns"
    # A scan of another place does not match: the guess comes back unchanged.
    elsewhere = returns(SegmentWorld(box(-0.7, -0.9, 0.9, 0.4)).scan((0.0, 0.0, 0.3)))
    result = matcher.match(surface_near(grid, pose), elsewhere, pose)
    assert not result.accepted and result.pose == pose


def test_corridor_direction_stays_at_the_guess():
    # Two long parallel walls: along the corridor the scan says nothing, the prior keeps the guess.
    world = SegmentWorld([(-20.0, -0.6, 20.0, -0.6), (-20.0, 0.6, 20.0, 0.6)])
    grid = LogOddsGrid(0.05)
    for x in np.arange(-1.0, 1.01, 0.1):
        integrate(grid, (x, 0.0, 0.0), world.scan((x, 0.0, 0.0)))
    guess = (0.08, 0.05, 0.02)
    result = ScanMatcher().match(surface_near(grid, guess), returns(world.scan((0.0, 0.0, 0.0))), guess)
    assert result.accepted
    assert result.pose[0] == pytest.approx(0.08, abs=0.01)  # unobservable: the guess
    assert result.pose[1] == pytest.approx(0.0, abs=0.01)   # across the corridor: corrected
    assert result.pose[2] == pytest.approx(0.0, abs=0.003)


def test_noisy_odometry_run_stays_together():
    """Mapping the loop from odometry with 5 % scale errors and heading noise: matching each scan against the
    map built so far keeps the pose within a few centimetres; dead reckoning drifts far more."""
    world = room_world()
    poses = loop_trajectory(LOOP)

    def run(match, seed):
        rng = np.random.default_rng(seed)
        grid, matcher = LogOddsGrid(0.05), ScanMatcher()
        estimate, previous, worst = poses[0], poses[0], 0.0
        for pose in poses:
            step = planar.relative(previous, pose)
            previous = pose
            step = (step[0] * (1 + rng.normal(0, 0.05)), step[1], step[2] * (1 + rng.normal(0, 0.05)) +
                    rng.normal(0, 0.01))
            estimate = planar.compose(estimate, step)
            ranges = world.scan(pose, noise=0.01, rng=rng)
            if match and grid.log_odds.size:
                estimate = matcher.match(surface_near(grid, estimate), returns(ranges), estimate).pose
            integrate(grid, estimate, ranges)
            worst = max(worst, math.hypot(estimate[0] - pose[0], estimate[1] - pose[1]))
        return worst

    assert run(True, seed=1) < 0.05
    assert run(False, seed=1) > 0.2


@pytest.mark.parametrize("field, value", [("sigma", 0.0), ("max_iterations", 0), ("prior_xy", -1.0)])
def test_bad_parameters_are_refused(field, value):
    with pytest.raises(ValueError, match=field):
        ScanMatcher(MatcherParams(**{field: value}))
