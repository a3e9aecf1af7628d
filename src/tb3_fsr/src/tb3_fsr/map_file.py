"""Maps in map_server format: saved as map_saver does, loaded through the core's C++ loader.

Saving: a binary PGM (254 free, 0 occupied, 205 unknown, image row 0 at the top of the map, i.e. the grid's
rows flipped) and a YAML with image, resolution, origin, negate 0, occupied_thresh 0.65, free_thresh 0.196.
Loading goes through tb3_fsr.core.load_map (the core's loadMap), so Python and C++ read maps by the same rules.
"""
import os
from dataclasses import dataclass

import numpy as np

from tb3_fsr import core

# map_saver's classification of OccupancyGrid values and its pixel values.
SAVER_FREE_MAX = 25       # 0..25 -> free
SAVER_OCCUPIED_MIN = 65   # 65..100 -> occupied, the rest (and -1) unknown
PIXEL_FREE = 254
PIXEL_OCCUPIED = 0
PIXEL_UNKNOWN = 205


@dataclass
class GridMap:
    """Cells as OccupancyGrid values (int8, shape (height, width), row 0 at the bottom)."""
    cells: np.ndarray
    resolution: float
    origin: tuple  # (x, y, yaw) of the lower-left corner

    @property
    def width(self):
        return self.cells.shape[1]

    @property
    def height(self):
        return self.cells.shape[0]


def map_pixels(cells):
    """map_saver's pixels for OccupancyGrid values, rows flipped so the image's top row is the map's top."""
    cells = np.asarray(cells)
    pixels = np.full(cells.shape, PIXEL_UNKNOWN, dtype=np.uint8)
    pixels[(cells >= 0) & (cells <= SAVER_FREE_MAX)] = PIXEL_FREE
    pixels[cells >= SAVER_OCCUPIED_MIN] = PIXEL_OCCUPIED
    return np.flipud(pixels)


def save_map(grid_map, base_path):
    """Writes base_path.pgm and base_path.yaml (replacing them atomically); returns the YAML path."""
    if grid_map.cells.size == 0:
        raise ValueError("cannot save an empty map to %s" % base_path)
    folder = os.path.dirname(os.path.abspath(base_path))
    os.makedirs(folder, exist_ok=True)
    pgm_path = base_path + ".pgm"
    yaml_path = base_path + ".yaml"
    pixels = map_pixels(grid_map.cells)
    header = "P5\n# CREATOR: tb3_fsr mapper %.3f m/pix\n%d %d\n255\n" % (
        grid_map.resolution, grid_map.width, grid_map.height)
    x, y, yaw = grid_map.origin
    yaml_text = ("image: %s\nresolution: %f\norigin: [%f, %f, %f]\nnegate: 0\noccupied_thresh: 0.65\n"
                 "free_thresh: 0.196\n\n" % (os.path.basename(pgm_path), grid_map.resolution, x, y, yaw))
    _write_atomically(pgm_path, header.encode("ascii") + pixels.tobytes())
    _write_atomically(yaml_path, yaml_text.encode("ascii"))
    return yaml_path


def _write_atomically(path, data):
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(data)
    os.replace(tmp, path)


# The core's error for a map that cannot be loaded (a RuntimeError naming the file and the field).
MapFileError = core.MapLoadError


def load_map(yaml_path):
    """Loads a map_server map with the core's loader. Raises MapFileError (core.MapLoadError) with the loader's
    message, file and field when the map is bad."""
    m = core.load_map(yaml_path)
    return GridMap(cells=np.array(m.cells), resolution=m.resolution, origin=m.origin)


def parse_dump(output):
    """Parses a grid dump (tb3_sim2d's rasterize_world writes one): a header line `width height resolution x y yaw`, then the cells as raw
    int8 bytes, rows bottom to top."""
    newline = output.index(b"\n")
    fields = output[:newline].split()
    width, height = int(fields[0]), int(fields[1])
    resolution = float(fields[2])
    origin = tuple(float(v) for v in fields[3:6])
    body = output[newline + 1:]
    if len(body) != width * height:
        raise MapFileError("grid dump: expected %d cells, got %d bytes" % (width * height, len(body)))
    cells = np.frombuffer(body, dtype=np.int8).reshape(height, width).copy()
    return GridMap(cells=cells, resolution=resolution, origin=origin)
