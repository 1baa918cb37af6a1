#!/usr/bin/env python3
"""Refine a learned table's greedy actions by rollouts: coordinate ascent over the most-visited states.

    refine_table.py TABLE --out DIR [--worlds LIST] [--seconds 60] [--conditions 10hz,5hz] [--min-visits 500]
                    [--passes 2] [--jobs N] [--seed 1] [--bin-dir DIR] [-- EXTRA train_fast flags]

The table is driven greedily (train_fast --episodes 0 --eval) from every start of the worlds under
each condition (named as in experiments/suites/validation.yaml: 10hz, 5hz, 10hz_real, 5hz_real; the
real ones add the robot's 100 ms latency and acceleration limits). Then, state by state (the most
visited first, those with at least --min-visits scans), each of the other four actions is made the
state's greedy one and driven again; the best of them is kept when no condition loses a crash-free
start and the mean time in band (0.45-0.55 m) rises by more than 0.1 points. Passes repeat until one changes nothing or --passes are done. The worlds default to the
table's own selection worlds (training.select_worlds), never the validation or test worlds.

Writes DIR/q_table.yaml (the refined table: a kept action's value is set one above the state's best,
the other values are the learned ones) and DIR/refine.csv (one row per kept change), after every kept
change, so that an interrupted run keeps what it found. An experiment
(experiments/README.md), not part of training: train_fast and train.launch do not refine.
"""
import argparse
import concurrent.futures
import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import suite  # noqa: E402  (beside this file: the conditions' flags)

SUMMARY = re.compile(r"greedy summary: .*starts (\d+)\s+crash-free ([\d.]+) %\s+band ([\d.]+) %\s+mean\|d-dw\| ([\d.]+) m")
STATE = re.compile(r"^  - index: (\d+)\s*$")
LABEL = re.compile(r"^    label: (.*)$")
VALUES = re.compile(r"^    q: \[(.*)\]\s*$")
ACTIONS = re.compile(r"^actions: \[(.*)\]\s*$")
MIN_GAIN = 0.1  # points of band a change must add


class Failure(Exception):
    pass


def train_fast(bin_dir):
    if bin_dir:
        return [os.path.join(bin_dir, "train_fast")]
    found = shutil.which("train_fast")
    return [found] if found else ["rosrun", "wallfollow_rl", "train_fast"]


class Table:
    """The states section of a Q-table file, kept as text so that everything else stays byte for byte."""

    def __init__(self, path):
        try:
            with open(path) as f:
                self.lines = f.read().split("\n")
        except OSError as e:
            raise Failure("%s: %s" % (path, e.strerror))
        self.path = path
        self.actions = None
        self.rows = {}  # state -> (line number of its values, label)
        state, label = None, ""
        for n, line in enumerate(self.lines):
            m = ACTIONS.match(line)
            if m:
                self.actions = [a.strip() for a in m.group(1).split(",")]
            m = STATE.match(line)
            if m:
                state, label = int(m.group(1)), ""
                continue
            m = LABEL.match(line)
            if m and state is not None:
                label = m.group(1)
                continue
            m = VALUES.match(line)
            if m and state is not None:
                self.rows[state] = (n, label)
                state = None
        if not self.actions or not self.rows:
            raise Failure("%s: no actions line or no states with values (is it a Q-table file?)" % path)

    def values(self, state):
        return [float(v) for v in VALUES.match(self.lines[self.rows[state][0]]).group(1).split(",")]

    def greedy(self, state):
        q = self.values(state)
        return q.index(max(q))

    def label(self, state):
        return self.rows[state][1]

    def with_greedy(self, state, action):
        """A copy whose greedy action in `state` is `action` (its value one above the state's best)."""
        t = Table.__new__(Table)
        t.path, t.actions, t.rows, t.lines = None, self.actions, self.rows, list(self.lines)
        q = self.values(state)
        q[action] = max(q) + 1.0
        t.lines[self.rows[state][0]] = "    q: [%s]" % ", ".join(repr(v) for v in q)
        return t

    def write(self, path):
        with open(path, "w") as f:
            f.write("\n".join(self.lines))


def select_worlds(path):
    """training.select_worlds of a format-2 table, or None."""
    with open(path) as f:
        for line in f:
            m = re.match(r"^\s+select_worlds: (.*)$", line)
            if m:
                value = m.group(1).strip().strip('"')
                return value or None
    return None


