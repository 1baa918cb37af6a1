#!/usr/bin/env python3
"""Evaluates one controller (the PD baseline, or a greedy Q-table) on the behaviour worlds and laps.

The command of python/wallfollow_rl/evaluate_behaviours.py: its docstring (and --help) has the details.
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
