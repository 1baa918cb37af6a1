#!/usr/bin/env python3
"""Do the "correct" actions of the watched states drive better than what a table learned?

    watched_counterfactual.py TABLE.yaml [TABLE.yaml ...] [--watched FILE] [--out DIR] [--per-state]

For each table, and for each action A of the watched-state file (plus "all"), writes a copy of the
table whose greedy choice in A's watched states is A (the value of A is raised just above the
row's maximum; nothing else changes), then checks the original and every copy in-process with
train_fast: the five behaviour worlds (60 s each) and the 8 starts of paper.yaml (300 s each).
Prints one line per table and variant and a total per variant. If forcing the watched actions
makes tables fail behaviours they passed, those actions are not the better choice there, and a
low watched-state ratio says nothing against the table (docs/results.md).
With --per-state the variants are the watched states one at a time (each forced alone), to tell
which of an action's states its low ratio comes from.
The tables must use the shipped discretisation (train_fast is run without --preset/--set).
"""
import argparse
import os
import re
import subprocess
import sys

import yaml

try:
    from wallfollow_rl import eval_common as ec
except ImportError:
    # Run from a source tree whose workspace is not sourced: the package is in ../python.
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), os.pardir, "python"))
    sys.modules.pop("wallfollow_rl", None)
    from wallfollow_rl import eval_common as ec

ACTIONS = ec.ACTIONS
WORLDS = ec.BEHAVIOUR_WORLDS


def die(text):
    sys.stderr.write("watched_counterfactual.py: %s\n" % text)
    sys.exit(1)


def load_table(path):
    try:
        with open(path) as f:
            table = yaml.safe_load(f)
        rows = {s["label"]: s for s in table["states"]}
    except (OSError, yaml.YAMLError, KeyError, TypeError) as e:
        die("%s: not a Q-table (%s)" % (path, e))
    if table.get("actions") != ACTIONS:
        die("%s: actions are %s, expected %s" % (path, table.get("actions"), ACTIONS))
    return table, rows


def forced_copy(path, forced, out_path):
    """Writes `path` with, for each action of `forced`, that action greedy in its listed states."""
    table, rows = load_table(path)
    for action, labels in forced.items():
        a = ACTIONS.index(action)
        for label in labels:
            if label not in rows:
                die("%s: no state %r" % (path, label))
            q = rows[label]["q"]
            top = max(q)
            if q[a] < top or q.count(top) > 1:
                q[a] = top + max(1.0, abs(top) * 1e-3)
    with open(out_path, "w") as f:
        yaml.safe_dump(table, f, sort_keys=False)


def train_fast(args):
    return subprocess.run(["rosrun", "wallfollow_rl", "train_fast"] + args, capture_output=True, text=True)


def check(table):
    """(behaviour worlds passed, starts without a crash, laps) of a table, in-process."""
    passed = 0
    for w in WORLDS:
        r = train_fast(["--world", w, "--episodes", "0", "--table", table, "--eval", "60"])
        if r.returncode != 0:
            die("train_fast failed (exit status %d) on %s with %s:\n%s" % (r.returncode, w, table, r.stderr))
        passed += "success" in r.stdout
    r = train_fast(["--world", "paper", "--episodes", "0", "--table", table, "--eval", "300"])
    if r.returncode != 0:
        die("train_fast failed (exit status %d) on paper with %s:\n%s" % (r.returncode, table, r.stderr))
    last = r.stdout.strip().splitlines()[-1] if r.stdout.strip() else ""
    m = re.search(r"(\d+) of (\d+) starts without a collision", last)
    laps = re.search(r"(\d+) laps", last)
    return passed, int(m.group(1)) if m else 0, int(laps.group(1)) if laps else 0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("tables", nargs="+")
    p.add_argument("--watched", default=None, help="watched-state YAML (default: the shipped one)")
    p.add_argument("--out", default="/tmp/wallfollow_watched_counterfactual", help="where the copies go")
    p.add_argument("--per-state", action="store_true", help="force each watched state alone")
    args = p.parse_args()
    try:
        watched_path = args.watched or os.path.join(ec.package_dir(), "config", "watched_states.yaml")
    except ec.UsageError as e:
        die(str(e))
    try:
        with open(watched_path) as f:
            watched = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        die("%s: %s" % (watched_path, e))
    if not isinstance(watched, dict) or set(watched) != set(ACTIONS):
        die("%s: expected one list of states per action %s" % (watched_path, ACTIONS))
    os.makedirs(args.out, exist_ok=True)
    # variant name -> {action: [states]} forced in its copies (None: the table as learned)
    forced = {"learned": None}
    if args.per_state:
        for action in ACTIONS:
            for label in watched[action]:
                forced["%s <- %s" % (label, action)] = {action: [label]}
    else:
        forced.update({a: {a: watched[a]} for a in ACTIONS})
        forced["all"] = watched
    variants = list(forced)
    totals = {v: [0, 0, 0, 0] for v in variants}  # tables passing all five, worlds, starts, laps
    for i, path in enumerate(args.tables):
        for v in variants:
            table = path
            if forced[v] is not None:
                table = os.path.join(args.out, "table%d_%d.yaml" % (i, variants.index(v)))
                forced_copy(path, forced[v], table)
            passed, starts, laps = check(table)
            t = totals[v]
            t[0] += passed == len(WORLDS)
            t[1] += passed
            t[2] += starts
            t[3] += laps
            print("%s %-12s  behaviour worlds %d/5, paper starts without a crash %d/8, laps %d"
                  % (path, v, passed, starts, laps), flush=True)
    n = len(args.tables)
    print("variant: tables passing all five worlds / worlds passed / paper starts without a crash / laps (of %d tables)" % n)
    for v in variants:
        t = totals[v]
        print("  %-12s  %d of %d   %d of %d   %d of %d   %d" % (v, t[0], n, t[1], 5 * n, t[2], 8 * n, t[3]))


if __name__ == "__main__":
    main()
