"""The seed's chapter-4 figures for one run, and the top view of the mission (matplotlib, Agg).

fig_x / fig_y: x and x_d, y and y_d against time (seed figs. 4.1/4.2, 4.5/4.6; for the tracking controller
also point B and its reference y_d(t)); fig_error: Cartesian error (4.3), plus the B-point error (4.7) for
the tracking controller; fig_velocity: v and omega with the limits drawn (4.4/4.8); top_view: map, costmap,
both trees, planned path and driven trajectory."""
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

from tb3_fsr.orientation import yaw_of  # noqa: E402
from tb3_fsr.run_metrics import Run  # noqa: E402

FIGURES = ("fig_x", "fig_y", "fig_error", "fig_velocity", "top_view")
TRACKING = "iofl"


def _reference_arrays(run):
    """Rows (t, x, y, x_d, y_d, bx, by, bx_d, by_d, position_error, b_error) of /controller/reference."""
    rows = [(t - run.arrival, r.pose.x, r.pose.y, r.desired.x, r.desired.y, r.b_point.x, r.b_point.y,
             r.b_reference.x, r.b_reference.y, r.position_error, r.b_error) for t, r in run.rec.reference]
    return np.array(rows, dtype=float).reshape(-1, 11)


def _title(run, what):
    return "%s (%s)" % (what, run.controller() or "unknown controller")


def _save(fig, out_dir, name, formats):
    paths = []
    for ext in formats:
        p = os.path.join(out_dir, "%s.%s" % (name, ext))
        fig.savefig(p, dpi=110, bbox_inches="tight")
        paths.append(p)
    plt.close(fig)
    return paths


def _coordinate_figure(run, ref, axis, symbol):
    fig, ax = plt.subplots(figsize=(7, 3.6))
    i = 1 if axis == "x" else 2
    ax.plot(ref[:, 0], ref[:, i], label=symbol, color="tab:blue")
    ax.step(ref[:, 0], ref[:, i + 2], where="post", label=symbol + "_d", color="tab:red", linestyle="--")
    if run.controller() == TRACKING:
        ax.plot(ref[:, 0], ref[:, i + 4], label="y%d (point B)" % i, color="tab:green", linewidth=0.9)
        ax.plot(ref[:, 0], ref[:, i + 6], label="y%d,d (reference)" % i, color="tab:orange",
                linewidth=0.9, linestyle=":")
    ax.set_xlabel("time since the plan arrived [s]")
    ax.set_ylabel("%s [m]" % symbol)
    ax.set_title(_title(run, "Evolution of %s and %s_d" % (symbol, symbol)))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return fig


def _error_figure(run, ref):
    fig, ax = plt.subplots(figsize=(7, 3.6))
    if run.controller() == TRACKING:
        ax.plot(ref[:, 0], ref[:, 10], color="tab:blue", linewidth=0.8, label="B-point error |y - y_d|")
    ax.plot(ref[:, 0], ref[:, 9], color="tab:red", linewidth=1.0, label="Cartesian error |p - p_d|")
    ax.set_xlabel("time since the plan arrived [s]")
    ax.set_ylabel("error [m]")
    ax.set_title(_title(run, "Cartesian error"))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return fig


def _velocity_figure(run, burger):
    cmd = run.rec.cmd_vel
    t = cmd[:, 0] - run.arrival
    fig, (av, aw) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    for ax, col, limit, label, unit in ((av, 1, burger.max_linear, "v", "m/s"),
                                        (aw, 2, burger.max_angular, "omega", "rad/s")):
        ax.plot(t, cmd[:, col], color="tab:blue", linewidth=0.9, label=label)
        for sign in (1, -1):
            ax.axhline(sign * limit, color="tab:red", linestyle="--", linewidth=0.8,
                       label="limit +/-%.2f %s" % (limit, unit) if sign > 0 else None)
        ax.set_ylabel("%s [%s]" % (label, unit))
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    av.set_title(_title(run, "Physical inputs (/cmd_vel)"))
    aw.set_xlabel("time since the plan arrived [s]")
    return fig


def _cells(grid):
    """(cells as OccupancyGrid values, row 0 at the bottom; resolution; origin x, y) of a grid message."""
    cells = np.asarray(grid.data, dtype=np.int16).reshape(grid.info.height, grid.info.width)
    return cells, grid.info.resolution, (grid.info.origin.position.x, grid.info.origin.position.y)


def grid_extent(cells, resolution, origin):
    return origin[0], origin[0] + cells.shape[1] * resolution, origin[1], origin[1] + cells.shape[0] * resolution


def known_extent(cells, resolution, origin, margin=0.5):
    """(x0, x1, y0, y1) around the known cells (the whole grid when nothing is known)."""
    rows, cols = np.nonzero(cells >= 0)
    if not len(rows):
        return grid_extent(cells, resolution, origin)
    return (origin[0] + cols.min() * resolution - margin, origin[0] + (cols.max() + 1) * resolution + margin,
            origin[1] + rows.min() * resolution - margin, origin[1] + (rows.max() + 1) * resolution + margin)


