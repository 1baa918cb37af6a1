"""K seeds x the algorithms: trains each (algorithm, seed) with an independent simulator/learner
pair in its own ROS namespace, evaluates its final Q-table on the behaviour worlds and paper.yaml,
and aggregates everything into one table with the median and spread over seeds.

    run_experiments.py --seeds 1-5 --algorithms q_learning,sarsa --episodes 1000 --out exp/
    run_experiments.py --seeds 1-3 --algorithms q_learning --preset paper --baselines --jobs 2 --out exp/

Layout: <out>/<algorithm>/seed_<k>/ holds run.yaml (the settings), the learner's q_table.yaml,
episodes.csv and checkpoint.yaml, train.log, eval/ (evaluate_behaviours.py output) and COMPLETE
(written last). A complete run is skipped; a run that finished training but not evaluation is
only evaluated (worlds already evaluated are kept); an interrupted ROS training with a
checkpoint.yaml resumes from it (train.launch resume:=true); any other partial run directory is
moved aside to seed_<k>.incomplete-<n> (never deleted) and run again. A run directory made with
other settings is an error, not overwritten.
--baselines adds the algorithms `pd` (the PD follower) and `hand_table` (config/hand_table.yaml),
evaluated with each seed and not trained. Aggregate: <out>/summary.{yaml,csv,md}, plots in
<out>/plots/.

All runs share one master (ours, on a free port, unless --master-uri names one); each runs in the
namespace exp_<algorithm>_s<k> with /clock remapped into it, so parallel runs do not share a clock.
--backend inprocess trains with the ROS-free `train_fast` executable (--train-fast, or found in the
workspace), called with the same arguments as train.launch: --algorithm A --episodes N --world W
--seed K --preset P --out DIR, plus --lap-check-every N (default 50): every N episodes the greedy
table drives from the world's first start for 300 s, and the first episode whose table drives a
lap without a crash is the "episodes to first clean lap" of the summary (lap_checks.csv in the run
directory; not available with --backend ros). Every training's wall time goes to train_time.yaml.
--hosts FILE spreads the runs over machines with roslaunch's <machine> tags (experiment_hosts.py
has the format): the runs are dealt round-robin to the hosts' slots, each run's launch files
(training and evaluation) send all its nodes to its host, and machine.yaml in the run directory
names the host that trained and the one that evaluated it. Every host needs this workspace at the
same path, --out on a filesystem they share, and SSH keys and known_hosts for roslaunch.
"""
import argparse
import concurrent.futures
import os
import statistics
import subprocess
import sys
import threading
import time

from wallfollow_rl import eval_common as ec
from wallfollow_rl import evaluate_behaviours as eb
from wallfollow_rl import experiment_hosts as eh

BASELINES = ["pd", "hand_table"]
PRINT_LOCK = threading.Lock()


def say(text):
    with PRINT_LOCK:
        print(text, flush=True)


def parse_seeds(text):
    seeds = []
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        try:
            if "-" in part:
                a, b = (int(v) for v in part.split("-", 1))
                seeds.extend(range(a, b + 1))
            else:
                seeds.append(int(part))
        except ValueError:
            raise ec.UsageError("--seeds: '%s' is not a seed, a range a-b or a list" % part)
    if not seeds:
        raise ec.UsageError("--seeds: no seed given")
    return sorted(set(seeds))


