"""suite.py --pictures: the worst start of a variant's tables on a world set, beside the PD.

The worst start is chosen from the per-start lines of the evaluation logs the suite already wrote
(one per seed): a start that crashed, the earliest crash first; if none crashed, the least time in
band; ties go to the lower seed, then the start name, then the world's place in the set. That one
start is driven again with --trajectory by the table (its seed) and by the PD (the same seed and
condition flags), and plot_trajectory.py draws both paths over the world.
"""
import os
import re
import subprocess
import sys
import threading

HERE = os.path.dirname(os.path.abspath(__file__))
PACKAGE = os.path.dirname(HERE)
# The source tree's script, else the one installed beside this file.
PLOT = next((p for p in (os.path.join(PACKAGE, "scripts", "plot_trajectory.py"), os.path.join(HERE, "plot_trajectory.py"))
             if os.path.isfile(p)), os.path.join(PACKAGE, "scripts", "plot_trajectory.py"))
# As src/core/sim/world_families.cpp lists them: families:A-B expands seed by seed in this order.
FAMILIES = ["polygon", "pillars", "clutter", "furniture", "floorplan", "curved"]
# greedy_evaluation.cpp's line per start and, before a world's starts when a set has several, its name.
START_LINE = re.compile(r"^  (\S+) from (\S+)\s+([\d.]+) s\s+(collision|time_limit)\s+([\d.]+) m\s+laps (\d+)\s+"
                        r"band\s+([\d.]+) %")
WORLD_LINE = re.compile(r"^world (\S+)\s*$")
WORLD_COUNT = re.compile(r"greedy summary: controller \S+\s+worlds (\d+)")


class PictureError(Exception):
    """A log or a run the pictures need is missing or unreadable: one line naming the file."""


def world_items(world_set):
    """The worlds of an --eval-world list one by one, in train_fast's order (world_list.cpp), each
    an item train_fast accepts alone: a path, a bare name, gen:N or FAMILY:N."""
    items = []
    for item in [i for i in world_set.split(",") if i]:
        prefix, _, rest = item.partition(":")
        if prefix in ["gen", "families"] + FAMILIES and rest:
            a, _, b = rest.partition("-")
            try:
                seeds = range(int(a), int(b or a) + 1)
            except ValueError:
                raise PictureError("world set item %s: expected %s:A-B" % (item, prefix))
            families = FAMILIES if prefix == "families" else [prefix]
            items.extend("%s:%d" % (f, s) for s in seeds for f in families)
        elif prefix == "dir" and rest:
            if not os.path.isdir(rest):
                raise PictureError("world set item %s: no directory %s" % (item, rest))
            items.extend(sorted(os.path.join(rest, n) for n in os.listdir(rest) if n.endswith(".yaml") and n != ".yaml"))
        else:
            items.append(item)
    return items


def starts_of_log(path, world_set):
    """The per-start lines of one evaluation log as dicts: world (an item of the set), world_index,
    start, seconds, crashed, band (%)."""
    if not os.path.isfile(path):
        raise PictureError("no evaluation log %s" % path)
    with open(path) as f:
        lines = f.read().splitlines()
    items = world_items(world_set)
    count = next((int(m.group(1)) for m in map(WORLD_COUNT.search, lines) if m), None)
    if count is not None and count != len(items):
        raise PictureError("%s evaluated %d worlds, its world set %s has %d" % (path, count, world_set, len(items)))
    index = 0 if len(items) == 1 else -1
    out = []
    for line in lines:
        m = WORLD_LINE.match(line)
        if m:
            index += 1
            if index >= len(items):
                raise PictureError("%s names more worlds than its world set %s has" % (path, world_set))
            # A generated world is named after its item (gen:5 is gen_5): a check of the order.
            prefix, _, seed = items[index].partition(":")
            if prefix in ["gen"] + FAMILIES and m.group(1) != "%s_%s" % (prefix, seed):
                raise PictureError("%s: world %d is %s, its world set %s says %s" % (
                    path, index + 1, m.group(1), world_set, items[index]))
            continue
        m = START_LINE.match(line)
        if m:
            if index < 0:
                raise PictureError("%s: a start line before the first 'world' line" % path)
            out.append({"world": items[index], "world_index": index, "start": m.group(2),
                        "seconds": float(m.group(3)), "crashed": m.group(4) == "collision",
                        "band": float(m.group(7))})
    if not out:
        raise PictureError("no per-start lines in %s" % path)
    return out


def worst_start(runs):
    """The worst of per-start results (dicts with seed, start, world_index, crashed, seconds, band)."""
    return min(runs, key=lambda r: (0 if r["crashed"] else 1, r["seconds"] if r["crashed"] else r["band"],
                                    r["seed"], r["start"], r["world_index"]))


