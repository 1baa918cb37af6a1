#!/usr/bin/env python3
"""Lockstep steps per second, side by side in one run: the transport limit (transport_probe.launch),
the simulator against the minimal controller (lockstep_bench.launch) and train.launch for each
algorithm, as nodes, as nodelets in one manager (nodelet:=true: their loops on one thread, and with
one_thread:=false on a thread each) and in one process without ROS
(train_fast), as steps/s and as a ratio to the limit measured in the same round, the nodelet rows also
as a ratio to train_fast of the same algorithm and round, with each node's (and the nodelet
manager's) peak RSS. Every launch gets a master of its own. Figures are printed, never asserted;
the first line says the load average and the cores, for the machine may not be idle.

    rosrun wallfollow_rl lockstep_table.py [--rounds 3] [--steps 20000] [--episodes 300]
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time

ALGORITHMS = ["q_learning", "sarsa", "sarsa_lambda", "expected_sarsa", "double_q"]
HIDDEN_NODES = {"rosout"}
# The learner's last line in lockstep: scans that waited for a contact in flight and their wall time.
CONTACT_WAITS = r"lockstep: (\d+) of \d+ scans waited for a contact in flight \(\d+ in vain, ([\d.]+) s wall\)"
POLL_PERIOD = 0.05  # s between peak-RSS samples (VmHWM only grows, so the last sample is the peak)


def node_name(pid):
    try:
        with open("/proc/%d/cmdline" % pid, "rb") as f:
            args = f.read().split(b"\0")
    except OSError:
        return None
    for a in args:
        if a.startswith(b"__name:="):
            return a[len(b"__name:="):].decode()
    return None


def peak_rss_kb(pid):
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return None


def children(ppid):
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == ppid:
            out.append(int(entry))
    return out


class RssWatch(threading.Thread):
    """Peak RSS (MB) of each node roslaunch `pid` starts, sampled until stop()."""

    def __init__(self, pid):
        super().__init__(daemon=True)
        self.pid = pid
        self.peaks = {}
        self.names = {}
        self.done = threading.Event()

    def run(self):
        while not self.done.is_set():
            for child in children(self.pid):
                # A child seen between fork and exec has no __name yet: look again next time.
                if self.names.get(child) is None:
                    self.names[child] = node_name(child)
                name = self.names[child]
                kb = peak_rss_kb(child)
                if name and name not in HIDDEN_NODES and kb is not None:
                    self.peaks[name] = max(self.peaks.get(name, 0), kb)
            time.sleep(POLL_PERIOD)

    def stop(self):
        self.done.set()
        self.join()
        return {k: v / 1024.0 for k, v in self.peaks.items()}


def launch(port, args, pattern, timeout, cwd):
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    proc = subprocess.Popen(["roslaunch", "-p", str(port), "wallfollow_rl"] + args, env=env, cwd=cwd,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    watch = RssWatch(proc.pid)
    watch.start()
    try:
        out, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.terminate()
        out, _ = proc.communicate()
        out += "\n(timed out after %d s)" % timeout
    rss = watch.stop()
    found = re.findall(pattern, out)
    if not found:
        sys.stderr.write("roslaunch %s: no figure; its output ends:\n%s\n" % (" ".join(args), out[-3000:]))
        return None, rss, None
    waits = re.findall(CONTACT_WAITS, out)
    return float(found[-1]), rss, (int(waits[-1][0]), float(waits[-1][1])) if waits else None


def in_process(args, pattern, timeout, cwd):
    """train_fast: the same training in one process without ROS, the ceiling of the nodelet rows."""
    proc = subprocess.run(["rosrun", "wallfollow_rl", "train_fast"] + args, cwd=cwd, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, universal_newlines=True, timeout=timeout)
    found = re.findall(pattern, proc.stdout)
    if not found:
        sys.stderr.write("train_fast %s: no figure; its output ends:\n%s\n" % (" ".join(args), proc.stdout[-3000:]))
        return None, {}, None
    return float(found[-1]), {}, None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=3, help="each round measures everything once")
    parser.add_argument("--steps", type=int, default=20000, help="round trips / steps of probe and bench controller")
    parser.add_argument("--episodes", type=int, default=60, help="train.launch episodes (seed 1, paper world)")
    parser.add_argument("--algorithms", default=",".join(ALGORITHMS))
    parser.add_argument("--port", type=int, default=11600, help="first master port (one per launch)")
    parser.add_argument("--timeout", type=int, default=300, help="wall s per launch")
    a = parser.parse_args()
    algorithms = [x for x in a.algorithms.split(",") if x]

    rows = [("transport limit", ["transport_probe.launch", "steps:=%d" % a.steps],
             r"transport_round_trips_per_second (\d+)"),
            ("bench controller", ["lockstep_bench.launch", "steps:=%d" % a.steps], r"lockstep_steps_per_second (\d+)")]
    out_root = tempfile.mkdtemp(prefix="lockstep_table_")
    trained = r"training finished after \d+ episodes \(\d+ steps in [\d.]+ s wall = ([\d.]+) steps/s\)"
    # Training only (select_every 0: the preset's checkpoint selection is not part of the step rate).
    common = ["episodes:=%d" % a.episodes, "select_every:=0", "seed:=1", "lockstep:=true"]
    for alg in algorithms:
        rows.append(("train " + alg, ["train.launch", "algorithm:=" + alg] + common +
                     ["out:=%s/%s" % (out_root, alg)], trained))
    # The same trainings with simulator and learner as nodelets in one manager (train_manager): their
    # loops on one thread (one_thread, the default), then on a thread each.
    for alg in algorithms:
        rows.append(("nodelet " + alg, ["train.launch", "nodelet:=true", "algorithm:=" + alg] + common +
                     ["out:=%s/nodelet_%s" % (out_root, alg)], trained))
    for alg in algorithms:
        rows.append(("nodelet 2 threads " + alg, ["train.launch", "nodelet:=true", "one_thread:=false",
                                                  "algorithm:=" + alg] + common +
                     ["out:=%s/threads_%s" % (out_root, alg)], trained))

    # The same trainings in one process (no ROS): what is left once transport and threads are gone.
    for alg in algorithms:
        rows.append(("in-process " + alg, ["@train_fast", "--algorithm", alg, "--episodes", str(a.episodes),
                                           "--select-every", "0", "--seed", "1",
                                           "--out", "%s/fast_%s" % (out_root, alg)],
                     r"steps in [\d.]+ s wall \((\d+) steps/s\)"))

    print("%d cores; load average at the start %.2f %.2f %.2f" % ((os.cpu_count(),) + os.getloadavg()), flush=True)
    rates = {name: [] for name, _, _ in rows}
    ratios = {name: [] for name, _, _ in rows}
    fast_ratios = {name: [] for name, _, _ in rows}
    rss = {name: {} for name, _, _ in rows}
    port = a.port
    try:
        for r in range(a.rounds):
            limit = None
            this_round = {}
            for name, args, pattern in rows:
                if args[0] == "@train_fast":
                    value, peaks, waits = in_process(args[1:], pattern, a.timeout, out_root)
                else:
                    value, peaks, waits = launch(port, args, pattern, a.timeout, out_root)
                    port += 1
                for node, mb in peaks.items():
                    rss[name][node] = max(rss[name].get(node, 0.0), mb)
                if value is None:
                    continue
                if limit is None and name == "transport limit":
                    limit = value
                this_round[name] = value
                rates[name].append(value)
                if limit:
                    ratios[name].append(value / limit)
                print("round %d  %-32s %8.0f steps/s  %5s  %s%s" % (
                    r + 1, name, value, "%.2fx" % (value / limit) if limit else "-",
                    "  ".join("%s %.1f MB" % kv for kv in sorted(peaks.items())),
                    "  contact waits: %d scans, %.2f s" % waits if waits else ""), flush=True)
            # Nodelets against train_fast of the same algorithm, both of this round.
            for name, value in this_round.items():
                fast = this_round.get("in-process " + name.split()[-1])
                if name.startswith("nodelet") and fast:
                    fast_ratios[name].append(value / fast)
                    print("round %d  %-32s %.2fx train_fast" % (r + 1, name, value / fast), flush=True)
    finally:
        shutil.rmtree(out_root, ignore_errors=True)

    def span(v, fmt):
        if not v:
            return "-"
        return fmt % min(v) if len(v) == 1 or fmt % min(v) == fmt % max(v) else (fmt + "-" + fmt) % (min(v), max(v))

    print("\n%d rounds; x limit = steps/s / transport limit of the same round, x train_fast = steps/s / "
          "in-process steps/s of the same algorithm and round; peak RSS per node (max over rounds); "
          "load average at the end %.2f %.2f %.2f" % ((a.rounds,) + os.getloadavg()))
    print("| %-32s | %-13s | %-11s | %-12s | %s |" % ("benchmark", "steps/s", "x limit", "x train_fast",
                                                      "peak RSS (MB)"))
    print("|%s|%s|%s|%s|%s|" % ("-" * 34, "-" * 15, "-" * 13, "-" * 14, "-" * 30))
    for name, _, _ in rows:
        print("| %-32s | %-13s | %-11s | %-12s | %s |" % (
            name, span(rates[name], "%.0f"), span(ratios[name], "%.2f"), span(fast_ratios[name], "%.2f"),
            ", ".join("%s %.1f" % kv for kv in sorted(rss[name].items()))))
    return 0 if all(rates[name] for name, _, _ in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
