#!/usr/bin/env python3
"""Top-down PNG of an evaluated run over its world map: walls as rectangles and circles, regions as
dashed outlines, the path coloured by the right-wall distance, collisions as red crosses and the
start as a green triangle.

    plot_trajectory.py /tmp/eval/trajectory.csv --world straight --out /tmp/eval/trajectory.png

The world defaults to the one named in evaluation.yaml beside the CSV. A reset (a jump of the
robot) breaks the path instead of drawing a line across the map.

With --also LABEL=CSV (repeatable) further runs over the same world are drawn beside the first
(--label names it): each path in a colour of its own, named in the legend, its collisions as
crosses in its colour, instead of one path coloured by d_right.

    plot_trajectory.py table.csv --label "table" --also "PD=pd.csv" --world paper --out both.png
"""
import argparse
import csv
import math
import os
import sys

try:
    from wallfollow_rl import eval_common as ec
except ImportError:
    # Run from a source tree whose workspace is not sourced: the package is in ../python.
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), os.pardir, "python"))
    sys.modules.pop("wallfollow_rl", None)
    from wallfollow_rl import eval_common as ec

COLUMNS = ["t", "x", "y", "yaw", "d_right", "v", "w", "collision"]
RESET_SPEED = 1.0  # m/s, as the evaluator: only a reset moves the robot faster
# One colour per path when several are drawn; none is the regions' blue or the collisions' red.
PATH_COLOURS = ["tab:orange", "tab:purple", "tab:green", "tab:brown", "tab:pink", "tab:olive"]


def read_trajectory(path):
    if path.endswith(".bag"):  # ground_truth, transition/scan and collision of a recording (docs/rosbag.md)
        from wallfollow_rl import bag_data
        return bag_data.trajectory_from_bag(path)
    if not os.path.isfile(path):
        raise ec.UsageError("trajectory %s does not exist" % path)
    rows = []
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            raise ec.UsageError("trajectory %s is empty (expected the header %s)" % (path, ",".join(COLUMNS)))
        missing = [c for c in COLUMNS if c not in header]
        if missing:
            raise ec.UsageError("trajectory %s: header lacks column(s) %s" % (path, ", ".join(missing)))
        index = [header.index(c) for c in COLUMNS]
        for line_no, row in enumerate(reader, start=2):
            if not row:
                continue
            try:
                rows.append([float(row[i]) for i in index])
            except (ValueError, IndexError):
                raise ec.UsageError("trajectory %s:%d: expected %d numbers" % (path, line_no, len(header)))
    return rows


def numbers(value, count, where):
    if not isinstance(value, (list, tuple)) or len(value) != count:
        raise ec.UsageError("%s: expected a list of %d numbers" % (where, count))
    try:
        return [float(v) for v in value]
    except (TypeError, ValueError):
        raise ec.UsageError("%s: expected numbers" % where)


def wall_shapes(world, path):
    """The rectangles as (center_x, center_y, length, width, yaw), as the simulator builds them, and
    the circles as (center_x, center_y, radius)."""
    walls = world.get("walls")
    if not isinstance(walls, list) or not walls:
        raise ec.UsageError("world %s: walls: expected a non-empty list" % path)
    out, circles = [], []
    for i, w in enumerate(walls):
        where = "world %s: walls[%d]" % (path, i)
        if not isinstance(w, dict):
            raise ec.UsageError(where + ": expected a mapping")
        if "segment" in w:
            x1, y1, x2, y2 = numbers(w["segment"], 4, where + ".segment")
            try:
                t = float(w.get("thickness"))
            except (TypeError, ValueError):
                raise ec.UsageError(where + ".thickness: expected a number")
            length = math.hypot(x2 - x1, y2 - y1)
            # Half the thickness beyond each end, as the simulator does, so corners close.
            out.append(((x1 + x2) / 2, (y1 + y2) / 2, length + t, t, math.atan2(y2 - y1, x2 - x1)))
        elif isinstance(w.get("box"), dict):
            b = w["box"]
            cx, cy = numbers(b.get("center"), 2, where + ".box.center")
            sx, sy = numbers(b.get("size"), 2, where + ".box.size")
            out.append((cx, cy, sx, sy, float(b.get("yaw", 0.0))))
        elif isinstance(w.get("circle"), dict):
            c = w["circle"]
            cx, cy = numbers(c.get("center"), 2, where + ".circle.center")
            (radius,) = numbers([c.get("radius")], 1, where + ".circle.radius")
            circles.append((cx, cy, radius))
        else:
            raise ec.UsageError(where + ": needs 'segment', 'box' or 'circle'")
    return out, circles


