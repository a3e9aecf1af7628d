"""Statistics, table and figure of the single- versus multiple-connection comparison (compare_connections)."""
from dataclasses import dataclass, field

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from tb3_fsr.map_file import load_map  # noqa: E402
from tb3_fsr.run_plots import draw_map, known_extent  # noqa: E402


@dataclass
class ConnectionSet:
    connections: int
    seeds: list
    results: list          # plan CLI JSON objects, one per seed
    ok: list               # [(seed, result)] that planned
    drives: list = field(default_factory=list)  # drive_plan JSON objects, one per ok result

    def lengths(self):
        return np.array([r["length"] for _, r in self.ok], dtype=float)

    def planning_ms(self):
        return np.array([r["time_ms"] for _, r in self.ok], dtype=float)

    def times(self):
        """Time to goal of every path the controller drove to the goal."""
        return np.array([d["time"] for d in self.drives if d.get("reached")], dtype=float)

    def reached(self):
        return sum(1 for d in self.drives if d.get("reached"))

    def as_dict(self):
        return {"connections": self.connections, "seeds": self.seeds, "plans": self.results,
                "drives": self.drives}


def _stats(values):
    if not len(values):
        return None
    return {"mean": float(np.mean(values)), "std": float(np.std(values)), "median": float(np.median(values)),
            "min": float(np.min(values)), "max": float(np.max(values))}


ROWS = (("path length [m]", "lengths", "%.2f"), ("time to goal [s]", "times", "%.1f"),
        ("planning time [ms]", "planning_ms", "%.1f"))


def _rows(sets):
    rows = []
    for label, getter, fmt in ROWS:
        for s in sets:
            st = _stats(getattr(s, getter)())
            cells = [fmt % st[k] for k in ("mean", "std", "median", "min", "max")] if st else ["-"] * 5
            rows.append([label, str(s.connections)] + cells)
    return rows


HEAD = ["quantity", "connections", "mean", "std", "median", "min", "max"]


def paired(sets):
    """Per seed (same seed, same trees up to the first connection): how the K-connection path compares."""
    single, multi = sets[0], sets[-1]
    a = {seed: r for seed, r in single.ok}
    b = {seed: r for seed, r in multi.ok}
    common = [s for s in single.seeds if s in a and s in b]
    saved = np.array([a[s]["length"] - b[s]["length"] for s in common], dtype=float)
    if not len(saved):
        return "no seed planned with both settings"
    return ("paired by seed: %d connections shorter in %d of %d seeds, equal in %d; saving %.2f m on average, "
            "%.2f m at most" % (multi.connections, int(np.sum(saved > 1e-6)), len(common),
                                int(np.sum(np.abs(saved) <= 1e-6)), float(np.mean(saved)), float(np.max(saved))))


def table_text(sets):
    rows = [HEAD] + _rows(sets)
    w = [max(len(r[c]) for r in rows) for c in range(len(HEAD))]
    lines = ["  ".join(c.rjust(wi) for c, wi in zip(r, w)) for r in rows]
    lines.insert(1, "  ".join("-" * wi for wi in w))
    counts = ", ".join("%d connection(s): %d/%d planned, %d/%d driven to the goal" % (
        s.connections, len(s.ok), len(s.seeds), s.reached(), len(s.ok)) for s in sets)
    return "\n".join(lines + [counts, paired(sets)])


def table_markdown(sets, args):
    lines = ["Query (%.2f, %.2f, %.2f) -> (%.2f, %.2f, %.2f), seeds %d..%d, %s controller, shortcutting %s."
             % (tuple(args.start) + tuple(args.goal) + (sets[0].seeds[0], sets[0].seeds[-1], args.controller,
                                                         "on" if args.shortcut else "off (as in the seed)")),
             "", "| " + " | ".join(HEAD) + " |", "|" + "---|" * len(HEAD)]
    lines += ["| " + " | ".join(r) + " |" for r in _rows(sets)]
    lines += [""] + ["%d connection(s): %d/%d seeds planned, %d driven to the goal." % (
        s.connections, len(s.ok), len(s.seeds), s.reached()) for s in sets] + [paired(sets) + "."]
    return "\n".join(lines) + "\n"


def plot_comparison(map_yaml, sets, args, path):
    grid = load_map(map_yaml)  # the core's loader, through dump_map
    cells, origin = grid.cells.astype(np.int16), grid.origin[:2]
    x0, x1, y0, y1 = known_extent(cells, grid.resolution, origin)
    fig, axes = plt.subplots(1, len(sets), figsize=(6.5 * len(sets), 6.8))
    colors = ("tab:red", "tab:blue")
    for ax, s, color in zip(axes, sets, colors):
        draw_map(ax, cells, grid.resolution, origin)
        for _, r in s.ok:
            p = np.array(r["path"], dtype=float)
            ax.plot(p[:, 0], p[:, 1], color=color, alpha=0.35, linewidth=1.1)
        ax.plot(*args.start[:2], "o", color="tab:green", markersize=8, label="start")
        ax.plot(*args.goal[:2], "*", color="gold", markeredgecolor="k", markersize=13, label="goal")
        L, T = _stats(s.lengths()), _stats(s.times())
        title = "%d connection%s: %d paths" % (s.connections, "" if s.connections == 1 else "s", len(s.ok))
        if L:
            title += "\nlength %.2f +/- %.2f m" % (L["mean"], L["std"])
        if T:
            title += ", time to goal %.1f +/- %.1f s" % (T["mean"], T["std"])
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        ax.legend(loc="lower left", fontsize=8)
    fig.suptitle("BiRRT + A*: single versus multiple connection (%d seeds)" % len(sets[0].seeds))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
