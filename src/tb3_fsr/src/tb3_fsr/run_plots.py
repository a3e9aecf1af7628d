"""The seed's chapter-4 figures for one run, and the top view of the mission (plot_style: one style).

fig_x / fig_y: x and x_d, y and y_d against time, with the error x - x_d in a panel below (seed figs. 4.1/4.2
for posture regulation, 4.5/4.6 for the tracking controller, which also draws point B's y1 and its reference
y1,d); fig_error: the Cartesian error |p - p_d| to the node driven to (4.3), or for the tracking controller the
seed's fig. 4.7: |p - y_d| in red (the offset b, removed by the final posture regulation) and |y - y_d| in blue,
on a linear and a logarithmic scale; fig_velocity: v, omega and the wheel rim speed with their limits (4.4/4.8);
top_view: map, costmap, both trees, planned path and driven trajectory. A dotted line marks the switch to the
final approach."""
import os

import numpy as np
from matplotlib.collections import LineCollection

from tb3_fsr import plot_style
from tb3_fsr.orientation import yaw_of
from tb3_fsr.plot_style import plt
from tb3_fsr.run_metrics import Run

FIGURES = ("fig_x", "fig_y", "fig_error", "fig_velocity", "top_view")
TRACKING = "iofl"
# The seed's figure numbers: (posture regulation, I/O linearization).
SEED_FIGURE = {"fig_x": ("4.1", "4.5"), "fig_y": ("4.2", "4.6"), "fig_error": ("4.3", "4.7"),
               "fig_velocity": ("4.4", "4.8")}
TIME_LABEL = "time since the plan arrived [s]"


def _reference_arrays(run):
    """Rows (t, x, y, x_d, y_d, bx, by, bx_d, by_d, position_error, b_error) of /controller/reference."""
    rows = [(t - run.arrival, r.pose.x, r.pose.y, r.desired.x, r.desired.y, r.b_point.x, r.b_point.y,
             r.b_reference.x, r.b_reference.y, r.position_error, r.b_error) for t, r in run.rec.reference]
    return np.array(rows, dtype=float).reshape(-1, 11)


def _profile(run):
    return (run.rec.run_info or {}).get("profile") or "unknown profile"


def _title(run, name, what):
    controller = run.controller() or "unknown controller"
    number = SEED_FIGURE.get(name, ("", ""))[1 if controller == TRACKING else 0]
    prefix = "Fig. %s: " % number if number else ""
    return "%s%s (%s, profile %s)" % (prefix, what, controller, _profile(run))


def _mark_switch(run, axes):
    """A dotted vertical line where tracking ended (the final approach began)."""
    if run.tracking_end is None:
        return
    for ax in axes:
        ax.axvline(run.tracking_end - run.arrival, color=plot_style.LIMIT, linestyle=":", linewidth=1.0,
                   label="final approach" if ax is axes[0] else None)


