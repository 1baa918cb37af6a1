#!/usr/bin/env python3
"""Trains variants and judges them beside the PD baseline on the world sets of a suite file.

A variant is a complete preset file: `default` is the package default (config/default.yaml), any
other NAME is experiments/presets/NAME.yaml (or a path). Each is trained by its own recipe (its
`training` map) with train_fast for every seed, then its greedy table is driven from every start
of every world set of the suite, under every condition of the suite (scan rate, latency,
acceleration limits, ...), for the suite's seconds with scan noise. The PD baseline is driven on
the same starts under the same conditions. Prints one markdown table per condition: per world set
the PD's figures, the variants' means over seeds (crash-free share of starts, time in the
0.45-0.55 m band, mean |d - d_w|) and whether the targets hold: crash-free >= the PD's - 2 points
and >= 95 % (beating the PD where it is below 95 %), band >= 0.95 x the PD's, error <= 1.05 x.
Writes every figure to OUT/results.json as well. With --pictures, per world set, condition and
variant, the worst start of its tables (suite_pictures.py) is drawn beside the PD from the same start
into OUT/pictures/CONDITION/WORLD_SET__VARIANT.png and listed after the tables.

  suite.py --suite validation --variants default --seeds 1-3 --out /tmp/suite
  suite.py --suite held_out --variants default --seeds 1-10 --out /tmp/held_out   # once

Finished runs are kept (re-running skips them). Exit status: 0, 1 when a run failed (its log is
named), 2 on bad usage.
"""
import argparse
import concurrent.futures
import json
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
if os.path.isdir(os.path.join(HERE, "suites")):  # a source checkout (rosrun runs the file in experiments/)
    EXPERIMENTS, PACKAGE = HERE, os.path.dirname(HERE)
else:  # an install space: lib/wallfollow_rl/suite.py, the suites and presets in share/wallfollow_rl/experiments
    PACKAGE = os.path.join(os.path.dirname(os.path.dirname(HERE)), "share", "wallfollow_rl")
    EXPERIMENTS = os.path.join(PACKAGE, "experiments")
sys.path.insert(0, HERE)
import suite_pictures  # noqa: E402  (beside this file, wherever it is run from)

SUMMARY = re.compile(r"greedy summary: controller \S+\s+worlds (\d+)\s+starts (\d+)\s+crash-free ([\d.]+) %\s+"
                     r"band ([\d.]+) %\s+mean\|d-dw\| ([\d.]+) m\s+laps (\d+)")
BIN_DIR = None


def tool(name):
    if BIN_DIR:
        return [os.path.join(BIN_DIR, name)]
    path = shutil.which(name)
    return [path] if path else ["rosrun", "wallfollow_rl", name]


def seeds_of(text):
    out = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        out.extend(range(int(a), int(b or a) + 1))
    return out


def load_suite(name):
    """A suite file: a YAML map with seconds, world_sets {name: world list} and conditions
    {name: [train_fast flags]}; every other key is an error."""
    path = name if os.path.sep in name or name.endswith(".yaml") else os.path.join(EXPERIMENTS, "suites", name + ".yaml")
    if not os.path.isfile(path):
        raise ValueError("no suite file %s" % path)
    try:
        import yaml
    except ImportError:
        raise ValueError("reading %s needs python3-yaml" % path)
    with open(path) as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict):
        raise ValueError("%s: must be a map" % path)
    known = {"description", "seconds", "world_sets", "conditions"}
    unknown = sorted(set(data) - known)
    if unknown:
        raise ValueError("%s: unknown key(s) %s (known: %s)" % (path, ", ".join(unknown), ", ".join(sorted(known))))
    sets = data.get("world_sets")
    conds = data.get("conditions") or {"10 Hz": []}
    if not isinstance(sets, dict) or not sets:
        raise ValueError("%s: world_sets must be a non-empty map of name: world list" % path)
    if not isinstance(conds, dict):
        raise ValueError("%s: conditions must be a map of name: [train_fast flags]" % path)
    for k, v in conds.items():
        if not isinstance(v, list):
            raise ValueError("%s: conditions.%s must be a list of flags" % (path, k))
    seconds = float(data.get("seconds", 300))
    if seconds <= 0:
        raise ValueError("%s: seconds must be > 0" % path)
    # "{package}" in a world list is the package's directory (worlds/test/... from anywhere).
    return {"path": path, "seconds": seconds,
            "world_sets": {str(k): str(v).replace("{package}", PACKAGE) for k, v in sets.items()},
            "conditions": {str(k): [str(x) for x in v] for k, v in conds.items()}}


