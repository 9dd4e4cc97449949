#!/usr/bin/env python3
"""Render the report figure of one `veer scenario run` output directory.

usage: scenario_report.py DIR [--title TEXT] [--formats png,svg]

Reads DIR/trajectory.csv, DIR/result.json and DIR/world.json and writes DIR/report.<format>:
the world to scale with the robot's path, and under it the translational velocity and the
heading over time (after figures 8, 10 and 12 of "Obstacle Avoidance for Autonomous Mobile
Robots Based on Mapping Method"). A missing or malformed input file gives one line on stderr
naming it, and exit status 2.
"""
import argparse
import csv
import json
import math
import sys
from pathlib import Path

try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.backend_bases import FigureCanvasBase
    from matplotlib.collections import PatchCollection, PolyCollection
    from matplotlib.patches import Circle, Polygon, Rectangle
    from matplotlib.transforms import ScaledTranslation
except ImportError as missing:
    sys.exit(f"scenario_report: needs numpy and matplotlib (python3-matplotlib): {missing}")

COLUMNS = ("t", "x", "y", "yaw", "x_est", "y_est", "yaw_est", "v_cmd", "w_cmd", "v", "w")
OUTCOME_COLOURS = {"succeeded": "tab:green", "collided": "tab:red",
                   "timed_out": "tab:orange", "aborted": "tab:purple"}


class InputError(Exception):
    """A missing or malformed input file; the message is `path: reason`."""

    def __init__(self, path, reason):
        super().__init__(f"{path}: {reason}")


