"""Reads an occupancy-grid map (map_server's YAML + PGM/PNG image) into box walls for
scripts/convert_world.py.

A pixel is occupied when its occupancy (255 - grey) / 255 (grey / 255 with `negate: 1`; a colour
pixel's grey is the mean of its channels, as map_server's) exceeds `occupied_thresh`, free below
`free_thresh`, unknown between. Occupied cells merge into rectangles: each row splits into runs of
occupied cells, and a run exactly below a rectangle's run extends it downwards (greedy row-run
merging), so a straight wall of any thickness is one box.
"""
import math
import os

import numpy as np
import yaml

from wallfollow_rl.sdf_world import ConvertError

MAP_KEYS = {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"}


def _read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    tokens, pos = [], 0
    while len(tokens) < 4:
        while pos < len(data) and data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            while pos < len(data) and data[pos:pos + 1] != b"\n":
                pos += 1
            continue
        start = pos
        while pos < len(data) and not data[pos:pos + 1].isspace():
            pos += 1
        if start == pos:
            raise ConvertError("%s: truncated PGM header" % path)
        tokens.append(data[start:pos])
    if tokens[0] != b"P5":
        raise ConvertError("%s: not a binary PGM (P5) image" % path)
    try:
        w, h, maxval = int(tokens[1]), int(tokens[2]), int(tokens[3])
    except ValueError:
        raise ConvertError("%s: bad PGM header" % path)
    if maxval != 255 or len(data) < pos + 1 + w * h:
        raise ConvertError("%s: only 8-bit PGM images of w x h bytes are supported" % path)
    return np.frombuffer(data, dtype=np.uint8, count=w * h, offset=pos + 1).reshape(h, w).astype(float)


def _read_image(path):
    if not os.path.isfile(path):
        raise ConvertError("%s: no such image" % path)
    if path.lower().endswith(".pgm"):
        return _read_pgm(path)
    try:
        from PIL import Image
        with Image.open(path) as im:
            rgb = np.asarray(im.convert("RGB"), dtype=float)
    except OSError as e:
        raise ConvertError("%s: cannot read the image: %s" % (path, e))
    return rgb.mean(axis=2)


def read_map(yaml_path):
    """(occupancy class per cell: 1 occupied, 0 free, -1 unknown, row 0 at the top; resolution; origin)."""
    if not os.path.isfile(yaml_path):
        raise ConvertError("%s: no such file" % yaml_path)
    try:
        with open(yaml_path) as f:
            meta = yaml.safe_load(f)
    except yaml.YAMLError as e:
        raise ConvertError("%s: not YAML: %s" % (yaml_path, e))
    if not isinstance(meta, dict):
        raise ConvertError("%s: not a map_server map (a mapping with image, resolution, origin)" % yaml_path)
    for key in meta:
        if key not in MAP_KEYS:
            raise ConvertError("%s: %s: unknown key" % (yaml_path, key))
    for key in ("image", "resolution", "origin"):
        if key not in meta:
            raise ConvertError("%s: %s: missing" % (yaml_path, key))
    res = meta["resolution"]
    if not isinstance(res, (int, float)) or not res > 0:
        raise ConvertError("%s: resolution: must be a number > 0" % yaml_path)
    origin = meta["origin"]
    if not isinstance(origin, list) or len(origin) != 3 or not all(isinstance(v, (int, float)) for v in origin):
        raise ConvertError("%s: origin: must be [x, y, yaw]" % yaml_path)
    grey = _read_image(os.path.join(os.path.dirname(yaml_path), str(meta["image"])))
    occ = grey / 255.0 if meta.get("negate", 0) else (255.0 - grey) / 255.0
    occupied, free = float(meta.get("occupied_thresh", 0.65)), float(meta.get("free_thresh", 0.196))
    cls = np.where(occ > occupied, 1, np.where(occ < free, 0, -1))
    return cls, float(res), [float(v) for v in origin]


def merge_cells(mask):
    """Rectangles (col, row, width, height) covering the True cells exactly, by row runs."""
    rects, open_runs = [], {}  # (c0, c1) -> index in rects of the rectangle ending on the last row
    for r, row in enumerate(mask):
        padded = np.concatenate(([False], row, [False]))
        edges = np.flatnonzero(padded[1:] != padded[:-1])
        runs = list(zip(edges[0::2], edges[1::2]))
        still = {}
        for c0, c1 in runs:
            key = (int(c0), int(c1))
            if key in open_runs:
                rects[open_runs[key]][3] += 1
                still[key] = open_runs[key]
            else:
                rects.append([key[0], r, key[1] - key[0], 1])
                still[key] = len(rects) - 1
        open_runs = still
    return [tuple(x) for x in rects]


def grid_walls(yaml_path, unknown_is_wall=False):
    """Box walls of the map, and a test of whether a point is on a free cell."""
    cls, res, (ox, oy, oyaw) = read_map(yaml_path)
    mask = (cls == 1) | ((cls == -1) if unknown_is_wall else False)
    h = cls.shape[0]
    c, s = math.cos(oyaw), math.sin(oyaw)
    walls = []
    for i, (col, row, w, hh) in enumerate(merge_cells(mask)):
        # map_server: the origin is the lower-left pixel's corner, image row 0 is the top.
        lx, ly = (col + w / 2) * res, (h - row - hh / 2) * res
        walls.append({"name": "cells%d" % (i + 1),
                      "box": (round(ox + c * lx - s * ly, 6), round(oy + s * lx + c * ly, 6),
                              round(w * res, 6), round(hh * res, 6), oyaw)})

    def on_free_cell(x, y):
        dx, dy = x - ox, y - oy
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        col, row = int(math.floor(lx / res)), h - 1 - int(math.floor(ly / res))
        return 0 <= row < h and 0 <= col < cls.shape[1] and cls[row, col] == 0

    return walls, on_free_cell, cls.shape