def preset_of(variant):
    if variant == "default":
        return os.path.join(PACKAGE, "config", "default.yaml")
    if os.path.sep in variant or variant.endswith(".yaml"):
        return variant
    return os.path.join(EXPERIMENTS, "presets", variant + ".yaml")


def run(cmd, log):
    with open(log, "w") as f:
        f.write(" ".join(cmd) + "\n")
        f.flush()
        r = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT)
    with open(log) as f:
        text = f.read()
    if r.returncode != 0:
        raise RuntimeError("%s failed (exit %d); log: %s" % (os.path.basename(cmd[0]), r.returncode, log))
    return text


def summary(text, log):
    m = SUMMARY.search(text)
    if not m:
        raise RuntimeError("no greedy summary in %s" % log)
    return {"starts": int(m.group(2)), "crash_free": float(m.group(3)), "band": float(m.group(4)),
            "error": float(m.group(5))}


def threads(args):
    """train_fast --threads: the cores shared out among the parallel runs (the output is the same)."""
    return ["--threads", str(max(1, (os.cpu_count() or 1) // max(1, args.jobs)))]


def train(args, variant, seed):
    d = os.path.join(args.out, variant, "seed_%d" % seed)
    table = os.path.join(d, "q_table.yaml")
    if not os.path.isfile(table):
        os.makedirs(d, exist_ok=True)
        cmd = tool("train_fast") + ["--quiet", "--preset", preset_of(variant), "--seed", str(seed), "--out", d]
        cmd += threads(args)
        if args.episodes:
            cmd += ["--episodes", str(args.episodes)]
        run(cmd, os.path.join(d, "train.txt"))
    return table


def eval_log(args, controller, seed, table, world_set, condition):
    """Where an evaluation's log goes: (its folder, its file name without .txt, the log)."""
    name = controller if table is None else "%s/seed_%d" % (controller, seed)
    d = os.path.join(args.out, "eval", name.replace("/", "_"))
    safe = re.sub(r"[^A-Za-z0-9_.-]", "_", "%s__%s" % (world_set, condition))
    return d, safe, os.path.join(d, safe + ".txt")


def evaluate(args, suite, controller, seed, table, world_set, condition):
    d, safe, log = eval_log(args, controller, seed, table, world_set, condition)
    os.makedirs(d, exist_ok=True)
    if os.path.isfile(log):
        with open(log) as f:
            text = f.read()
        if SUMMARY.search(text):
            return summary(text, log)
    cmd = tool("train_fast") + ["--quiet", "--episodes", "0", "--seed", str(seed), "--eval", str(suite["seconds"]),
                                "--eval-world", suite["world_sets"][world_set]]
    cmd += ["--controller", controller] if table is None else ["--table", table]
    cmd += suite["conditions"][condition] + threads(args)
    if args.trajectories:
        cmd += ["--trajectory", os.path.join(d, safe + ".csv")]
    return summary(run(cmd, log), log)


def worst_picture(args, suite, variant, seeds, tables, world_set, condition):
    """The worst start of a variant's tables on a world set under a condition, drawn (suite_pictures)."""
    runs = []
    for seed in seeds:
        log = eval_log(args, variant, seed, tables[(variant, seed)], world_set, condition)[2]
        for r in suite_pictures.starts_of_log(log, suite["world_sets"][world_set]):
            runs.append(dict(r, seed=seed, log=log, table=tables[(variant, seed)]))
    return suite_pictures.picture(tool, args.out, suite, world_set, condition, variant, runs)


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


def verdict(t, pd):
    """The targets of a table's means `t` against the PD's `pd` on the same starts."""
    crash_target = max(95.0, pd["crash_free"] - 2.0) if pd["crash_free"] >= 95.0 else pd["crash_free"] + 1e-9
    ok = (t["crash_free"] >= crash_target and t["band"] >= 0.95 * pd["band"] and t["error"] <= 1.05 * pd["error"])
    return "yes" if ok else "no"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--suite", default="validation", help="experiments/suites/NAME.yaml or a path")
    ap.add_argument("--variants", default="default", help="comma-separated: default or experiments/presets/NAME")
    ap.add_argument("--seeds", default="1-3", help="learner (and simulator) seeds, e.g. 1-10 or 1,4")
    ap.add_argument("--out", required=True)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="parallel runs (default: every core)")
    ap.add_argument("--episodes", type=int, default=0, help="train this many episodes instead of each recipe's")
    ap.add_argument("--conditions", help="comma-separated: only these of the suite's conditions")
    ap.add_argument("--world-sets", help="comma-separated: only these of the suite's world sets")
    ap.add_argument("--trajectories", action="store_true", help="write every evaluation's trajectory CSV")
    ap.add_argument("--pd-actions", action="store_true",
                    help="also drive the PD restricted to the default preset's five actions (train_fast --controller "
                    "pd_actions): what the action set allows, a column beside the PD")
    ap.add_argument("--pictures", action="store_true",
                    help="per world set, condition and variant draw the worst start of the tables (the earliest "
                    "crash, else the least time in band, over every seed) beside the PD from that start: "
                    "OUT/pictures/CONDITION/WORLD_SET__VARIANT.png")
    ap.add_argument("--tables", action="append", metavar="NAME=DIR",
                    help="judge tables trained elsewhere as variant NAME: DIR/seed_S/q_table.yaml for every seed "
                    "(nothing is trained for it; repeatable)")
    ap.add_argument("--bin-dir", help="where train_fast is (default: PATH, then rosrun)")
    args = ap.parse_args(argv)
    global BIN_DIR
    BIN_DIR = args.bin_dir
    try:
        seeds = seeds_of(args.seeds)
    except ValueError:
        ap.error("--seeds: expected e.g. 1-10 or 1,4, got %r" % args.seeds)
    try:
        suite = load_suite(args.suite)
    except ValueError as e:
        ap.error(str(e))
    for flag, key in (("conditions", "conditions"), ("world_sets", "world_sets")):
        chosen = getattr(args, flag)
        if chosen:
            names = [c for c in chosen.split(",") if c]
            bad = [c for c in names if c not in suite[key]]
            if bad:
                ap.error("--%s: %s not in the suite (%s)" % (flag.replace("_", "-"), ", ".join(bad), ", ".join(suite[key])))
            suite[key] = {c: suite[key][c] for c in names}
    if args.pictures and suite_pictures.matplotlib_problem():
        print("suite: %s" % suite_pictures.matplotlib_problem(), file=sys.stderr)
        return 2
    variants = [v for v in args.variants.split(",") if v]
    missing = [v for v in variants if not os.path.isfile(preset_of(v))]
    if missing:
        ap.error("no preset file for variant(s) %s (looked in %s)" % (", ".join(missing), os.path.join(EXPERIMENTS, "presets")))
    given = {}
    for item in args.tables or []:
        name, sep, folder = item.partition("=")
        if not sep or not name or not folder or os.path.sep in name:
            ap.error("--tables: expected NAME=DIR, got %r" % item)
        absent = [s for s in seeds if not os.path.isfile(os.path.join(folder, "seed_%d" % s, "q_table.yaml"))]
        if absent:
            ap.error("--tables %s: no %s" % (item, os.path.join(folder, "seed_%d" % absent[0], "q_table.yaml")))
        if name in variants or name in given:
            ap.error("--tables: %s is named twice" % name)
        given[name] = folder
    os.makedirs(args.out, exist_ok=True)
    failed = False
    tables = {(name, s): os.path.join(folder, "seed_%d" % s, "q_table.yaml") for name, folder in given.items() for s in seeds}
    variants += list(given)
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = {pool.submit(train, args, v, s): (v, s) for v in variants if v not in given for s in seeds}
        for f in concurrent.futures.as_completed(futures):
            try:
                tables[futures[f]] = f.result()
                print("trained %s seed %d" % futures[f], file=sys.stderr, flush=True)
            except RuntimeError as e:
                print("suite: %s" % e, file=sys.stderr)
                failed = True
        jobs = []
        for ws in suite["world_sets"]:
            for cond in suite["conditions"]:
                jobs.append((("pd", None), ws, cond, None))
                if args.pd_actions:
                    jobs.append((("pd_actions", None), ws, cond, None))
                for (v, s), table in tables.items():
                    jobs.append(((v, s), ws, cond, table))
        results = {}
        futures = {}
        for key, ws, cond, table in jobs:
            controller, seed = (key[0], 1) if table is None else key
            futures[pool.submit(evaluate, args, suite, controller, seed, table, ws, cond)] = (key, ws, cond)
        for i, f in enumerate(concurrent.futures.as_completed(futures), 1):
            key, ws, cond = futures[f]
            try:
                results[(key, ws, cond)] = f.result()
            except RuntimeError as e:
                print("suite: %s" % e, file=sys.stderr)
                failed = True
            print("[%d/%d] evaluated" % (i, len(futures)), file=sys.stderr, flush=True)
        worst = {}
        if args.pictures:
            futures = {}
            for ws in suite["world_sets"]:
                for cond in suite["conditions"]:
                    for v in variants:
                        trained = [s for s in seeds if (v, s) in tables]
                        lost = [s for s in trained if ((v, s), ws, cond) not in results]
                        if lost:  # its failure is reported above; a part of the starts would mislead
                            print("suite: no picture of %s, %s, %s: the evaluation of seed %d failed" % (
                                ws, cond, v, lost[0]), file=sys.stderr)
                        elif trained:
                            futures[pool.submit(worst_picture, args, suite, v, trained, tables, ws, cond)] = (v, ws, cond)
            for i, f in enumerate(concurrent.futures.as_completed(futures), 1):
                try:
                    worst[futures[f]] = f.result()
                except (suite_pictures.PictureError, OSError) as e:
                    print("suite: %s" % e, file=sys.stderr)
                    failed = True
                print("[%d/%d] pictures" % (i, len(futures)), file=sys.stderr, flush=True)
    out = []
    for cond in suite["conditions"]:
        print("\n### %s (%s, %g s from every start)\n" % (cond, os.path.basename(suite["path"]), suite["seconds"]))
        head = "| world set | starts | PD: crash-free | band | error |"
        rule = "|---|---|---|---|---|"
        if args.pd_actions:
            head += " PD on the actions: crash-free | band | error |"
            rule += "---|---|---|"
        for v in variants:
            head += " %s (%d seeds): crash-free | band | error | targets |" % (v, len(seeds))
            rule += "---|---|---|---|"
        print(head)
        print(rule)
        for ws in suite["world_sets"]:
            pd = results.get((("pd", None), ws, cond))
            if not pd:
                continue
            row = "| %s | %d | %.1f %% | %.1f %% | %.3f m |" % (ws, pd["starts"], pd["crash_free"], pd["band"], pd["error"])
            entry = {"condition": cond, "world_set": ws, "pd": pd, "variants": {}}
            if args.pd_actions:
                pa = results.get((("pd_actions", None), ws, cond))
                row += " %.1f %% | %.1f %% | %.3f m |" % (pa["crash_free"], pa["band"], pa["error"]) if pa else " - | - | - |"
                entry["pd_actions"] = pa
            for v in variants:
                rs = [results[((v, s), ws, cond)] for s in seeds if ((v, s), ws, cond) in results]
                if not rs:
                    row += " - | - | - | - |"
                    continue
                t = {k: mean([r[k] for r in rs]) for k in ("crash_free", "band", "error")}
                t["min_crash_free"] = min(r["crash_free"] for r in rs)
                t["seeds"] = len(rs)
                row += " %.1f %% | %.1f %% | %.3f m | %s |" % (t["crash_free"], t["band"], t["error"], verdict(t, pd))
                if (v, ws, cond) in worst:
                    t["worst"] = worst[(v, ws, cond)]
                entry["variants"][v] = t
            print(row)
            out.append(entry)
    if worst:
        print("\n### The worst start of each world set (the tables beside the PD from it)\n")
        for cond in suite["conditions"]:
            for ws in suite["world_sets"]:
                for v in variants:
                    w = worst.get((v, ws, cond))
                    if w:
                        print("- %s, %s, %s: %s from %s, seed %d: %s; PD %s: %s" % (
                            ws, cond, v, suite_pictures.world_label(w["world"]), w["start"], w["seed"],
                            w["table"]["outcome"], w["pd"]["outcome"], w["picture"]))
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump(out, f, indent=1)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