def algorithms(train_fast=""):
    """The update strategies train.launch and train_fast load (pluginlib's: this package's and
    other packages' plugins), as `train_fast --list-algorithms` lists them."""
    try:
        out = subprocess.run([train_fast or "rosrun", *([] if train_fast else [ec.PACKAGE, "train_fast"]),
                              "--list-algorithms"], check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        raise ec.UsageError("cannot list the update strategies (train_fast --list-algorithms): %s" % e)
    return out.split()


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--seeds", default="1-5", help="e.g. 1-5 or 1,2,7 (default 1-5)")
    p.add_argument("--algorithms", default="q_learning,sarsa", help="comma-separated update strategies (train_fast --list-algorithms)")
    p.add_argument("--episodes", type=int, default=1000)
    p.add_argument("--preset", default="default", help="learner preset (config/<preset>.yaml): default, paper")
    p.add_argument("--select-every", type=int, default=0,
                   help="checkpoint selection as train_fast --select-every (default 0: each run keeps its last "
                        "table, whatever the preset's training recipe says)")
    p.add_argument("--world", default="paper", help="training world")
    p.add_argument("--jobs", type=int, default=None, help="runs in parallel on this host (default: every core)")
    p.add_argument("--hosts", default="", help="hosts file: spread the runs over these machines (slots instead of --jobs)")
    p.add_argument("--out", required=True)
    p.add_argument("--baselines", action="store_true", help="also evaluate pd and hand_table with each seed")
    p.add_argument("--eval-worlds", default=",".join(ec.BEHAVIOUR_WORLDS + [ec.LAP_WORLD]))
    p.add_argument("--paper-duration", type=float, default=600.0)
    p.add_argument("--paper-laps", type=int, default=2)
    p.add_argument("--backend", choices=["ros", "inprocess"], default="ros")
    p.add_argument("--scan-rate", type=float, default=10.0,
                   help="Hz: scans and decisions per second, in training and evaluation (5: the real LDS-01)")
    p.add_argument("--train-fast", default="", help="path of the in-process trainer (backend inprocess)")
    p.add_argument("--lap-check-every", type=int, default=50,
                   help="backend inprocess: episodes between greedy lap checks (0: none)")
    p.add_argument("--master-uri", default="", help="use this master instead of starting one")
    p.add_argument("--train-timeout", type=float, default=24 * 3600.0, help="wall s per training run")
    p.add_argument("--eval-timeout", type=float, default=900.0, help="wall s per evaluation world")
    args = p.parse_args(argv)
    args.seed_list = parse_seeds(args.seeds)
    args.algorithm_list = [a for a in args.algorithms.split(",") if a]
    known = algorithms(args.train_fast)
    for a in args.algorithm_list:
        if a not in known:
            raise ec.UsageError("--algorithms: unknown '%s' (known: %s)" % (a, ", ".join(known)))
    if args.baselines:
        args.algorithm_list += [b for b in BASELINES if b not in args.algorithm_list]
    if args.episodes < 1 or (args.jobs is not None and args.jobs < 1):
        raise ec.UsageError("--episodes and --jobs must be >= 1")
    if args.hosts:
        if args.jobs is not None:
            raise ec.UsageError("--hosts: give each host's runs in parallel as its 'slots', not --jobs")
        if args.backend == "inprocess":
            raise ec.UsageError("--hosts needs --backend ros: train_fast runs outside roslaunch, on this host")
        args.host_list = eh.load_hosts(args.hosts)
    else:
        args.host_list = [eh.local_host(args.jobs or os.cpu_count() or 1)]
    args.jobs = sum(h.slots for h in args.host_list)
    if args.lap_check_every < 0:
        raise ec.UsageError("--lap-check-every must be >= 0")
    if args.select_every < 0:
        raise ec.UsageError("--select-every must be >= 0")
    if not args.scan_rate > 0.0:
        raise ec.UsageError("--scan-rate must be > 0 Hz")
    return args


def run_settings(args, algorithm, seed):
    s = {"algorithm": algorithm, "seed": seed, "world": args.world, "eval_worlds": args.eval_worlds,
         "paper_duration": args.paper_duration, "paper_laps": args.paper_laps}
    if args.scan_rate != 10.0:  # recorded only when not the default, so older directories still match
        s["scan_rate"] = args.scan_rate
    if algorithm not in BASELINES:
        s.update({"episodes": args.episodes, "preset": args.preset, "backend": args.backend})
        if args.backend == "inprocess":
            s["lap_check_every"] = args.lap_check_every
        if args.select_every:  # recorded only when set, so older directories still match
            s["select_every"] = args.select_every
    return s


def training_done(run_dir, episodes):
    """True when q_table.yaml holds all `episodes` (an interrupted learner also saves one)."""
    path = os.path.join(run_dir, "q_table.yaml")
    if not os.path.isfile(path):
        return False
    try:
        meta = ec.load_yaml(path, "Q-table").get("metadata") or {}
        return int(meta.get("episodes_done", 0)) >= episodes
    except (ec.UsageError, TypeError, ValueError):
        return False


def prepare_dir(run_dir, settings):
    """Returns 'complete', 'evaluate', 'resume' or 'train' after making run_dir ready for that."""
    baseline = settings["algorithm"] in BASELINES
    if os.path.isdir(run_dir):
        recorded = ec.load_yaml(os.path.join(run_dir, "run.yaml"), "run settings") \
            if os.path.isfile(os.path.join(run_dir, "run.yaml")) else None
        if recorded is not None and recorded != settings:
            raise ec.UsageError("%s was run with other settings (%s); use another --out" % (run_dir, recorded))
        if os.path.isfile(os.path.join(run_dir, "COMPLETE")):
            return "complete"
        if recorded is not None:
            if baseline or training_done(run_dir, settings["episodes"]):
                return "evaluate"  # evaluate_behaviours keeps and skips worlds already evaluated
            if settings.get("backend") == "ros" and os.path.isfile(os.path.join(run_dir, "checkpoint.yaml")):
                return "resume"
        n = 1
        while os.path.exists("%s.incomplete-%d" % (run_dir, n)):
            n += 1
        os.rename(run_dir, "%s.incomplete-%d" % (run_dir, n))
        say("moved the unfinished %s aside to %s.incomplete-%d" % (run_dir, run_dir, n))
    os.makedirs(run_dir)
    ec.write_yaml(os.path.join(run_dir, "run.yaml"), settings)
    return "evaluate" if baseline else "train"


def find_train_fast(args):
    if args.train_fast:
        if not os.access(args.train_fast, os.X_OK):
            raise ec.UsageError("--train-fast %s is not an executable" % args.train_fast)
        return args.train_fast
    dirs = [os.path.join(p, "lib", ec.PACKAGE) for p in os.environ.get("CMAKE_PREFIX_PATH", "").split(":") if p]
    path = ec.which("train_fast", dirs)
    if not path:
        raise ec.UsageError("--backend inprocess: no train_fast executable found (give --train-fast)")
    return path


def train(master, args, algorithm, seed, run_dir, ns, host, resume=False):
    train_args = {"algorithm": algorithm, "episodes": args.episodes, "world": args.world, "seed": seed,
                  "preset": args.preset, "out": os.path.abspath(run_dir)}
    log = os.path.join(run_dir, "train.log")
    if args.backend == "inprocess":
        cmd = [find_train_fast(args)]
        for k, v in train_args.items():
            cmd += ["--" + k, str(v)]
        cmd += ["--lap-check-every", str(args.lap_check_every), "--scan-rate", str(args.scan_rate),
                "--select-every", str(args.select_every), "--quiet"]
        start = time.monotonic()
        with open(log, "a") as f:
            status = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, timeout=args.train_timeout).returncode
    else:
        train_args.update({"lockstep": "true", "record": "false", "resume": "true" if resume else "false",
                           "scan_rate": args.scan_rate, "select_every": args.select_every})
        launch = os.path.join(run_dir, "train_run.launch")
        ec.namespaced_launch(launch, ns, os.path.join(ec.package_dir(), "launch", "train.launch"), train_args,
                             eh.machine_tag(host))
        start = time.monotonic()
        status = ec.run_launch(master, launch, log, args.train_timeout)
    wall = time.monotonic() - start
    if not training_done(run_dir, args.episodes):
        raise RuntimeError("training %s seed %d did not finish its %d episodes (status %s; see %s)"
                           % (algorithm, seed, args.episodes, status, log))
    # A resumed ROS training adds its time to the interrupted one's.
    timing = os.path.join(run_dir, "train_time.yaml")
    earlier = ec.load_yaml(timing, "training time").get("wall_seconds", 0.0) if resume and os.path.isfile(timing) else 0.0
    ec.write_yaml(timing, {"wall_seconds": round(earlier + wall, 2), "backend": args.backend,
                           "jobs_in_parallel": args.jobs, "machine": host.name})


