#!/usr/bin/env python3
"""Plan the demo route on the bookstore map and drive it with both controllers, without ROS (tb3_fsr.core):
the top view and the report's fig. 4.4 (v and omega) in one figure.
  source devel/setup.bash && examples/plan_and_drive.py [--out DIR]   (writes DIR/plan_and_drive.png)"""
import argparse
import math
import os

from tb3_fsr import core
from tb3_fsr.plot_style import ACTUAL, SECOND, legend_above, plt, save, style
from tb3_fsr.run_plots import draw_map

HERE = os.path.dirname(os.path.abspath(__file__))
START, GOAL = (-6.5, 6.3, 0.0), (6.3, -6.3, math.pi / 2)  # launch/demo.launch


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="folder of plan_and_drive.png")
    out = parser.parse_args().out

    grid = core.load_map(os.path.join(HERE, "..", "maps", "bookstore.yaml"))
    costmap = core.Costmap(grid, inflation_radius=0.20)
    route = core.plan(costmap, START[:2], GOAL[:2], planner="birrt", seed=1)
    runs = {c: core.simulate(route.path, c, start=START, goal_yaw=GOAL[2], costmap=costmap)
            for c in ("posture", "iofl")}

    style()
    fig = plt.figure(figsize=(11, 5.2))
    top = fig.add_subplot(1, 2, 1)
    draw_map(top, grid.cells, grid.resolution, grid.origin)
    for tree in (route.start_tree, route.goal_tree):
        for (a, b) in tree:
            top.plot([a[0], b[0]], [a[1], b[1]], color="0.7", linewidth=0.4)
    top.plot(route.path[:, 0], route.path[:, 1], "o--", color="tab:red", markersize=3, label="BiRRT path")
    colours = {"posture": ACTUAL, "iofl": SECOND}
    for name, run in runs.items():
        top.plot(run.pose[:, 0], run.pose[:, 1], color=colours[name], label="%s (%.1f s)" % (name, run.time))
    top.set_aspect("equal")
    top.set_xlabel("x [m]")
    top.set_ylabel("y [m]")
    legend_above(top, ncol=2)
    for row, (column, label, unit) in enumerate(((0, "v", "m/s"), (1, "omega", "rad/s"))):
        ax = fig.add_subplot(2, 2, 2 * row + 2)
        for name, run in runs.items():
            ax.plot(run.t, run.command[:, column], color=colours[name], linewidth=0.8, label=name)
        ax.set_ylabel("%s [%s]" % (label, unit))
        if row == 0:
            legend_above(ax)
    ax.set_xlabel("time [s]")
    fig.suptitle("plan %.2f m in %.1f ms; fig. 4.4: the commands of both controllers" % (route.length, route.time_ms))
    fig.tight_layout()
    print(save(fig, out, "plan_and_drive")[0])
    for name, run in runs.items():
        print("%s: %s in %.2f s (lower bound %.2f s), final error %.4f m, %.3f deg" % (
            name, run.final_state, run.time, run.lower_bound_time, run.final_position_error,
            math.degrees(abs(run.final_heading_error))))


if __name__ == "__main__":
    main()
