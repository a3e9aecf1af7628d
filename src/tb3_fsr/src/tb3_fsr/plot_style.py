"""One style for every figure of the project (run figures, benchmarks, the connection study): sizes, fonts,
grid, the colours of what is measured and what is desired, legends outside the data, units on every axis.

Use: `from tb3_fsr.plot_style import plt, style, legend_above, save`; each figure function calls style() first."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401

# What each curve is, everywhere: the robot as measured, what it was asked to do, point B and its reference.
ACTUAL = "tab:blue"
DESIRED = "tab:red"
B_POINT = "tab:green"
B_REFERENCE = "tab:orange"
LIMIT = "0.35"
SECOND = "tab:purple"   # a second controller or setting in a comparison
DPI = 120

RC = {
    "figure.figsize": (7.5, 4.2),
    "font.size": 9,
    "axes.titlesize": 10,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "lines.linewidth": 1.1,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.frameon": False,
    "savefig.dpi": DPI,
    "savefig.bbox": "tight",
}


def style():
    """Applies the project's style to the figures made after it."""
    matplotlib.rcParams.update(RC)


def legend_above(ax, ncol=None, handles=None, labels=None):
    """The legend in one row above the axes, never over the data."""
    if handles is None:
        handles, labels = ax.get_legend_handles_labels()
    if not handles:
        return None
    return ax.legend(handles, labels, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=ncol or len(handles),
                     borderaxespad=0.2, handlelength=2.2, columnspacing=1.2)


def legend_right(ax, handles=None, labels=None):
    """The legend beside the axes (plots of the map, whose data fill the axes)."""
    if handles is None:
        handles, labels = ax.get_legend_handles_labels()
    if not handles:
        return None
    return ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)


def save(fig, out_dir, name, formats=("png",)):
    """Writes fig as out_dir/name.<ext> for each format; returns the paths."""
    paths = []
    for ext in formats:
        p = os.path.join(out_dir, "%s.%s" % (name, ext))
        fig.savefig(p)
        paths.append(p)
    plt.close(fig)
    return paths
