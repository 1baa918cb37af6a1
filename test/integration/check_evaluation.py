#!/usr/bin/env python3
"""rostest check of an evaluator run: waits for the evaluator's latched ~result (the path of its
evaluation.yaml) and checks that the behaviour succeeded without a collision and that every scan
of the evaluated span became a sample with its own command and ground-truth pose."""
import os
import shutil
import unittest

import rospy
import rostest
import yaml
from std_msgs.msg import String


class CheckEvaluation(unittest.TestCase):
    def test_behaviour_succeeds_without_collision(self):
        topic = rospy.get_param("~result_topic", "/evaluator/result")
        timeout = float(rospy.get_param("~timeout", 180.0))
        behaviour = rospy.get_param("~behaviour")
        msg = rospy.wait_for_message(topic, String, timeout=timeout)
        with open(msg.data) as f:
            result = yaml.safe_load(f)
        b, m, n = result["behaviour"], result["metrics"], result["messages"]
        self.assertTrue(b["evaluated"])
        self.assertEqual(b["name"], behaviour)
        self.assertTrue(b["success"], "outcome %s" % b["outcome"])
        self.assertEqual(m["stop_reason"], "goal")
        self.assertEqual(m["collisions"], 0)
        self.assertGreater(m["distance"], 1.0)
        self.assertGreater(m["band_share"], 0.5)
        self.assertGreater(m["samples"], 10)
        self.assertEqual(n["scans"], m["samples"])
        self.assertEqual(n["ground_truth"], m["samples"])
        self.assertEqual(n["cmd_vel"], m["samples"])
        self.assertEqual(n["scan_gaps"], 0)
        self.assertEqual(n["uncommanded"], 0)
        self.assertEqual(n["pose_mismatch"], 0)
        out = os.path.dirname(msg.data)
        if os.path.basename(out).startswith("wallfollow_rl_test_"):
            shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    rospy.init_node("check_evaluation")
    rostest.rosrun("wallfollow_rl", "check_evaluation", CheckEvaluation)
