"""Reads a Gazebo SDF world (or one model) into plan-view walls for scripts/convert_world.py.

Kept: every box, cylinder and sphere collision whose vertical extent the robot (0 to
`robot_height` above the floor) would hit, or that the scan plane (`scan_height`) crosses. A box
becomes a `box` wall with its yaw, a cylinder or sphere a `circle`. `model://name` includes are
looked up in the model path (each directory holding `name/model.config` or `name/model.sdf`), and
poses compose through world, include, model, nested model, link and collision. A world's `<state>`
(what Gazebo saved) places its models, as Gazebo does on load. Only yaw composes in plan: a part
whose roll or pitch (of its own or of any frame above it) is not about 0 is skipped and reported,
as are meshes, polylines and other geometry a plan cannot hold.
"""
import math
import os
import re
import xml.etree.ElementTree as ET

TILT_TOLERANCE = 1e-3  # rad: roll or pitch below this counts as level
FLOOR_LEVEL = 0.02  # m: a part entirely below this is the floor or a mat (the robot drives over it)
SETTLE_TOLERANCE = 1e-3  # m: a loose model whose lowest part is higher than this ...
SETTLE_MAX = 0.05  # m: ... but not higher than this falls to the floor (higher up it rests on something)


class ConvertError(Exception):
    """Input the converter cannot read; the message names the file and the element."""


class Pose:
    """x, y, z, yaw, and whether any frame on the way was tilted (roll or pitch not about 0)."""

    def __init__(self, x=0.0, y=0.0, z=0.0, yaw=0.0, tilted=False):
        self.x, self.y, self.z, self.yaw, self.tilted = x, y, z, yaw, tilted

    def compose(self, child):
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return Pose(self.x + c * child.x - s * child.y, self.y + s * child.x + c * child.y, self.z + child.z,
                    self.yaw + child.yaw, self.tilted or child.tilted)


def _numbers(elem, count, where):
    try:
        values = [float(v) for v in (elem.text or "").split()]
    except ValueError:
        raise ConvertError("%s: <%s> '%s' is not %d numbers" % (where, elem.tag, (elem.text or "").strip(), count))
    if len(values) != count or not all(math.isfinite(v) for v in values):
        raise ConvertError("%s: <%s> '%s' is not %d finite numbers" % (where, elem.tag, (elem.text or "").strip(),
                                                                        count))
    return values


def _pose_of(elem, where):
    p = elem.find("pose")
    if p is None:
        return Pose()
    frame = p.get("relative_to") or p.get("frame")
    if frame:
        raise ConvertError("%s: <pose relative_to='%s'>: only poses relative to the parent frame are supported"
                           % (where, frame))
    x, y, z, roll, pitch, yaw = _numbers(p, 6, where)
    return Pose(x, y, z, yaw, abs(math.remainder(roll, 2 * math.pi)) > TILT_TOLERANCE or
                abs(math.remainder(pitch, 2 * math.pi)) > TILT_TOLERANCE)


def _parse(path):
    if not os.path.isfile(path):
        raise ConvertError("%s: no such file" % path)
    try:
        with open(path, "rb") as f:
            text = f.read()
        # Gazebo's parser accepts an XML declaration after a comment (gazebo's cafe.world has one).
        return ET.fromstring(re.sub(rb"<\?xml[^>]*\?>", b"", text))
    except ET.ParseError as e:
        raise ConvertError("%s: not XML: %s" % (path, e))