def region_outlines(world, path):
    out = []
    for i, r in enumerate(world.get("regions") or []):
        where = "world %s: regions[%d]" % (path, i)
        if not isinstance(r, dict):
            raise ec.UsageError(where + ": expected a mapping")
        if isinstance(r.get("box"), dict):
            x0, y0 = numbers(r["box"].get("min"), 2, where + ".box.min")
            x1, y1 = numbers(r["box"].get("max"), 2, where + ".box.max")
            pts = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        elif isinstance(r.get("polygon"), list):
            pts = [tuple(numbers(p, 2, where + ".polygon")) for p in r["polygon"]]
        else:
            raise ec.UsageError(where + ": needs 'box' or 'polygon'")
        out.append((str(r.get("name", "?")), pts))
    return out


def rectangle_corners(cx, cy, length, width, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return [(cx + c * dx - s * dy, cy + s * dx + c * dy)
            for dx, dy in ((-length / 2, -width / 2), (length / 2, -width / 2), (length / 2, width / 2),
                           (-length / 2, width / 2))]


def path_segments(rows):
    """The drawn segments of a path and the d_right at the start of each: none across a reset."""
    segments, colours = [], []
    for a, b in zip(rows, rows[1:]):
        dt = b[0] - a[0]
        if dt > 0 and math.hypot(b[1] - a[1], b[2] - a[2]) <= RESET_SPEED * dt:
            segments.append([(a[1], a[2]), (b[1], b[2])])
            colours.append(a[4])
    return segments, colours


def also_runs(items):
    """--also LABEL=CSV items as (label, rows)."""
    out = []
    for item in items:
        label, sep, path = item.partition("=")
        if not sep or not label or not path:
            raise ec.UsageError("--also %s: expected LABEL=CSV" % item)
        out.append((label, read_trajectory(path)))
    return out


def draw_world(ax, walls, circles, regions):
    from matplotlib.patches import Circle, Polygon
    for rect in walls:
        ax.add_patch(Polygon(rectangle_corners(*rect), closed=True, facecolor="0.35", edgecolor="0.2"))
    for cx, cy, radius in circles:
        ax.add_patch(Circle((cx, cy), radius, facecolor="0.35", edgecolor="0.2"))
    for name, pts in regions:
        ax.add_patch(Polygon(pts, closed=True, fill=False, edgecolor="tab:blue", linestyle="--", linewidth=1))
        ax.text(sum(x for x, _ in pts) / len(pts), sum(y for _, y in pts) / len(pts), name, color="tab:blue",
                fontsize=7, ha="center", va="center", alpha=0.8)


def draw_runs(ax, runs, legend, marker_size=15):
    """Several paths, a colour each; the first widest, underneath, so a later one that retraces it
    stays visible on it. Collisions as crosses in the path's colour."""
    from matplotlib.collections import LineCollection
    for i, (label, rows) in enumerate(runs):
        colour = PATH_COLOURS[i % len(PATH_COLOURS)]
        width = 3.0 if i == 0 else 1.5
        ax.add_collection(LineCollection(path_segments(rows)[0], colors=colour, linewidths=width, alpha=0.85,
                                         zorder=2 + i))
        if legend:
            ax.plot([], [], color=colour, linewidth=width, label=label)
        hits = [r for r in rows if r[7] > 0.5]
        if hits:
            ax.plot([r[1] for r in hits], [r[2] for r in hits], "X", markerfacecolor=colour, markeredgecolor="red",
                    markersize=marker_size, mew=2.0 * marker_size / 15, linestyle="none", zorder=10,
                    label="%s: collision (%d)" % (label, len(hits)) if legend else None)
    first = next((rows[0] for _, rows in runs if rows), None)
    if first:
        ax.plot([first[1]], [first[2]], marker=(3, 0, math.degrees(first[3]) - 90), markersize=0.8 * marker_size,
                color="tab:green", linestyle="none", label="start" if legend else None, zorder=11)


def zoom_on_runs(ax, runs, walls, circles, regions, xs, ys):
    """A magnified inset on the paths when they cover little of the world (a crash soon after the
    start in a large map), in the corner of the plot farthest from them."""
    px = [r[1] for _, rows in runs for r in rows]
    py = [r[2] for _, rows in runs for r in rows]
    if not px:
        return
    span = max(max(px) - min(px), max(py) - min(py)) + 2.0
    world_span = min(max(xs) - min(xs), max(ys) - min(ys))
    if span > 0.25 * world_span:
        return
    cx, cy = (max(px) + min(px)) / 2, (max(py) + min(py)) / 2
    fx = (cx - min(xs)) / (max(xs) - min(xs))
    fy = (cy - min(ys)) / (max(ys) - min(ys))
    # A square on the screen: the plot's box has the world's aspect (equal axes).
    ratio = (max(xs) - min(xs)) / (max(ys) - min(ys))
    w, h = (0.55 / ratio, 0.55) if ratio >= 1 else (0.55, 0.55 * ratio)
    inset = ax.inset_axes([0.02 if fx > 0.5 else 0.98 - w, 0.02 if fy > 0.5 else 0.98 - h, w, h])
    draw_world(inset, walls, circles, regions)
    draw_runs(inset, runs, legend=False, marker_size=9)
    inset.set_xlim(cx - span / 2, cx + span / 2)
    inset.set_ylim(cy - span / 2, cy + span / 2)
    inset.set_aspect("equal")
    inset.set_facecolor("white")
    inset.set_xticks([])
    inset.set_yticks([])
    ax.indicate_inset_zoom(inset, edgecolor="black")


def world_from_args(args):
    if args.world:
        return ec.resolve_world(args.world)
    beside = os.path.join(os.path.dirname(os.path.abspath(args.trajectory)), "evaluation.yaml")
    if os.path.isfile(beside):
        world = ec.load_evaluation(beside)["evaluated"].get("world")
        if world:
            return ec.resolve_world(str(world))
    raise ec.UsageError("no --world given and no evaluation.yaml naming one beside %s" % args.trajectory)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("trajectory", help="trajectory.csv written by the evaluator, or a recorded bag")
    p.add_argument("--world", default="", help="world name or file (default: from evaluation.yaml beside the CSV)")
    p.add_argument("--out", default="", help="PNG path (default: trajectory.png beside the CSV)")
    p.add_argument("--title", default="")
    p.add_argument("--label", default="", help="the first path's name in the legend (with --also)")
    p.add_argument("--also", action="append", default=[], metavar="LABEL=CSV",
                   help="another run over the same world, drawn beside the first (repeatable)")
    p.add_argument("--d-min", type=float, default=0.25, help="colour scale of d_right (m), centred on d_w")
    p.add_argument("--d-max", type=float, default=0.75)
    p.add_argument("--dpi", type=int, default=120)
    args = p.parse_args(argv)
    try:
        rows = read_trajectory(args.trajectory)
        world_path = world_from_args(args)
        world = ec.load_yaml(world_path, "world")
        walls, circles = wall_shapes(world, world_path)
        regions = region_outlines(world, world_path)
        others = also_runs(args.also)
    except ec.UsageError as e:
        ec.fail(str(e))
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(args.trajectory)), "trajectory.png")

    try:
        import matplotlib
    except ImportError:
        ec.fail("plot_trajectory.py needs matplotlib (apt install python3-matplotlib) for %s" % sys.executable)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    every_row = rows + [r for _, run_rows in others for r in run_rows]
    xs = [c[0] for rect in walls for c in rectangle_corners(*rect)] + [r[1] for r in every_row]
    ys = [c[1] for rect in walls for c in rectangle_corners(*rect)] + [r[2] for r in every_row]
    xs += [cx + s * radius for cx, _, radius in circles for s in (-1, 1)]
    ys += [cy + s * radius for _, cy, radius in circles for s in (-1, 1)]
    runs = [(args.label or "path", rows)] + others if others else []
    # Several paths: a figure of the world's shape (a long map is not a strip in a square).
    ratio = (max(xs) - min(xs) + 0.6) / (max(ys) - min(ys) + 0.6)
    fig, ax = plt.subplots(figsize=(8, min(11.0, max(4.5, 7.0 / ratio + 1.9))) if runs else (8, 7))
    draw_world(ax, walls, circles, regions)
    if runs:
        draw_runs(ax, runs, legend=True)
        fig.legend(loc="lower center", ncol=3, fontsize=8)
    else:
        segments, colours = path_segments(rows)
        if segments:
            lc = LineCollection(segments, cmap="coolwarm", linewidths=2.0)
            lc.set_array(__import__("numpy").asarray(colours))
            lc.set_clim(args.d_min, args.d_max)
            ax.add_collection(lc)
            fig.colorbar(lc, ax=ax, label="right-wall distance d_right (m)", shrink=0.7)
    if rows and not runs:
        x0, y0, yaw0 = rows[0][1], rows[0][2], rows[0][3]
        ax.plot([x0], [y0], marker=(3, 0, math.degrees(yaw0) - 90), markersize=12, color="tab:green",
                linestyle="none", label="start")
        hits = [r for r in rows if r[7] > 0.5]
        if hits:
            ax.plot([r[1] for r in hits], [r[2] for r in hits], "x", color="red", markersize=10, mew=2.5,
                    label="collision (%d)" % len(hits))
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2, fontsize=8)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlim(min(xs) - 0.3, max(xs) + 0.3)
    ax.set_ylim(min(ys) - 0.3, max(ys) + 0.3)
    if runs:
        zoom_on_runs(ax, runs, walls, circles, regions, xs, ys)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(args.title or "%s: %d samples, %.1f s" % (
        world.get("name", os.path.basename(world_path)), len(rows), rows[-1][0] - rows[0][0] if rows else 0.0))
    ax.grid(alpha=0.25)
    # Room at the bottom for the figure's legend of several paths.
    fig.tight_layout(rect=(0, 0.75 / fig.get_figheight(), 1, 1) if runs else None)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=args.dpi)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
