"""Simulated worlds as grids, for judging maps built in them: runs tb3_sim2d's rasterize_world, which
rasterises with the simulator's own geometry (cells within half a cell of an obstacle are obstacle)."""
import math
import subprocess

from tb3_fsr.map_file import GridMap, MapFileError, parse_dump


def _run(args):
    result = subprocess.run(["rosrun", "tb3_sim2d", "rasterize_world", *args], capture_output=True, timeout=120)
    if result.returncode != 0:
        raise MapFileError(result.stderr.decode(errors="replace").strip() or
                           "rasterize_world failed (exit %d)" % result.returncode)
    return result.stdout


def world_start(world_yaml):
    """The start pose (x, y, yaw) the simulator uses for the world by default."""
    return tuple(float(v) for v in _run(["--start", world_yaml]).split())


def rasterize_world(world_yaml, resolution, origin_xy, width, height):
    return parse_dump(_run([world_yaml, repr(resolution), repr(origin_xy[0]), repr(origin_xy[1]), str(width),
                            str(height)]))


def truth_around(built, world_yaml, margin=2.0):
    """The world rasterised on the built map's lattice over its extent and `margin` metres around it."""
    cells = int(math.ceil(margin / built.resolution))
    origin = (built.origin[0] - cells * built.resolution, built.origin[1] - cells * built.resolution)
    return rasterize_world(world_yaml, built.resolution, origin, built.width + 2 * cells, built.height + 2 * cells)
