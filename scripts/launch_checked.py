#!/usr/bin/env python3
"""Runs one of the package's launch files like roslaunch, but ends with its main node's verdict.

roslaunch ends a run by a required node's death, printing a red "REQUIRED process [...] has died!"
banner even when the node finished its work, and exits 0 even when the node failed. This runs the
same launch file through roslaunch's own API with the main node not required: when the main node
ends, the launch is shut down, one line says how it ended, and the exit status is the node's (0 on
success). When another required node ends first (the simulator, say), the run fails naming it; a
node the launch file does not require (play.launch evaluate:=true's player) may end before,
with status 0.

  launch_checked.py train.launch out:=/tmp/run episodes:=20
  launch_checked.py evaluate.launch q_table:=... out:=...
  launch_checked.py --main learner --expect /tmp/run/q_table.yaml train.launch out:=/tmp/run

--main NODE    the node whose end ends the run (default: evaluator for evaluate.launch, else learner)
--expect FILE  after a successful end, FILE must exist (else the run fails)
A main node run as a nodelet (train.launch nodelet:=true: a `nodelet load` process, which exits 0
whatever the nodelet did) is judged by the status the nodelet leaves in its parameter ~exit_status
when it ends (wallfollow_rl's LoopNodelet); a missing ~exit_status is a failure.
Exit status: the main node's (1 when it was killed by a signal), 1 when another node ended first
or when the recording of a record:=true run is incomplete (the recorder's line says what is
missing), 2 on bad usage.
"""
import argparse
import os
import sys
import threading
import time

import rosgraph
import roslaunch
import roslaunch.parent
import roslaunch.pmon
import roslaunch.rlutil
import rospkg
from roslaunch.core import RLException

DEFAULT_MAIN = {"evaluate.launch": "evaluator"}
RECORDER = "record"  # the node name of record.launch's bag_recorder


def say(msg):
    print("\033[1m[wallfollow_rl]\033[0m " + msg, flush=True)


class Watch(roslaunch.pmon.ProcessListener):
    """Remembers how the first process that ended did so."""

    def __init__(self, main):
        self.main = main
        self.ended = threading.Event()
        self.name = None
        self.exit_code = None
        self.recorder_exit_code = None  # the bag_recorder (record.launch) checks its bag at the end
        self.optional = set()  # nodes the launch file does not require: their clean end ends nothing

    def process_died(self, process_name, exit_code):
        if exit_code == 0 and process_name.rsplit("-", 1)[0] in self.optional:
            return
        if process_name.rsplit("-", 1)[0] == RECORDER:
            self.recorder_exit_code = exit_code
            if exit_code == 0:
                # Its bag is complete; a main node that is a nodelet ends a little later (its
                # loader exits after the unload).
                return
        if self.ended.is_set():
            return
        # roslaunch names processes NODE-N.
        self.name = process_name.rsplit("-", 1)[0]
        self.exit_code = exit_code
        self.ended.set()


class Parent(roslaunch.parent.ROSLaunchParent):
    """ROSLaunchParent whose main node is not required, so that its end prints no banner."""

    def __init__(self, main, watch, *args, **kwargs):
        self._main = main
        self._watch = watch
        self.status_param = None  # ~exit_status of a main node that is a nodelet
        super().__init__(*args, **kwargs)

    def _load_config(self):
        super()._load_config()
        self._watch.optional = {n.name for n in self.config.nodes
                                if not n.required and n.name not in (self._main, RECORDER)}
        found = [n for n in self.config.nodes if n.name == self._main]
        if not found:
            raise RLException(
                "the launch has no node named '%s' (--main)" % self._main)
        for node in found:
            node.required = False
            if node.package == "nodelet" and node.args.split()[:1] == ["load"]:
                self.status_param = rosgraph.names.ns_join(
                    rosgraph.names.ns_join(node.namespace or "/", node.name), "exit_status")


def resolve(launch):
    if os.path.isfile(launch):
        return os.path.abspath(launch)
    path = os.path.join(rospkg.RosPack().get_path("wallfollow_rl"), "launch", launch)
    if not os.path.isfile(path):
        raise SystemExit("launch_checked: no launch file %s (neither a path nor in the package's "
                         "launch/)" % launch)
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--main", help="the node whose end ends the run")
    ap.add_argument("--expect", help="a file the main node must have written")
    ap.add_argument("launch")
    ap.add_argument("launch_args", nargs="*", metavar="name:=value")
    args = ap.parse_args(argv)
    bad = [a for a in args.launch_args if ":=" not in a]
    if bad:
        ap.error("launch arguments are name:=value, not %s" % " ".join(bad))
    main_node = args.main or DEFAULT_MAIN.get(os.path.basename(args.launch), "learner")
    path = resolve(args.launch)

    watch = Watch(main_node)
    uuid = roslaunch.rlutil.get_or_generate_uuid(None, False)
    roslaunch.configure_logging(uuid)
    parent = Parent(main_node, watch, uuid, [(path, args.launch_args)], process_listeners=[watch])
    try:
        parent.start()
    except RLException as e:
        say("launch failed: %s" % e)
        return 1
    try:
        while not watch.ended.is_set() and parent.runner is not None and \
                not parent.pm.is_shutdown:
            parent.spin_once()
            time.sleep(0.05)
    except KeyboardInterrupt:
        say("interrupted; shutting the launch down")
        parent.shutdown()
        return 130
    nodelet_status = None
    if watch.ended.is_set() and watch.name == main_node and watch.exit_code == 0 and parent.status_param:
        # A nodelet's loader exits 0 whatever the nodelet did: read its status before the master goes.
        try:
            nodelet_status = rosgraph.Master("/launch_checked").getParam(parent.status_param)
        except (rosgraph.MasterException, OSError):
            nodelet_status = None
        if not isinstance(nodelet_status, int):
            say("FAILED: the %s nodelet left no %s" % (main_node, parent.status_param))
            parent.shutdown()
            return 1
        watch.exit_code = nodelet_status
    parent.shutdown()

    if not watch.ended.is_set():
        say("the launch ended before %s did" % main_node)
        return 1
    if watch.name != main_node:
        say("FAILED: %s ended (exit code %s) before %s was done" % (watch.name, watch.exit_code,
                                                                     main_node))
        return 1
    code = watch.exit_code if watch.exit_code is not None else 1
    if code < 0:
        say("FAILED: %s was killed by signal %d" % (main_node, -code))
        return 1
    if code != 0:
        say("FAILED: %s exited with status %d (its messages above say why)" % (main_node, code))
        return code
    if watch.recorder_exit_code not in (None, 0):
        say("FAILED: %s finished, but the recording is incomplete (the recorder's line above says what "
            "is missing)" % main_node)
        return 1
    if args.expect and not os.path.isfile(args.expect):
        say("FAILED: %s ended without writing %s" % (main_node, args.expect))
        return 1
    say("done: %s finished successfully%s" % (main_node, " (%s)" % args.expect if args.expect else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