class SdfReader:
    def __init__(self, model_path, robot_height=0.141, scan_height=0.17, floor=0.0):
        self.model_path = model_path
        self.floor = floor  # z of the floor the robot drives on; heights count from it
        self.robot_height, self.scan_height = robot_height, scan_height
        self.walls = []  # {"name", "box"|"circle"}
        self.dropped = []  # (name, why)
        self.sources = []  # every file read: the world and each included model
        self.settled = []  # (model, metres it fell): loose models put on the floor
        self._pending = []  # the current top-level model's parts, before it settles

    def read(self, path):
        root = _parse(path)
        self.sources.append(path)
        if root.tag != "sdf":
            raise ConvertError("%s: the root element is <%s>, not <sdf>" % (path, root.tag))
        world = root.find("world")
        if world is None:
            model = root.find("model")
            if model is None:
                raise ConvertError("%s: <sdf> holds neither <world> nor <model>" % path)
            self._model(model, Pose(), model.get("name", "model"), path)
            self._settle(True, model.get("name", "model"))
            return
        state = {}
        for m in world.findall("state/model"):
            if m.find("pose") is not None:
                state[m.get("name")] = _pose_of(m, "%s: <state> model '%s'" % (path, m.get("name")))
        for child in world:
            if child.tag == "model":
                name = child.get("name", "model")
                pose = state.get(name) or _pose_of(child, "%s: model '%s'" % (path, name))
                self._model(child, pose, name, path, placed=True)
                self._settle(_is_static(child), name)
            elif child.tag == "actor":
                self.dropped.append((child.get("name", "actor"), "actor (it moves)"))
            elif child.tag == "population":
                self.dropped.append((child.get("name", "population"), "population (not expanded)"))
            elif child.tag == "include":
                model = self._include(child, Pose(), path, state)
                if model is not None:
                    self._settle(_is_static(model) or _is_static(child), model.get("name"))

    def _resolve(self, uri, where):
        if not uri.startswith("model://"):
            raise ConvertError("%s: <uri>%s</uri>: only model:// URIs are supported" % (where, uri))
        rest = uri[len("model://"):].strip("/")
        name = rest.split("/")[0]
        for d in self.model_path:
            folder = os.path.join(d, name)
            config = os.path.join(folder, "model.config")
            if os.path.isfile(config):
                sdfs = _parse(config).findall("sdf")
                if not sdfs:
                    raise ConvertError("%s: no <sdf> file named" % config)
                best = max(sdfs, key=lambda e: [int(v) for v in e.get("version", "0").split(".") if v.isdigit()])
                return os.path.join(folder, (best.text or "").strip())
            if os.path.isfile(os.path.join(folder, "model.sdf")):
                return os.path.join(folder, "model.sdf")
        raise ConvertError("%s: %s not found in the model path (%s)" % (where, uri, ":".join(self.model_path)
                                                                       or "empty: give --model-path"))

    def _include(self, inc, parent, where, state=None, prefix=""):
        uri_elem = inc.find("uri")
        if uri_elem is None or not (uri_elem.text or "").strip():
            raise ConvertError("%s: <include> without <uri>" % where)
        uri = uri_elem.text.strip()
        path = self._resolve(uri, where)
        root = _parse(path)
        self.sources.append(path)
        model = root.find("model")
        if model is None:
            if root.find("light") is not None:
                self.dropped.append((uri, "light"))
                return
            raise ConvertError("%s: %s holds no <model>" % (where, path))
        name = prefix + (inc.findtext("name") or model.get("name", "model")).strip()
        # The include's pose (or a world's <state>) overrides the model's own, as in Gazebo.
        own = (state or {}).get(name)
        if own is None:
            source = inc if inc.find("pose") is not None else model
            own = parent.compose(_pose_of(source, "%s: <include> %s" % (where, uri)))
        self._model(model, own, name, path, placed=True)
        return model

    def _model(self, model, pose, name, where, placed=False):
        if not placed:
            pose = pose.compose(_pose_of(model, "%s: model '%s'" % (where, name)))
        for child in model:
            if child.tag == "model":
                cname = "%s/%s" % (name, child.get("name", "model"))
                self._model(child, pose, cname, where)
            elif child.tag == "include":
                self._include(child, pose, where, prefix=name + "/")
            elif child.tag == "link":
                lname = "%s/%s" % (name, child.get("name", "link"))
                lpose = pose.compose(_pose_of(child, "%s: link '%s'" % (where, lname)))
                for col in child.findall("collision"):
                    cname = "%s/%s" % (lname, col.get("name", "collision"))
                    self._collision(col, lpose.compose(_pose_of(col, "%s: collision '%s'" % (where, cname))),
                                    cname, where)

    def _collision(self, col, pose, name, where):
        geometry = col.find("geometry")
        shape = geometry[0] if geometry is not None and len(geometry) else None
        if shape is None:
            raise ConvertError("%s: collision '%s' has no <geometry>" % (where, name))
        at = "%s: collision '%s'" % (where, name)
        if shape.tag == "plane":
            self.dropped.append((name, "plane (the floor)"))
            return
        if shape.tag == "box":
            sx, sy, sz = _numbers(_child(shape, "size", at), 3, at)
            half_height = sz / 2
        elif shape.tag == "cylinder":
            r = _numbers(_child(shape, "radius", at), 1, at)[0]
            half_height = _numbers(_child(shape, "length", at), 1, at)[0] / 2
        elif shape.tag == "sphere":
            r = _numbers(_child(shape, "radius", at), 1, at)[0]
            half_height = r
        else:
            self.dropped.append((name, "%s geometry (not a box, cylinder or sphere)" % shape.tag))
            return
        if pose.tilted:
            self.dropped.append((name, "tilted %s (roll or pitch not 0)" % shape.tag))
            return
        if shape.tag == "box" and (sx <= 0 or sy <= 0):
            raise ConvertError("%s: box size %g %g must be > 0" % (at, sx, sy))
        if shape.tag != "box" and r <= 0:
            raise ConvertError("%s: radius must be > 0" % at)
        self._pending.append({"name": name, "tag": shape.tag, "pose": pose, "half_height": half_height,
                              "size": (sx, sy) if shape.tag == "box" else None,
                              "radius": r if shape.tag != "box" else None})

    def _settle(self, static, name):
        """A model that is not static and hovers just above the floor falls onto it, as Gazebo's
        physics would at the start (gazebo's cafe.world includes its tables 1 cm up); one further up
        stands on something (a can on a table) and stays."""
        parts = self._pending
        lowest = min((p["pose"].z - p["half_height"] - self.floor for p in parts), default=0.0)
        if not static and SETTLE_TOLERANCE < lowest <= SETTLE_MAX:
            self.settled.append((name, lowest))
            for p in parts:
                p["pose"].z -= lowest
        for p in parts:
            self._keep_or_drop(p)
        self._pending = []

    def _keep_or_drop(self, part):
        name, tag, pose = part["name"], part["tag"], part["pose"]
        low, high = pose.z - part["half_height"] - self.floor, pose.z + part["half_height"] - self.floor
        hits_robot = low < self.robot_height and high > FLOOR_LEVEL
        in_scan = low <= self.scan_height <= high
        if not (hits_robot or in_scan):
            why = "below %.2f m (the floor)" % FLOOR_LEVEL if high <= FLOOR_LEVEL else "above the robot and the scan plane"
            self.dropped.append((name, "%s %s" % (tag, why)))
        elif tag == "box":
            sx, sy = part["size"]
            self.walls.append({"name": name, "box": (pose.x, pose.y, sx, sy, math.remainder(pose.yaw, 2 * math.pi))})
        else:
            r = part["radius"]
            if tag == "sphere":  # the widest circle the robot's height or the scan plane cuts
                centre = pose.z - self.floor
                z = min(max(centre, low, 0.0), high, max(self.robot_height, self.scan_height))
                r = math.sqrt(max(0.0, r * r - (z - centre) ** 2))
            self.walls.append({"name": name, "circle": (pose.x, pose.y, r)})


def _is_static(elem):
    return (elem.findtext("static") or "").strip().lower() in ("1", "true")


def _child(elem, tag, where):
    c = elem.find(tag)
    if c is None:
        raise ConvertError("%s: <%s> without <%s>" % (where, elem.tag, tag))
    return c
