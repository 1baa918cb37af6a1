#!/usr/bin/env python3
"""rosbag integration test: record, check, play back, evaluate, learn offline (docs/rosbag.md)."""
import collections
import glob
import os
import shutil
import signal
import subprocess
import tempfile
import threading
import unittest

import rosbag
import rospy
import rostest
import yaml
from sensor_msgs.msg import LaserScan

PKG = 'wallfollow_rl'
EPISODES = 3
RUN_STEPS = 300          # run-mode steps to record
SCAN_MARGIN = 20         # scans the learner may let pass while it waits for the recorder
LAUNCH_TIMEOUT = 180.0   # wall s for a launch to finish by itself
ACTIONS = [1.5707963267948966, 0.7853981633974483, 0.0, -0.7853981633974483, -1.5707963267948966]


def nearest_action(z):
    return min(range(len(ACTIONS)), key=lambda a: abs(ACTIONS[a] - z))


def wait_exit(proc, timeout):
    """Waits for a launch to end by itself; False (and the launch stopped) on timeout."""
    try:
        proc.wait(timeout=timeout)
        return True
    except subprocess.TimeoutExpired:
        stop(proc)
        return False


def stop(proc):
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=60.0)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


class BagRecordPlay(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_bag_record_play', anonymous=True)
        cls.dir = tempfile.mkdtemp(prefix='wallfollow_bag_')
        cls.table = os.path.join(rospy.get_param('~pkg_dir', ''), 'config', 'hand_table.yaml')
        if not os.path.isfile(cls.table):
            cls.table = os.path.join(
                subprocess.check_output(['rospack', 'find', PKG]).decode().strip(), 'config', 'hand_table.yaml')
        cls.log = open(os.path.join(cls.dir, 'launches.log'), 'w')

    @classmethod
    def tearDownClass(cls):
        cls.log.close()
        if os.environ.get('KEEP_BAG_TEST_DIR') is None:
            shutil.rmtree(cls.dir, ignore_errors=True)

    def launch(self, *args):
        return subprocess.Popen(['roslaunch', PKG] + list(args), stdout=self.log, stderr=subprocess.STDOUT,
                                cwd=self.dir)

    def read(self, path):
        counts = collections.Counter()
        transitions, episodes, commands = [], [], []
        with rosbag.Bag(path) as bag:
            for topic, msg, _ in bag.read_messages():
                topic = '/' + topic.lstrip('/')  # record.launch stores relative names
                counts[topic] += 1
                if topic == '/transition':
                    transitions.append(msg)
                elif topic == '/episode':
                    episodes.append(msg)
                elif topic == '/cmd_vel':
                    commands.append(msg)
        return counts, transitions, episodes, commands

    def test_1_training_bag(self):
        out = os.path.join(self.dir, 'train')
        proc = self.launch('train.launch', 'algorithm:=q_learning', 'episodes:=%d' % EPISODES, 'world:=paper', 'lockstep:=true', 'record:=true',
                           'seed:=3', 'out:=' + out, 'checkpoint_every:=0')
        self.assertTrue(wait_exit(proc, LAUNCH_TIMEOUT), 'training did not end')
        bags = sorted(glob.glob(os.path.join(out, 'train_q_learning_paper_seed3*.bag')))
        self.assertEqual(len(bags), 1, 'expected one bag named after the run, got %s' % os.listdir(out))
        counts, transitions, episodes, commands = self.read(bags[0])
        for topic in ['/scan', '/odom', '/ground_truth', '/cmd_vel', '/tf', '/tf_static', '/episode',
                      '/transition', '/world_markers', '/robot_markers']:
            self.assertGreater(counts[topic], 0, topic + ' missing from the bag')
        # One episode message per episode, one transition per step, one command per decision.
        self.assertEqual([e.episode for e in episodes], list(range(1, EPISODES + 1)))
        per_episode = collections.Counter(t.episode for t in transitions)
        for e in episodes:
            self.assertEqual(per_episode[e.episode], e.steps, 'episode %d' % e.episode)
            steps = [t.step for t in transitions if t.episode == e.episode]
            self.assertEqual(steps, list(range(e.steps)))
            self.assertTrue([t for t in transitions if t.episode == e.episode][-1].done)
        self.assertEqual(len(commands), len(transitions))
        # Every step starts from a scan, every episode from one more; the simulator does not wait
        # for the recorder, and on a loaded machine a recorder stall can cost a few dozen scans of
        # a lockstep run (docs/rosbag.md), never more than it published.
        self.assertGreaterEqual(counts['/scan'], 0.5 * (len(transitions) + EPISODES))
        self.assertLessEqual(counts['/scan'], len(transitions) + 2 * EPISODES + 1)
        crashes = sum(1 for e in episodes if e.end_reason == 'collision')
        self.assertGreaterEqual(counts['/collision'], crashes)
        # The episode messages agree with the CSV of the same run.
        with open(os.path.join(out, 'episodes.csv')) as f:
            rows = f.read().strip().splitlines()[1:]
        self.assertEqual([int(r.split(',')[2]) for r in rows], [e.steps for e in episodes])
        self.__class__.train_bag = bags[0]

    def test_2_offline_learning_is_deterministic(self):
        bag = getattr(self.__class__, 'train_bag', None)
        self.assertIsNotNone(bag, 'needs the training bag of test_1')
        tables = []
        for name in ['a.yaml', 'b.yaml']:
            path = os.path.join(self.dir, name)
            subprocess.check_call(['rosrun', PKG, 'learn_from_bag', '--out', path, '--algorithm', 'double_q',
                                   '--sweeps', '3', '--seed', '5', bag], stdout=self.log, stderr=self.log)
            with open(path) as f:
                tables.append(yaml.safe_load(f))
        self.assertEqual(tables[0], tables[1])
        note = tables[0]['metadata']['note']
        self.assertIn('sweeps 3;', note)
        self.assertIn('source transition;', note)
        self.assertIn('diag_bound', tables[0]['config']['state'])
        # A bad bag: one clear error, non-zero exit.
        bad = os.path.join(self.dir, 'not_a.bag')
        with open(bad, 'w') as f:
            f.write('nope')
        rc = subprocess.call(['rosrun', PKG, 'learn_from_bag', '--out', os.path.join(self.dir, 'c.yaml'), bad],
                             stdout=self.log, stderr=self.log)
        self.assertNotEqual(rc, 0)

    def test_2b_plots_from_the_bag(self):
        bag = getattr(self.__class__, 'train_bag', None)
        self.assertIsNotNone(bag, 'needs the training bag of test_1')
        scripts = os.path.join(subprocess.check_output(['rospack', 'find', PKG]).decode().strip(), 'scripts')
        out = os.path.join(self.dir, 'plots')
        subprocess.check_call(['/usr/bin/python3', os.path.join(scripts, 'plot_learning.py'), bag, '--out', out,
                               '--window', '1'], stdout=self.log, stderr=self.log)
        subprocess.check_call(['/usr/bin/python3', os.path.join(scripts, 'plot_trajectory.py'), bag, '--world', 'paper',
                               '--out', os.path.join(out, 'trajectory.png')], stdout=self.log, stderr=self.log)
        for png in ['return.png', 'length.png', 'trajectory.png']:
            self.assertGreater(os.path.getsize(os.path.join(out, png)), 1000, png)

    def test_3_run_bag_plays_back_into_evaluate(self):
        prefix = os.path.join(self.dir, 'demo', 'run')
        seen = []
        enough = threading.Event()

        def on_scan(msg):
            seen.append(msg.header.stamp)
            if len(seen) >= RUN_STEPS + SCAN_MARGIN:
                enough.set()

        # Progress is counted on the simulator's scans, not on `transition` or `cmd_vel`: the learner
        # waits for the recorder by counting those topics' subscribers, and a subscriber of ours
        # would pass for the recorder.
        sub = rospy.Subscriber('/scan', LaserScan, on_scan)
        proc = self.launch('run.launch', 'q_table:=' + self.table, 'lockstep:=true', 'record:=true',
                           'bag:=' + prefix)
        enough.wait(timeout=LAUNCH_TIMEOUT)
        sub.unregister()
        stop(proc)
        self.assertGreaterEqual(len(seen), RUN_STEPS, 'the run did not drive')
        bags = sorted(glob.glob(prefix + '_hand_table_paper_*.bag'))
        self.assertEqual(len(bags), 1, os.listdir(os.path.dirname(prefix)))
        counts, transitions, _, commands = self.read(bags[0])
        self.assertGreaterEqual(len(transitions), RUN_STEPS)
        self.assertTrue(all(t.greedy for t in transitions))
        # The recorded transitions carry the commanded actions (one command per scan: CI twice saw
        # an extra command, the learner answering both copies of the first scan, stamp 0.0).
        driving = [nearest_action(c.angular.z) for c in commands if abs(c.linear.x) > 1e-6]
        self.assertEqual([t.action for t in transitions], driving[:len(transitions)])

        out = os.path.join(self.dir, 'eval')
        proc = self.launch('play.launch', 'bag:=' + bags[0], 'evaluate:=true', 'q_table:=' + self.table,
                           'out:=' + out, 'rviz:=false', 'rate:=20')
        self.assertTrue(wait_exit(proc, LAUNCH_TIMEOUT), 'the bag evaluation did not end')
        with open(os.path.join(out, 'bag_evaluation.yaml')) as f:
            report = yaml.safe_load(f)
        self.assertEqual(report['source'], 'transition')
        self.assertEqual(report['state_mismatches'], 0)
        # Every recorded step whose scan reached the evaluator (all of them on an idle machine).
        self.assertGreaterEqual(report['compared'], 0.95 * len(transitions))
        self.assertLessEqual(report['compared'], len(transitions))
        self.assertEqual(report['agreed'], report['compared'])
        self.assertEqual(report['agreement'], 1.0)
        self.assertEqual(sum(report['state_visits'].values()), report['scans'])
        with open(os.path.join(out, 'bag_steps.csv')) as f:
            self.assertEqual(len(f.read().strip().splitlines()), report['compared'] + 1)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'bag_record_play', BagRecordPlay)