def _coordinate_figure(run, ref, axis):
    plot_style.style()
    fig, (ax, err) = plt.subplots(2, 1, figsize=(7.5, 5.0), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    i = 1 if axis == "x" else 2
    k = i
    tracking = run.controller() == TRACKING
    ax.plot(ref[:, 0], ref[:, i], color=plot_style.ACTUAL, label="%s (axle)" % axis)
    ax.step(ref[:, 0], ref[:, i + 2], where="post", color=plot_style.DESIRED, linestyle="--",
            label="%s_d" % axis)
    err.plot(ref[:, 0], 1000.0 * (ref[:, i] - ref[:, i + 2]), color=plot_style.ACTUAL,
             label="%s - %s_d" % (axis, axis))
    if tracking:
        ax.plot(ref[:, 0], ref[:, i + 4], color=plot_style.B_POINT, linewidth=0.9, label="y%d (point B)" % k)
        ax.plot(ref[:, 0], ref[:, i + 6], color=plot_style.B_REFERENCE, linewidth=0.9, linestyle=":",
                label="y%d,d (reference)" % k)
        err.plot(ref[:, 0], 1000.0 * (ref[:, i + 4] - ref[:, i + 6]), color=plot_style.B_POINT,
                 label="y%d - y%d,d" % (k, k))
    _mark_switch(run, (ax, err))
    ax.set_ylabel("%s [m] (map)" % axis)
    err.set_ylabel("error [mm]")
    err.set_xlabel(TIME_LABEL)
    ax.set_title(_title(run, "fig_" + axis, "evolution of %s and %s_d" % (axis, axis)), pad=22)
    plot_style.legend_above(ax)
    plot_style.legend_above(err)
    fig.tight_layout()
    return fig


def _error_figure(run, ref):
    plot_style.style()
    fig, (lin, log) = plt.subplots(2, 1, figsize=(7.5, 5.0), sharex=True)
    tracking = run.controller() == TRACKING
    if tracking:
        # The seed's definition: the axle against y_d (the offset b while tracking), and B against y_d.
        p_yd = np.hypot(ref[:, 1] - ref[:, 7], ref[:, 2] - ref[:, 8])
        curves = ((p_yd, plot_style.DESIRED, "|p - y_d| (axle to B's reference)"),
                  (ref[:, 10], plot_style.ACTUAL, "|y - y_d| (point B to its reference)"))
    else:
        curves = ((ref[:, 9], plot_style.DESIRED, "|p - p_d| (axle to the node driven to)"),)
    for values, color, label in curves:
        lin.plot(ref[:, 0], values, color=color, label=label)
        log.semilogy(ref[:, 0], np.maximum(values, 1e-6), color=color, label=label)
    _mark_switch(run, (lin, log))
    lin.set_ylabel("error [m]")
    log.set_ylabel("error [m], log scale")
    log.set_ylim(bottom=1e-5)
    log.set_xlabel(TIME_LABEL)
    lin.set_title(_title(run, "fig_error", "Cartesian error"), pad=22)
    plot_style.legend_above(lin)
    fig.tight_layout()
    return fig


def _velocity_figure(run, burger):
    plot_style.style()
    cmd = run.rec.cmd_vel
    t = cmd[:, 0] - run.arrival
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 6.0), sharex=True)
    rim = burger.wheel_rim_speed(cmd[:, 1], cmd[:, 2])
    panels = ((cmd[:, 1], burger.max_linear, "v", "m/s", True),
              (cmd[:, 2], burger.max_angular, "omega", "rad/s", True),
              (rim, burger.max_wheel_rim, "|v| + (d/2)|omega|", "m/s", False))
    for ax, (values, limit, label, unit, signed) in zip(axes, panels):
        ax.plot(t, values, color=plot_style.ACTUAL, linewidth=0.9, label=label + " (/cmd_vel)")
        for sign in ((1, -1) if signed else (1,)):
            ax.axhline(sign * limit, color=plot_style.LIMIT, linestyle="--", linewidth=0.8,
                       label="limit %s%.4g %s" % ("+/-" if signed else "", limit, unit) if sign > 0 else None)
        margin = 0.12 * limit
        ax.set_ylim(-limit - margin if signed else 0.0, limit + margin)
        ax.set_ylabel("%s [%s]" % ("wheel rim" if not signed else label, unit))
    _mark_switch(run, axes)
    for ax in axes:
        plot_style.legend_above(ax)
    axes[0].set_title(_title(run, "fig_velocity", "physical inputs v and omega"), pad=22)
    axes[-1].set_xlabel(TIME_LABEL)
    fig.tight_layout()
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


def distance_to_polyline(points, polyline):
    """Distance of each point (N x 2) to the polyline (M x 2, M >= 1)."""
    best = np.hypot(points[:, 0] - polyline[0, 0], points[:, 1] - polyline[0, 1])
    for a, b in zip(polyline[:-1], polyline[1:]):
        d = b - a
        u = np.clip(((points - a) @ d) / max(float(d @ d), 1e-18), 0.0, 1.0)
        best = np.minimum(best, np.hypot(*(points - (a + u[:, None] * d)).T))
    return best