def evaluate(master, args, algorithm, seed, run_dir, ns, host):
    eval_args = eb.parse_args(["--out", os.path.join(run_dir, "eval"), "--seed", str(seed),
                               "--worlds", args.eval_worlds, "--paper-duration", str(args.paper_duration),
                               "--paper-laps", str(args.paper_laps), "--ns", ns,
                               "--timeout", str(args.eval_timeout), "--scan-rate", str(args.scan_rate)])
    eval_args.machine_tag = eh.machine_tag(host)
    if algorithm == "pd":
        eval_args.controller = "pd"
    else:
        eval_args.controller = "table"
        eval_args.q_table = (os.path.join(ec.package_dir(), "config", "hand_table.yaml") if algorithm == "hand_table"
                             else os.path.join(run_dir, "q_table.yaml"))
    summary = eb.evaluate_all(eval_args, master)
    if summary["errors"]:
        raise RuntimeError("evaluation of %s seed %d: %s" % (algorithm, seed, "; ".join(summary["errors"])))
    return summary


def record_machine(run_dir, phase, host):
    """machine.yaml: the host that ran each phase of the run (a resumed run may change hosts)."""
    path = os.path.join(run_dir, "machine.yaml")
    data = ec.load_yaml(path, "machine record") if os.path.isfile(path) else {}
    data[phase] = host.name
    ec.write_yaml(path, data)


