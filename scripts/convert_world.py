#!/usr/bin/env python3
"""Converts a public robot-simulation world into this package's world YAML (worlds/README.md):
a Gazebo SDF world (boxes, cylinders, spheres; model:// includes resolved) or an occupancy-grid
map (map_server YAML + PGM/PNG; occupied cells merged into rectangles). Starts are placed
automatically: 0.5 m from a wall on the robot's right, heading along it, the footprint at least
--clearance from every wall, spread over the world, deterministic.

    convert_world.py sdf small_office.world --model-path models --name pal_small_office --out x.yaml
    convert_world.py grid hospital_section.yaml --name hospital --out hospital.yaml

The scan plane is taken at z = 0.17 m in the world (the LDS-01 0.132 m above base_footprint plus
the base's height off the floor); a part is kept when it crosses that plane or reaches below the
robot's top (0.141 m) and above the floor (0.02 m). What is dropped, and why, is printed.
Exit status: 0 on success, 2 on bad usage or input it cannot read (the message names the file).
"""
import argparse
import collections
import math
import os
import sys

try:
    from wallfollow_rl import grid_world, sdf_world, world_geometry
except ImportError:
    # Run from a source tree whose workspace is not sourced: the package is in ../python.
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), os.pardir, "python"))
    sys.modules.pop("wallfollow_rl", None)
    from wallfollow_rl import grid_world, sdf_world, world_geometry

ConvertError = sdf_world.ConvertError


def _num(v, digits=6):
    """Fixed point (YAML 1.1 readers take 1e-06 for a string), trailing zeros off."""
    text = ("%.*f" % (digits, round(v, digits))).rstrip("0")
    text = text + "0" if text.endswith(".") else text
    return "0.0" if text in ("-0.0", "0.0") else text


