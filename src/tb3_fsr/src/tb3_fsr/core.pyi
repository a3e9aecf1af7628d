# Type hints of tb3_fsr.core, the C++ core for Python (src/python/*.cpp; docs/python.md).
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

Point = Union[Tuple[float, float], Sequence[float], npt.NDArray[np.float64]]
Pose = Union[Tuple[float, float, float], Sequence[float], npt.NDArray[np.float64]]
ArrayLike = npt.ArrayLike

PLAN_STATUSES: list[str]  # the plan CLI's status strings, indexed by tb3_fsr/PlannerStatus code
PLANNERS: list[str]       # birrt, ompl_rrtconnect, ompl_rrtstar, ompl_prmstar


class MapLoadError(RuntimeError):
    """A map that cannot be loaded; the message names the file and the field."""
    file: Optional[str]
    field: Optional[str]


class Map:
    """An occupancy grid: cells 0 free .. 100 occupied, -1 unknown."""
    def __init__(self, cells: ArrayLike, resolution: float, origin: Pose = (0.0, 0.0, 0.0)) -> None: ...
    @property
    def cells(self) -> npt.NDArray[np.int8]: ...  # (height, width), row 0 at the bottom, read-only
    width: int
    height: int
    resolution: float
    @property
    def origin(self) -> Tuple[float, float, float]: ...


def load_map(path: str) -> Map: ...


class Costmap:
    def __init__(self, map: Map, inflation_radius: float = 0.20, allow_unknown: bool = False,
                 footprint_radius: float = 0.105) -> None: ...
    @staticmethod
    def from_profile(map: Map, profile: str = "default") -> "Costmap": ...
    def is_free(self, x: Union[float, ArrayLike], y: Union[float, ArrayLike]) -> Union[bool, npt.NDArray[np.bool_]]: ...
    def segment_free(self, a: Point, b: Point) -> bool: ...
    @property
    def distance(self) -> npt.NDArray[np.float32]: ...  # (height, width), m to the nearest obstacle cell
    @property
    def cells(self) -> npt.NDArray[np.int8]: ...  # 0 free, 99 inflated, 100 obstacle
    @property
    def map(self) -> Map: ...
    @property
    def resolution(self) -> float: ...
    @property
    def inflation_radius(self) -> float: ...
    @property
    def allow_unknown(self) -> bool: ...
    @property
    def free_cell_count(self) -> int: ...


class PlanResult:
    @property
    def status(self) -> str: ...  # "ok", "start_occupied", "goal_occupied", "outside_map", "invalid_request", ...
    @property
    def code(self) -> int: ...
    @property
    def ok(self) -> bool: ...
    message: str
    @property
    def path(self) -> npt.NDArray[np.float64]: ...  # (N, 2)
    length: float
    time_ms: float
    nodes: int
    @property
    def start_tree(self) -> npt.NDArray[np.float64]: ...  # (M, 2, 2) edges
    @property
    def goal_tree(self) -> npt.NDArray[np.float64]: ...
    @property
    def connections(self) -> npt.NDArray[np.float64]: ...
    @property
    def route(self) -> npt.NDArray[np.float64]: ...  # (K, 2) before shortcutting
    @property
    def lengths(self) -> list[float]: ...


def plan(costmap: Costmap, start: Point, goal: Point, planner: str = "birrt", seed: int = 1,
         profile: str = "default", seed_growth: bool = False,
         **params: Union[bool, int, float, str]) -> PlanResult: ...


class ControlOutput:
    @property
    def command(self) -> Tuple[float, float]: ...
    publish: bool
    limited: bool
    stepped: bool
    @property
    def state(self) -> str: ...  # IDLE, TRACKING, FINAL_APPROACH, GOAL_REACHED, FAILED
    @property
    def desired(self) -> Tuple[float, float, float]: ...
    @property
    def b_point(self) -> Tuple[float, float]: ...
    @property
    def b_reference(self) -> Tuple[float, float]: ...
    @property
    def position_error(self) -> float: ...
    @property
    def heading_error(self) -> float: ...
    @property
    def b_error(self) -> float: ...


class Controller:
    def __init__(self, kind: str = "iofl", profile: str = "default", costmap: Optional[Costmap] = None) -> None: ...
    def set_plan(self, plan: ArrayLike, pose: Pose, t: float) -> None: ...
    def step(self, pose: Pose, velocity: Tuple[float, float], t: float) -> ControlOutput: ...
    def fail(self, reason: str) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def state(self) -> str: ...
    @property
    def message(self) -> str: ...
    @property
    def lower_bound_time(self) -> float: ...
    @property
    def goal_position_error(self) -> float: ...
    @property
    def goal_heading_error(self) -> float: ...


def plan_poses(vertices: ArrayLike, start_yaw: float = 0.0, goal_yaw: float = 0.0) -> npt.NDArray[np.float64]: ...
def lower_bound_time(start: Pose, plan: ArrayLike) -> float: ...


class Simulation:
    @property
    def t(self) -> npt.NDArray[np.float64]: ...          # (N,)
    @property
    def pose(self) -> npt.NDArray[np.float64]: ...       # (N, 3)
    @property
    def velocity(self) -> npt.NDArray[np.float64]: ...   # (N, 2)
    @property
    def command(self) -> npt.NDArray[np.float64]: ...    # (N, 2)
    @property
    def reference(self) -> npt.NDArray[np.float64]: ...  # (N, 3)
    @property
    def b_reference(self) -> npt.NDArray[np.float64]: ...  # (N, 2)
    @property
    def state(self) -> npt.NDArray[np.int8]: ...
    @property
    def final_state(self) -> str: ...
    @property
    def reached(self) -> bool: ...
    @property
    def message(self) -> str: ...
    @property
    def time(self) -> float: ...
    @property
    def lower_bound_time(self) -> float: ...
    @property
    def final_pose(self) -> Tuple[float, float, float]: ...
    @property
    def final_position_error(self) -> float: ...
    @property
    def final_heading_error(self) -> float: ...
    @property
    def max_cross_track(self) -> float: ...
    @property
    def stops(self) -> int: ...
    @property
    def limits_held(self) -> bool: ...
    @property
    def accel_held(self) -> bool: ...


def simulate(path: ArrayLike, controller: str = "iofl", start: Optional[Pose] = None, goal_yaw: float = 0.0,
             profile: str = "default", costmap: Optional[Costmap] = None, dt: float = 0.01, max_time: float = 1200.0,
             accel: Optional[Tuple[float, float]] = None) -> Simulation: ...
