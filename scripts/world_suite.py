#!/usr/bin/env python3
"""Trains and judges controllers in-process on paper.yaml and on generated worlds.

For every variant and seed: trains with train_fast (on paper.yaml, plus the training worlds for a
variant that asks for them), then drives the greedy table from every start of paper.yaml and of
each evaluation world for --seconds with scan noise, and prints one markdown table of the means
over seeds beside the PD baseline and the hand-written table (driven on the same starts).

World seed ranges (never mixed): training 1000+, validation 2000+ (choose on these), checkpoint
selection 3000+ (train_fast --select-every, inside the default_selected* variants), held-out 9000+,
9100+, 9200+, 9300+, 9400+ and 9500+ (--held-out [--eval-seed 9100|...|9500]: each reported once, for
one release's default). Worlds are generated into OUT/worlds/ on first use.

  world_suite.py --out /tmp/suite --seeds 1-3
  world_suite.py --out /tmp/suite --seeds 1-10 --variants sixty_states,default --held-out

Exit status: 0, 1 when a run failed (its log is named), 2 on bad usage.
"""
import argparse
import concurrent.futures
import os
import re
import shutil
import subprocess
import sys

# name -> (train_fast options, trains on the generated training worlds too). The default preset's
# additions to the 60-state set-up, one left out per ablation row.
PAPER_HARD_LEFT = "actions.hard_left=1.5707963267948966"
# Option lists the variants below combine: the package default's training recipe (3000 episodes,
# a checkpoint every 100), the selection without a margin, and the additions tried on top of it.
RECIPE = ["--episodes", "3000", "--select-every", "100"]
MARGIN_0 = ["--select-margin", "0"]
SLIGHT_0P4 = ["--set", "actions.slight_left=0.4", "--set", "actions.slight_right=-0.4"]
HARD_RIGHT_1P0 = ["--set", "actions.hard_right=-1.0"]
FRONT_0P6 = ["--set", "state.front_bounds=[0.6,0.75]"]
BEARING = ["--set", "state.heading_fit_radius=0.3"]
VARIANTS = {
    # The paper's and the 60-state set-up's 1000 episodes; the default preset's 2000 (MEASURED_WITH).
    "paper": (["--preset", "paper", "--episodes", "1000"], False),
    "sixty_states": (["--preset", "sixty_states", "--episodes", "1000"], False),
    "default": ([], False),
    "default_no_heading": (["--set", "state.heading_bounds=[]"], False),
    "default_paper_actions": (["--set", PAPER_HARD_LEFT], False),
    "default_paper_reward": (["--set", "reward.graded=false", "--set", "reward.mirror_close=false",
                              "--set", "reward.front_weight=1"], False),
    # The default with checkpoint selection on the selection worlds (gen:3000-3019, a range of its own).
    "default_selected": (["--select-every", "100", "--select-margin", "0"], False),
    # Without a margin: the rule of the previous release (the most crash-free checkpoint wins).
    "default_selected_3000": (["--episodes", "3000", "--select-every", "100", "--select-margin", "0"], False),
    # Finer state on top of the package default's recipe: the "good" right bin split at d_w, and/or
    # five heading bins (+-5 and +-15 degrees) instead of three.
    "default_fine_right": (["--episodes", "3000", "--select-every", "100",
                            "--set", "state.right_bounds=[0.35,0.45,0.5,0.55,0.75]"], False),
    "default_fine_heading": (["--episodes", "3000", "--select-every", "100",
                              "--set", "state.heading_bounds=[-15,-5,5,15]"], False),
    "default_fine_both": (["--episodes", "3000", "--select-every", "100",
                           "--set", "state.right_bounds=[0.35,0.45,0.5,0.55,0.75]",
                           "--set", "state.heading_bounds=[-15,-5,5,15]"], False),
    "default_finer_right": (["--episodes", "3000", "--select-every", "100",
                             "--set", "state.right_bounds=[0.35,0.42,0.47,0.53,0.58,0.75]"], False),
    # default_fine_right, but the paper's right bins while the front is close (the U-turn's states).
    "default_fine_right_fc": (["--episodes", "3000", "--select-every", "100",
                               "--set", "state.right_bounds=[0.35,0.45,0.5,0.55,0.75]",
                               "--set", "state.right_bounds_front_close=[0.35,0.45,0.55,0.75]"], False),
    # The same runs, a checkpoint chosen with a margin (--select-margin): the same training.
    "default_fine_right_fc_m2": (["--episodes", "3000", "--select-every", "100", "--select-margin", "0.02",
                                  "--set", "state.right_bounds=[0.35,0.45,0.5,0.55,0.75]",
                                  "--set", "state.right_bounds_front_close=[0.35,0.45,0.55,0.75]"], False),
    "default_fine_right_fc_m3": (["--episodes", "3000", "--select-every", "100", "--select-margin", "0.03",
                                  "--set", "state.right_bounds=[0.35,0.45,0.5,0.55,0.75]",
                                  "--set", "state.right_bounds_front_close=[0.35,0.45,0.55,0.75]"], False),
    "default_selected_3000_m2": (["--episodes", "3000", "--select-every", "100", "--select-margin", "0.02"], False),
    # The package default's recipe (--select-margin 0.03 is train_fast's default).
    "default_selected_3000_m3": (["--episodes", "3000", "--select-every", "100", "--select-margin", "0.03"], False),
    # Slight turns at 0.4 rad/s: the package default (config/default.yaml) since they were chosen on
    # the validation worlds; 0.3 rad/s (both against the paper's pi/4 of the rows above).
    "default_slight_0p4": (RECIPE + SLIGHT_0P4, False),
    # What train.launch and train_fast gave without options until the presets' training recipes:
    # the last table of 2000 episodes.
    "default_slight_0p4_last_2000": (SLIGHT_0P4, False),
    # The package default with a gentler hard right (-1.0 rad/s, a 0.2 m radius at 0.2 m/s, instead of
    # the paper's -pi/2, 0.13 m): the tables cut round the free ends of wall stubs with it.
    "default_slight_0p4_hr1p0": (RECIPE + SLIGHT_0P4 + HARD_RIGHT_1P0, False),
    # The package default with the front "close" bound at 0.6 m instead of the paper's 0.5: a hard left
    # begun at 0.5 m ends an inside corner 0.39 m from the new wall (its radius is 0.11 m).
    "default_slight_0p4_front0p6": (RECIPE + SLIGHT_0P4 + FRONT_0P6, False),
    # The same with the PD baseline's front_turn_distance (0.62 m = d_w + the hard left's radius) and a
    # wider "medium" bin (0.62-0.9 m).
    "default_slight_0p4_front0p62": (RECIPE + SLIGHT_0P4 + ["--set", "state.front_bounds=[0.62,0.9]"], False),
    # The front "close" bound at 0.6 m and the gentler hard right together.
    "default_slight_0p4_front0p6_hr1p0": (RECIPE + SLIGHT_0P4 + FRONT_0P6 + HARD_RIGHT_1P0, False),
    # The package default with the PD baseline's bearing as the heading (state.heading_fit_radius
    # 0.3 m: the nearest wall point's direction, not the line through the whole heading sector).
    "default_slight_0p4_bearing": (RECIPE + SLIGHT_0P4 + BEARING, False),
    # The same runs, the checkpoint chosen without a margin (the most crash-free one wins).
    "default_slight_0p4_bearing_m0": (RECIPE + MARGIN_0 + SLIGHT_0P4 + BEARING, False),
    "default_slight_0p4_bearing_front0p6": (RECIPE + SLIGHT_0P4 + BEARING + FRONT_0P6, False),
    "default_slight_0p4_bearing_front0p6_m0": (RECIPE + MARGIN_0 + SLIGHT_0P4 + BEARING + FRONT_0P6, False),
    # The package default with the front read in the lane ahead (state.front_width): the sector's
    # edge read the followed wall, or a wall end beside the lane, as "close" or "medium".
    "default_slight_0p4_bearing_front0p6_m0_lane0p4": (RECIPE + MARGIN_0 + SLIGHT_0P4 + BEARING + FRONT_0P6 +
                                                       ["--set", "state.front_width=0.4"], False),
    "default_slight_0p4_bearing_front0p6_m0_lane0p6": (RECIPE + MARGIN_0 + SLIGHT_0P4 + BEARING + FRONT_0P6 +
                                                       ["--set", "state.front_width=0.6"], False),
    "default_slight_0p3": (RECIPE + ["--set", "actions.slight_left=0.3", "--set", "actions.slight_right=-0.3"], False),
    # The previous package default (slight turns at pi/4) with a narrower front sector (+-20 degrees
    # instead of the paper's +-30).
    "default_front20": (RECIPE + ["--set", "state.front_sector=[-20,20]"], False),
    "default_multi": (["--episodes", "3000"], True),
    "sixty_states_multi": (["--preset", "sixty_states", "--episodes", "3000"], True),
}
# What the default preset said when the rows above were measured, where it has changed since: slight
# turns at the paper's pi/4 rad/s (0.4 rad/s since), the heading the line fitted to the whole
# heading sector (the PD baseline's bearing since, state.heading_fit_radius 0.3), the front close
# below 0.5 m (0.6 m since) and the front the sector's minimum (the lane ahead since,
# state.front_width 0.4). Each pin goes to the default* variants that do not set the key themselves,
# so that those rows stay what they were whatever config/default.yaml says now.
PREVIOUS_DEFAULT = {
    "actions.slight_left": "0.7853981633974483",
    "actions.slight_right": "-0.7853981633974483",
    "state.heading_fit_radius": "0",
    "state.front_bounds": "[0.5,0.75]",
    "state.front_width": "0",
}
for _name, (_opts, _multi) in list(VARIANTS.items()):
    if _name.startswith("default"):
        for _key, _value in PREVIOUS_DEFAULT.items():
            if not any(o.startswith(_key + "=") for o in _opts):
                _opts = _opts + ["--set", "%s=%s" % (_key, _value)]
        VARIANTS[_name] = (_opts, _multi)
