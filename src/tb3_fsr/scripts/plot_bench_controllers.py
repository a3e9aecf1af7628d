#!/usr/bin/env python3
"""plot_bench_controllers.py DIR ROUTE [PROFILE]: the seed's comparison from bench_controllers' time series
(DIR/series_<controller>_<ROUTE>.csv): the path driven against the desired poses, and v(t) and omega(t) of
posture regulation and I/O linearization (the profile's gains). Writes DIR/controllers_<ROUTE>.png in the
project's figure style (tb3_fsr.plot_style)."""
import csv
import os
import sys

from tb3_fsr import plot_style
from tb3_fsr.plot_style import plt

CONTROLLERS = [("posture", "posture regulation (waypoint mode)"),
               ("iofl", "I/O linearization + posture regulation")]


def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit("usage: plot_bench_controllers.py DIR ROUTE [PROFILE]")
    out, route = sys.argv[1], sys.argv[2]
    profile = sys.argv[3] if len(sys.argv) == 4 else "default"
    plot_style.style()
    fig, axes = plt.subplots(len(CONTROLLERS), 3, figsize=(14, 3.8 * len(CONTROLLERS)),
                             gridspec_kw={"width_ratios": [1.2, 1, 1]})
    for row, (name, title) in zip(axes, CONTROLLERS):
        path = os.path.join(out, "series_%s_%s.csv" % (name, route))
        if not os.path.exists(path):
            sys.exit("plot_bench_controllers.py: missing %s" % path)
        s = load(path)
        ax = row[0]
        ax.plot(s["x_d"], s["y_d"], ".", color=plot_style.DESIRED, markersize=1.5, label="desired pose")
        ax.plot(s["x"], s["y"], color=plot_style.ACTUAL, label="wheel-axle centre")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title(title, loc="left", pad=20)
        plot_style.legend_above(ax)
        for ax, key, unit in ((row[1], "v", "m/s"), (row[2], "omega", "rad/s")):
            ax.plot(s["t"], s[key], color=plot_style.ACTUAL, linewidth=0.9, label="%s command" % key)
            ax.axhline(0.0, color=plot_style.LIMIT, linewidth=0.5)
            ax.set_xlabel("time [s]")
            ax.set_ylabel("%s [%s]" % (key, unit))
            plot_style.legend_above(ax)
    fig.suptitle("bench_controllers, route %s, profile %s (unicycle model, Burger velocity and acceleration limits)"
                 % (route, profile))
    fig.tight_layout()
    png = os.path.join(out, "controllers_%s.png" % route)
    fig.savefig(png)
    print("plot_bench_controllers.py: wrote %s" % png)


if __name__ == "__main__":
    main()
