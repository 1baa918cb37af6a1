#!/usr/bin/env python3
"""Lossless recording (docs/rosbag.md): full-speed lockstep recordings through train.launch and
evaluate.launch hold exactly one message of each kind per step, counted against the steps the
nodes report; the recorder reports an incomplete bag as an error."""
import collections
import glob
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest
from std_msgs.msg import String

from wallfollow_rl.msg import RecordCounts, RecordStatus

PKG = 'wallfollow_rl'
EPISODES = 8
LAUNCH_TIMEOUT = 240.0  # wall s for a launch to finish by itself
WAIT = 30.0             # wall s for the recorder to answer


class RecordLossless(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_record_lossless', anonymous=True)
        cls.dir = tempfile.mkdtemp(prefix='wallfollow_record_')
        cls.scripts = os.path.join(subprocess.check_output(['rospack', 'find', PKG]).decode().strip(), 'scripts')

    @classmethod
    def tearDownClass(cls):
        if os.environ.get('KEEP_BAG_TEST_DIR') is None:
            shutil.rmtree(cls.dir, ignore_errors=True)

    def checked_launch(self, name, *args):
        """Runs launch_checked.py; returns (exit status, output)."""
        log_path = os.path.join(self.dir, name + '.log')
        with open(log_path, 'w') as log:
            proc = subprocess.Popen(['/usr/bin/python3', os.path.join(self.scripts, 'launch_checked.py')] + list(args),
                                    stdout=log, stderr=subprocess.STDOUT, cwd=self.dir)
            try:
                proc.wait(timeout=LAUNCH_TIMEOUT)
            except subprocess.TimeoutExpired:
                proc.send_signal(signal.SIGINT)
                proc.wait(timeout=60.0)
                self.fail('%s did not end' % name)
        with open(log_path) as f:
            return proc.returncode, f.read()

    @staticmethod
    def read(path):
        counts = collections.Counter()
        stamps = collections.defaultdict(list)
        transitions = []
        statics = []
        with rosbag.Bag(path) as bag:
            for topic, msg, _ in bag.read_messages():
                topic = '/' + topic.lstrip('/')
                counts[topic] += 1
                if topic == '/tf_static':
                    statics.extend(t.child_frame_id for t in msg.transforms)
                if hasattr(msg, 'header'):
                    stamps[topic].append(msg.header.stamp)
                if topic == '/transition':
                    transitions.append(msg)
        return counts, stamps, transitions, statics

    def assert_one_state_per_scan(self, counts, stamps, statics, scans):
        # The simulator publishes odometry, ground truth and tf once per scan it takes (one per
        # step, one per reset, one at the start); a scan may be sent twice (same stamp) to a
        # controller that connected late.
        self.assertEqual(len(set(stamps['/scan'])), scans)
        self.assertLessEqual(counts['/scan'] - scans, 1)
        for topic in ['/ground_truth', '/odom', '/tf']:
            self.assertEqual(counts[topic], scans, topic)
        self.assertEqual(counts['/world_markers'], 1)
        # The static transforms once each: the simulator's base_scan mount and, from
        # robot_state_publisher (sim.launch description:=true), base_link and the wheels.
        self.assertEqual(counts['/tf_static'], 2)
        self.assertEqual(sorted(statics), ['base_link', 'base_scan', 'wheel_left_link', 'wheel_right_link'])

    def test_1_full_speed_training_bag_holds_every_step(self):
        out = os.path.join(self.dir, 'train')
        code, log = self.checked_launch('train', 'train.launch', 'algorithm:=q_learning', 'world:=paper', 'episodes:=%d' % EPISODES,
                                        'lockstep:=true', 'record:=true', 'seed:=3', 'out:=' + out,
                                        'checkpoint_every:=0')
        self.assertEqual(code, 0, log[-3000:])
        self.assertEqual(len([l for l in log.splitlines() if 'bag complete:' in l]), 1, log[-3000:])
        self.assertNotIn('INCOMPLETE', log)
        bags = glob.glob(os.path.join(out, 'train_q_learning_paper_seed3*.bag'))
        self.assertEqual(len(bags), 1, os.listdir(out))
        counts, stamps, transitions, statics = self.read(bags[0])
        with open(os.path.join(out, 'episodes.csv')) as f:
            steps = sum(int(r.split(',')[2]) for r in f.read().strip().splitlines()[1:])
        # Exactly one transition and one command per step the learner reports, one episode each.
        self.assertEqual(counts['/transition'], steps)
        self.assertEqual(counts['/cmd_vel'], steps)
        self.assertEqual(counts['/episode'], EPISODES)
        self.assertEqual([(t.episode, t.step) for t in transitions],
                         sorted((t.episode, t.step) for t in transitions))
        self.assert_one_state_per_scan(counts, stamps, statics, steps + EPISODES + 1)
        # The recorder's line counts the same steps.
        self.assertIn('/learner %d steps' % steps, log)

    def test_2_full_speed_evaluation_bag_holds_every_step(self):
        out = os.path.join(self.dir, 'eval')
        code, log = self.checked_launch('eval', 'evaluate.launch', 'world:=straight', 'controller:=pd', 'record:=true',
                                        'out:=' + out)
        self.assertEqual(code, 0, log[-3000:])
        self.assertEqual(len([l for l in log.splitlines() if 'bag complete:' in l]), 1, log[-3000:])
        bags = glob.glob(os.path.join(out, 'eval_pd_straight*.bag'))
        self.assertEqual(len(bags), 1, os.listdir(out))
        counts, stamps, _, statics = self.read(bags[0])
        # The simulator's steps, as its counts on the recorder's line report them.
        line = [l for l in log.splitlines() if 'bag complete:' in l][0]
        sim_steps = int(line.split('/simulator ')[1].split(' steps')[0])
        self.assertGreater(sim_steps, 50)
        # One command per lockstep period, plus the answer to the last scan, which the simulator
        # (paused by the evaluator at the end of the run) does not step on, and maybe the answer to
        # the scan before the evaluator's reset.
        self.assertIn(counts['/cmd_vel'] - sim_steps, (1, 2))
        # One state at the start, one per step and one per reset (the evaluator resets once).
        self.assert_one_state_per_scan(counts, stamps, statics, sim_steps + 2)

    def run_recorder(self, name, published, claimed):
        """A recorder of topic `fake`; this node publishes `published` messages, claims `claimed`."""
        bag = os.path.join(self.dir, name)
        proc = subprocess.Popen(['rosrun', PKG, 'bag_recorder', '__name:=' + name, '_topics:=fake', '_name:=' + bag,
                                 '_split_size:=0', '_finish_timeout:=2.0'], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, cwd=self.dir)
        status = []
        status_sub = rospy.Subscriber('record_status', RecordStatus, status.append)
        fake = rospy.Publisher('fake', String, queue_size=0)
        counts = rospy.Publisher('record_counts', RecordCounts, queue_size=0, latch=True)
        me = rospy.get_name()
        counts.publish(RecordCounts(node=me, topics=['/fake'], counts=[0], final=False))
        deadline = time.time() + WAIT
        while not any(me in s.listening for s in status):
            self.assertLess(time.time(), deadline, 'the recorder never listened')
            rospy.rostime.wallsleep(0.05)
        for i in range(published):
            fake.publish(String(data=str(i)))
        counts.publish(RecordCounts(node=me, topics=['/fake'], counts=[claimed], final=True, steps=published))
        if published >= claimed:
            # A complete bag: the recorder closes it by itself once it holds the claimed messages.
            while not any(s.closed for s in status):
                self.assertLess(time.time(), deadline, 'the recorder did not close the bag')
                rospy.rostime.wallsleep(0.05)
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)  # the end of the run
        output = proc.communicate(timeout=WAIT)[0].decode()
        status_sub.unregister()
        counts.unregister()
        fake.unregister()
        return proc.returncode, output, bag + '.bag'

    def test_3_recorder_passes_a_complete_bag(self):
        code, output, bag = self.run_recorder('rec_complete', 3, 3)
        self.assertEqual(code, 0, output)
        self.assertIn('bag complete:', output)
        self.assertIn('/fake 3/3', output)
        self.assertTrue(os.path.isfile(bag), output)

    def test_4_recorder_reports_an_incomplete_bag_as_an_error(self):
        code, output, _ = self.run_recorder('rec_incomplete', 3, 5)
        self.assertEqual(code, 1, output)
        self.assertIn('bag INCOMPLETE:', output)
        self.assertIn('/fake 3/5 MISSING 2', output)
        self.assertNotIn('bag complete:', output)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'record_lossless', RecordLossless)