# train_fast trains a preset by its training recipe unless told (config/default.yaml: 3000 episodes,
# selection every 100); the variants above were measured when it trained 2000 and kept the last
# table, so that stays their base (a later --episodes or --select-every wins); a variant that selects
# a checkpoint does so with the margin of its day, 0.03, unless it names one (the default preset's
# recipe now says 0).
MEASURED_WITH = ["--episodes", "2000", "--select-every", "0", "--select-margin", "0.03"]
SUMMARY = re.compile(r"greedy summary: controller \S+\s+worlds (\d+)\s+starts (\d+)\s+crash-free ([\d.]+) %\s+"
                     r"band ([\d.]+) %\s+mean\|d-dw\| ([\d.]+) m\s+laps (\d+)")


def seeds_of(text):
    out = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        out.extend(range(int(a), int(b or a) + 1))
    return out


BIN_DIR = None  # --bin-dir


def tool(name):
    if BIN_DIR:
        return [os.path.join(BIN_DIR, name)]
    path = shutil.which(name)
    if path:
        return [path]
    return ["rosrun", "wallfollow_rl", name]


def ensure_worlds(out, first, count):
    d = os.path.join(out, "worlds", "seeds_%d_%d" % (first, first + count - 1))
    if not os.path.isdir(d) or len([f for f in os.listdir(d) if f.endswith(".yaml")]) != count:
        os.makedirs(d, exist_ok=True)
        subprocess.run(tool("generate_world") + ["--seed", str(first), "--count", str(count), "--out", d],
                       check=True, stdout=subprocess.DEVNULL)
    return d


