#!/usr/bin/env python3
"""No run silently trains what the user did not ask for: a finished training resumed trains
nothing (and completes a selection a kill cut short), one output folder takes one training at a
time (a kill -9 leaves no stale lock), a launch takes nothing from the parameters a run before it
left on the master, a misspelt parameter section is an error, Ctrl-C saves the table its
label names, and a bag that cannot be played whole is an error, not a wait or a half report. Each case has its own master on its own port (fault_injection.py's Master).

  run_safety.py PORT [RunSafety.test_NAME]   (run by test_run_safety)"""
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fault_injection as fi  # noqa: E402  (the Master, its nodes and episodes.csv helpers)

PORT = int(sys.argv[1]) if len(sys.argv) > 1 else 11801
PKG = fi.PKG


def read(path):
    with open(path, "rb") as f:
        return f.read()


def table_values(path):
    """The Q-values of a table file, without its metadata."""
    text = read(path).decode()
    return text[text.index("\nstates:"):]


class RunSafety(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="wallfollow_rl_safety_")
        self.master = None

    def tearDown(self):
        if self.master:
            self.master.close()
        shutil.rmtree(self.tmp, ignore_errors=True)

    def logs(self):
        return "\n".join("---- %s\n%s" % (n.log_path, n.text()[-3000:]) for n in self.master.nodes[1:])

    def launch(self, name, *args):
        return self.master.start(name, ["roslaunch", "wallfollow_rl", "train.launch"] + list(args))

    def test_a_finished_run_resumed_trains_nothing_and_completes_a_killed_selection(self):
        self.master = fi.Master(PORT, self.tmp)
        simulator = self.master.simulator("_lockstep_warn_after:=1.0")
        out = os.path.join(self.tmp, "finished")
        self.assertEqual(self.master.learner(out, 4, "_checkpoint_every:=2", "__name:=first").wait(120), 0, self.logs())
        names = ["q_table.yaml", "checkpoint.yaml", "episodes.csv"]
        before = {n: read(os.path.join(out, n)) for n in names}
        again = self.master.learner(out, 4, "_checkpoint_every:=2", "_resume:=true", "__name:=again")
        self.assertEqual(again.wait(60), 0, self.logs())
        self.assertIn("already finished after 4 of 4 episodes: nothing to train", again.text())
        self.assertNotRegex(again.text(), r"episode 5\b")
        self.assertEqual({n: read(os.path.join(out, n)) for n in names}, before)

        # Killed during the checkpoint selection: no table is named q_table.yaml until the choice is
        # written, and the resume makes the choice without training.
        out = os.path.join(self.tmp, "selecting")
        select = ["_select_every:=2", "_select_worlds:=gen:3000-3019", "_select_seconds:=150"]
        selecting = self.master.learner(out, 4, "__name:=selecting", *select)
        self.assertTrue(selecting.wait_for(r"checkpoint selection: driving", 120), self.logs())
        selecting.signal(signal.SIGKILL)
        selecting.wait(10)
        self.assertNotIn("selected:", selecting.text(), "the selection ended before the kill: " + self.logs())
        self.assertFalse(os.path.exists(os.path.join(out, "q_table.yaml")))
        last = read(os.path.join(out, "q_table_last.yaml"))
        rows = read(os.path.join(out, "episodes.csv"))
        resumed = self.master.learner(out, 4, "_resume:=true", "__name:=completing", *select)
        self.assertTrue(resumed.wait_for(r"checkpoint selection: driving", 120), self.logs())
        during = len(simulator.text())
        self.assertEqual(resumed.wait(180), 0, self.logs())
        # The simulator waited for the selecting learner (connected, silent) without a warning.
        waited = simulator.text()[during:]
        self.assertNotIn("lockstep: no cmd_vel", waited, self.logs())
        self.assertIn("waiting for the connected controller's cmd_vel", simulator.text(), self.logs())
        self.assertIn("its final table was not written: writing it", resumed.text())
        self.assertNotRegex(resumed.text(), r"episode 5\b")
        self.assertIn('selection: "episode ', read(os.path.join(out, "q_table.yaml")).decode())
        self.assertIn("episodes_done: 4", read(os.path.join(out, "q_table_last.yaml")).decode())
        self.assertEqual(read(os.path.join(out, "q_table_last.yaml")), last)
        self.assertEqual(read(os.path.join(out, "episodes.csv")), rows)
        # A resume with another seed is refused.
        other = self.master.learner(out, 4, "_resume:=true", "_seed:=7", "__name:=other_seed", *select)
        self.assertEqual(other.wait(60), 1, self.logs())
        self.assertIn("trained with seed 5, this run asks for 7", other.text())

    def test_one_output_folder_takes_one_training_at_a_time(self):
        self.master = fi.Master(PORT + 1, self.tmp)
        out = os.path.join(self.tmp, "shared")
        # No simulator: the first learner waits for it, holding the folder.
        first = self.master.learner(out, 3, "__name:=first")
        self.assertTrue(first.wait_for(r"waiting for the simulator", 30), self.logs())
        second = self.master.learner(out, 3, "__name:=second")
        self.assertEqual(second.wait(30), 1, self.logs())
        self.assertRegex(second.text(), r"output folder '%s' is in use by another training \(pid \d+ on host \S+ "
                         r"since \S+, learner /first\)" % re.escape(out))
        nodelet = self.master.start("nodelet", ["rosrun", "nodelet", "nodelet", "standalone", "wallfollow_rl/Learner",
                                                "__name:=third", "_mode:=train", "_out:=" + out])
        self.assertTrue(nodelet.wait_for(r"is in use by another training", 30), self.logs())
        fast = subprocess.run(["rosrun", "wallfollow_rl", "train_fast", "--quiet", "--episodes", "1", "--out", out],
                              env=self.master.env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=60)
        self.assertEqual(fast.returncode, 2, fast.stdout)
        self.assertIn(b"is in use by another training", fast.stdout)
        # Killed with -9, the first leaves no lock behind.
        first.stop()
        later = self.master.learner(out, 3, "__name:=later")
        self.assertTrue(later.wait_for(r"waiting for the simulator", 30), self.logs())
        self.assertNotIn("in use", later.text())

    def test_a_misspelt_parameter_section_or_a_missing_selection_world_is_an_error(self):
        self.master = fi.Master(PORT + 2, self.tmp)
        learner = self.master.learner(os.path.join(self.tmp, "misspelt"), 2, "_rewards/collision_reward:=-50",
                                      "__name:=misspelt")
        self.assertEqual(learner.wait(30), 1, self.logs())
        self.assertIn("parameters under /misspelt", learner.text())
        self.assertIn("unknown key 'rewards'", learner.text())
        # A selection world that does not exist fails the run before it trains, not after.
        out = os.path.join(self.tmp, "no_world")
        learner = self.master.learner(out, 4, "_select_every:=2", "_select_worlds:=straight,nosuchworld",
                                      "__name:=no_world")
        self.assertEqual(learner.wait(30), 1, self.logs())
        self.assertIn("/no_world/select_worlds: ", learner.text())
        self.assertIn("nosuchworld", learner.text())
        self.assertFalse(os.path.exists(os.path.join(out, "episodes.csv")))

    def test_a_launch_takes_nothing_from_the_parameters_a_run_before_it_left(self):
        self.master = fi.Master(PORT + 3, self.tmp)
        common = ["preset:=paper", "world:=straight", "algorithm:=q_learning", "seed:=5"]
        first = self.launch("first", "episodes:=2", "select_every:=0", "alpha:=0.3",
                            "out:=" + os.path.join(self.tmp, "a"), *common)
        self.assertEqual(first.wait(180), 0, self.logs())
        self.assertRegex(first.text(), r"train: q_learning, 2 episodes.*alpha 0\.3")
        # The same learner name, nothing said about the episodes or alpha: the preset's, not the last run's.
        plain = self.launch("plain", "out:=" + os.path.join(self.tmp, "b"), *common)
        self.assertTrue(plain.wait_for(r"train: q_learning, \d+ episodes", 60), self.logs())
        # Ctrl-C: roslaunch ends its nodes (each in a session of its own, out of reach of a kill).
        plain.signal(signal.SIGINT)
        plain.wait(60)
        self.assertRegex(plain.text(), r"train: q_learning, 1000 episodes.*alpha 0\.1,")
        # A nodelet run leaves ~exit_status; a node run after it starts clean.
        nodelet = self.launch("nodelet", "nodelet:=true", "episodes:=2", "out:=" + os.path.join(self.tmp, "c"),
                              *common)
        self.assertEqual(nodelet.wait(180), 0, self.logs())
        node = self.launch("node", "episodes:=2", "out:=" + os.path.join(self.tmp, "d"), *common)
        self.assertEqual(node.wait(180), 0, self.logs())
        self.assertNotIn("unknown key", node.text())
        self.assertTrue(os.path.exists(os.path.join(self.tmp, "d", "q_table.yaml")), self.logs())

    def test_ctrl_c_saves_the_table_of_the_last_finished_episode(self):
        self.master = fi.Master(PORT + 4, self.tmp)
        sim = self.master.simulator()
        out = os.path.join(self.tmp, "interrupted")
        learner = self.master.learner(out, 50, "_checkpoint_every:=0", "__name:=interrupted")
        self.assertTrue(fi.wait_rows(out, 3, 120), self.logs())
        learner.signal(signal.SIGINT)
        self.assertEqual(learner.wait(60), 0, self.logs())
        # (mid-episode nearly always, a shutdown row then; between two episodes the check still holds)
        done = len([r for r in fi.episode_rows(out) if r["end_reason"] != "shutdown"])
        self.assertIn("episodes_done: %d\n" % done, read(os.path.join(out, "q_table.yaml")).decode())
        # The same run on a fresh simulator, keeping the table after every episode (a selection every
        # episode, cut short): the one after the last finished episode has the same values.
        # (stopped cleanly, so that the master forgets its reset service before the new one offers it)
        sim.signal(signal.SIGINT)
        sim.wait(30)
        fresh = self.master.simulator()
        self.assertTrue(fresh.wait_for(r"world .*straight", 60), self.logs())
        again = os.path.join(self.tmp, "kept")
        keeping = self.master.learner(again, 50, "_checkpoint_every:=0", "_select_every:=1", "_select_from:=1",
                                      "__name:=keeping")
        self.assertTrue(fi.wait_rows(again, done + 1, 180), self.logs())
        keeping.stop()
        kept = os.path.join(again, "checkpoints", "q_table_%06d.yaml" % done)
        self.assertEqual(table_values(os.path.join(out, "q_table.yaml")), table_values(kept))
        self.assertEqual(table_values(os.path.join(out, "checkpoint.yaml")), table_values(kept))

    def write_bag(self, path, scans=40, chunk_threshold=4096):
        """A bag of `scans` usable scans on /scan, 0.1 s apart, in small chunks."""
        import rosbag
        import rospy
        from sensor_msgs.msg import LaserScan
        with rosbag.Bag(path, "w", chunk_threshold=chunk_threshold) as bag:
            for k in range(scans):
                scan = LaserScan()
                scan.header.stamp = rospy.Time.from_sec(1.0 + 0.1 * k)
                scan.header.frame_id = "base_scan"
                scan.angle_min, scan.angle_max = 0.0, 6.2657
                scan.angle_increment = 0.017453292
                scan.range_min, scan.range_max = 0.12, 3.5
                scan.ranges = [1.0 if 45 <= i <= 135 else 0.5 for i in range(360)]
                bag.write("/scan", scan, scan.header.stamp)

    def evaluate_bag(self, name, bag):
        out = os.path.join(self.tmp, name + "_report")
        return self.master.start(name, ["/usr/bin/python3", os.path.join(PKG, "scripts", "launch_checked.py"),
                                        "--main", "bag_evaluator", "play.launch", "bag:=" + bag, "evaluate:=true",
                                        "q_table:=" + os.path.join(PKG, "config", "hand_table.yaml"),
                                        "rviz:=false", "rate:=10", "out:=" + out]), out

    def test_a_bad_bag_is_an_error_not_a_wait_or_a_half_report(self):
        self.master = fi.Master(PORT + 5, self.tmp)
        good = os.path.join(self.tmp, "good.bag")
        self.write_bag(good)
        played, out = self.evaluate_bag("good", good)
        self.assertEqual(played.wait(120), 0, self.logs())
        self.assertTrue(os.path.exists(os.path.join(out, "bag_evaluation.yaml")), self.logs())
        # Empty, and truncated (no index): refused when the evaluator starts.
        empty = os.path.join(self.tmp, "empty.bag")
        open(empty, "w").close()
        truncated = os.path.join(self.tmp, "truncated.bag")
        with open(truncated, "wb") as f:
            f.write(read(good)[:len(read(good)) // 2])
        for name, bag in (("empty", empty), ("truncated", truncated)):
            played, out = self.evaluate_bag(name, bag)
            self.assertEqual(played.wait(120), 1, self.logs())
            self.assertIn("bag '%s' cannot be played" % bag, played.text())
            self.assertFalse(os.path.exists(os.path.join(out, "bag_evaluation.yaml")))
        # Damaged mid-file (a message of a middle chunk unreadable, the index intact): the player dies
        # half way; the evaluator says so and writes no report. Through plain roslaunch (which exits 0
        # whatever its nodes did) the evaluator's own count is the only check.
        import struct
        import rosbag
        with rosbag.Bag(good) as bag:
            chunks = [c.pos for c in bag._chunks]
        data = bytearray(read(good))
        pos = chunks[len(chunks) // 2]
        header_len = struct.unpack_from("<I", data, pos)[0]
        first_record = pos + 4 + header_len + 4
        data[first_record:first_record + 4] = b"\xff\xff\xff\x7f"
        damaged = os.path.join(self.tmp, "damaged.bag")
        with open(damaged, "wb") as f:
            f.write(bytes(data))
        out = os.path.join(self.tmp, "damaged_report")
        played = self.master.start("damaged", ["roslaunch", "wallfollow_rl", "play.launch", "bag:=" + damaged,
                                               "evaluate:=true", "rviz:=false", "rate:=10", "out:=" + out,
                                               "q_table:=" + os.path.join(PKG, "config", "hand_table.yaml")])
        self.assertIsNotNone(played.wait(120), self.logs())
        self.assertRegex(played.text(), r"\[play-1\] process has died")
        self.assertRegex(played.text(), r"bag evaluation: \d+ of the bag's 40 scans were played: the playback ended "
                         r"early")
        self.assertFalse(os.path.exists(os.path.join(out, "bag_evaluation.yaml")))
        # launch_checked.py turns it into an exit status.
        played, out = self.evaluate_bag("damaged_checked", damaged)
        self.assertEqual(played.wait(120), 1, self.logs())
        self.assertFalse(os.path.exists(os.path.join(out, "bag_evaluation.yaml")))

if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]] + sys.argv[2:], verbosity=2)
