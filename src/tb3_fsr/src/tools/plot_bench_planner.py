#!/usr/bin/env python3
"""Plots bench_planner's summary CSV: per map, success rate, median (bar) / p90 (tick) planning time and
median / p90 path length over the reference, one bar per planner variant."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    maps = list(dict.fromkeys(r["map"] for r in rows))
    fig, axes = plt.subplots(len(maps), 3, figsize=(16, 4.5 * len(maps)), squeeze=False)
    for m, name in enumerate(maps):
        sub = [r for r in rows if r["map"] == name]
        labels = [r["variant"] for r in sub]
        x = range(len(sub))
        panels = [("success rate %", [100 * float(r["success_rate"]) for r in sub], None, False),
                  ("planning time ms (median, p90)", [float(r["time_median_ms"]) for r in sub],
                   [float(r["time_p90_ms"]) for r in sub], True),
                  ("length / reference (median, p90)", [float(r["length_ratio_median"]) for r in sub],
                   [float(r["length_ratio_p90"]) for r in sub], False)]
        for ax, (title, values, p90, log) in zip(axes[m], panels):
            ax.bar(x, values, color="tab:blue")
            if p90 is not None:
                ax.scatter(x, p90, color="tab:red", marker="_", s=300, zorder=3, label="p90")
                ax.legend(loc="upper left")
            if log:
                ax.set_yscale("log")
            if title.startswith("length"):
                ax.set_ylim(0.95, max([v for v in p90 if v == v] + [1.1]) * 1.05)
                ax.axhline(1.05, color="gray", linestyle="--", linewidth=1)
            ax.set_xticks(list(x))
            ax.set_xticklabels(labels, rotation=60, ha="right", fontsize=8)
            ax.set_title("%s: %s" % (name, title))
            ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(png_path, dpi=90)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
