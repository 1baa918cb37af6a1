"""Evaluates one controller (the PD baseline, or a Q-table run greedily by the learner) on the five
behaviour worlds and on laps of paper.yaml, and writes one summary table.

    evaluate_behaviours.py --controller pd --out /tmp/pd_eval
    evaluate_behaviours.py --controller table --q-table run/q_table.yaml --out run/eval

Each world runs `evaluate.launch` (simulator + controller + evaluator, lockstep) to completion in
its own namespace on one master; results go to <out>/<world>/evaluation.yaml and the table to
<out>/summary.{yaml,csv,md}. Worlds with an evaluation.yaml already in place are not run again
unless --force is given.
"""
import argparse
import os
import shutil
import sys

from wallfollow_rl import eval_common as ec

COLUMNS = [
    ("world", "world"),
    ("behaviour", "behaviour"),
    ("success", "success"),
    ("outcome", "outcome"),
    ("goal_time", "goal s", 1),
    ("laps", "laps"),
    ("laps_before_collision", "laps w/o crash"),
    ("band_percent", "% in band", 1),
    ("mean_abs_error", "mean abs error m"),
    ("rms_error", "RMS error m"),
    ("along_wall_speed", "speed m/s", 3),
    ("collisions", "collisions"),
    ("collisions_per_100m", "coll./100 m", 2),
    ("switches_per_metre", "switches/m", 2),
    ("duration", "sim s", 1),
    ("distance", "m", 2),
    ("stop_reason", "stopped by"),
    ("lost_messages", "lost messages"),
]


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--controller", choices=["pd", "table"], default="pd")
    p.add_argument("--q-table", default="", help="Q-table YAML for --controller table")
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--seed", type=int, default=1, help="simulator seed")
    p.add_argument("--scan-rate", type=float, default=10.0,
                   help="Hz: scans and decisions per second (5 for the real LDS-01; docs/real_robot.md); "
                        "results of another rate belong in another --out")
    p.add_argument("--worlds", default=",".join(ec.BEHAVIOUR_WORLDS + [ec.LAP_WORLD]),
                   help="comma-separated world names or paths (default: the five behaviours and paper)")
    p.add_argument("--paper-duration", type=float, default=600.0, help="s of simulated time on paper.yaml")
    p.add_argument("--paper-laps", type=int, default=2, help="stop on paper.yaml after this many laps")
    p.add_argument("--ns", default="", help="namespace prefix of the runs (default: eval_<pid>)")
    p.add_argument("--timeout", type=float, default=900.0, help="wall-clock limit per world (s)")
    p.add_argument("--force", action="store_true", help="re-run worlds that already have results")
    p.add_argument("--retries", type=int, default=2,
                   help="re-runs of a world whose run lost messages (scan gaps, scans without a command or "
                        "a pose; a loaded machine); the last run is kept either way")
    # run_experiments.py sends a run's evaluation to its host (experiment_hosts.machine_tag).
    p.set_defaults(machine_tag="")
    args = p.parse_args(argv)
    if not args.scan_rate > 0.0:
        p.error("--scan-rate must be > 0 Hz")
    if args.retries < 0:
        p.error("--retries must be >= 0")
    return args


def real(value):
    """A YAML number as float (yaml-cpp writes 24.0 as 24); None for anything else."""
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else None


def row_of(world, data):
    m = data["metrics"]
    b = data["behaviour"]
    band = real(m.get("band_share"))
    return {
        "world": world,
        "behaviour": b.get("name") or "-",
        "success": b.get("success") if b.get("evaluated") else None,
        "outcome": b.get("outcome") or "-",
        "goal_time": real(b.get("goal_time")),
        "laps": m.get("laps"),
        "laps_before_collision": m.get("laps_before_collision"),
        "band_percent": None if band is None else 100.0 * band,
        "mean_abs_error": real(m.get("mean_abs_error")),
        "rms_error": real(m.get("rms_error")),
        "along_wall_speed": real(m.get("along_wall_speed")),
        "collisions": m.get("collisions"),
        "collisions_per_100m": real(m.get("collisions_per_100m")),
        "switches_per_metre": real(m.get("switches_per_metre")),
        "duration": real(m.get("duration")),
        "distance": real(m.get("distance")),
        "stop_reason": m.get("stop_reason") or "-",
        "lost_messages": lost_in(data) or "-",
    }


def lost_in(data):
    """What a lockstep run lost ('' when it is complete), from its evaluation: the evaluator counts
    scans more than 1.5 periods apart, scans without a command and scans without a pose of their own."""
    m = data.get("messages") or {}
    return ", ".join("%s %s" % (k, m[k]) for k in ("scan_gaps", "uncommanded", "pose_mismatch") if m.get(k))


def lost_messages(path):
    return lost_in(ec.load_evaluation(path))