def _plan_and_driven(ax, run, plan, driven, label, zoom=False):
    _draw_grids(ax, run.rec)
    if not zoom:
        _draw_markers(ax, run.rec.markers)
    if plan is not None:
        ax.plot(plan[:, 0], plan[:, 1], "-o", color=plot_style.DESIRED, markersize=3, linewidth=1.6,
                label="planned path", zorder=3)
    if driven is not None:
        ax.plot(driven[:, 0], driven[:, 1], color=plot_style.ACTUAL, linewidth=1.2, label=label, zorder=3)


def _top_view(run, burger):
    plot_style.style()
    fig, ax = plt.subplots(figsize=(9.0, 7.0))
    rec = run.rec
    p = np.array([(s.pose.position.x, s.pose.position.y) for s in run.plan.poses]) if run.plan is not None else None
    driven, label = _driven(run)
    _plan_and_driven(ax, run, p, driven, label)
    if p is not None:
        ax.add_patch(plt.Circle(p[0], burger.radius, fill=False, color="tab:green", zorder=4))
        ax.add_patch(plt.Circle(p[-1], burger.radius, fill=False, color="tab:red", zorder=4))
        ax.annotate("start", p[0], xytext=(4, 4), textcoords="offset points", fontsize=8)
        ax.annotate("goal", p[-1], xytext=(4, 4), textcoords="offset points", fontsize=8)
    if rec.grid is not None:
        x0, x1, y0, y1 = known_extent(*_cells(rec.grid))
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
    else:
        ax.autoscale()
    ax.set_aspect("equal")
    ax.grid(False)  # the map has its own cells
    ax.set_xlabel("x [m] (map)")
    ax.set_ylabel("y [m] (map)")
    ax.set_title(_title(run, "top_view", "top view: map, costmap, trees, plan and trajectory"))
    if p is not None and driven is not None and len(driven):
        # The plan and the drive lie on top of each other at this scale: a 1 m x 1 m inset where they differ most.
        off = distance_to_polyline(driven, p)
        cx, cy = driven[int(np.argmax(off))]
        inset = ax.inset_axes([1.03, 0.0, 0.42, 0.42])
        _plan_and_driven(inset, run, p, driven, label, zoom=True)
        inset.set_xlim(cx - 0.5, cx + 0.5)
        inset.set_ylim(cy - 0.5, cy + 0.5)
        inset.set_aspect("equal")
        inset.grid(False)
        inset.tick_params(labelsize=7)
        inset.set_title("largest offset from the plan, %.0f mm (axes in m)" % (1000.0 * off.max()), fontsize=8)
        ax.indicate_inset_zoom(inset, edgecolor="0.3")
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    plot_style.legend_right(ax, list(unique.values()), list(unique.keys()))
    return fig


def write_figures(rec, burger, out_dir, formats=("png",)):
    """Writes every figure the bag has data for; returns {figure name: [paths]}."""
    os.makedirs(out_dir, exist_ok=True)
    run = Run(rec)
    ref = _reference_arrays(run)
    written = {}
    save = plot_style.save
    if len(ref):
        written["fig_x"] = save(_coordinate_figure(run, ref, "x"), out_dir, "fig_x", formats)
        written["fig_y"] = save(_coordinate_figure(run, ref, "y"), out_dir, "fig_y", formats)
        written["fig_error"] = save(_error_figure(run, ref), out_dir, "fig_error", formats)
    if len(rec.cmd_vel):
        written["fig_velocity"] = save(_velocity_figure(run, burger), out_dir, "fig_velocity", formats)
    if rec.grid is not None or run.plan is not None:
        written["top_view"] = save(_top_view(run, burger), out_dir, "top_view", formats)
    return written
