"""Plan-view geometry of converted worlds: walls as boxes and circles, rays against them, the
robot's footprint clearance, and the automatic start placement of scripts/convert_world.py.

A wall is a dict: {"name": str, "box": (cx, cy, sx, sy, yaw)} or {"name": str,
"circle": (cx, cy, r)}, in the world file's units (metres, radians), as worlds/README.md reads them.
"""
import math

import numpy as np

# The Waffle Pi's navigation footprint in the robot frame (worlds/README.md, the footprint rule).
FOOTPRINT = ((-0.205, -0.155), (-0.205, 0.155), (0.077, 0.155), (0.077, -0.155))
WALL_DISTANCE = 0.5  # m, the paper's d_w: a start has the wall this far on its right
ALONG_CHECK = 0.1  # m ahead of and behind a start that the right wall must be as far (parallel)
DISTANCE_TOLERANCE = 1e-6  # m, as test/support/world_checks.hpp
ENCLOSURE_RAYS = 36  # a start sees a wall in every one of these directions (inside the building)
FRONT_FREE = 1.0  # m free ahead over the front sector (+-30 degrees): room to turn before a wall ahead
FRONT_HALF_ANGLE = math.radians(30)


def box_corners(box):
    cx, cy, sx, sy, yaw = box
    c, s = math.cos(yaw), math.sin(yaw)
    return [(cx + c * dx - s * dy, cy + s * dx + c * dy)
            for dx, dy in ((-sx / 2, -sy / 2), (sx / 2, -sy / 2), (sx / 2, sy / 2), (-sx / 2, sy / 2))]


def footprint_corners(x, y, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return [(x + c * fx - s * fy, y + s * fx + c * fy) for fx, fy in FOOTPRINT]


def _segment_distance(p, q, a, b):
    """Distance between segments pq and ab (0 when they cross)."""
    def cross(o, u, v):
        return (u[0] - o[0]) * (v[1] - o[1]) - (u[1] - o[1]) * (v[0] - o[0])

    d1, d2, d3, d4 = cross(a, b, p), cross(a, b, q), cross(p, q, a), cross(p, q, b)
    if ((d1 > 0) != (d2 > 0)) and ((d3 > 0) != (d4 > 0)) and d1 * d2 != 0 and d3 * d4 != 0:
        return 0.0
    return min(_point_segment(p, a, b), _point_segment(q, a, b), _point_segment(a, p, q), _point_segment(b, p, q))


def _point_segment(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    length2 = ax * ax + ay * ay
    t = 0.0 if length2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / length2))
    return math.hypot(p[0] - a[0] - t * ax, p[1] - a[1] - t * ay)


def _inside_convex(p, poly):
    sign = 0
    for i in range(len(poly)):
        a, b = poly[i], poly[(i + 1) % len(poly)]
        c = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        if c != 0:
            if sign == 0:
                sign = 1 if c > 0 else -1
            elif (c > 0) != (sign > 0):
                return False
    return True


def polygon_wall_distance(poly, wall):
    """Distance from a convex polygon to a wall; 0 when they overlap."""
    if "circle" in wall:
        cx, cy, r = wall["circle"]
        if _inside_convex((cx, cy), poly):
            return 0.0
        d = min(_point_segment((cx, cy), poly[i], poly[(i + 1) % len(poly)]) for i in range(len(poly)))
        return max(0.0, d - r)
    corners = box_corners(wall["box"])
    if _inside_convex(poly[0], corners) or _inside_convex(corners[0], poly):
        return 0.0
    return min(_segment_distance(poly[i], poly[(i + 1) % len(poly)], corners[j], corners[(j + 1) % 4])
               for i in range(len(poly)) for j in range(4))


