#!/usr/bin/env python3
"""rostest: every node that drives stops on an unusable scan and stays alive.

A fake simulator (the reset service, a collision publisher, scans) talks to a training learner, a
run-mode learner and the PD follower, each in its own namespace. For each kind of bad scan it first
sends a good scan (the answer must drive: 0.2 m/s), then the bad one: the run-mode learner and the
PD follower must answer it with a zero cmd_vel; the training learner must end its episode
(end_reason unusable_scan) and reset the robot, which stops it, without a command. Each node must
answer the next good scan again (it did not die)."""
import math
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from sensor_msgs.msg import LaserScan
from wallfollow_rl.msg import Collision, EpisodeStats
from wallfollow_rl.srv import Reset, ResetResponse

NAMESPACES = ("train", "run", "pd")
NAN = float("nan")
INF = float("inf")


def good_scan():
    s = LaserScan()
    s.header.frame_id = "base_scan"
    s.angle_min, s.angle_increment = 0.0, math.radians(1.0)
    s.angle_max = math.radians(359.0)
    s.range_min, s.range_max = 0.12, 3.5
    s.ranges = [1.5] * 360
    for i in range(250, 321):
        s.ranges[i] = 0.5  # a wall on the right at d_w
    return s


def bad(**fields):
    s = good_scan()
    for k, v in fields.items():
        setattr(s, k, v)
    return s


BAD_SCANS = {
    "angle_increment 0": bad(angle_increment=0.0),
    "angle_increment negative": bad(angle_increment=-math.radians(1.0)),
    "angle_increment NaN": bad(angle_increment=NAN),
    "range_max 0": bad(range_max=0.0),
    "range_max NaN": bad(range_max=NAN),
    "no beams": bad(ranges=[]),
    "one beam": bad(ranges=[0.5]),
    "all NaN": bad(ranges=[NAN] * 360),
    "all 0": bad(ranges=[0.0] * 360),
    "all inf": bad(ranges=[INF] * 360),
    "all negative": bad(ranges=[-1.0] * 360),
    "angle_min NaN": bad(angle_min=NAN),
    "range_min above range_max": bad(range_min=4.0),
}


class Node:
    """One controller under test, seen through its namespace's topics."""

    def __init__(self, ns):
        self.ns = ns
        self.cond = threading.Condition()
        self.commands = []
        self.episodes = []
        self.resets = 0
        self.scan_pub = rospy.Publisher("/%s/scan" % ns, LaserScan, queue_size=10)
        self.collision_pub = rospy.Publisher("/%s/collision" % ns, Collision, queue_size=10)
        rospy.Subscriber("/%s/cmd_vel" % ns, Twist, self.on_cmd, queue_size=100)
        rospy.Service("/%s/simulator/reset" % ns, Reset, self.on_reset)  # the simulator's ~reset
        rospy.Subscriber("/%s/episode" % ns, EpisodeStats, self.on_episode, queue_size=100)

    def on_episode(self, msg):
        with self.cond:
            self.episodes.append(msg)
            self.cond.notify_all()

    def on_cmd(self, msg):
        with self.cond:
            self.commands.append(msg)
            self.cond.notify_all()

    def on_reset(self, _req):
        with self.cond:
            self.resets += 1
            self.cond.notify_all()
        return ResetResponse(success=True, message="fake", start="", stamp=rospy.Time.now())

    def episode_end(self, scan, timeout=10.0):
        """Publishes `scan` (stamped now); returns (end reasons of the episodes it ended, whether a
        reset followed, the commands sent meanwhile)."""
        with self.cond:
            seen = (len(self.commands), len(self.episodes), self.resets)
        scan.header.stamp = rospy.Time.now()
        self.scan_pub.publish(scan)
        deadline = rospy.get_time() + timeout
        with self.cond:
            while (len(self.episodes) == seen[1] or self.resets == seen[2]) and rospy.get_time() < deadline:
                self.cond.wait(0.05)
            rospy.sleep(0.1)  # a command sent by mistake would arrive meanwhile
            return ([e.end_reason for e in self.episodes[seen[1]:]], self.resets > seen[2],
                    self.commands[seen[0]:])

    def answer(self, scan, timeout=10.0, stamp=None):
        """Publishes `scan` (stamped now, or `stamp`) and returns the next command, or None."""
        with self.cond:
            seen = len(self.commands)
        scan.header.stamp = rospy.Time.now() if stamp is None else stamp
        self.scan_pub.publish(scan)
        deadline = rospy.get_time() + timeout
        with self.cond:
            while len(self.commands) == seen and rospy.get_time() < deadline:
                self.cond.wait(0.05)
            return self.commands[seen] if len(self.commands) > seen else None


