#!/usr/bin/env python3
"""K seeds x the algorithms: trains each (algorithm, seed) with an independent simulator/learner
pair in its own ROS namespace, evaluates its final Q-table on the behaviour worlds and paper.yaml,
and aggregates everything into one table with the median and spread over seeds.

    run_experiments.py --seeds 1-5 --algorithms q_learning,sarsa --episodes 1000 --out exp/
    run_experiments.py --seeds 1-3 --algorithms q_learning --preset paper --baselines --jobs 2 --out exp/

Layout: <out>/<algorithm>/seed_<k>/ holds run.yaml (the settings), the learner's q_table.yaml,
episodes.csv and checkpoint.yaml, train.log, eval/ (evaluate_behaviours.py output) and COMPLETE
(written last). A complete run is skipped; a run that finished training but not evaluation is
only evaluated (worlds already evaluated are kept); an interrupted ROS training with a
checkpoint.yaml resumes from it (train.launch resume:=true); any other partial run directory is
moved aside to seed_<k>.incomplete-<n> (never deleted) and run again. A run directory made with
other settings is an error, not overwritten.
--baselines adds the algorithms `pd` (the PD follower) and `hand_table` (config/hand_table.yaml),
evaluated with each seed and not trained. Aggregate: <out>/summary.{yaml,csv,md}, plots in
<out>/plots/.

All runs share one master (ours, on a free port, unless --master-uri names one); each runs in the
namespace exp_<algorithm>_s<k> with /clock remapped into it, so parallel runs do not share a clock.
--backend inprocess trains with the ROS-free `train_fast` executable (--train-fast, or found in the
workspace), called with the same arguments as train.launch: --algorithm A --episodes N --world W
--seed K --preset P --out DIR, plus --lap-check-every N (default 50): every N episodes the greedy
table drives from the world's first start for 300 s, and the first episode whose table drives a
lap without a crash is the "episodes to first clean lap" of the summary (lap_checks.csv in the run
directory; not available with --backend ros). Every training's wall time goes to train_time.yaml.
--hosts FILE spreads the runs over machines with roslaunch's <machine> tags (experiment_hosts.py
has the format): the runs are dealt round-robin to the hosts' slots, each run's launch files
(training and evaluation) send all its nodes to its host, and machine.yaml in the run directory
names the host that trained and the one that evaluated it. Every host needs this workspace at the
same path, --out on a filesystem they share, and SSH keys and known_hosts for roslaunch.
"""
# The code is the package's module (python/wallfollow_rl/run_experiments.py); this is its command.
import os
import sys

try:
    from wallfollow_rl import run_experiments as module
except ImportError:
    # Run from a source tree whose workspace is not sourced: the package is in ../python.
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), os.pardir, "python"))
    sys.modules.pop("wallfollow_rl", None)
    from wallfollow_rl import run_experiments as module

if __name__ == "__main__":
    sys.exit(module.main())
# Imported from this directory (tests, fast_experiment.sh): the package's module itself.
sys.modules[__name__] = module
