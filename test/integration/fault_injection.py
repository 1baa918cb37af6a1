#!/usr/bin/env python3
"""Fault injection into a lockstep training: the simulator killed and started again under a
running learner, the learner killed (kill -9 and Ctrl-C) and resumed, a frozen clock, a lost
master. Each case has its own master on its own port; the nodes run as separate processes so that
they can be killed, and their output is read back.

  fault_injection.py PORT [FaultInjection.test_NAME]   (run by test_fault_injection)

Checks: the learner recovers from the restarted simulator (a new episode) and finishes; after each
resume episodes.csv holds one row per episode; resuming with another setting is an error naming
it; while nothing answers, the learner keeps saying what it waits for in wall time; a lost master
is reported again and again, not once."""
import csv
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest

PORT = int(sys.argv[1]) if len(sys.argv) > 1 else 11761
PKG = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


class Node:
    """One process with its output in a file."""

    def __init__(self, env, log_path, args):
        self.log_path = log_path
        self.log = open(log_path, "w")
        self.proc = subprocess.Popen(args, env=env, stdout=self.log, stderr=subprocess.STDOUT,
                                     start_new_session=True)

    def text(self):
        with open(self.log_path, errors="replace") as f:
            return f.read()

    def wait_for(self, pattern, timeout):
        """True once `pattern` (a regex) is in the output, within `timeout` wall seconds."""
        deadline = time.time() + timeout
        while time.time() < deadline:
            if re.search(pattern, self.text()):
                return True
            time.sleep(0.2)
        return False

    def signal(self, sig):
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, sig)

    def wait(self, timeout):
        try:
            return self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            return None

    def stop(self):
        self.signal(signal.SIGKILL)
        self.proc.wait()
        self.log.close()


def free_port(start):
    """The first port from `start` on that nothing listens on: a master left over by a killed run
    would otherwise be taken for this case's own, with its parameters."""
    for port in range(start, start + 100):
        with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
            return port
    raise RuntimeError("no free port in %d..%d" % (start, start + 99))


class Master:
    """A master of its own and the nodes started on it."""

    def __init__(self, port, tmp):
        port = free_port(port)
        self.tmp = tmp
        self.env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port, ROSCONSOLE_STDOUT_LINE_BUFFERED="1",
                        ROS_LOG_DIR=os.path.join(tmp, "ros_log"), PYTHONUNBUFFERED="1")
        self.nodes = []
        # rosmaster itself, not roscore: roscore starts it in a session of its own, out of reach of
        # a kill of roscore's process group.
        self.core = self.start("rosmaster", ["rosmaster", "--core", "-p", str(port), "-w", "3"])
        deadline = time.time() + 30
        while time.time() < deadline:
            if self.core.proc.poll() is not None:
                break
            if subprocess.call(["rosparam", "set", "/use_sim_time", "true"], env=self.env,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) == 0:
                return
            time.sleep(0.3)
        raise RuntimeError("rosmaster on port %d did not start:\n%s" % (port, self.core.text()))

    def start(self, name, args):
        node = Node(self.env, os.path.join(self.tmp, "%s_%d.log" % (name, len(self.nodes))), args)
        self.nodes.append(node)
        return node

    def simulator(self, *extra):
        return self.start("simulator", ["rosrun", "wallfollow_rl", "simulator", "_world:=straight",
                                        "_worlds_dir:=" + os.path.join(PKG, "worlds"), "_lockstep:=true"] +
                          list(extra))

    def learner(self, out, episodes, *extra):
        return self.start("learner", ["rosrun", "wallfollow_rl", "learner", "_mode:=train", "_out:=" + out,
                                      "_episodes:=%d" % episodes, "_lockstep:=true", "_world:=straight",
                                      "_worlds_dir:=" + os.path.join(PKG, "worlds"), "_reset_retry:=2.0",
                                      "_algorithm:=q_learning", "_seed:=5"] + list(extra))

    def close(self):
        for node in reversed(self.nodes):
            node.stop()