class Judge:
    def __init__(self, args, scratch):
        self.args, self.scratch, self.count = args, scratch, 0

    def drive(self, table_path, condition, trajectory=None):
        a = self.args
        cmd = train_fast(a.bin_dir) + ["--quiet", "--episodes", "0", "--seed", str(a.seed), "--eval", str(a.seconds),
                                       "--eval-world", a.worlds, "--table", table_path]
        # The cores shared out among the parallel drives (train_fast --threads; the same output).
        cmd += a.flags[condition] + ["--threads", str(max(1, (os.cpu_count() or 1) // a.jobs))] + a.extra
        if trajectory:
            cmd += ["--trajectory", trajectory]
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        m = SUMMARY.search(r.stdout)
        if r.returncode != 0 or not m:
            lines = r.stdout.strip().splitlines()
            said = [l for l in lines if l.startswith("train_fast:")] or lines[-1:] or ["no output"]
            raise Failure("train_fast failed (exit %d): %s" % (r.returncode, said[0]))
        return {"starts": int(m.group(1)), "crash_free": float(m.group(2)), "band": float(m.group(3)),
                "error": float(m.group(4))}

    def score(self, table):
        self.count += 1
        path = os.path.join(self.scratch, "candidate_%d.yaml" % self.count)
        table.write(path)
        try:
            return [self.drive(path, c) for c in self.args.conditions]
        finally:
            os.remove(path)


def band(result):
    return sum(r["band"] for r in result) / len(result)


def acceptable(candidate, current):
    """No condition loses a crash-free start, and the mean band rises by more than MIN_GAIN points."""
    for c, k in zip(candidate, current):
        if c["crash_free"] < k["crash_free"]:
            return False
    return band(candidate) > band(current) + MIN_GAIN


def describe(result, conditions):
    return ", ".join("%s %.1f %% crash-free %.1f %% in band" % (c, r["crash_free"], r["band"])
                     for c, r in zip(conditions, result))


def visits_of(trajectory):
    counts = {}
    with open(trajectory, newline="") as f:
        for row in csv.DictReader(f):
            s = int(row["state"])
            counts[s] = counts.get(s, 0) + 1
    return counts


def save(args, table, changes):
    """OUT/q_table.yaml and OUT/refine.csv as they stand, each written whole then renamed."""
    path = os.path.join(args.out, "q_table.yaml")
    table.write(path + ".tmp")
    os.replace(path + ".tmp", path)
    path = os.path.join(args.out, "refine.csv")
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["pass", "state", "label", "scans", "from", "to"] +
                   ["%s_%s" % (k, c) for c in args.conditions for k in ("crash_free", "band", "error")])
        w.writerows(changes)
    os.replace(path + ".tmp", path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("table")
    ap.add_argument("--out", required=True)
    ap.add_argument("--worlds", help="as train_fast --eval-world (default: the table's training.select_worlds)")
    ap.add_argument("--seconds", type=float, default=60.0, help="simulated seconds from each start (default 60)")
    ap.add_argument("--conditions", default="10hz,5hz",
                    help="conditions every candidate is driven under, of experiments/suites/validation.yaml "
                    "(default 10hz,5hz; 10hz_real,5hz_real add the robot's latency and acceleration limits)")
    ap.add_argument("--min-visits", type=int, default=500, help="refine only states seen at least this often")
    ap.add_argument("--passes", type=int, default=2)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--seed", type=int, default=1, help="simulator and scan-noise seed of every drive")
    ap.add_argument("--bin-dir", help="where train_fast is (default: PATH, then rosrun)")
    ap.epilog = "Arguments after -- go to every train_fast drive (e.g. -- --latency 0.1 --accel-limits)."
    argv = list(sys.argv[1:] if argv is None else argv)
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    args = ap.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    args.extra = extra
    try:
        args.flags = suite.load_suite("validation")["conditions"]
    except ValueError as e:
        print("refine_table: %s" % e, file=sys.stderr)
        return 1
    args.conditions = [c for c in args.conditions.split(",") if c]
    unknown = [c for c in args.conditions if c not in args.flags]
    if unknown or not args.conditions:
        ap.error("--conditions: %s (known: %s)" % ("unknown %s" % ", ".join(unknown) if unknown else "none given",
                                                    ", ".join(args.flags)))
    if args.seconds <= 0 or args.passes < 1 or args.min_visits < 1 or args.jobs < 1:
        ap.error("--seconds, --passes, --min-visits and --jobs must be positive")
    try:
        table = Table(args.table)
        if not args.worlds:
            args.worlds = select_worlds(args.table)
            if not args.worlds:
                raise Failure("%s names no training.select_worlds: give --worlds" % args.table)
        os.makedirs(args.out, exist_ok=True)
        with tempfile.TemporaryDirectory(dir=args.out) as scratch:
            judge = Judge(args, scratch)
            trajectory = os.path.join(scratch, "visits.csv")
            current = [judge.drive(args.table, args.conditions[0], trajectory)] + [
                judge.drive(args.table, c) for c in args.conditions[1:]]
            visits = visits_of(trajectory)
            states = [s for s, n in sorted(visits.items(), key=lambda kv: (-kv[1], kv[0]))
                      if n >= args.min_visits and s in table.rows]
            print("refine_table: %s on %s, %g s: %s; %d of %d visited states seen %d times or more" %
                  (args.table, args.worlds, args.seconds, describe(current, args.conditions), len(states), len(visits),
                   args.min_visits), flush=True)
            changes = []
            with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
                for p in range(1, args.passes + 1):
                    kept = 0
                    for i, s in enumerate(states, 1):
                        greedy = table.greedy(s)
                        tries = {a: table.with_greedy(s, a) for a in range(len(table.actions)) if a != greedy}
                        results = dict(zip(tries, pool.map(judge.score, tries.values())))
                        good = [a for a in tries if acceptable(results[a], current)]
                        if good:
                            best = max(good, key=lambda a: (band(results[a]), -a))
                            table, current = tries[best], results[best]
                            kept += 1
                            changes.append([p, s, table.label(s), visits[s], table.actions[greedy], table.actions[best]] +
                                           [x for r in current for x in (r["crash_free"], r["band"], r["error"])])
                            save(args, table, changes)  # an interrupted run keeps what it found
                            print("pass %d, state %d/%d (%s, %d scans): %s -> %s: %s" %
                                  (p, i, len(states), table.label(s), visits[s], table.actions[greedy],
                                   table.actions[best], describe(current, args.conditions)), flush=True)
                    print("pass %d: %d change(s); %s" % (p, kept, describe(current, args.conditions)), flush=True)
                    if not kept:
                        break
        save(args, table, changes)
        print("refined table: %s (%d change(s), %d drives)" % (os.path.join(args.out, "q_table.yaml"), len(changes),
                                                                judge.count * len(args.conditions)))
        return 0
    except Failure as e:
        print("refine_table: %s" % e, file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
