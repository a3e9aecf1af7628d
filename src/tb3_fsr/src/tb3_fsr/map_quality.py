"""How well a built map matches the world: precision, recall and known free space on a common lattice.

The truth is the world rasterised at the built map's resolution (cells 100 inside obstacles, 0 free). On the
union of both extents:
- surface: truth obstacle cells with a free 4-neighbour;
- reachable free: truth free cells 4-connected to the robot's start cell;
- visible surface: surface cells 4-adjacent to reachable free space (the ones the laser can see);
- precision: built occupied cells within one cell (8-neighbourhood) of a surface cell, over built occupied;
- recall: visible surface cells within one cell of a built occupied cell, over visible surface;
- known free: reachable free cells the built map marks free, over reachable free.
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from tb3_fsr.map_file import GridMap

FOUR = ndimage.generate_binary_structure(2, 1)
EIGHT = ndimage.generate_binary_structure(2, 2)


@dataclass
class MapQuality:
    precision: float
    recall: float
    known_free: float
    built_occupied: int
    visible_surface: int
    reachable_free: int
    false_free: int  # built free cells inside truth obstacles

    def passes(self, min_precision=0.9, min_recall=0.9, min_known_free=0.95):
        return self.precision >= min_precision and self.recall >= min_recall and self.known_free >= min_known_free

    def summary(self):
        return ("precision %.3f (%d occupied cells), recall %.3f (%d visible surface cells), known free %.3f "
                "(%d reachable free cells), %d free cells inside obstacles" % (
                    self.precision, self.built_occupied, self.recall, self.visible_surface, self.known_free,
                    self.reachable_free, self.false_free))


def _lattice_offset(grid_map):
    offset = np.array(grid_map.origin[:2]) / grid_map.resolution
    rounded = np.round(offset)
    if np.any(np.abs(offset - rounded) > 1e-3) or abs(grid_map.origin[2]) > 1e-9:
        raise ValueError("map origin %s is not on the %.3f m lattice (or is rotated)" % (
            grid_map.origin, grid_map.resolution))
    return rounded.astype(np.int64)


def common_lattice(truth, built, fill_truth=0, fill_built=-1):
    """Both maps' cells on the union of their extents (they must share resolution and lattice). Returns
    (truth cells, built cells, offset of the union's cell (0, 0) on the lattice)."""
    if not math.isclose(truth.resolution, built.resolution, rel_tol=1e-6):
        raise ValueError("resolutions differ: truth %.4f, built %.4f" % (truth.resolution, built.resolution))
    ot, ob = _lattice_offset(truth), _lattice_offset(built)
    lo = np.minimum(ot, ob)
    hi = np.maximum(ot + [truth.width, truth.height], ob + [built.width, built.height])
    shape = (hi[1] - lo[1], hi[0] - lo[0])

    def embed(grid_map, offset, fill):
        out = np.full(shape, fill, dtype=np.int8)
        dx, dy = offset - lo
        out[dy:dy + grid_map.height, dx:dx + grid_map.width] = grid_map.cells
        return out

    return embed(truth, ot, fill_truth), embed(built, ob, fill_built), lo


@dataclass
class Comparison:
    """Both maps on the common lattice, the truth's cell classes and the built map's misses."""
    truth: np.ndarray          # int8 cells
    built: np.ndarray          # int8 cells
    surface: np.ndarray        # bool masks
    reachable: np.ndarray
    visible: np.ndarray
    missed: np.ndarray         # visible surface with no built occupied cell within one cell
    stray: np.ndarray          # built occupied cells farther than one cell from any surface
    quality: MapQuality


def compare(truth, built, start_xy):
    """Scores `built` against `truth` (both GridMap); start_xy is the robot's start in the world."""
    truth_cells, built_cells, lo = common_lattice(truth, built)
    obstacle = truth_cells == 100
    free = ~obstacle
    surface = obstacle & ndimage.binary_dilation(free, FOUR)

    start = (np.floor(np.array(start_xy) / truth.resolution).astype(np.int64) - lo)[::-1]  # (row, col)
    if not (0 <= start[0] < free.shape[0] and 0 <= start[1] < free.shape[1]) or not free[tuple(start)]:
        raise ValueError("start %s is not in free space of the world" % (tuple(start_xy),))
    labels, _ = ndimage.label(free, FOUR)
    reachable = labels == labels[tuple(start)]
    if reachable[[0, -1], :].any() or reachable[:, [0, -1]].any():
        raise ValueError("the free space around the start reaches the edge of the truth grid: the world is not "
                         "closed or the grid does not cover it")
    visible = surface & ndimage.binary_dilation(reachable, FOUR)

    built_occ = built_cells == 100
    built_free = built_cells == 0
    missed = visible & ~ndimage.binary_dilation(built_occ, EIGHT)
    stray = built_occ & ~ndimage.binary_dilation(surface, EIGHT)

    n_occ = int(built_occ.sum())
    n_visible = int(visible.sum())
    n_reachable = int(reachable.sum())
    quality = MapQuality(
        precision=float(n_occ - stray.sum()) / n_occ if n_occ else 0.0,
        recall=float(n_visible - missed.sum()) / n_visible if n_visible else 0.0,
        known_free=float((reachable & built_free).sum()) / n_reachable if n_reachable else 0.0,
        built_occupied=n_occ, visible_surface=n_visible, reachable_free=n_reachable,
        false_free=int((obstacle & built_free).sum()))
    return Comparison(truth=truth_cells, built=built_cells, surface=surface, reachable=reachable, visible=visible,
                      missed=missed, stray=stray, quality=quality)


def evaluate(truth, built, start_xy):
    return compare(truth, built, start_xy).quality


def truth_from_mask(obstacle, resolution, origin_xy):
    """A truth GridMap from a boolean obstacle mask (rows from the bottom)."""
    return GridMap(cells=np.where(obstacle, 100, 0).astype(np.int8), resolution=resolution,
                   origin=(origin_xy[0], origin_xy[1], 0.0))
