#!/usr/bin/env python3
"""Plots bench_planner's summary CSV: per map, success rate, median (bar) / p90 (tick) planning time and
median / p90 path length over the reference, one bar per planner variant, with the issue's targets for the
default BiRRT as dashed lines (time: 5 ms median, 20 ms p90; length: 1.02 median, 1.10 p90)."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TARGETS = {"time": (5.0, 20.0), "length": (1.02, 1.10)}


def main(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    maps = list(dict.fromkeys(r["map"] for r in rows))
    fig, axes = plt.subplots(len(maps), 3, figsize=(15, 3.6 * len(maps)), squeeze=False)
    for m, name in enumerate(maps):
        sub = [r for r in rows if r["map"] == name]
        labels = ["%s (n=%s)" % (r["variant"], r["queries"]) for r in sub]
        x = range(len(sub))
        panels = [("success rate %", [100 * float(r["success_rate"]) for r in sub], None, None),
                  ("planning time ms (median, p90)", [float(r["time_median_ms"]) for r in sub],
                   [float(r["time_p90_ms"]) for r in sub], "time"),
                  ("length / reference (median, p90)", [float(r["length_ratio_median"]) for r in sub],
                   [float(r["length_ratio_p90"]) for r in sub], "length")]
        for ax, (title, values, p90, kind) in zip(axes[m], panels):
            ax.bar(x, values, color="tab:blue")
            if p90 is not None:
                ax.scatter(x, p90, color="tab:red", marker="_", s=300, zorder=3, label="p90")
                for target, style in zip(TARGETS[kind], ("--", ":")):
                    ax.axhline(target, color="gray", linestyle=style, linewidth=1)
                ax.legend(loc="upper left")
            if kind == "time":
                ax.set_yscale("log")
            if kind == "length":
                ax.set_ylim(0.95, max([v for v in p90 if v == v] + [1.15]) * 1.05)
            ax.set_xticks(list(x))
            ax.set_xticklabels(labels, rotation=30, ha="right", fontsize=8)
            ax.set_title("%s: %s" % (name, title), fontsize=10)
            ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(png_path, dpi=80)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
