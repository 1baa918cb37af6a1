#!/usr/bin/env python3
"""run_experiments.py --hosts over SSH: this host and a second "machine", an sshd on a loopback
port (test/support/loopback_sshd.py) that roslaunch reaches with paramiko and an env-loader.

  run_experiments_hosts.py PORT [HostsSpread.test_NAME]   (run by test_run_experiments_hosts)

PORT is the master's. Checks: runs dealt to both hosts ran there (machine.yaml, the <machine> tag
in the run's launch files, the env-loader called over SSH for the remote run's training and
evaluation and for nothing else, sshd's log of the key accepted); the Q-tables and the summary
table equal those of the same seeds run on this host alone; a bad hosts file is refused before
anything starts. sshd is stopped afterwards, whatever happened. Nothing here looks at times."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest


HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(PKG, "test", "support"))
from wallfollow_rl import eval_common as ec  # noqa: E402
import loopback_sshd  # noqa: E402

PORT = int(sys.argv[1]) if len(sys.argv) > 1 else 11781
RUNNER = os.path.join(PKG, "scripts", "run_experiments.py")
# Tiny runs: 3 training episodes, one short evaluation world.
RUN_ARGS = ["--seeds", "1-2", "--algorithms", "q_learning", "--episodes", "3", "--eval-worlds", "straight"]


def run_experiments(args, env, log_path):
    with open(log_path, "w") as log:
        return subprocess.run(["/usr/bin/python3", RUNNER] + args, env=env, stdout=log,
                              stderr=subprocess.STDOUT, timeout=1800).returncode


def text(path):
    with open(path, errors="replace") as f:
        return f.read()


def states(path):
    """A Q-table's states section (labels and values): the metadata names the output directory."""
    return ec.load_yaml(path, "Q-table")["states"]


def summary_without_times(path):
    """summary.csv's rows without the wall-time columns (those differ between any two runs)."""
    with open(path, newline="") as f:
        return [{k: v for k, v in row.items() if "wall_seconds" not in k} for row in csv.DictReader(f)]