def one_run(master, args, algorithm, seed, host):
    run_dir = os.path.join(args.out, algorithm, "seed_%d" % seed)
    ns = ec.safe_ns("exp_%s_s%d" % (algorithm, seed))
    state = prepare_dir(run_dir, run_settings(args, algorithm, seed))
    if state == "complete":
        say("%-15s seed %-3d complete, skipped" % (algorithm, seed))
        return
    if state in ("train", "resume"):
        say("%-15s seed %-3d %s (%d episodes, ns /%s%s)" % (
            algorithm, seed, "training" if state == "train" else "resuming from checkpoint.yaml", args.episodes, ns,
            ", on " + host.name if args.hosts else ""))
        record_machine(run_dir, "training", host)
        train(master, args, algorithm, seed, run_dir, ns, host, resume=state == "resume")
    say("%-15s seed %-3d evaluating%s" % (algorithm, seed, " on " + host.name if args.hosts else ""))
    record_machine(run_dir, "evaluation", host)
    s = evaluate(master, args, algorithm, seed, run_dir, ns, host)
    for w in s["worlds"]:
        if w.get("lost_messages", "-") != "-":
            say("warning: %s seed %d, %s: the evaluation lost messages after its retries (%s)"
                % (algorithm, seed, w["world"], w["lost_messages"]))
    ec.write_yaml(os.path.join(run_dir, "COMPLETE"), {"behaviours_passed": s["behaviours_passed"],
                                                      "paper_laps_without_crash": s["paper_laps_without_crash"]})
    say("%-15s seed %-3d done: %d/%d behaviours, %s paper laps without a crash" % (
        algorithm, seed, s["behaviours_passed"], s["behaviours_evaluated"], s["paper_laps_without_crash"]))


# ---- aggregation ----------------------------------------------------------------------------

def spread(values):
    v = sorted(x for x in values if isinstance(x, (int, float)) and x == x)
    if not v:
        return None
    if len(v) == 1:
        q1 = q3 = v[0]
    else:
        q1, _, q3 = statistics.quantiles(v, n=4, method="inclusive")
    return {"median": statistics.median(v), "q1": q1, "q3": q3, "min": v[0], "max": v[-1], "n": len(v),
            "mean": statistics.fmean(v)}


def is_share(key):
    """Metrics that are 1 or 0 per seed: the table shows their mean, the share of seeds."""
    return key.startswith("success_") or key == "lap_check_reached"


def pooled_watched_ratio(data, action, n):
    """The watched-state ratio of `action` over the last `n` episodes of `data` (read_episodes), as
    the paper defines it: correct greedy choices over all visits to the action's watched states
    (each episode's ratio weighted by its visits). None when they were not visited."""
    ratios, visits = data["watched_" + action][-n:], data["visits_" + action][-n:]
    seen = [(r, v) for r, v in zip(ratios, visits) if v > 0 and r == r]
    total = sum(v for _, v in seen)
    return sum(r * v for r, v in seen) / total if total > 0 else None


def final_episode_metrics(path, share=0.1):
    """The mean return and the watched-state ratios over the last `share` of the episodes of one
    episodes.csv, read once; {} for a file that cannot be read."""
    try:
        from wallfollow_rl import plot_learning
        data = plot_learning.read_episodes(path)
    except ec.UsageError:
        return {}
    n = max(1, int(len(data["episode"]) * share))
    returns = [x for x in data["total_reward"][-n:] if x == x]
    m = {"final_return": sum(returns) / len(returns) if returns else None}
    for a in ec.ACTIONS:
        m["final_watched_" + a] = pooled_watched_ratio(data, a, n)
    return m


def last_watched_ratio(path, action, share=0.1):
    return final_episode_metrics(path, share).get("final_watched_" + action)


def first_clean_lap(path):
    """(checked, first episode whose greedy table drove a lap without a crash, or None)."""
    if not os.path.isfile(path):
        return False, None
    import csv
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            try:
                if int(row["laps"]) > 0:
                    return True, int(row["episode"])
            except (KeyError, ValueError):
                raise ec.UsageError("%s: not a lap_checks.csv (row %s)" % (path, row))
    return True, None


