#!/usr/bin/env python3
"""Learning curves as PNG from one or many learner episodes.csv files (like the paper's Figs. 3-4).

    plot_learning.py run/episodes.csv --out plots/
    plot_learning.py run/train_q_learning_paper_seed1_0.bag --out plots/   (a recorded training run)
    plot_learning.py q_learning=exp/q_learning/seed_*/episodes.csv sarsa=exp/sarsa/seed_*/episodes.csv --out plots/

Each argument is [LABEL=]PATH, where PATH is an episodes.csv, a directory searched for them, or a
glob. Files with the same label are seeds of one algorithm: curves show their median over seeds
with a spread band (interquartile range, or min-max with --spread minmax), after a moving average
of --window episodes. Without a label, files in .../<label>/seed_<k>/episodes.csv get <label>.
Writes, per label, watched_<label>.png (correct-action ratio per action vs episode, as the paper's
Figures 3 and 4), and across labels return.png, length.png and good_band.png.
"""
# The code is the package's module (python/wallfollow_rl/plot_learning.py); this is its command.
import os
import sys

try:
    from wallfollow_rl import plot_learning as module
except ImportError:
    # Run from a source tree whose workspace is not sourced: the package is in ../python.
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), os.pardir, "python"))
    sys.modules.pop("wallfollow_rl", None)
    from wallfollow_rl import plot_learning as module

if __name__ == "__main__":
    sys.exit(module.main())
# Imported from this directory (tests, fast_experiment.sh): the package's module itself.
sys.modules[__name__] = module
