#!/usr/bin/env python3
"""A grid PNG of world files, one panel each: walls and circles grey, lap checkpoints dashed blue,
starts as green triangles (pointing along the heading). The worlds/README.md gallery is

    generate_world --family polygon --seed 9000 --out /tmp/g   # and so on per family
    plot_world_gallery.py /tmp/g/*.yaml --columns 3 --out docs/images/world_families.png
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import plot_trajectory as pt  # noqa: E402  (the world drawing lives there)

ec = pt.ec


def shapes(world, path):
    """The world's rectangles as plot_trajectory reads them, and its circles
    (`circle: {center: [x, y], radius: r}` entries of `walls:`) as (center_x, center_y, radius)."""
    circles, boxes = [], []
    for i, w in enumerate(world.get("walls") or []):
        if isinstance(w, dict) and isinstance(w.get("circle"), dict):
            where = "world %s: walls[%d].circle" % (path, i)
            cx, cy = pt.numbers(w["circle"].get("center"), 2, where + ".center")
            (r,) = pt.numbers([w["circle"].get("radius")], 1, where + ".radius")
            circles.append((cx, cy, r))
        else:
            boxes.append(w)
    boxes_only = dict(world, walls=boxes)
    if hasattr(pt, "wall_shapes"):  # plot_trajectory that reads circles itself
        return pt.wall_shapes(boxes_only, path)[0], circles
    return pt.wall_rectangles(boxes_only, path), circles


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("worlds", nargs="+", help="world YAML files")
    p.add_argument("--columns", type=int, default=3)
    p.add_argument("--out", required=True, help="PNG path")
    p.add_argument("--dpi", type=int, default=110)
    args = p.parse_args(argv)
    if args.columns < 1:
        ec.fail("--columns must be >= 1")
    try:
        worlds = []
        for path in args.worlds:
            w = ec.load_yaml(path, "world")
            rects, circles = shapes(w, path)
            worlds.append((w, rects, circles, pt.region_outlines(w, path)))
    except ec.UsageError as e:
        ec.fail(str(e))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Polygon

    rows = int(math.ceil(len(worlds) / float(args.columns)))
    fig, axes = plt.subplots(rows, args.columns, figsize=(4.2 * args.columns, 4.2 * rows), squeeze=False)
    for ax in axes.flat:
        ax.axis("off")
    for ax, (world, walls, circles, regions) in zip(axes.flat, worlds):
        ax.axis("on")
        for rect in walls:
            ax.add_patch(Polygon(pt.rectangle_corners(*rect), closed=True, facecolor="0.35", edgecolor="0.2", lw=0.5))
        for cx, cy, r in circles:
            ax.add_patch(Circle((cx, cy), r, facecolor="0.35", edgecolor="0.2", lw=0.5))
        for _, pts in regions:
            ax.add_patch(Polygon(pts, closed=True, fill=False, edgecolor="tab:blue", linestyle="--", linewidth=0.8))
        for s in world.get("starts") or []:
            x, y, yaw = s["pose"]
            ax.plot([x], [y], marker=(3, 0, math.degrees(yaw) - 90), markersize=8, color="tab:green", linestyle="none")
        xs = [c[0] for rect in walls for c in pt.rectangle_corners(*rect)] + [c[0] for c in circles]
        ys = [c[1] for rect in walls for c in pt.rectangle_corners(*rect)] + [c[1] for c in circles]
        ax.set_xlim(min(xs) - 0.3, max(xs) + 0.3)
        ax.set_ylim(min(ys) - 0.3, max(ys) + 0.3)
        ax.set_aspect("equal")
        ax.grid(alpha=0.25)
        ax.tick_params(labelsize=7)
        ax.set_title(str(world.get("name", "?")), fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=args.dpi)
    print(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