class WallIndex:
    """The walls as numpy arrays, for rays and for finding the walls near a point."""

    def __init__(self, walls):
        self.walls = walls
        boxes = [w for w in walls if "box" in w]
        circles = [w for w in walls if "circle" in w]
        self.box_walls, self.circle_walls = boxes, circles
        b = np.array([w["box"] for w in boxes], dtype=float).reshape(-1, 5)
        self.bc = b[:, 0:2]
        self.bhalf = b[:, 2:4] / 2
        self.bcos, self.bsin = np.cos(b[:, 4]), np.sin(b[:, 4])
        self.bradius = np.hypot(self.bhalf[:, 0], self.bhalf[:, 1])
        c = np.array([w["circle"] for w in circles], dtype=float).reshape(-1, 3)
        self.cc, self.cr = c[:, 0:2], c[:, 2]

    def near(self, x, y, reach):
        """Walls whose bounding circle comes within `reach` of (x, y)."""
        db = np.hypot(self.bc[:, 0] - x, self.bc[:, 1] - y) - self.bradius
        dc = np.hypot(self.cc[:, 0] - x, self.cc[:, 1] - y) - self.cr
        return [self.box_walls[i] for i in np.nonzero(db < reach)[0]] + \
               [self.circle_walls[i] for i in np.nonzero(dc < reach)[0]]

    def cast(self, x, y, angle):
        """Range to the first wall along the ray, math.inf when none (a box is a rectangle, a circle exact)."""
        dx, dy = math.cos(angle), math.sin(angle)
        best = math.inf
        if len(self.bc):
            # The ray in each box's frame, then the slab test.
            ox, oy = x - self.bc[:, 0], y - self.bc[:, 1]
            lx, ly = self.bcos * ox + self.bsin * oy, -self.bsin * ox + self.bcos * oy
            ldx, ldy = self.bcos * dx + self.bsin * dy, -self.bsin * dx + self.bcos * dy
            with np.errstate(divide="ignore", invalid="ignore"):
                t1x, t2x = (-self.bhalf[:, 0] - lx) / ldx, (self.bhalf[:, 0] - lx) / ldx
                t1y, t2y = (-self.bhalf[:, 1] - ly) / ldy, (self.bhalf[:, 1] - ly) / ldy
            inside_x = np.abs(lx) <= self.bhalf[:, 0]
            inside_y = np.abs(ly) <= self.bhalf[:, 1]
            tminx = np.where(ldx == 0, np.where(inside_x, -np.inf, np.inf), np.minimum(t1x, t2x))
            tmaxx = np.where(ldx == 0, np.where(inside_x, np.inf, -np.inf), np.maximum(t1x, t2x))
            tminy = np.where(ldy == 0, np.where(inside_y, -np.inf, np.inf), np.minimum(t1y, t2y))
            tmaxy = np.where(ldy == 0, np.where(inside_y, np.inf, -np.inf), np.maximum(t1y, t2y))
            tmin, tmax = np.maximum(tminx, tminy), np.minimum(tmaxx, tmaxy)
            hit = (tmax >= tmin) & (tmax >= 0)
            if hit.any():
                best = min(best, float(np.max([np.zeros(int(hit.sum())), tmin[hit]], axis=0).min()))
        if len(self.cc):
            ox, oy = x - self.cc[:, 0], y - self.cc[:, 1]
            bq = ox * dx + oy * dy
            disc = bq * bq - (ox * ox + oy * oy - self.cr * self.cr)
            ok = disc >= 0
            if ok.any():
                root = np.sqrt(disc[ok])
                t0, t1 = -bq[ok] - root, -bq[ok] + root
                t = np.where(t0 >= 0, t0, np.where(t1 >= 0, 0.0, np.inf))
                best = min(best, float(t.min()))
        return best

    def clearance(self, x, y, yaw, reach):
        """The footprint's distance to the nearest wall, capped at `reach`."""
        poly = footprint_corners(x, y, yaw)
        near = self.near(x, y, reach + 0.26)  # 0.26 m: the footprint's circumradius about the origin
        return min([reach] + [polygon_wall_distance(poly, w) for w in near])


def _face_candidates(walls, spacing):
    """Poses 0.5 m off each straight face of each box, heading along it with the face on the right."""
    for w in walls:
        if "box" not in w:
            continue
        corners = box_corners(w["box"])
        for i in range(4):
            a, b = corners[i], corners[(i + 1) % 4]
            length = math.hypot(b[0] - a[0], b[1] - a[1])
            if length < 2 * ALONG_CHECK:
                continue
            tx, ty = (b[0] - a[0]) / length, (b[1] - a[1]) / length
            nx, ny = ty, -tx  # outward normal: the corners go counter-clockwise
            heading = math.atan2(-nx, ny)  # the normal turned by -90 degrees: the face on the right
            count = max(1, int(length / spacing))
            for k in range(count):
                s = (length - (count - 1) * spacing) / 2 + k * spacing
                px, py = a[0] + tx * s + nx * WALL_DISTANCE, a[1] + ty * s + ny * WALL_DISTANCE
                yield (px, py, heading)


def _right_distance(index, x, y, yaw):
    return index.cast(x, y, yaw - math.pi / 2)


def valid_start(index, x, y, yaw, clearance, inside=None):
    """Whether a pose passes the start rules: footprint `clearance` from every wall, the wall 0.5 m on
    the right here and 0.1 m ahead and behind, 1 m free ahead (a start facing an inside corner at
    the clearance crashes any follower that turns while it drives), walls in every direction
    (inside a building), and `inside(x, y, yaw)` when given."""
    if inside is not None and not inside(x, y, yaw):
        return False
    if index.clearance(x, y, yaw, clearance) < clearance:
        return False
    for d in (0.0, -ALONG_CHECK, ALONG_CHECK):
        if abs(_right_distance(index, x + d * math.cos(yaw), y + d * math.sin(yaw), yaw) - WALL_DISTANCE) > \
                DISTANCE_TOLERANCE / 10:
            return False
    if any(index.cast(x, y, yaw + FRONT_HALF_ANGLE * k / 3) < FRONT_FREE for k in range(-3, 4)):
        return False
    return all(math.isfinite(index.cast(x, y, 2 * math.pi * k / ENCLOSURE_RAYS)) for k in range(ENCLOSURE_RAYS))


def place_starts(walls, count, clearance=0.15, spacing=0.5, min_separation=1.0, inside=None):
    """Up to `count` valid start poses spread over the world: every valid pose 0.5 m off a box face
    (sampled every `spacing` m), then farthest-point selection from the one nearest the walls'
    lower-left corner, no two closer than `min_separation`. Deterministic: no randomness at all."""
    index = WallIndex(walls)
    seen = set()
    candidates = []
    for x, y, yaw in _face_candidates(walls, spacing):
        key = (round(x, 6), round(y, 6), round(yaw, 6))
        if key in seen:
            continue
        seen.add(key)
        if valid_start(index, x, y, yaw, clearance, inside):
            candidates.append((x, y, yaw))
    if not candidates:
        return []
    pts = np.array([(c[0], c[1]) for c in candidates])
    lo = pts.min(axis=0)
    first = int(np.argmin(np.hypot(pts[:, 0] - lo[0], pts[:, 1] - lo[1])))
    chosen = [first]
    dist = np.hypot(pts[:, 0] - pts[first, 0], pts[:, 1] - pts[first, 1])
    while len(chosen) < count:
        nxt = int(np.argmax(dist))
        if dist[nxt] < min_separation:
            break
        chosen.append(nxt)
        dist = np.minimum(dist, np.hypot(pts[:, 0] - pts[nxt, 0], pts[:, 1] - pts[nxt, 1]))
    return [candidates[i] for i in chosen]