def is_number(value):
    """True for a JSON number (not a bool)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def load_trajectory(path):
    """Return {column: float array} for the known columns of trajectory.csv (others ignored)."""
    try:
        with open(path, newline="") as f:
            rows = [row for row in csv.reader(f) if any(cell.strip() for cell in row)]
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(path, getattr(e, "strerror", None) or str(e))
    if not rows:
        raise InputError(path, "empty file (no header line)")
    header = [h.strip() for h in rows[0]]
    for name in COLUMNS:
        if name not in header:
            raise InputError(path, f"missing column '{name}'")
    index = [header.index(name) for name in COLUMNS]
    table = np.full((len(rows) - 1, len(COLUMNS)), np.nan)
    for r, row in enumerate(rows[1:]):
        if len(row) < len(header):
            raise InputError(path, f"row {r + 1}: {len(row)} fields, header has {len(header)}")
        for c, i in enumerate(index):
            cell = row[i].strip()
            try:
                table[r, c] = float(cell) if cell else np.nan
            except ValueError:
                raise InputError(path, f"row {r + 1}, column '{COLUMNS[c]}': "
                                       f"not a number: {cell!r}")
    return {name: table[:, c] for c, name in enumerate(COLUMNS)}


def load_json_object(path):
    """Return the top-level object of a JSON file."""
    try:
        with open(path) as f:
            value = json.load(f)
    except OSError as e:
        raise InputError(path, e.strerror or str(e))
    except (ValueError, UnicodeDecodeError) as e:
        raise InputError(path, f"not valid JSON ({e})")
    if not isinstance(value, dict):
        raise InputError(path, "the top level is not a JSON object")
    return value


def load_result(path):
    """Return result.json, checked for the one key the figure cannot do without."""
    result = load_json_object(path)
    if not isinstance(result.get("outcome"), str):
        raise InputError(path, "missing or non-string 'outcome'")
    return result


def load_world(path):
    """Return world.json with its shapes checked; point lists become numpy arrays."""
    world = load_json_object(path)

    def points(value, where, width=2, min_rows=3):
        """`value` as an (n, width) float array with n >= min_rows."""
        try:
            arr = np.array(value, dtype=float)
        except (TypeError, ValueError):
            arr = None
        if arr is None or arr.ndim != 2 or arr.shape[1] != width or len(arr) < min_rows:
            raise InputError(path, f"{where}: expected a list of at least {min_rows} "
                                   f"[{', '.join('txy'[3 - width:])}] lists")
        return arr

    def number(obj, key, where, optional=False):
        """Check that obj[key] is a number (or null/absent when optional)."""
        value = obj.get(key) if isinstance(obj, dict) else None
        if not (is_number(value) or (optional and value is None)):
            raise InputError(path, f"{where}: missing or non-numeric '{key}'")

    needs = {"static_obstacles": {"circle": ("x", "y", "radius"), "polygon": ()},
             "dynamic_obstacles": {"circle": ("radius",), "rectangle": ("width", "height")}}
    for group, kinds in needs.items():
        if not isinstance(world.get(group) or [], list):
            raise InputError(path, f"'{group}' is not a list")
        for i, ob in enumerate(world.get(group) or []):
            where = f"{group}[{i}]"
            kind = ob.get("type") if isinstance(ob, dict) else None
            if kind not in kinds:
                raise InputError(path, f"{where}: type {kind!r} is not one of {', '.join(kinds)}")
            for key in kinds[kind]:
                number(ob, key, where)
            if kind == "polygon":
                ob["points"] = points(ob.get("points"), where + ".points")
            if group == "dynamic_obstacles":
                track = ob.get("track") or []
                ob["track"] = points(track, where + ".track", 3, 1) if track else np.empty((0, 3))
    for key in ("start", "goal"):
        for field in ("x", "y", "yaw", "xy_tolerance"):
            number(world.get(key), field, key, optional=field in ("yaw", "xy_tolerance"))
    if world.get("footprint"):
        world["footprint"] = points(world["footprint"], "footprint")
    if world.get("collision") is not None:
        for field in ("x", "y"):
            number(world["collision"], field, "collision")
    if world.get("bounds") is not None:
        for field in ("xmin", "ymin", "xmax", "ymax"):
            number(world["bounds"], field, "bounds")
    return world


def placed(outline, x, y, yaw):
    """A polygon given in the robot frame, placed at pose (x, y, yaw)."""
    c, s = math.cos(yaw), math.sin(yaw)
    return outline @ np.array([[c, s], [-s, c]]) + (x, y)


def moving_outline(ob, x, y):
    """Outline of a moving obstacle centred at (x, y); rectangles are axis-aligned."""
    if ob["type"] == "circle":
        a = np.linspace(0, 2 * math.pi, 33)
        return np.column_stack([x + ob["radius"] * np.cos(a), y + ob["radius"] * np.sin(a)])
    hw, hh = ob["width"] / 2, ob["height"] / 2
    return np.array([[x - hw, y - hh], [x + hw, y - hh], [x + hw, y + hh], [x - hw, y + hh]])


def snapshot_times(t):
    """Times between start and end for the snapshots: a round step giving about ten."""
    if not np.isfinite(t).any():
        return np.empty(0)
    t0, t1 = np.nanmin(t), np.nanmax(t)
    step = next(s for s in (1, 2, 5, 10, 20, 30, 60, 120, 300, 600, 1e9) if s >= (t1 - t0) / 10)
    return np.arange(math.floor(t0 / step + 1) * step, t1 - 0.3 * step, step)


def draw_world(ax, world, times):
    """Static obstacles and walls (grey), moving obstacles (track, snapshots), start, goal."""
    shapes = [Circle((ob["x"], ob["y"]), ob["radius"]) if ob["type"] == "circle"
              else Polygon(ob["points"]) for ob in world.get("static_obstacles") or []]
    ax.add_collection(PatchCollection(shapes, facecolor="0.6", edgecolor="0.35", lw=0.6,
                                      zorder=1))
    if world.get("bounds"):
        b = world["bounds"]
        ax.add_patch(Rectangle((b["xmin"], b["ymin"]), b["xmax"] - b["xmin"],
                               b["ymax"] - b["ymin"], fill=False, ls=":", lw=0.8, color="0.5"))
    for i, ob in enumerate(world.get("dynamic_obstacles") or []):
        tr = ob["track"]
        if not len(tr):
            continue
        ax.plot(tr[:, 1], tr[:, 2], "--", color="tab:brown", lw=1, zorder=2,
                label="moving obstacle" if i == 0 else None)
        when = times if len(times) else np.linspace(tr[0, 0], tr[-1, 0], 6)[:-1]
        faint = [moving_outline(ob, np.interp(s, tr[:, 0], tr[:, 1]),
                                np.interp(s, tr[:, 0], tr[:, 2])) for s in when]
        ax.add_collection(PolyCollection(faint, facecolor="tab:brown", edgecolor="tab:brown",
                                         alpha=0.15, zorder=2))
        end = tr[-1, 1:]
        ax.add_patch(Polygon(moving_outline(ob, *end), facecolor="tab:brown", edgecolor="black",
                             lw=0.6, zorder=3))
        moved = np.nonzero(np.hypot(*(tr[:, 1:] - end).T) > 1e-3)[0]
        if len(moved):
            d = end - tr[moved[-1], 1:]
            d /= np.hypot(*d)
            size = max(ob.get("radius", 0), ob.get("width", 0) / 2, ob.get("height", 0) / 2, 0.15)
            ax.annotate("", xy=end + d * (size + 0.5), xytext=end + d * size, zorder=4,
                        arrowprops=dict(arrowstyle="-|>", color="tab:brown", lw=1.5))
    start, goal = world["start"], world["goal"]
    ax.plot(start["x"], start["y"], "o", ms=7, color="tab:green", mec="black", mew=0.5,
            zorder=7, label="start")
    tol = goal.get("xy_tolerance") or 0
    if tol > 0:
        ax.add_patch(Circle((goal["x"], goal["y"]), tol, fill=False, ls="--", lw=0.9,
                            color="tab:blue"))
    ax.plot(goal["x"], goal["y"], "*", ms=11, color="gold", mec="black", mew=0.6, zorder=4,
            label="goal" + (f" (\u00b1{tol:g} m)" if tol > 0 else ""))


def draw_path(ax, traj, world, outcome, times):
    """Ground-truth path, the estimate when it differs by > 1 cm, footprints, collision."""
    x, y, yaw, t = traj["x"], traj["y"], traj["yaw"], traj["t"]
    valid = np.nonzero(np.isfinite(x) & np.isfinite(y) & np.isfinite(yaw) & np.isfinite(t))[0]
    ax.plot(x, y, "-", color="tab:blue", lw=1.8, zorder=5,
            label="path (ground truth)" if len(valid) else None)
    gap = np.hypot(traj["x_est"] - x, traj["y_est"] - y)
    if np.isfinite(gap).any() and np.nanmax(gap) > 0.01:
        ax.plot(traj["x_est"], traj["y_est"], "--", color="tab:purple", lw=0.9, zorder=5,
                label=f"estimated (max error {np.nanmax(gap):.2f} m)")
    start = world["start"]
    poses = [(start["x"], start["y"], start.get("yaw") or 0.0)]
    if len(valid):
        picked = [valid[np.argmin(np.abs(t[valid] - s))] for s in times]
        poses += [(x[k], y[k], yaw[k]) for k in picked + [valid[-1]]]
        for s, k in zip(times, picked):  # the time to the right of the direction of travel
            side = (15 * math.sin(yaw[k]), -15 * math.cos(yaw[k]))
            ax.annotate(f"{s:g} s", (x[k], y[k]), xytext=side, textcoords="offset points",
                        ha="center", va="center", fontsize=7, color="0.3", zorder=7)
    fp = world.get("footprint")
    if fp is not None:
        ordered = poses[1:-1] + poses[:1] + poses[-1:] if len(poses) > 1 else poses
        end_colour = OUTCOME_COLOURS.get(outcome, "0.25")
        colours = ["0.25"] * (len(poses) - 2) + ["tab:green", end_colour]
        ax.add_collection(PolyCollection([placed(fp, *p) for p in ordered], facecolor="none",
                                         edgecolor=colours[-len(ordered):], lw=0.9, zorder=6,
                                         label="robot footprint"))
    hit = world.get("collision")
    if hit is not None:
        ax.plot(hit["x"], hit["y"], "x", ms=14, mew=3, color="red", zorder=8, label="collision")
    if not (np.isfinite(x) & np.isfinite(y)).any():
        ax.text(0.5, 0.5, "no motion recorded", transform=ax.transAxes, ha="center", va="center",
                fontsize=14, color="0.3", zorder=9,
                bbox=dict(facecolor="white", alpha=0.85, edgecolor="0.6"))


def map_extent(world, traj):
    """(xmin, xmax, ymin, ymax) covering bounds, obstacles, tracks, path, start and goal."""
    goal, tol = world["goal"], world["goal"].get("xy_tolerance") or 0
    pts = [[world["start"]["x"], world["start"]["y"]], [goal["x"] - tol, goal["y"] - tol],
           [goal["x"] + tol, goal["y"] + tol]]
    if world.get("bounds"):
        b = world["bounds"]
        pts += [[b["xmin"], b["ymin"]], [b["xmax"], b["ymax"]]]
    for ob in world.get("static_obstacles") or []:
        if ob["type"] == "polygon":
            pts += ob["points"].tolist()
        else:
            pts += [[ob["x"] + s * ob["radius"], ob["y"] + s * ob["radius"]] for s in (-1, 1)]
    for ob in world.get("dynamic_obstacles") or []:
        pts += ob["track"][:, 1:].tolist()
    pts = np.vstack([np.array(pts, dtype=float), np.column_stack([traj["x"], traj["y"]])])
    pts = pts[np.isfinite(pts).all(axis=1)]
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = 0.03 * max(hi - lo) + 0.2
    return lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad


def headline(result, world):
    """`world — outcome — time` and the BARN score when there is one."""
    parts = [str(result.get("world_name") or world.get("name") or "scenario"),
             result["outcome"].replace("_", " ")]
    if is_number(result.get("time_to_goal_s")):
        parts.append(f"{result['time_to_goal_s']:.1f} s to goal")
    elif is_number(result.get("sim_time_s")):
        parts.append(f"after {result['sim_time_s']:.1f} s")
    if is_number(result.get("barn_score")):
        parts.append(f"BARN score {result['barn_score']:.3f}")
    return "  \u2014  ".join(parts)


def metrics_line(result):
    """The run's numbers on one line (those present), then the reason if there is one."""
    spec = (("path_length_m", "path {:.2f} m"), ("min_clearance_m", "min clearance {:.2f} m"),
            ("collisions", "collisions {:g}"), ("mean_speed_mps", "mean speed {:.2f} m/s"),
            ("max_speed_mps", "max {:.2f} m/s"), ("seed", "seed {}"))
    text = ",  ".join(fmt.format(result[k]) for k, fmt in spec if is_number(result.get(k)))
    return text + (f"\n{result['reason']}" if result.get("reason") else "")