def _yaml_text(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _unique_names(walls):
    seen = collections.Counter()
    for w in walls:
        base = "".join(ch if ch.isalnum() or ch in "_/-." else "_" for ch in w["name"])
        seen[base] += 1
        w["name"] = base if seen[base] == 1 else "%s_%d" % (base, seen[base])


def world_yaml(name, description, walls, starts):
    lines = ["name: %s" % name, "description: %s" % _yaml_text(description), "walls:"]
    for w in walls:
        if "box" in w:
            cx, cy, sx, sy, yaw = w["box"]
            lines.append("  - {name: %s, box: {center: [%s, %s], size: [%s, %s], yaw: %s}}"
                         % (_yaml_text(w["name"]), _num(cx), _num(cy), _num(sx), _num(sy), _num(yaw, 9)))
        else:
            cx, cy, r = w["circle"]
            lines.append("  - {name: %s, circle: {center: [%s, %s], radius: %s}}"
                         % (_yaml_text(w["name"]), _num(cx), _num(cy), _num(r)))
    lines.append("starts:")
    for i, (x, y, yaw) in enumerate(starts):
        yaw = 0.0 if abs(yaw) < 1e-13 else yaw  # not -0.0
        lines.append("  - {name: s%d, pose: [%.9f, %.9f, %.12f]}" % (i + 1, x, y, yaw))
    return "\n".join(lines) + "\n"


def _crop(walls, dropped, box):
    x0, y0, x1, y1 = box
    kept = []
    for w in walls:
        cx, cy = (w["box"] if "box" in w else w["circle"])[:2]
        if x0 <= cx <= x1 and y0 <= cy <= y1:
            kept.append(w)
        else:
            dropped.append((w["name"], "outside --crop"))
    return kept


def _rounded(walls):
    for w in walls:
        if "box" in w:
            cx, cy, sx, sy, yaw = w["box"]
            w["box"] = (round(cx, 6), round(cy, 6), round(sx, 6), round(sy, 6), round(yaw, 9))
        else:
            w["circle"] = tuple(round(v, 6) for v in w["circle"])
    return walls


def convert(args):
    dropped = []
    inside = None
    if args.kind == "sdf":
        reader = sdf_world.SdfReader([p for p in args.model_path.split(":") if p], args.robot_height,
                                     args.scan_height, args.floor)
        reader.read(args.input)
        walls, dropped = reader.walls, reader.dropped
        for model, fell in reader.settled:
            print("  %s is not static: put on the floor (%.3f m down)" % (model, fell))
    else:
        walls, on_free, shape = grid_world.grid_walls(args.input, args.unknown == "wall")

        def inside(x, y, yaw):  # the whole footprint on free (known) cells
            return on_free(x, y) and all(on_free(px, py) for px, py in world_geometry.footprint_corners(x, y, yaw))
    for prefix in args.exclude:
        keep = [w for w in walls if not w["name"].startswith(prefix)]
        dropped += [(w["name"], "excluded (--exclude %s)" % prefix) for w in walls if w["name"].startswith(prefix)]
        walls = keep
    if args.crop:
        walls = _crop(walls, dropped, args.crop)
    if not walls:
        raise ConvertError("%s: no wall left to convert" % args.input)
    _unique_names(walls)
    walls = _rounded(walls)
    starts = world_geometry.place_starts(walls, args.starts, args.clearance, inside=inside)
    if len(starts) < args.min_starts:
        raise ConvertError("%s: only %d valid starts (at least %d wanted): no long enough free wall faces"
                           % (args.input, len(starts), args.min_starts))
    return walls, dropped, starts


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("kind", choices=["sdf", "grid"], help="an SDF world or model file, or a map_server map YAML")
    parser.add_argument("input")
    parser.add_argument("--name", required=True, help="the world's name")
    parser.add_argument("--out", required=True, help="the world YAML to write")
    parser.add_argument("--description", default="", help="put first in the world's description")
    parser.add_argument("--model-path", default=os.environ.get("GAZEBO_MODEL_PATH", ""),
                        help="directories holding model://name folders, ':'-separated (default $GAZEBO_MODEL_PATH)")
    parser.add_argument("--unknown", choices=["free", "wall"], default="free", help="grid: unknown cells are")
    parser.add_argument("--exclude", action="append", default=[], metavar="PREFIX",
                        help="drop the walls whose name starts with PREFIX (repeatable)")
    parser.add_argument("--crop", type=float, nargs=4, metavar=("X0", "Y0", "X1", "Y1"),
                        help="keep only walls whose centre lies in this box (m)")
    parser.add_argument("--starts", type=int, default=8, help="starts to place (6-12; default 8)")
    parser.add_argument("--min-starts", type=int, default=6, help="fail when fewer valid starts exist")
    parser.add_argument("--clearance", type=float, default=0.15, help="footprint to every wall, m")
    parser.add_argument("--floor", type=float, default=0.0,
                        help="sdf: z of the floor the robot drives on (m); heights count from it")
    parser.add_argument("--robot-height", type=float, default=0.141, help="m; parts lower down are kept")
    parser.add_argument("--scan-height", type=float, default=0.17, help="m; parts crossing it are kept")
    args = parser.parse_args(argv)
    if not 1 <= args.starts <= 12 or args.min_starts > args.starts:
        parser.error("--starts must be 1-12 and at least --min-starts")
    try:
        walls, dropped, starts = convert(args)
    except ConvertError as e:
        print("convert_world: %s" % e, file=sys.stderr)
        return 2
    boxes = sum(1 for w in walls if "box" in w)
    reasons = collections.Counter(why for _, why in dropped)
    summary = "%d boxes, %d circles, %d starts" % (boxes, len(walls) - boxes, len(starts))
    description = (args.description + " " if args.description else "") + \
        "Converted by convert_world.py (%s %s): %s; dropped: %s." % (
            args.kind, os.path.basename(args.input), summary,
            ", ".join("%d %s" % (n, why) for why, n in sorted(reasons.items())) or "nothing")
    text = world_yaml(args.name, description, walls, starts)
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, args.out)
    print("%s: %s" % (args.out, summary))
    for why, n in sorted(reasons.items()):
        print("  dropped %d: %s (%s)" % (n, why, ", ".join(sorted(nm for nm, w in dropped if w == why)[:6]) +
                                        (", ..." if n > 6 else "")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