def draw_map(ax, cells, resolution, origin):
    """Occupancy grid values as RViz shows a map: free white, occupied black, unknown grey."""
    img = np.full(cells.shape, 0.75)
    img[cells == 0] = 1.0
    img[cells > 50] = 0.0
    ax.imshow(img, cmap="gray", vmin=0, vmax=1, origin="lower", extent=grid_extent(cells, resolution, origin),
              interpolation="nearest", zorder=0)


def _draw_grids(ax, rec):
    if rec.grid is not None:
        draw_map(ax, *_cells(rec.grid))
    if rec.costmap is not None:
        cells, resolution, origin = _cells(rec.costmap)
        over = np.zeros(cells.shape + (4,))
        over[cells > 0] = (0.2, 0.4, 1.0, 0.25)   # inflated: translucent blue
        over[cells >= 99] = (0.1, 0.2, 0.8, 0.45)  # lethal (grown obstacles)
        ax.imshow(over, origin="lower", extent=grid_extent(cells, resolution, origin), interpolation="nearest",
                  zorder=1)


def _marker_points(m):
    c, s = np.cos(yaw_of(m.pose.orientation)), np.sin(yaw_of(m.pose.orientation))
    p = np.array([(q.x, q.y) for q in m.points], dtype=float).reshape(-1, 2)
    return np.column_stack((m.pose.position.x + c * p[:, 0] - s * p[:, 1],
                            m.pose.position.y + s * p[:, 0] + c * p[:, 1]))


def _draw_markers(ax, markers):
    for (ns, _), m in sorted(markers.items()):
        if not m.points:
            continue
        p = _marker_points(m)
        color = (m.color.r, m.color.g, m.color.b, max(m.color.a, 0.3))
        width = max(0.6, min(2.5, 40.0 * m.scale.x))
        if m.type == 5:    # LINE_LIST
            segs = p[: len(p) // 2 * 2].reshape(-1, 2, 2)
            ax.add_collection(LineCollection(segs, colors=[color], linewidths=width, zorder=2, label=ns))
        elif m.type == 4:  # LINE_STRIP
            ax.plot(p[:, 0], p[:, 1], color=color, linewidth=width, zorder=2, label=ns)
        elif m.type in (6, 7, 8):  # CUBE_LIST, SPHERE_LIST, POINTS
            ax.scatter(p[:, 0], p[:, 1], s=4, color=[color], zorder=2, label=ns)


def _driven(run):
    """Driven trajectory in map: ground truth when recorded, else the controller's own pose estimate."""
    if len(run.rec.ground_truth):
        return run.rec.ground_truth[:, 1:3], "driven (ground truth)"
    ref = _reference_arrays(run)
    if len(ref):
        return ref[:, 1:3], "driven (controller pose)"
    return None, None


def _top_view(run, burger):
    fig, ax = plt.subplots(figsize=(7.5, 7.5))
    rec = run.rec
    _draw_grids(ax, rec)
    _draw_markers(ax, rec.markers)
    if run.plan is not None:
        p = np.array([(s.pose.position.x, s.pose.position.y) for s in run.plan.poses])
        ax.plot(p[:, 0], p[:, 1], "-o", color="tab:red", markersize=3, linewidth=1.6, label="planned path",
                zorder=3)
        ax.add_patch(plt.Circle(p[0], burger.radius, fill=False, color="tab:green", zorder=4))
        ax.add_patch(plt.Circle(p[-1], burger.radius, fill=False, color="tab:red", zorder=4))
        ax.annotate("start", p[0], xytext=(4, 4), textcoords="offset points", fontsize=8)
        ax.annotate("goal", p[-1], xytext=(4, 4), textcoords="offset points", fontsize=8)
    driven, label = _driven(run)
    if driven is not None:
        ax.plot(driven[:, 0], driven[:, 1], color="tab:blue", linewidth=1.2, label=label, zorder=3)
    if rec.grid is not None:
        x0, x1, y0, y1 = known_extent(*_cells(rec.grid))
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
    else:
        ax.autoscale()
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (map)")
    ax.set_ylabel("y [m] (map)")
    ax.set_title(_title(run, "Top view: map, costmap, trees, plan and trajectory"))
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    ax.legend(unique.values(), unique.keys(), loc="upper right", fontsize=7, framealpha=0.85)
    return fig


def write_figures(rec, burger, out_dir, formats=("png",)):
    """Writes every figure the bag has data for; returns {figure name: [paths]}."""
    os.makedirs(out_dir, exist_ok=True)
    run = Run(rec)
    ref = _reference_arrays(run)
    written = {}
    if len(ref):
        written["fig_x"] = _save(_coordinate_figure(run, ref, "x", "x"), out_dir, "fig_x", formats)
        written["fig_y"] = _save(_coordinate_figure(run, ref, "y", "y"), out_dir, "fig_y", formats)
        written["fig_error"] = _save(_error_figure(run, ref), out_dir, "fig_error", formats)
    if len(rec.cmd_vel):
        written["fig_velocity"] = _save(_velocity_figure(run, burger), out_dir, "fig_velocity", formats)
    if rec.grid is not None or run.plan is not None:
        written["top_view"] = _save(_top_view(run, burger), out_dir, "top_view", formats)
    return written