def unwrapped_degrees(angle):
    """Angles in degrees without the jumps at +-180 (NaNs stay NaN and are skipped)."""
    out = np.full(len(angle), np.nan)
    ok = np.isfinite(angle)
    out[ok] = np.degrees(np.unwrap(angle[ok]))
    return out


def render(traj, result, world, title):
    """Build and return the figure: map on top, velocity and heading over time below."""
    xmin, xmax, ymin, ymax = map_extent(world, traj)
    map_h = min(max(7.5 * (ymax - ymin) / (xmax - xmin), 2.5), 8.0)
    fig = plt.figure(figsize=(9, map_h + 4.6), layout="constrained")
    grid = fig.add_gridspec(3, 1, height_ratios=[map_h + 0.6, 2, 2])
    ax_map, ax_v = fig.add_subplot(grid[0]), fig.add_subplot(grid[1])
    ax_yaw = fig.add_subplot(grid[2], sharex=ax_v)
    times = snapshot_times(traj["t"])
    draw_world(ax_map, world, times)
    draw_path(ax_map, traj, world, result["outcome"], times)
    ax_map.set(xlim=(xmin, xmax), ylim=(ymin, ymax), aspect="equal",
               xlabel="x [m]", ylabel="y [m]")
    ax_map.grid(True, alpha=0.3)
    below = ax_map.transAxes + ScaledTranslation(0, -0.5, fig.dpi_scale_trans)
    ax_map.legend(loc="upper center", bbox_to_anchor=(0.5, 0), bbox_transform=below, ncol=4,
                  fontsize=8, frameon=False)
    ax_map.set_title(metrics_line(result), fontsize=9, color="0.3")
    fig.suptitle(title or headline(result, world), fontsize=12,
                 color=OUTCOME_COLOURS.get(result["outcome"], "black"))

    t = traj["t"]
    ax_v.plot(t, traj["v"], "-", color="tab:blue", lw=1.6, label="v (actual)")
    ax_v.plot(t, traj["v_cmd"], "-", color="tab:orange", lw=0.8, label="v_cmd (commanded)")
    ax_v.axhline(0, color="0.4", lw=0.8)  # keeps v = 0 in view
    ax_v.set_ylabel("translational velocity [m/s]", fontsize=9)
    ax_yaw.plot(t, unwrapped_degrees(traj["yaw"]), "-", color="tab:blue", lw=1.6,
                label="heading (ground truth)")
    error = np.angle(np.exp(1j * (traj["yaw_est"] - traj["yaw"])))
    if np.isfinite(error).any() and np.nanmax(np.abs(error)) > 0.01:
        ax_yaw.plot(t, unwrapped_degrees(traj["yaw_est"]), "--", color="tab:purple", lw=0.8,
                    label="heading (estimated)")
    ax_yaw.set_ylabel("heading [deg]", fontsize=9)
    ax_yaw.set_xlabel("time [s]")
    hit = world.get("collision")
    for ax in (ax_v, ax_yaw):
        first = ax is ax_v
        if is_number(result.get("time_to_goal_s")):
            ax.axvline(result["time_to_goal_s"], color="tab:green", ls=":", lw=1.2,
                       label="goal reached" if first else None)
        if hit is not None and is_number(hit.get("t")):
            ax.axvline(hit["t"], color="red", ls=":", lw=1.2,
                       label="collision" if first else None)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
        if not len(t):
            ax.text(0.5, 0.5, "no motion recorded", transform=ax.transAxes, ha="center",
                    va="center", color="0.4", bbox=dict(facecolor="white", edgecolor="none"))
            if is_number(result.get("sim_time_s")) and result["sim_time_s"] > 0:
                ax.set_xlim(0, result["sim_time_s"])
    ax_v.tick_params(labelbottom=False)
    return fig


