"""Drives evaluate_behaviours.evaluate_world with a stand-in for roslaunch that first writes a run
that lost messages and then a complete one; prints what the suite kept. Used by test_plot_scripts.
    check_behaviour_retries.py SCRIPTS_DIR FIXTURES_DIR OUT_DIR RETRIES
"""
import os
import shutil
import sys

sys.path.insert(0, sys.argv[1])
import evaluate_behaviours as eb  # noqa: E402

fixtures, out, retries = sys.argv[2], sys.argv[3], sys.argv[4]
runs = [os.path.join(fixtures, "evaluation_lost_messages.yaml"), os.path.join(fixtures, "evaluation_complete.yaml")]
calls = []


def fake_run_world(master, world, args, out_dir, ns):
    os.makedirs(out_dir, exist_ok=True)
    shutil.copyfile(runs[min(len(calls), len(runs) - 1)], os.path.join(out_dir, "evaluation.yaml"))
    calls.append(world)


eb.run_world = fake_run_world
args = eb.parse_args(["--out", out, "--retries", retries])
path = eb.evaluate_world(None, "paper", args, os.path.join(out, "paper"), "ns")
print("runs %d, kept %s, incomplete copies %d" % (
    len(calls), "complete" if not eb.lost_messages(path) else "incomplete",
    len([f for f in os.listdir(os.path.join(out, "paper")) if ".incomplete-" in f])))