class HostsSpread(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="wallfollow_rl_hosts_")
        cls.sshd = loopback_sshd.LoopbackSshd(os.path.join(cls.tmp, "ssh"))
        cls.master = None
        try:
            cls.sshd.start()
            cls.master = ec.Master(port=PORT, log_dir=cls.tmp)
        except BaseException:
            cls.tearDownClass()
            raise
        cls.calls = os.path.join(cls.tmp, "env_loader_calls.txt")
        loader = cls.sshd.write_env_loader(os.path.join(cls.tmp, "env_loader.sh"), cls.calls)
        cls.hosts = os.path.join(cls.tmp, "hosts.yaml")
        ec.write_yaml(cls.hosts, {"hosts": [{"name": "here", "address": "localhost", "slots": 1},
                                            cls.sshd.host_entry("loop", loader)]})
        cls.env = cls.sshd.client_env(dict(os.environ, ROS_LOG_DIR=os.path.join(cls.tmp, "ros_log")))
        common = RUN_ARGS + ["--master-uri", cls.master.uri]
        cls.spread_dir = os.path.join(cls.tmp, "spread")
        cls.local_dir = os.path.join(cls.tmp, "local")
        cls.spread_status = run_experiments(common + ["--hosts", cls.hosts, "--out", cls.spread_dir], cls.env,
                                            os.path.join(cls.tmp, "spread.txt"))
        cls.local_status = run_experiments(common + ["--jobs", "1", "--out", cls.local_dir], cls.env,
                                           os.path.join(cls.tmp, "local.txt"))

    @classmethod
    def tearDownClass(cls):
        if cls.master is not None:
            cls.master.close()
        cls.sshd.stop()
        if os.environ.get("KEEP_TEST_DIR") != "1":
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def output(self):
        return "\n".join("--- %s\n%s" % (n, text(os.path.join(self.tmp, n)))
                         for n in ("spread.txt", "local.txt") if os.path.isfile(os.path.join(self.tmp, n)))

    def run_dir(self, out, seed):
        return os.path.join(out, "q_learning", "seed_%d" % seed)

    def test_both_hosts_ran_the_runs_dealt_to_them(self):
        self.assertEqual(self.spread_status, 0, self.output())
        for seed, host in ((1, "here"), (2, "loop")):
            d = self.run_dir(self.spread_dir, seed)
            self.assertEqual(ec.load_yaml(os.path.join(d, "machine.yaml")),
                             {"training": host, "evaluation": host}, seed)
            self.assertEqual(ec.load_yaml(os.path.join(d, "train_time.yaml"))["machine"], host)
            for launch in ("train_run.launch", os.path.join("eval", "straight", "evaluate_run.launch")):
                self.assertIn('<machine name="%s"' % host, text(os.path.join(d, launch)), launch)
            # Each run keeps its last table whatever the preset's recipe: selection off, explicitly.
            self.assertIn('<arg name="select_every" value="0"', text(os.path.join(d, "train_run.launch")))
            self.assertTrue(os.path.isfile(os.path.join(d, "COMPLETE")), seed)
        # The remote run's training and its evaluation each started one roslaunch child over SSH
        # through the env-loader; the local run never went through it.
        calls = text(self.calls).splitlines() if os.path.isfile(self.calls) else []
        self.assertEqual(len(calls), 2, calls)
        for call in calls:
            self.assertIn("roslaunch -c", call)
        self.assertIn("Accepted publickey for", self.sshd.log_text())
        self.assertIn("remote[", text(os.path.join(self.run_dir(self.spread_dir, 2), "train.log")))
        self.assertNotIn("remote[", text(os.path.join(self.run_dir(self.spread_dir, 1), "train.log")))

    def test_the_results_equal_those_of_a_run_on_this_host_alone(self):
        self.assertEqual(self.spread_status, 0, self.output())
        self.assertEqual(self.local_status, 0, self.output())
        for seed in (1, 2):
            self.assertEqual(ec.load_yaml(os.path.join(self.run_dir(self.local_dir, seed), "machine.yaml")),
                             {"training": "localhost", "evaluation": "localhost"})
            self.assertEqual(states(os.path.join(self.run_dir(self.spread_dir, seed), "q_table.yaml")),
                             states(os.path.join(self.run_dir(self.local_dir, seed), "q_table.yaml")), seed)
        spread = summary_without_times(os.path.join(self.spread_dir, "summary.csv"))
        self.assertEqual(len(spread), 1)
        self.assertEqual(spread, summary_without_times(os.path.join(self.local_dir, "summary.csv")))

    def test_a_bad_hosts_file_is_refused_before_anything_starts(self):
        bad = os.path.join(self.tmp, "bad_hosts.yaml")
        out = os.path.join(self.tmp, "bad")
        for hosts, message in (({"hosts": [{"address": "localhost", "slot": 2}]}, "unknown key 'slot'"),
                               ({"hosts": [{"name": "a"}]}, "'address' is required"),
                               ({"hosts": []}, "non-empty list"),
                               ({"hosts": [{"address": "localhost", "slots": 0}]}, "'slots'")):
            ec.write_yaml(bad, hosts)
            log = os.path.join(self.tmp, "bad.txt")
            self.assertEqual(run_experiments(RUN_ARGS + ["--hosts", bad, "--out", out], self.env, log), 2, hosts)
            self.assertIn(message, text(log))
            self.assertIn(bad, text(log))
        ec.write_yaml(bad, {"hosts": [{"address": "localhost"}]})
        log = os.path.join(self.tmp, "bad.txt")
        self.assertEqual(run_experiments(RUN_ARGS + ["--hosts", bad, "--jobs", "2", "--out", out], self.env, log), 2)
        self.assertIn("slots", text(log))
        self.assertEqual(run_experiments(RUN_ARGS + ["--hosts", bad, "--backend", "inprocess", "--out", out],
                                         self.env, log), 2)
        self.assertIn("--backend ros", text(log))
        self.assertEqual(run_experiments(RUN_ARGS + ["--select-every", "-1", "--out", out], self.env, log), 2)
        self.assertIn("--select-every must be >= 0", text(log))
        self.assertFalse(os.path.isdir(os.path.join(out, "q_learning")))

    def test_runs_are_dealt_in_turn_to_the_slots(self):
        from wallfollow_rl import experiment_hosts as eh
        hosts = [eh.Host("a", 1), eh.Host("b", 2)]
        dealt = [h.name for _, h in eh.round_robin(list(range(7)), hosts)]
        self.assertEqual(dealt, ["a", "b", "b", "a", "b", "b", "a"])


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]] + sys.argv[2:], verbosity=2)
