#!/usr/bin/env python3
"""plot_bench_controllers.py DIR ROUTE: the seed's comparison from bench_controllers' time series
(DIR/series_<controller>_<ROUTE>.csv): the path driven against the planned route, and v(t), omega(t) for
seed-gain posture regulation, tuned posture regulation and I/O linearization. Writes DIR/controllers_<ROUTE>.png."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CONTROLLERS = [("posture_seed", "posture regulation, seed gains"),
               ("posture_tuned", "posture regulation, tuned gains"),
               ("iofl", "I/O linearization + posture regulation")]


def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot_bench_controllers.py DIR ROUTE")
    out, route = sys.argv[1], sys.argv[2]
    fig, axes = plt.subplots(len(CONTROLLERS), 2, figsize=(13, 3.6 * len(CONTROLLERS)),
                             gridspec_kw={"width_ratios": [1, 2]})
    for row, (name, title) in zip(axes, CONTROLLERS):
        path = os.path.join(out, "series_%s_%s.csv" % (name, route))
        if not os.path.exists(path):
            sys.exit("plot_bench_controllers.py: missing %s" % path)
        s = load(path)
        ax = row[0]
        ax.plot(s["x_d"], s["y_d"], ".", color="0.7", markersize=2, label="desired pose")
        ax.plot(s["x"], s["y"], "b-", linewidth=1.2, label="wheel-axle centre")
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=10)
        ax.legend(fontsize=7, loc="best")
        ax = row[1]
        ax.plot(s["t"], s["v"], "b-", linewidth=1, label="v (m/s)")
        ax.plot(s["t"], [w / 10.0 for w in s["omega"]], "r-", linewidth=1, label="omega / 10 (rad/s)")
        ax.axhline(0.0, color="0.5", linewidth=0.5)
        ax.set_xlabel("t (s)")
        ax.legend(fontsize=7, loc="upper right")
        if name == "posture_seed":
            ax.set_xlim(0, min(s["t"][-1], 200.0))
    fig.suptitle("bench_controllers, route %s (unicycle model, Burger limits)" % route)
    fig.tight_layout()
    png = os.path.join(out, "controllers_%s.png" % route)
    fig.savefig(png, dpi=90)
    print("plot_bench_controllers.py: wrote %s" % png)


if __name__ == "__main__":
    main()