def completed_runs(out):
    """{algorithm: [seed, ...]} of every complete run under `out`, whatever call made it."""
    runs = {}
    for algorithm in sorted(os.listdir(out)):
        base = os.path.join(out, algorithm)
        if not os.path.isdir(base):
            continue
        for name in os.listdir(base):
            if name.startswith("seed_") and name[5:].isdigit() and os.path.isfile(os.path.join(base, name, "COMPLETE")):
                runs.setdefault(algorithm, []).append(int(name[5:]))
    # The strategies by name (as train_fast --list-algorithms lists them), then the baselines.
    order = {b: i + 1 for i, b in enumerate(BASELINES)}
    return {a: sorted(runs[a]) for a in sorted(runs, key=lambda a: (order.get(a, 0), a))}


def aggregate(args):
    """summary.{yaml,csv,md} over every complete run in args.out (earlier calls included)."""
    per_algorithm = {}
    rows = []
    for algorithm, seed_list in completed_runs(args.out).items():
        seeds = {}
        settings = None
        for seed in seed_list:
            run_dir = os.path.join(args.out, algorithm, "seed_%d" % seed)
            if settings is None and os.path.isfile(os.path.join(run_dir, "run.yaml")):
                settings = ec.load_yaml(os.path.join(run_dir, "run.yaml"), "run settings")
                settings.pop("seed", None)
            summary_path = os.path.join(run_dir, "eval", "summary.yaml")
            if not os.path.isfile(os.path.join(run_dir, "COMPLETE")) or not os.path.isfile(summary_path):
                continue
            s = ec.load_yaml(summary_path, "evaluation summary")
            worlds = {w["world"]: w for w in s.get("worlds", [])}
            paper = worlds.get(ec.LAP_WORLD, {})
            m = {"behaviours_passed": s.get("behaviours_passed"),
                 "paper_laps_without_crash": s.get("paper_laps_without_crash"),
                 "paper_band_percent": paper.get("band_percent"),
                 "paper_mean_abs_error": paper.get("mean_abs_error"),
                 "paper_rms_error": paper.get("rms_error"),
                 "paper_speed": paper.get("along_wall_speed"),
                 "paper_collisions_per_100m": paper.get("collisions_per_100m"),
                 "paper_switches_per_metre": paper.get("switches_per_metre")}
            for b in ec.BEHAVIOUR_WORLDS:
                if b in worlds:
                    m["success_" + b] = 1.0 if worlds[b].get("success") else 0.0
            episodes = os.path.join(run_dir, "episodes.csv")
            if os.path.isfile(episodes):
                m.update(final_episode_metrics(episodes))
            checked, first = first_clean_lap(os.path.join(run_dir, "lap_checks.csv"))
            if checked:
                m["lap_check_reached"] = 0.0 if first is None else 1.0
                m["episodes_to_first_clean_lap"] = first
            timing = os.path.join(run_dir, "train_time.yaml")
            if os.path.isfile(timing):
                m["train_wall_seconds"] = ec.load_yaml(timing, "training time").get("wall_seconds")
            seeds[seed] = m
        keys = sorted({k for m in seeds.values() for k in m})
        stats = {k: spread([m.get(k) for m in seeds.values()]) for k in keys}
        per_algorithm[algorithm] = {"settings": settings, "seeds": sorted(seeds), "metrics": stats,
                                    "per_seed": seeds}
        row = {"algorithm": algorithm, "seeds": len(seeds)}
        for k, st in stats.items():
            if st is not None:
                row.update({k + "_median": st["median"], k + "_q1": st["q1"], k + "_q3": st["q3"],
                            k + "_mean": st["mean"]})
        rows.append(row)
    ec.write_yaml(os.path.join(args.out, "summary.yaml"), {
        "spread": "median, quartiles (q1, q3), min, max over seeds",
        "algorithms": per_algorithm})
    write_summary_tables(rows, os.path.join(args.out, "summary"))
    return rows


SHOWN = [("behaviours_passed", "behaviours passed /5", 1)] + [
    ("success_" + b, b.replace("_", " ") + " success", 2) for b in ec.BEHAVIOUR_WORLDS] + [
    ("paper_laps_without_crash", "paper laps w/o crash", 1), ("paper_band_percent", "paper % in band", 1),
    ("paper_mean_abs_error", "paper mean abs error m", 3), ("paper_speed", "paper speed m/s", 3),
    ("paper_collisions_per_100m", "paper coll./100 m", 1), ("paper_switches_per_metre", "paper switches/m", 1),
    ("episodes_to_first_clean_lap", "episodes to first clean lap", 0),
    ("lap_check_reached", "share with a clean lap in training checks", 2),
    ("train_wall_seconds", "training wall s", 1), ("final_return", "final return", 1)] + [
    ("final_watched_" + a, "watched " + a.replace("_", " "), 2) for a in ec.ACTIONS]


