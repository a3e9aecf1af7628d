"""The committed maps/bookstore still matches tb3_sim2d/worlds/bookstore.yaml by the mapping issue's
measures (precision and recall >= 0.90, known free >= 0.95); `make maps` rebuilds it when the world
changes."""
import os

import pytest
import rospkg

from tb3_fsr.map_file import load_map
from tb3_fsr.map_quality import evaluate
from tb3_system.world_raster import truth_around, world_start

WORKSPACE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "..", ".."))
MAP = os.path.join(WORKSPACE, "maps", "bookstore.yaml")
WORLD = os.path.join(rospkg.RosPack().get_path("tb3_sim2d"), "worlds", "bookstore.yaml")


def test_committed_bookstore_map_matches_the_world():
    built = load_map(MAP)
    assert built.resolution == pytest.approx(0.025)  # scripts/make_maps's MAP_RESOLUTION
    quality = evaluate(truth_around(built, WORLD), built, world_start(WORLD)[:2])
    assert quality.precision >= 0.90, quality.summary()
    assert quality.recall >= 0.90, quality.summary()
    assert quality.known_free >= 0.95, quality.summary()
