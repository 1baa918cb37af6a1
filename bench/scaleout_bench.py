#!/usr/bin/env python3
"""1 against 2 parallel runs of run_experiments.py, side by side in one call: the same runs
(--seeds, q_learning, --episodes, evaluated on straight.yaml) done
  - one at a time on this host (--jobs 1),
  - two at a time on this host (--jobs 2),
  - two at a time over two hosts, this one and an sshd on a loopback port reached by roslaunch
    over SSH (--hosts, test/support/loopback_sshd.py), as a second machine would be.
Prints one markdown row per setting: wall seconds of the whole call, training steps per wall
second over all runs (episodes.csv), and the speed-up over one at a time.

    python3 bench/scaleout_bench.py [--seeds 1-4] [--episodes 100] [--out DIR]

Each setting starts its own master; the outputs stay in --out (default: a temporary directory).
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time

PKG = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.join(PKG, "test", "support"))
from wallfollow_rl import eval_common as ec  # noqa: E402
import loopback_sshd  # noqa: E402


def training_steps(out):
    steps = 0
    for root, _, names in os.walk(out):
        if "episodes.csv" in names:
            with open(os.path.join(root, "episodes.csv"), newline="") as f:
                steps += sum(int(row["steps"]) for row in csv.DictReader(f))
    return steps


def run(label, extra, args, env, out):
    cmd = ["/usr/bin/python3", os.path.join(PKG, "scripts", "run_experiments.py"), "--seeds", args.seeds,
           "--algorithms", "q_learning", "--episodes", str(args.episodes), "--eval-worlds", "straight",
           "--out", out] + extra
    start = time.monotonic()
    with open(out + ".log", "w") as log:
        status = subprocess.run(cmd, env=env, stdout=log, stderr=subprocess.STDOUT).returncode
    wall = time.monotonic() - start
    if status != 0:
        raise SystemExit("%s: run_experiments.py exited with %d (see %s.log)" % (label, status, out))
    train = sum(ec.load_yaml(os.path.join(root, "train_time.yaml"))["wall_seconds"]
                for root, _, names in os.walk(out) if "train_time.yaml" in names)
    return {"label": label, "wall": wall, "steps": training_steps(out), "train_sum": train}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--seeds", default="1-4")
    p.add_argument("--episodes", type=int, default=100)
    p.add_argument("--out", default="")
    args = p.parse_args()
    out = os.path.abspath(args.out or tempfile.mkdtemp(prefix="scaleout_bench_"))
    os.makedirs(out, exist_ok=True)
    rows = []
    env = dict(os.environ)
    rows.append(run("1 at a time, this host (--jobs 1)", ["--jobs", "1"], args, env, os.path.join(out, "jobs1")))
    rows.append(run("2 at a time, this host (--jobs 2)", ["--jobs", "2"], args, env, os.path.join(out, "jobs2")))
    with loopback_sshd.LoopbackSshd(os.path.join(out, "ssh")) as sshd:
        loader = sshd.write_env_loader(os.path.join(out, "env_loader.sh"), os.path.join(out, "env_loader_calls.txt"))
        hosts = os.path.join(out, "hosts.yaml")
        ec.write_yaml(hosts, {"hosts": [{"name": "here", "address": "localhost", "slots": 1},
                                        sshd.host_entry("loop", loader)]})
        rows.append(run("2 at a time, this host + 1 over SSH (--hosts)", ["--hosts", hosts], args,
                        sshd.client_env(env), os.path.join(out, "hosts2")))
    base = rows[0]["wall"]
    print("%d cores; %s seeds x q_learning, %d episodes each, evaluated on straight.yaml; outputs in %s\n"
          % (os.cpu_count(), args.seeds, args.episodes, out))
    print("| setting | wall s | training steps ÷ wall s | sum of training wall s | speed-up |")
    print("|---|---|---|---|---|")
    for r in rows:
        print("| %s | %.1f | %.0f | %.1f | %.2f |" % (r["label"], r["wall"], r["steps"] / r["wall"], r["train_sum"],
                                                 base / r["wall"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