def write_summary_tables(rows, stem):
    """CSV with median, q1, q3 and mean columns per metric; markdown with 'median [q1, q3]' cells
    (the mean, a share of seeds, for the yes/no metrics)."""
    import csv
    keys = [k for k, _, _ in SHOWN]
    with open(stem + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["algorithm", "seeds"] + ["%s_%s" % (k, q) for k in keys for q in ("median", "q1", "q3", "mean")])
        for r in rows:
            w.writerow([r["algorithm"], r["seeds"]] + [r.get("%s_%s" % (k, q), "") for k in keys
                                                       for q in ("median", "q1", "q3", "mean")])
    with open(stem + ".md", "w") as f:
        f.write("# Experiments: median [interquartile range] over seeds\n\n")
        f.write("Success columns and the clean-lap share are the share of seeds (the mean of 1 = yes, 0 = no); "
                "the others are medians.\n\n")
        f.write("| algorithm | seeds | " + " | ".join(h for _, h, _ in SHOWN) + " |\n")
        f.write("|---|---|" + "---|" * len(SHOWN) + "\n")
        for r in rows:
            cells = []
            for k, _, d in SHOWN:
                if k + "_median" not in r:
                    cells.append("n/a")
                elif is_share(k):
                    cells.append(ec.fmt(float(r[k + "_mean"]), d))
                elif r[k + "_q1"] == r[k + "_q3"]:
                    cells.append(ec.fmt(float(r[k + "_median"]), d))
                else:
                    cells.append("%s [%s, %s]" % tuple(ec.fmt(float(r[k + q]), d) for q in ("_median", "_q1", "_q3")))
            f.write("| %s | %d | %s |\n" % (r["algorithm"], r["seeds"], " | ".join(cells)))


def plot(args):
    specs = []
    for algorithm, seed_list in completed_runs(args.out).items():
        paths = [os.path.join(args.out, algorithm, "seed_%d" % s, "episodes.csv") for s in seed_list]
        specs += ["%s=%s" % (algorithm, p) for p in paths if os.path.isfile(p)]
    if not specs:
        return
    # The entry point beside the one running (scripts/, or the workspace's lib/wallfollow_rl).
    cmd = [sys.executable, os.path.join(os.path.dirname(os.path.realpath(sys.argv[0])), "plot_learning.py")] + specs + [
        "--out", os.path.join(args.out, "plots")]
    if subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode != 0:
        say("warning: plot_learning.py failed")


def main():
    try:
        args = parse_args()
    except ec.UsageError as e:
        ec.fail(str(e))
    os.makedirs(args.out, exist_ok=True)
    remote = [h.name for h in args.host_list if h.is_remote()]
    if args.master_uri:
        os.environ["ROS_MASTER_URI"] = args.master_uri
        master = ec.Master()
        if remote and ("//localhost:" in master.uri or "//127." in master.uri):
            say("warning: --master-uri %s names this host as localhost: the nodes on %s reach it only if "
                "they run on this machine" % (master.uri, ", ".join(remote)))
    else:
        # Nodes on other machines reach our master by this host's name (ROS_HOSTNAME, ROS_IP or hostname).
        import rosgraph.network
        master = ec.Master(log_dir=args.out, host=rosgraph.network.get_host_name() if remote else "localhost")
    failures = []
    pools = {h.name: concurrent.futures.ThreadPoolExecutor(max_workers=h.slots) for h in args.host_list}
    try:
        runs = [(a, s) for s in args.seed_list for a in args.algorithm_list]
        futures = {pools[host.name].submit(one_run, master, args, a, s, host): (a, s)
                   for (a, s), host in eh.round_robin(runs, args.host_list)}
        for f in concurrent.futures.as_completed(futures):
            try:
                f.result()
            except (RuntimeError, ec.UsageError, subprocess.TimeoutExpired) as e:
                failures.append(str(e))
                say("FAILED: %s" % e)
    finally:
        for pool in pools.values():
            pool.shutdown(wait=True)
        master.close()
    aggregate(args)
    plot(args)
    say("summary: %s (%d failed runs)" % (os.path.join(args.out, "summary.md"), len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