def evaluate_world(master, world, args, out_dir, ns):
    """Runs one evaluation unless a complete result exists; a run that lost messages is repeated
    up to args.retries times (the incomplete results are kept beside it as
    evaluation.yaml.incomplete-N). Returns the path of its evaluation.yaml."""
    result = os.path.join(out_dir, "evaluation.yaml")
    if os.path.isfile(result) and not args.force and not lost_messages(result):
        return result
    for attempt in range(args.retries + 1):
        run_world(master, world, args, out_dir, ns)
        lost = lost_messages(result)
        if not lost:
            break
        n = 1
        while os.path.exists("%s.incomplete-%d" % (result, n)):
            n += 1
        shutil.copyfile(result, "%s.incomplete-%d" % (result, n))
        print("%-15s the run lost messages (%s)%s" % (
            os.path.basename(out_dir), lost, "; running it again" if attempt < args.retries else "; kept as it is"),
            flush=True)
    return result


def run_world(master, world, args, out_dir, ns):
    """One run of evaluate.launch on `world` into out_dir; RuntimeError when it wrote no result."""
    result = os.path.join(out_dir, "evaluation.yaml")
    os.makedirs(out_dir, exist_ok=True)
    launch_args = {
        "world": ec.resolve_world(world),
        "controller": args.controller,
        "q_table": os.path.abspath(args.q_table) if args.q_table else "",
        "seed": args.seed,
        "scan_rate": args.scan_rate,
        "lockstep": "true",
        "out": os.path.abspath(out_dir),
    }
    name = os.path.splitext(os.path.basename(world))[0]
    if name == ec.LAP_WORLD:
        launch_args["duration"] = args.paper_duration
        launch_args["laps"] = args.paper_laps
    launch_path = os.path.join(out_dir, "evaluate_run.launch")
    ec.namespaced_launch(launch_path, ns, os.path.join(ec.package_dir(), "launch", "evaluate.launch"), launch_args,
                         args.machine_tag)
    if os.path.isfile(result):
        os.replace(result, result + ".previous")
    status = ec.run_launch(master, launch_path, os.path.join(out_dir, "launch.log"), args.timeout)
    if not os.path.isfile(result):
        raise RuntimeError("%s: no evaluation.yaml (roslaunch status %s; see %s)"
                           % (world, status, os.path.join(out_dir, "launch.log")))


def evaluate_all(args, master=None):
    """Evaluates every world of args.worlds; returns the summary dict (also written to disk)."""
    if args.controller == "table" and not args.q_table:
        raise ec.UsageError("--controller table needs --q-table")
    if args.q_table and not os.path.isfile(args.q_table):
        raise ec.UsageError("Q-table %s does not exist" % args.q_table)
    os.makedirs(args.out, exist_ok=True)
    own_master = master is None
    master = master or ec.Master(log_dir=args.out)
    prefix = args.ns or "eval_%d" % os.getpid()
    rows = []
    errors = []
    try:
        for world in [w for w in args.worlds.split(",") if w]:
            name = os.path.splitext(os.path.basename(world))[0]
            try:
                path = evaluate_world(master, world, args, os.path.join(args.out, name),
                                      ec.safe_ns("%s_%s" % (prefix, name)))
                rows.append(row_of(name, ec.load_evaluation(path)))
                r = rows[-1]
                print("%-15s %-8s band %s %%, laps %s, collisions %s" % (
                    name, r["outcome"], ec.fmt(r["band_percent"], 1), r["laps"], r["collisions"]), flush=True)
            except (RuntimeError, ec.UsageError) as e:
                errors.append(str(e))
                print("%-15s ERROR %s" % (name, e), flush=True)
    finally:
        if own_master:
            master.close()
    behaviours = [r for r in rows if r["success"] is not None]
    summary = {
        "controller": args.controller,
        "q_table": os.path.abspath(args.q_table) if args.q_table else "",
        "seed": args.seed,
        "behaviours_passed": sum(1 for r in behaviours if r["success"]),
        "behaviours_evaluated": len(behaviours),
        "paper_laps_without_crash": next((r["laps_before_collision"] for r in rows if r["world"] == ec.LAP_WORLD), None),
        "errors": errors,
        "worlds": rows,
    }
    ec.write_yaml(os.path.join(args.out, "summary.yaml"), summary)
    title = "Evaluation of %s%s (seed %d): %d/%d behaviours" % (
        args.controller, " " + args.q_table if args.q_table else "", args.seed, summary["behaviours_passed"],
        summary["behaviours_evaluated"])
    ec.write_table(rows, COLUMNS, os.path.join(args.out, "summary"), title)
    return summary


def main():
    args = parse_args()
    try:
        summary = evaluate_all(args)
    except ec.UsageError as e:
        ec.fail(str(e))
    print("behaviours passed: %d/%d; paper laps without a crash: %s; table: %s" % (
        summary["behaviours_passed"], summary["behaviours_evaluated"], summary["paper_laps_without_crash"],
        os.path.join(args.out, "summary.md")))
    return 1 if summary["errors"] else 0


if __name__ == "__main__":
    sys.exit(main())
