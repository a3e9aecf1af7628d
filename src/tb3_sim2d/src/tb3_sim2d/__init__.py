"""tb3_sim2d for Python: `from tb3_sim2d import core` is the simulator's C++ core (worlds, robot, laser) without
ROS (docs/python.md). It lives here and not in tb3_fsr.core because tb3_sim2d depends on tb3_fsr."""