def episode_rows(out):
    path = os.path.join(out, "episodes.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def wait_rows(out, n, timeout):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if len(episode_rows(out)) >= n:
            return True
        time.sleep(0.1)
    return False


class FaultInjection(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="wallfollow_rl_faults_")
        self.master = None

    def tearDown(self):
        if self.master:
            self.master.close()

    def logs(self):
        return "\n".join("---- %s\n%s" % (n.log_path, n.text()[-3000:]) for n in self.master.nodes[1:])

    def assertOneRowPerEpisode(self, out, episodes):
        numbers = [int(r["episode"]) for r in episode_rows(out)]
        self.assertEqual(numbers, list(range(1, episodes + 1)), "episodes.csv of %s:\n%s" % (out, self.logs()))
        self.assertNotIn("shutdown", [r["end_reason"] for r in episode_rows(out)])

    def test_a_restarted_simulator_is_recovered_from(self):
        self.master = Master(PORT, self.tmp)
        out = os.path.join(self.tmp, "restart")
        sim = self.master.simulator()
        learner = self.master.learner(out, 12, "_checkpoint_every:=0")
        self.assertTrue(wait_rows(out, 3, 90), self.logs())
        sim.stop()
        time.sleep(1.0)
        self.master.simulator()
        self.assertTrue(learner.wait_for(r"clock went back .* it was restarted; episode \d+ starts again", 60),
                        self.logs())
        self.assertEqual(learner.wait(120), 0, self.logs())
        self.assertOneRowPerEpisode(out, 12)

    def test_a_killed_or_interrupted_learner_resumes_with_one_row_per_episode(self):
        self.master = Master(PORT + 1, self.tmp)
        out = os.path.join(self.tmp, "resume")
        self.master.simulator()
        learner = self.master.learner(out, 16, "_checkpoint_every:=3")
        # Killed between checkpoints: the episodes after the last one run again.
        self.assertTrue(wait_rows(out, 5, 90), self.logs())
        while len(episode_rows(out)) % 3 == 0:
            time.sleep(0.01)
        learner.stop()
        # Resuming with another setting is refused before anything is touched.
        rows = episode_rows(out)
        # (under another name: private parameters stay on the master after a node ends)
        wrong = self.master.learner(out, 16, "_checkpoint_every:=3", "_resume:=true", "_alpha:=0.3",
                                    "__name:=learner_wrong")
        self.assertEqual(wrong.wait(60), 1, self.logs())
        self.assertIn("alpha: the table has 0.1, this run asks for 0.3", wrong.text())
        self.assertEqual(episode_rows(out), rows)
        # Resumed, then interrupted with Ctrl-C mid-episode, then resumed again to the end.
        resumed = self.master.learner(out, 16, "_checkpoint_every:=3", "_resume:=true")
        self.assertTrue(resumed.wait_for(r"resuming from .* after episode \d+", 60), self.logs())
        self.assertTrue(wait_rows(out, 10, 90), self.logs())
        resumed.signal(signal.SIGINT)
        self.assertEqual(resumed.wait(60), 0, self.logs())
        self.assertIn("interrupted after", resumed.text())
        last = self.master.learner(out, 16, "_checkpoint_every:=3", "_resume:=true")
        self.assertEqual(last.wait(120), 0, self.logs())
        self.assertOneRowPerEpisode(out, 16)

    def test_waits_are_reported_in_wall_time_while_the_clock_stands_still(self):
        self.master = Master(PORT + 2, self.tmp)
        # No simulator: /use_sim_time is set and no /clock ever comes.
        learner = self.master.learner(os.path.join(self.tmp, "frozen"), 2)
        self.assertTrue(learner.wait_for(r"(?s)(waiting for the simulator.*){3}", 20),
                        "the learner went quiet while waiting:\n" + learner.text())

    def test_a_lost_master_is_reported_again_and_again(self):
        self.master = Master(PORT + 3, self.tmp)
        self.master.simulator()
        learner = self.master.learner(os.path.join(self.tmp, "master"), 1000, "_checkpoint_every:=0")
        self.assertTrue(wait_rows(os.path.join(self.tmp, "master"), 2, 90), self.logs())
        self.master.core.stop()
        self.assertTrue(learner.wait_for(r"(?s)(has not answered for.*){2}", 30),
                        "the learner did not keep reporting the lost master:\n" + learner.text()[-3000:])

    def test_unknown_parameters_are_errors(self):
        self.master = Master(PORT + 4, self.tmp)
        sim = self.master.start("simulator", ["rosrun", "wallfollow_rl", "simulator", "_world:=straight",
                                              "_worlds_dir:=" + os.path.join(PKG, "worlds"), "_scan_rat:=5"])
        pd = self.master.start("pd_follower", ["rosrun", "wallfollow_rl", "pd_follower", "_kpp:=1"])
        self.assertTrue(sim.wait_for(r"parameter /simulator/scan_rat is not one of this node's", 30), sim.text())
        self.assertTrue(pd.wait_for(r"parameter /pd_follower/kpp is not one of this node's", 30), pd.text())
        self.assertNotIn("/simulator/world ", sim.text())
        # Neither runs with a setting it does not have.
        self.assertEqual(sim.wait(30), 1, sim.text())
        self.assertEqual(pd.wait(30), 1, pd.text())


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]] + sys.argv[2:], verbosity=2)
