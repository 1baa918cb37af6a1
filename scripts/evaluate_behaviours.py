#!/usr/bin/env python3
"""Evaluates one controller (the PD baseline, or a Q-table run greedily by the learner) on the five
behaviour worlds and on laps of paper.yaml, and writes one summary table.

    evaluate_behaviours.py --controller pd --out /tmp/pd_eval
    evaluate_behaviours.py --controller table --q-table run/q_table.yaml --out run/eval

Each world runs `evaluate.launch` (simulator + controller + evaluator, lockstep) to completion in
its own namespace on one master; results go to <out>/<world>/evaluation.yaml and the table to
<out>/summary.{yaml,csv,md}. Worlds with an evaluation.yaml already in place are not run again
unless --force is given.
"""
# The code is the package's module (python/wallfollow_rl/evaluate_behaviours.py); this is its command.
import os
import sys

try:
    from wallfollow_rl import evaluate_behaviours as module
except ImportError:
    # Run from a source tree whose workspace is not sourced: the package is in ../python.
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), os.pardir, "python"))
    sys.modules.pop("wallfollow_rl", None)
    from wallfollow_rl import evaluate_behaviours as module

if __name__ == "__main__":
    sys.exit(module.main())
# Imported from this directory (tests, fast_experiment.sh): the package's module itself.
sys.modules[__name__] = module
