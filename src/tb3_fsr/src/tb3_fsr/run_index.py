"""results/<run>/index.html: one page per run with its metrics table, the parameters it ran with and its
figures, by relative paths and with no script or external resource, so it opens from disk in any browser."""
import html
import json
import os

from tb3_fsr.run_metrics import SUMMARY

# Units of the metrics that have one (by key suffix or name).
UNITS = (("_mm", "mm"), ("_ms", "ms"), ("_m", "m"), ("_s", "s"), ("_rad", "rad"), ("_accel_cmd", ""),
         ("max_linear_accel", "m/s^2"), ("max_angular_accel", "rad/s^2"), ("max_abs_v", "m/s"),
         ("max_abs_omega", "rad/s"), ("max_wheel_speed", "m/s"))
CAPTIONS = {"fig_x": "x and x_d (seed fig. 4.1 / 4.5), error below",
            "fig_y": "y and y_d (seed fig. 4.2 / 4.6), error below",
            "fig_error": "Cartesian error (seed fig. 4.3 / 4.7: red |p - y_d|, blue |y - y_d|)",
            "fig_velocity": "physical inputs v and omega, and the wheel rim speed (seed fig. 4.4 / 4.8)",
            "top_view": "map, costmap, trees, planned path and driven trajectory"}
STYLE = ("body{font-family:sans-serif;margin:1.5em;max-width:1100px}table{border-collapse:collapse}"
         "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left;font-size:90%}"
         "td.v{text-align:right;font-family:monospace}figure{margin:1em 0}img{max-width:100%}"
         "pre{background:#f6f6f6;padding:0.5em;font-size:85%;overflow-x:auto}")


def _unit(key):
    if key.endswith("_accel_cmd"):
        return "m/s^2" if "linear" in key else "rad/s^2"
    for suffix, unit in UNITS:
        if key == suffix or key.endswith(suffix):
            return unit
    return ""


def _value(v):
    if isinstance(v, float):
        return "%.6g" % v
    if v is None:
        return "null"
    return str(v)


def write_index(out_dir, metrics, title=None):
    """Writes out_dir/index.html for a run's metrics dict (its "figures" list names the images)."""
    # The summary table's keys first, in its order, then the rest alphabetically.
    first = [k for k, _, _ in SUMMARY if k in metrics]
    rest = sorted(k for k in metrics if k not in first)
    flat = {k: metrics[k] for k in first + rest if not isinstance(metrics[k], (dict, list))}
    rows = "\n".join('<tr><th>%s</th><td class="v">%s</td><td>%s</td></tr>'
                     % (html.escape(k), html.escape(_value(v)), html.escape(_unit(k))) for k, v in flat.items())
    figures = [f for f in metrics.get("figures", []) if f.endswith(".png")]
    figs = "\n".join('<figure><img src="%s" alt="%s"><figcaption>%s</figcaption></figure>'
                     % (html.escape(f), html.escape(f), html.escape(CAPTIONS.get(f[:-4], f)))
                     for f in sorted(figures, key=lambda f: list(CAPTIONS).index(f[:-4]) if f[:-4] in CAPTIONS else 99))
    nested = {k: metrics.get(k) for k in ("mission", "parameters") if metrics.get(k) is not None}
    details = ("<details><summary>mission and parameters in effect</summary><pre>%s</pre></details>"
               % html.escape(json.dumps(nested, indent=1, sort_keys=True))) if nested else ""
    title = title or "run: %s, profile %s" % (metrics.get("controller"), metrics.get("profile"))
    page = ("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>%s</title><style>%s</style></head>\n"
            "<body>\n<h1>%s</h1>\n<h2>Metrics</h2>\n<table>\n%s\n</table>\n%s\n<h2>Figures</h2>\n%s\n</body></html>\n"
            % (html.escape(title), STYLE, html.escape(title), rows, details, figs))
    path = os.path.join(out_dir, "index.html")
    with open(path, "w") as f:
        f.write(page)
    return path