def summary(text):
    m = SUMMARY.search(text)
    if not m:
        return None
    return {"starts": int(m.group(2)), "crash_free": float(m.group(3)), "band": float(m.group(4)),
            "error": float(m.group(5)), "laps": int(m.group(6))}


def run(cmd, log):
    with open(log, "w") as f:
        r = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT)
    with open(log) as f:
        text = f.read()
    if r.returncode != 0:
        raise RuntimeError("%s failed (exit %d); log: %s" % (" ".join(cmd[:3]), r.returncode, log))
    return text


def job(args, variant, seed, train_dir, eval_dir):
    """Returns (variant, seed, {world set: summary})."""
    d = os.path.join(args.out, variant, "seed_%d" % seed)
    os.makedirs(d, exist_ok=True)
    tf = tool("train_fast")
    results = {}
    if variant in ("pd", "hand"):
        base = tf + ["--quiet", "--episodes", "0", "--controller", variant, "--seed", str(seed)]
    else:
        opts, multi = VARIANTS[variant]
        table = os.path.join(d, "q_table.yaml")
        if not os.path.isfile(table):
            # Each variant's options on top of train_fast's defaults as they were when these rows were
            # measured (2000 episodes, the last table), not of the preset's training recipe.
            cmd = tf + ["--quiet", "--seed", str(seed), "--out", d] + MEASURED_WITH + opts
            if args.episodes:
                cmd += ["--episodes", str(args.episodes)]  # the last --episodes counts
            if multi:
                cmd += ["--worlds-dir", train_dir]
            run(cmd, os.path.join(d, "train.txt"))
        keep = [o for i, o in enumerate(opts) if o == "--preset" or (i > 0 and opts[i - 1] == "--preset")]
        base = tf + ["--quiet", "--episodes", "0", "--table", table, "--seed", str(seed)] + keep
    for label, worlds in (("paper", "paper"), ("eval", "dir:" + eval_dir)):
        text = run(base + ["--eval", str(args.seconds), "--eval-world", worlds],
                   os.path.join(d, "eval_%s.txt" % label))
        results[label] = summary(text)
    return variant, seed, results


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--seeds", default="1-3", help="learner (and simulator) seeds, e.g. 1-10 or 1,4")
    ap.add_argument("--variants", default="paper,sixty_states,default",
                    help="comma-separated of: " + ", ".join(VARIANTS))
    ap.add_argument("--held-out", action="store_true", help="judge on the held-out worlds 9000+ (report once)")
    ap.add_argument("--eval-worlds", type=int, default=20, help="number of evaluation worlds (default 20)")
    ap.add_argument("--eval-seed", type=int,
                    help="first seed of the evaluation worlds (default 2000, with --held-out 9000)")
    ap.add_argument("--train-worlds", type=int, default=40, help="number of training worlds (default 40)")
    ap.add_argument("--seconds", type=float, default=300.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--episodes", type=int, default=0,
                    help="training episodes of every variant (default: each variant's: 1000 for paper and sixty_states, 3000 for *_multi, else 2000)")
    ap.add_argument("--bin-dir", help="where train_fast and generate_world are (default: PATH, then rosrun)")
    args = ap.parse_args(argv)
    global BIN_DIR
    BIN_DIR = args.bin_dir
    try:
        seeds = seeds_of(args.seeds)
    except ValueError:
        ap.error("--seeds: expected e.g. 1-10 or 1,4, got %r" % args.seeds)
    variants = [v for v in args.variants.split(",") if v]
    bad = [v for v in variants if v not in VARIANTS]
    if bad:
        ap.error("unknown variant(s) %s; known: %s" % (", ".join(bad), ", ".join(VARIANTS)))
    os.makedirs(args.out, exist_ok=True)
    train_dir = ensure_worlds(args.out, 1000, args.train_worlds)
    eval_seed = args.eval_seed if args.eval_seed is not None else (9000 if args.held_out else 2000)
    eval_dir = ensure_worlds(args.out, eval_seed, args.eval_worlds)
    eval_name = "held-out" if args.held_out else "validation"

    jobs = [("pd", 1), ("hand", 1)] + [(v, s) for v in variants for s in seeds]
    rows = {}
    failed = False
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = [pool.submit(job, args, v, s, train_dir, eval_dir) for v, s in jobs]
        for i, f in enumerate(concurrent.futures.as_completed(futures), 1):
            try:
                v, s, r = f.result()
                rows.setdefault(v, []).append(r)
                print("[%d/%d] %s seed %d: paper %s; %s %s" % (i, len(jobs), v, s, r["paper"], eval_name, r["eval"]),
                      file=sys.stderr, flush=True)
            except RuntimeError as e:
                print("world_suite: %s" % e, file=sys.stderr)
                failed = True
    print("| controller | seeds | paper: crash-free | band | mean \\|d − d_w\\| | laps per seed | "
          "%s (%d worlds): crash-free | band | mean \\|d − d_w\\| |" % (eval_name, args.eval_worlds))
    print("|---|---|---|---|---|---|---|---|---|")
    for v in ["pd", "hand"] + variants:
        rs = [r for r in rows.get(v, []) if r["paper"] and r["eval"]]
        if not rs:
            continue
        p = [r["paper"] for r in rs]
        e = [r["eval"] for r in rs]
        print("| %s | %d | %.1f %% | %.1f %% | %.3f m | %.1f | %.1f %% | %.1f %% | %.3f m |" % (
            v, len(rs), mean([x["crash_free"] for x in p]), mean([x["band"] for x in p]),
            mean([x["error"] for x in p]), mean([x["laps"] for x in p]), mean([x["crash_free"] for x in e]),
            mean([x["band"] for x in e]), mean([x["error"] for x in e])))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
