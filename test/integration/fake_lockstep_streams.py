#!/usr/bin/env python3
"""rostest of the evaluator's sample assembly without a simulator: plays a scripted lockstep run
(ground truth, scan and command for each 0.1 s step, the robot at 0.2 m/s beside a wall 0.5 m to
its right) and sends a collision stamped at step `collision_step` only after every scan, as a
collision message that arrived late would. The evaluator must still end the run there."""
import math
import os
import shutil
import unittest

import rospy
import rostest
import yaml
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String
from wallfollow_rl.msg import Collision

STEPS = 40
PERIOD = 0.1


def scan_at(stamp):
    s = LaserScan()
    s.header.stamp = stamp
    s.header.frame_id = "base_scan"
    s.angle_min, s.angle_increment = 0.0, math.radians(1.0)
    s.angle_max = math.radians(359.0)
    s.range_min, s.range_max = 0.12, 3.5
    # A straight wall 0.5 m to the right (y = -0.5 in the scanner frame).
    ranges = []
    for i in range(360):
        a = math.radians(i)
        ranges.append(min(3.5, -0.5 / math.sin(a)) if math.sin(a) < -1e-9 and -0.5 / math.sin(a) <= 3.5 else 0.0)
    s.ranges = ranges
    return s


class LateCollision(unittest.TestCase):
    def test_late_collision_ends_the_run_where_it_happened(self):
        collision_step = int(rospy.get_param("~collision_step", 12))
        pubs = {
            "ground_truth": rospy.Publisher("ground_truth", Odometry, queue_size=1000),
            "scan": rospy.Publisher("scan", LaserScan, queue_size=1000),
            "cmd_vel": rospy.Publisher("cmd_vel", Twist, queue_size=1000),
            "collision": rospy.Publisher("collision", Collision, queue_size=10),
        }
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        while any(p.get_num_connections() == 0 for p in pubs.values()):
            self.assertLess(rospy.Time.now(), deadline, "the evaluator did not subscribe")
            rospy.rostime.wallsleep(0.05)
        for k in range(STEPS):
            stamp = rospy.Time(1.0 + k * PERIOD)
            gt = Odometry()
            gt.header.stamp = stamp
            gt.header.frame_id = "map"
            gt.pose.pose.position.x = 0.02 * k
            gt.pose.pose.orientation.w = 1.0
            pubs["ground_truth"].publish(gt)
            pubs["scan"].publish(scan_at(stamp))
            cmd = Twist()
            cmd.linear.x = 0.2
            cmd.angular.z = 0.1 * (k % 2)  # a switch every step
            pubs["cmd_vel"].publish(cmd)
        c = Collision()
        c.header.stamp = rospy.Time(1.0 + collision_step * PERIOD - 0.03)
        c.pose.x = 0.02 * collision_step
        c.wall = "scripted"
        pubs["collision"].publish(c)

        msg = rospy.wait_for_message("/evaluator/result", String, timeout=60.0)
        with open(msg.data) as f:
            result = yaml.safe_load(f)
        m, n = result["metrics"], result["messages"]
        self.assertEqual(m["stop_reason"], "collision")
        self.assertEqual(m["collisions"], 1)
        self.assertAlmostEqual(m["end_time"], 1.0 + collision_step * PERIOD, places=6)
        self.assertEqual(m["samples"], collision_step + 1)
        self.assertAlmostEqual(m["distance"], 0.02 * collision_step, places=6)
        self.assertEqual(m["switches"], collision_step)
        self.assertAlmostEqual(m["band_share"], 1.0, places=6)
        self.assertEqual(n["cmd_vel"], collision_step + 1)
        self.assertEqual(n["uncommanded"], 0)
        self.assertEqual(n["scan_gaps"], 0)
        with open(msg.data.replace("evaluation.yaml", "trajectory.csv")) as f:
            rows = f.read().strip().split("\n")
        self.assertEqual(len(rows), collision_step + 2)  # header + samples
        self.assertTrue(rows[-1].endswith(",1"), rows[-1])
        out = os.path.dirname(msg.data)
        if os.path.basename(out).startswith("wallfollow_rl_test_"):
            shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    rospy.init_node("fake_lockstep_streams")
    rostest.rosrun("wallfollow_rl", "late_collision", LateCollision)