def main(argv=None):
    """Parse the arguments, read the inputs, write the figures; return the exit status."""
    parser = argparse.ArgumentParser(prog="scenario_report.py",
                                     description="Render the report figure of a scenario run.")
    parser.add_argument("dir", metavar="DIR", help="output directory of `veer scenario run`")
    parser.add_argument("--title", help="figure title (default: world, outcome, time, BARN)")
    parser.add_argument("--formats", default="png,svg", help="comma-separated (default: png,svg)")
    args = parser.parse_args(argv)
    formats = [f.strip().lower() for f in args.formats.split(",") if f.strip()]
    supported = FigureCanvasBase.get_supported_filetypes()
    unknown = [f for f in formats if f not in supported] or ([] if formats else ["(none)"])
    if unknown:
        print(f"scenario_report: --formats: unsupported {','.join(unknown)} "
              f"(choose from {','.join(sorted(supported))})", file=sys.stderr)
        return 2
    out = Path(args.dir)
    try:
        traj = load_trajectory(out / "trajectory.csv")
        result = load_result(out / "result.json")
        world = load_world(out / "world.json")
    except InputError as e:
        print(f"scenario_report: {e}", file=sys.stderr)
        return 2
    fig = render(traj, result, world, args.title)
    for fmt in formats:
        target = out / f"report.{fmt}"
        try:
            fig.savefig(target, dpi=120)
        except OSError as e:
            print(f"scenario_report: {target}: cannot write: {e.strerror or e}", file=sys.stderr)
            return 1
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
