"""Reads a mission bag (simulated or from a real robot) into plain arrays and messages for the analysis.

Times are seconds in the bag's own clock: header stamps where a message has one, the record time otherwise
(simulated time when the recorder ran with use_sim_time, wall time on a real robot). Topics a bag lacks stay
empty, so a real robot's bag without /base_pose_ground_truth or /collision still reads."""
from dataclasses import dataclass, field

import numpy as np
import rosbag
import yaml

from tb3_fsr.orientation import yaw_of

# The topics the analysis reads; the demo also records the high-rate /odom, /scan and /tf for replay and RViz.
ANALYSED = ("/cmd_vel", "/plan", "/base_pose_ground_truth", "/map", "/costmap", "/planner/markers",
            "/planner/status", "/controller/reference", "/controller/status", "/collision", "/navigator/status",
            "/sim/contact", "/sim/clearance", "/safety/status", "/localization/pose", "/localization/status",
            "/run_info")


def _stamp(msg, t):
    stamp = getattr(getattr(msg, "header", None), "stamp", None)
    return stamp.to_sec() if stamp is not None and not stamp.is_zero() else t.to_sec()


def _pose_rows(samples):
    """[(t, Odometry or PoseWithCovarianceStamped)] -> array of rows (t, x, y, theta)."""
    rows = [(t, m.pose.pose.position.x, m.pose.pose.position.y, yaw_of(m.pose.pose.orientation))
            for t, m in samples]
    return np.array(rows, dtype=float).reshape(-1, 4)


@dataclass
class BagRecord:
    path: str
    topics: set = field(default_factory=set)      # every topic of the bag that holds a message
    grid: object = None                            # last /map (nav_msgs/OccupancyGrid)
    costmap: object = None                         # last /costmap
    markers: dict = field(default_factory=dict)    # (ns, id) -> Marker, after applying every MarkerArray
    plans: list = field(default_factory=list)      # [(t, nav_msgs/Path)]
    planner_status: list = field(default_factory=list)     # [(t, PlannerStatus)]
    controller_status: list = field(default_factory=list)  # [(t, ControllerStatus)]
    navigator_status: list = field(default_factory=list)   # [(t, NavigatorStatus)]
    reference: list = field(default_factory=list)          # [(t, ControllerReference)]
    cmd_vel: np.ndarray = None        # rows (t, v, omega)
    ground_truth: np.ndarray = None   # rows (t, x, y, theta) in map
    ground_truth_twist: np.ndarray = None  # rows (t, v, omega): the velocity the simulated robot had
    collision: np.ndarray = None      # rows (t, 0|1)
    contacts: list = field(default_factory=list)        # [(t, tb3_fsr/Contact)]: the simulator's, on change
    clearance: np.ndarray = None      # rows (t, m): the simulator's least footprint clearance to the static world
    safety_status: list = field(default_factory=list)   # [(t, SafetyStatus)]
    localization: np.ndarray = None   # rows (t, x, y, theta) of /localization/pose in map
    localization_status: list = field(default_factory=list)  # [(t, LocalizationStatus)]
    run_info: dict = None             # the last /run_info (profile, mission, parameters), None without one
    start_time: float = None
    end_time: float = None


def _apply_markers(markers, array):
    for m in array.markers:
        if m.action == 3:  # DELETEALL
            markers.clear()
        elif m.action == 2:  # DELETE
            markers.pop((m.ns, m.id), None)
        else:
            markers[(m.ns, m.id)] = m


def read_bag(path):
    """Reads every analysed topic of the bag at `path`; raises IOError/ROSBagException on an unreadable file."""
    rec = BagRecord(path=path)
    cmd, gt, coll, clear, loc = [], [], [], [], []
    with rosbag.Bag(path) as bag:
        info = bag.get_type_and_topic_info().topics
        rec.topics = {name for name, t in info.items() if t.message_count > 0}
        if rec.topics:
            rec.start_time, rec.end_time = bag.get_start_time(), bag.get_end_time()
        for topic, msg, t in bag.read_messages(topics=list(ANALYSED)):
            if topic == "/cmd_vel":
                cmd.append((t.to_sec(), msg.linear.x, msg.angular.z))
            elif topic == "/base_pose_ground_truth":
                gt.append((_stamp(msg, t), msg))
            elif topic == "/collision":
                coll.append((t.to_sec(), 1.0 if msg.data else 0.0))
            elif topic == "/map":
                rec.grid = msg
            elif topic == "/costmap":
                rec.costmap = msg
            elif topic == "/planner/markers":
                _apply_markers(rec.markers, msg)
            elif topic == "/plan":
                rec.plans.append((_stamp(msg, t), msg))
            elif topic == "/planner/status":
                rec.planner_status.append((_stamp(msg, t), msg))
            elif topic == "/controller/status":
                rec.controller_status.append((_stamp(msg, t), msg))
            elif topic == "/navigator/status":
                rec.navigator_status.append((_stamp(msg, t), msg))
            elif topic == "/controller/reference":
                rec.reference.append((_stamp(msg, t), msg))
            elif topic == "/sim/contact":
                rec.contacts.append((_stamp(msg, t), msg))
            elif topic == "/sim/clearance":
                clear.append((t.to_sec(), msg.data))
            elif topic == "/safety/status":
                rec.safety_status.append((_stamp(msg, t), msg))
            elif topic == "/localization/pose":
                loc.append((_stamp(msg, t), msg))
            elif topic == "/localization/status":
                rec.localization_status.append((_stamp(msg, t), msg))
            elif topic == "/run_info":
                info = yaml.safe_load(msg.data)
                rec.run_info = info if isinstance(info, dict) else None
    rec.cmd_vel = np.array(cmd, dtype=float).reshape(-1, 3)
    rec.ground_truth = _pose_rows(gt)
    rec.ground_truth_twist = np.array([(t, m.twist.twist.linear.x, m.twist.twist.angular.z) for t, m in gt],
                                      dtype=float).reshape(-1, 3)
    rec.collision = np.array(coll, dtype=float).reshape(-1, 2)
    rec.clearance = np.array(clear, dtype=float).reshape(-1, 2)
    rec.localization = _pose_rows(loc)
    return rec