def outcome(run):
    if run["crashed"]:
        return "crashed after %.*f s" % (0 if run["seconds"] >= 10 else 1, run["seconds"])
    return "%.0f s, %.0f %% in band" % (run["seconds"], run["band"])


def world_label(item):
    return os.path.basename(item)[:-5] if item.endswith(".yaml") else item


def world_file(item, tool, folder):
    """A YAML file of the world for plot_trajectory.py: generated worlds are written by generate_world."""
    prefix, _, seed = item.partition(":")
    if prefix not in ["gen"] + FAMILIES or not seed.isdigit():
        # A bare name (no '/', no '.') is worlds/NAME.yaml of the package, as world.cpp resolves it.
        bare = "/" not in item and "." not in item
        path = os.path.join(PACKAGE, "worlds", item + ".yaml") if bare else item
        if not os.path.isfile(path):
            raise PictureError("world file %s does not exist" % path)
        return path
    path = os.path.join(folder, "%s_%s.yaml" % (prefix, seed))
    # Written aside, then moved: two pictures of one world (in two sets) may want it at once.
    part = "%s.%d_%d.yaml" % (path[:-5], os.getpid(), threading.get_ident())
    os.makedirs(folder, exist_ok=True)
    cmd = tool("generate_world") + ([] if prefix == "gen" else ["--family", prefix]) + ["--seed", seed, "--out", part]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    if r.returncode != 0 or not os.path.isfile(part):
        last = (r.stdout.strip().splitlines() or ["exit %d" % r.returncode])[-1]
        raise PictureError("generate_world could not write %s: %s" % (path, last))
    os.replace(part, path)
    return path


def drive_once(tool, base, controller_flags, log, csv):
    """One start driven with --trajectory; its per-start result (as starts_of_log's)."""
    cmd = tool("train_fast") + base + controller_flags + ["--trajectory", csv]
    with open(log, "w") as f:
        f.write(" ".join(cmd) + "\n")
        f.flush()
        r = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        raise PictureError("train_fast failed (exit %d); log: %s" % (r.returncode, log))
    with open(log) as f:
        ms = [START_LINE.match(line) for line in f.read().splitlines()]
    ms = [m for m in ms if m]
    if len(ms) != 1:
        raise PictureError("%s: expected one per-start line, found %d" % (log, len(ms)))
    m = ms[0]
    return {"seconds": float(m.group(3)), "crashed": m.group(4) == "collision", "band": float(m.group(7))}


def picture(tool, out, suite, world_set, condition, variant, runs):
    """Chooses the worst of `runs` (every seed's per-start results), drives it again with the table
    and the PD and draws both: the `worst` entry of results.json."""
    w = worst_start(runs)
    safe = re.sub(r"[^A-Za-z0-9_.-]", "_", "%s__%s" % (world_set, variant))
    folder = os.path.join(out, "pictures", re.sub(r"[^A-Za-z0-9_.-]", "_", condition))
    os.makedirs(folder, exist_ok=True)
    base = ["--quiet", "--episodes", "0", "--seed", str(w["seed"]), "--eval", str(suite["seconds"]),
            "--eval-world", w["world"], "--eval-start", w["start"]] + suite["conditions"][condition]
    stem = os.path.join(folder, safe)
    table = drive_once(tool, base, ["--table", w["table"]], stem + ".table.txt", stem + ".table.csv")
    pd = drive_once(tool, base, ["--controller", "pd"], stem + ".pd.txt", stem + ".pd.csv")
    logged = {k: w[k] for k in ("seconds", "crashed", "band")}
    if table != logged:
        print("suite: warning: %s from %s (seed %d) gave %s again, its log %s says %s (a stale log?)" % (
            world_label(w["world"]), w["start"], w["seed"], outcome(table), w["log"], outcome(logged)),
            file=sys.stderr)
    world = world_file(w["world"], tool, os.path.join(out, "pictures", "worlds"))
    png = stem + ".png"
    title = "%s, start %s, seed %d, %s\n%s: %s  |  PD: %s" % (
        world_label(w["world"]), w["start"], w["seed"], condition, variant, outcome(table), outcome(pd))
    cmd = [sys.executable, PLOT, stem + ".table.csv", "--world", world, "--out", png, "--title", title,
           "--label", "%s (seed %d)" % (variant, w["seed"]), "--also", "PD=" + stem + ".pd.csv"]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    if r.returncode != 0:
        last = (r.stdout.strip().splitlines() or ["exit %d" % r.returncode])[-1]
        raise PictureError("plot_trajectory.py could not draw %s: %s" % (png, last))
    return {"world": w["world"], "start": w["start"], "seed": w["seed"], "log": logged,
            "table": dict(table, outcome=outcome(table)), "pd": dict(pd, outcome=outcome(pd)), "picture": png}


def matplotlib_problem():
    """Why plot_trajectory.py could not draw with this Python, or None."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return "--pictures needs matplotlib (apt install python3-matplotlib) for %s" % sys.executable
    return None