NODES = {}


def node(ns):
    """The one Node of `ns` (its reset service can be offered once per process)."""
    if ns not in NODES:
        NODES[ns] = Node(ns)
    return NODES[ns]


class BadScans(unittest.TestCase):
    def test_every_driving_node_stops_on_unusable_scans(self):
        nodes = [node(ns) for ns in NAMESPACES]
        deadline = rospy.get_time() + 60.0
        for n in nodes:
            while n.scan_pub.get_num_connections() == 0 and rospy.get_time() < deadline:
                rospy.sleep(0.1)
            self.assertGreater(n.scan_pub.get_num_connections(), 0, "%s does not subscribe to scan" % n.ns)
        train = nodes[0]
        with train.cond:
            while train.resets == 0 and rospy.get_time() < deadline:
                train.cond.wait(0.1)
        self.assertGreater(train.resets, 0, "the training learner never asked for a reset")
        rospy.sleep(0.2)
        # A node that has waited for scans may have sent a stop of its own just now (never driving
        # blind): good scans until one is answered by driving, so that each answer below is the
        # answer to its scan (a loaded machine made the first one the stop).
        for n in nodes:
            for _ in range(10):
                warm = n.answer(good_scan())
                if warm is not None and abs(warm.linear.x - 0.2) < 1e-3:
                    break
            self.assertIsNotNone(warm, "%s: no answer to a good scan" % n.ns)
        for n in nodes:
            for name, scan in BAD_SCANS.items():
                before = n.answer(good_scan())
                self.assertIsNotNone(before, "%s: no answer to a good scan before '%s'" % (n.ns, name))
                self.assertAlmostEqual(before.linear.x, 0.2, places=3, msg="%s: good scan before '%s'" % (n.ns, name))
                if n.ns == "train":
                    ends, reset, commands = n.episode_end(scan)
                    self.assertEqual(ends, ["unusable_scan"], "train: the scan with %s" % name)
                    self.assertTrue(reset, "train: no reset after the scan with %s" % name)
                    self.assertEqual(commands, [], "train: a command answered the scan with %s" % name)
                    continue
                answer = n.answer(scan)
                self.assertIsNotNone(answer, "%s: no answer to the scan with %s" % (n.ns, name))
                self.assertEqual((answer.linear.x, answer.angular.z), (0.0, 0.0),
                                 "%s drives on a scan with %s" % (n.ns, name))
            after = n.answer(good_scan())
            self.assertIsNotNone(after, "%s: no answer to a good scan after the bad ones (did it die?)" % n.ns)
            self.assertAlmostEqual(after.linear.x, 0.2, places=3)

    def test_run_mode_answers_every_scan_of_a_driver_that_stamps_them_alike(self):
        # A driver without a clock stamps every scan 0: only a lockstep simulator re-sends a scan.
        run = node("run")
        deadline = rospy.get_time() + 60.0
        while run.scan_pub.get_num_connections() == 0 and rospy.get_time() < deadline:
            rospy.sleep(0.1)
        for k in range(3):
            answer = run.answer(good_scan(), stamp=rospy.Time(0))
            self.assertIsNotNone(answer, "run: scan %d stamped 0 was not answered" % (k + 1))
            self.assertAlmostEqual(answer.linear.x, 0.2, places=3)


if __name__ == "__main__":
    rospy.init_node("learner_bad_scans")
    rostest.rosrun("wallfollow_rl", "learner_bad_scans", BadScans)
