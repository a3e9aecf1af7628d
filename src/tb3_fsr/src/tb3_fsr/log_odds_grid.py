"""A log-odds occupancy grid updated along laser beams, vectorised with numpy.

Conventions follow nav_msgs/OccupancyGrid and the core's OccupancyGrid: row-major, row 0 at the bottom, the
origin is the lower-left corner of cell (0, 0). The grid's cells lie on a fixed lattice anchored at the world
origin (cell edges at multiples of the resolution), so growing the grid never shifts a cell and two maps of the
same resolution compare cell for cell.
"""
import math
from dataclasses import dataclass

import numpy as np

FREE = 0
OCCUPIED = 100
UNKNOWN = -1


class GridLimitError(ValueError):
    """Growing the grid as asked would exceed its maximum extent or cell count; the grid is unchanged."""


def logit(p):
    return math.log(p / (1.0 - p))


@dataclass
class LogOddsParams:
    """Inverse sensor model and classification, as probabilities (see config/mapper.yaml)."""
    p_hit: float = 0.7           # the cell at a return
    p_miss: float = 0.4          # a cell a beam passes through
    p_min: float = 0.12          # clamping keeps the map able to change its mind
    p_max: float = 0.97
    occupied_thresh: float = 0.65   # classified occupied above, free below free_thresh, unknown between
    free_thresh: float = 0.196

    def validate(self):
        for name in ("p_hit", "p_miss", "p_min", "p_max", "occupied_thresh", "free_thresh"):
            value = getattr(self, name)
            if not 0.0 < value < 1.0:
                raise ValueError("log-odds parameter %s must lie in (0, 1), got %r" % (name, value))
        if not self.p_miss < 0.5 < self.p_hit:
            raise ValueError("need p_miss < 0.5 < p_hit, got p_miss %r, p_hit %r" % (self.p_miss, self.p_hit))
        if not self.p_min < self.free_thresh < self.occupied_thresh < self.p_max:
            raise ValueError("need p_min < free_thresh < occupied_thresh < p_max")


@dataclass
class ScanBeams:
    """The usable beams of one scan: end points and whether each ends at a return."""
    end_x: np.ndarray
    end_y: np.ndarray
    hit: np.ndarray  # bool: True at a return, False for a beam cleared to the maximum range

    def returns(self):
        """End points of the beams that returned, shape (N, 2)."""
        return np.stack([self.end_x[self.hit], self.end_y[self.hit]], axis=1)

    def moved(self, pose):
        """The beams seen from pose (x, y, yaw) instead of from the frame they are given in."""
        c, s = math.cos(pose[2]), math.sin(pose[2])
        return ScanBeams(end_x=pose[0] + c * self.end_x - s * self.end_y,
                         end_y=pose[1] + s * self.end_x + c * self.end_y, hit=self.hit)


def beams_from_scan(sensor_pose, ranges, angle_min, angle_increment, range_min, range_max, max_range=math.inf):
    """Turns LaserScan ranges into world end points from the sensor pose (x, y, yaw).

    A finite range in [range_min, range_max] is a return; +inf (no return, REP 117) clears the beam up to
    range_max; 0, NaN, -inf and finite ranges outside the limits (what a real LDS-01 sends for bad readings)
    are ignored. max_range (the sensor model's own range) caps range_max: a scan cannot claim to see
    farther than the sensor does."""
    range_max = min(range_max, max_range)
    r = np.asarray(ranges, dtype=np.float64)
    angles = angle_min + angle_increment * np.arange(r.size)
    hit = np.isfinite(r) & (r > 0.0) & (r >= range_min) & (r <= range_max)
    clear = np.isposinf(r)
    use = hit | clear
    length = np.where(hit, r, range_max)[use]
    heading = sensor_pose[2] + angles[use]
    return ScanBeams(end_x=sensor_pose[0] + length * np.cos(heading),
                     end_y=sensor_pose[1] + length * np.sin(heading),
                     hit=hit[use])


class LogOddsGrid:
    """Log-odds per cell (0 = unknown), grown on demand to contain every beam. Each cell also keeps the sum
    of the positions of the returns that fell in it, which puts the surface within the cell for the scan
    matcher (a wall along a cell edge is otherwise half a cell off)."""

    def __init__(self, resolution, params=None, grow_margin=2.0, max_extent=math.inf, max_cells=None):
        """max_extent (m) bounds the grid's width and height, max_cells its cell count (None: no bound)."""
        if not resolution > 0.0:
            raise ValueError("resolution must be positive, got %r" % resolution)
        if not max_extent > 0.0 or (max_cells is not None and not max_cells > 0):
            raise ValueError("max_extent and max_cells must be positive, got %r and %r" % (max_extent, max_cells))
        self.resolution = float(resolution)
        self.max_extent = float(max_extent)
        self.max_cells = max_cells
        self.params = params or LogOddsParams()
        self.params.validate()
        self.grow_margin = float(grow_margin)
        self._l_hit = logit(self.params.p_hit)
        self._l_miss = logit(self.params.p_miss)
        self._l_min = logit(self.params.p_min)
        self._l_max = logit(self.params.p_max)
        self.l_occupied = logit(self.params.occupied_thresh)
        self.l_free = logit(self.params.free_thresh)
        self.offset = np.zeros(2, dtype=np.int64)  # lattice index (column, row) of cell (0, 0)
        self.log_odds = np.zeros((0, 0), dtype=np.float32)
        self.hit_count = np.zeros((0, 0), dtype=np.float64)
        self.hit_sum_x = np.zeros((0, 0), dtype=np.float64)  # relative to the cell's lower-left corner
        self.hit_sum_y = np.zeros((0, 0), dtype=np.float64)

    @property
    def width(self):
        return self.log_odds.shape[1]

    @property
    def height(self):
        return self.log_odds.shape[0]

    @property
    def origin(self):
        """(x, y) of the lower-left corner of cell (0, 0)."""
        return float(self.offset[0] * self.resolution), float(self.offset[1] * self.resolution)

    def lattice_index(self, x, y):
        """Lattice cell (column, row) of world points, independent of the grid's extent."""
        return (np.floor(np.asarray(x) / self.resolution).astype(np.int64),
                np.floor(np.asarray(y) / self.resolution).astype(np.int64))

    def world_to_cell(self, x, y):
        cx, cy = self.lattice_index(x, y)
        return cx - self.offset[0], cy - self.offset[1]

    def ensure_contains(self, xmin, ymin, xmax, ymax):
        """Grows the grid (unknown cells) so that the box lies inside it, with grow_margin to spare (less near
        max_extent). Raises GridLimitError, and changes nothing, when the grid cannot hold the box within
        max_extent (m, width and height) and max_cells."""
        box = (xmin, ymin, xmax, ymax)
        if not all(math.isfinite(v) for v in box):
            raise GridLimitError("the scan's box %s is not finite" % (box,))
        if self.log_odds.size:
            x0, y0 = self.origin
            box = (min(xmin, x0), min(ymin, y0), max(xmax, x0 + self.width * self.resolution),
                   max(ymax, y0 + self.height * self.resolution))
        # In metres first: lattice indices of far-away points would overflow int64.
        if max(box[2] - box[0], box[3] - box[1]) > self.max_extent:
            raise GridLimitError("the map would grow to %.1f m x %.1f m, beyond max_extent %.1f m" % (
                box[2] - box[0], box[3] - box[1], self.max_extent))
        lo = np.array(self.lattice_index(xmin, ymin))
        hi = np.array(self.lattice_index(xmax, ymax))
        if self.log_odds.size and np.all(lo >= self.offset) and np.all(hi < self.offset + [self.width, self.height]):
            return False

        def bounds_with(m):
            if self.log_odds.size:
                return np.minimum(self.offset, lo - m), np.maximum(self.offset + [self.width, self.height], hi + 1 + m)
            return lo - m, hi + 1 + m

        max_side = math.floor(self.max_extent / self.resolution + 1e-9) if math.isfinite(self.max_extent) else math.inf
        new_lo, new_hi = bounds_with(int(math.ceil(self.grow_margin / self.resolution)))
        # Near the limit an axis grows only as far as the box needs.
        tight_lo, tight_hi = bounds_with(0)
        too_wide = new_hi - new_lo > max_side
        new_lo, new_hi = np.where(too_wide, tight_lo, new_lo), np.where(too_wide, tight_hi, new_hi)
        shape = (int(new_hi[1] - new_lo[1]), int(new_hi[0] - new_lo[0]))
        if max(shape) > max_side:
            raise GridLimitError("the map would grow to %d x %d cells, beyond max_extent %.1f m (%d cells)" % (
                shape[1], shape[0], self.max_extent, max_side))
        if self.max_cells is not None and shape[0] * shape[1] > self.max_cells:
            raise GridLimitError("the map would grow to %d x %d cells, beyond max_map_cells %d" % (
                shape[1], shape[0], self.max_cells))
        dx, dy = self.offset - new_lo
        for name in ("log_odds", "hit_count", "hit_sum_x", "hit_sum_y"):
            layer = getattr(self, name)
            grown = np.zeros(shape, dtype=layer.dtype)
            if layer.size:
                grown[dy:dy + layer.shape[0], dx:dx + layer.shape[1]] = layer
            setattr(self, name, grown)
        self.offset = new_lo
        return True

    def integrate(self, sensor_x, sensor_y, beams):
        """Updates the cells of one scan: each cell a beam passes through once as a miss, each return cell
        once as a hit (a return wins over a miss of another beam in the same scan)."""
        if beams.end_x.size == 0:
            return
        self.ensure_contains(min(sensor_x, beams.end_x.min()), min(sensor_y, beams.end_y.min()),
                             max(sensor_x, beams.end_x.max()), max(sensor_y, beams.end_y.max()))
        sx, sy = self.world_to_cell(sensor_x, sensor_y)
        ex, ey = self.world_to_cell(beams.end_x, beams.end_y)
        free_x, free_y = ray_cells(sx, sy, ex, ey)
        # A cleared beam (no return) also frees its end cell.
        free_x = np.concatenate([free_x, ex[~beams.hit]])
        free_y = np.concatenate([free_y, ey[~beams.hit]])
        # Work on the scan's bounding window: per-cell flags there instead of sorting indices.
        c0, r0 = min(sx, ex.min()), min(sy, ey.min())
        shape = (max(sy, ey.max()) + 1 - r0, max(sx, ex.max()) + 1 - c0)
        window = np.s_[r0:r0 + shape[0], c0:c0 + shape[1]]
        size = shape[0] * shape[1]
        hx, hy = ex[beams.hit], ey[beams.hit]
        local_hit = (hy - r0) * shape[1] + (hx - c0)
        hits = np.bincount(local_hit, minlength=size).reshape(shape)
        hit = hits > 0
        free = np.zeros(size, dtype=bool)
        free[(free_y - r0) * shape[1] + (free_x - c0)] = True
        free = free.reshape(shape) & ~hit
        view = self.log_odds[window]
        view[free] = np.maximum(view[free] + self._l_miss, self._l_min)
        view[hit] = np.minimum(view[hit] + self._l_hit, self._l_max)
        # Positions relative to the cell corner keep the sums small and exact in float64.
        corner_x = (hx + self.offset[0]) * self.resolution
        corner_y = (hy + self.offset[1]) * self.resolution
        self.hit_count[window] += hits
        self.hit_sum_x[window] += np.bincount(local_hit, beams.end_x[beams.hit] - corner_x, minlength=size).reshape(shape)
        self.hit_sum_y[window] += np.bincount(local_hit, beams.end_y[beams.hit] - corner_y, minlength=size).reshape(shape)

    def surface_points(self, xmin, ymin, xmax, ymax):
        """Mean return position (world) of each occupied cell within the box, shape (M, 2)."""
        c0, r0 = np.maximum(self.world_to_cell(xmin, ymin), 0)
        c1, r1 = self.world_to_cell(xmax, ymax)
        c1, r1 = min(c1 + 1, self.width), min(r1 + 1, self.height)
        if c1 <= c0 or r1 <= r0:
            return np.zeros((0, 2))
        window = np.s_[r0:r1, c0:c1]
        rows, cols = np.nonzero((self.log_odds[window] > self.l_occupied) & (self.hit_count[window] > 0))
        rows += r0
        cols += c0
        count = self.hit_count[rows, cols]
        x = (cols + self.offset[0]) * self.resolution + self.hit_sum_x[rows, cols] / count
        y = (rows + self.offset[1]) * self.resolution + self.hit_sum_y[rows, cols] / count
        return np.stack([x, y], axis=1)

    def occupied_mask(self):
        return self.log_odds > self.l_occupied

    def observed_free_mask(self):
        """Cells seen free more often than occupied: the free side of the surface for scan matching, which
        cannot wait for the several passes that classify a cell free."""
        return self.log_odds < 0.0

    def classify(self):
        """int8 cells with OccupancyGrid values: 100 occupied, 0 free, -1 unknown."""
        cells = np.full(self.log_odds.shape, UNKNOWN, dtype=np.int8)
        cells[self.log_odds > self.l_occupied] = OCCUPIED
        cells[self.log_odds < self.l_free] = FREE
        return cells


def ray_cells(sx, sy, ex, ey):
    """Cells from the sensor cell (sx, sy) towards each end cell, end cells excluded: a DDA line that steps
    one cell at a time along the major axis (n = Chebyshev distance steps, rounding half up on the minor
    axis). Returns flat arrays of columns and rows."""
    dx = ex - sx
    dy = ey - sy
    n = np.maximum(np.abs(dx), np.abs(dy))
    steps = int(n.max()) if n.size else 0
    if steps == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    k = np.arange(steps, dtype=np.int64)[None, :]
    valid = k < n[:, None]
    # floor(k * d / n + 1/2) in exact integer arithmetic.
    two_n = 2 * np.maximum(n, 1)[:, None]
    cx = sx + (2 * k * dx[:, None] + two_n // 2) // two_n
    cy = sy + (2 * k * dy[:, None] + two_n // 2) // two_n
    return cx[valid], cy[valid]
