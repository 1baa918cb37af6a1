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
import argparse
import glob
import math
import os
import sys

from wallfollow_rl import eval_common as ec

ACTIONS = ec.ACTIONS
HEADER = ("episode,epsilon,steps,sim_time,total_reward,end_reason,distance,good_band_share,mean_abs_error,"
          + ",".join("watched_" + a for a in ACTIONS) + "," + ",".join("visits_" + a for a in ACTIONS)).split(",")
NUMERIC = [c for c in HEADER if c != "end_reason"]


def read_episodes(path):
    """Returns {column: list of floats} (NaN where the CSV says nan); UsageError on a bad file."""
    if path.endswith(".bag"):  # the `episode` messages of a recording (docs/rosbag.md)
        from wallfollow_rl import bag_data
        return bag_data.episodes_from_bag(path)
    import csv
    if not os.path.isfile(path):
        raise ec.UsageError("%s does not exist" % path)
    with open(path, newline="") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            raise ec.UsageError("%s is empty (expected the header %s)" % (path, ",".join(HEADER)))
        missing = [c for c in HEADER if c not in header]
        if missing:
            raise ec.UsageError("%s: header lacks column(s) %s" % (path, ", ".join(missing)))
        index = {c: header.index(c) for c in NUMERIC}
        data = {c: [] for c in NUMERIC}
        for line_no, row in enumerate(reader, start=2):
            if not row:
                continue
            if len(row) != len(header):
                raise ec.UsageError("%s:%d: %d fields, expected %d" % (path, line_no, len(row), len(header)))
            for c, i in index.items():
                try:
                    data[c].append(float(row[i]))
                except ValueError:
                    raise ec.UsageError("%s:%d: column %s: '%s' is not a number" % (path, line_no, c, row[i]))
    if not data["episode"]:
        raise ec.UsageError("%s has a header but no episodes" % path)
    return data


def default_label(path):
    d = os.path.dirname(os.path.abspath(path))
    if os.path.basename(d).startswith("seed"):
        return os.path.basename(os.path.dirname(d))
    return os.path.basename(d) or "run"


def collect(specs):
    groups = {}
    for spec in specs:
        label, _, pattern = spec.partition("=") if "=" in spec and not os.path.exists(spec) else ("", "", spec)
        if os.path.isdir(pattern):
            paths = sorted(glob.glob(os.path.join(pattern, "**", "episodes.csv"), recursive=True))
        else:
            paths = sorted(glob.glob(pattern)) or [pattern]
        if not paths:
            raise ec.UsageError("no episodes.csv under %s" % pattern)
        for p in paths:
            groups.setdefault(label or default_label(p), []).append(p)
    return groups


def moving_average(values, window):
    """Trailing mean over `window` episodes, ignoring NaN (NaN only when the window has no value)."""
    import numpy as np
    v = np.asarray(values, dtype=float)
    if window <= 1:
        return v
    ok = ~np.isnan(v)
    sums = np.cumsum(np.where(ok, v, 0.0))
    counts = np.cumsum(ok)
    out = np.full(len(v), np.nan)
    for i in range(len(v)):
        j = i - window
        s = sums[i] - (sums[j] if j >= 0 else 0.0)
        n = counts[i] - (counts[j] if j >= 0 else 0)
        if n > 0:
            out[i] = s / n
    return out


def band(runs, column, window, spread):
    """Median and spread over seeds of a smoothed column, on the episodes all seeds share."""
    import numpy as np
    n = min(len(r[column]) for r in runs)
    stack = np.vstack([moving_average(r[column][:n], window) for r in runs])
    episodes = np.asarray(runs[0]["episode"][:n])
    with np.errstate(all="ignore"):
        import warnings
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            median = np.nanmedian(stack, axis=0)
            if spread == "minmax":
                low, high = np.nanmin(stack, axis=0), np.nanmax(stack, axis=0)
            else:
                low, high = np.nanpercentile(stack, 25, axis=0), np.nanpercentile(stack, 75, axis=0)
    return episodes, median, low, high


def plot_watched(plt, label, runs, args):
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for action in ACTIONS:
        x, med, lo, hi = band(runs, "watched_" + action, args.window, args.spread)
        line, = ax.plot(x, med, label=action.replace("_", " "), linewidth=1.4)
        if len(runs) > 1:
            ax.fill_between(x, lo, hi, color=line.get_color(), alpha=0.18, linewidth=0)
    ax.axhline(0.2, color="grey", linestyle=":", linewidth=1, label="chance (1/5)")
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("episode")
    ax.set_ylabel("correct greedy action in watched states")
    ax.set_title("%s: watched-state correct ratio (%d seed%s, window %d%s)" % (
        label, len(runs), "" if len(runs) == 1 else "s", args.window,
        "" if len(runs) == 1 else ", median and " + ("min-max" if args.spread == "minmax" else "IQR")))
    ax.legend(loc="upper left", fontsize=8, ncol=3)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    path = os.path.join(args.out, "watched_%s.png" % ec.safe_ns(label))
    fig.savefig(path, dpi=args.dpi)
    plt.close(fig)
    return path


def plot_metric(plt, groups, column, ylabel, name, args):
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for label, runs in groups.items():
        x, med, lo, hi = band(runs, column, args.window, args.spread)
        line, = ax.plot(x, med, label="%s (%d)" % (label, len(runs)), linewidth=1.4)
        if len(runs) > 1:
            ax.fill_between(x, lo, hi, color=line.get_color(), alpha=0.18, linewidth=0)
    ax.set_xlabel("episode")
    ax.set_ylabel(ylabel)
    ax.set_title("%s vs episode (window %d)" % (ylabel, args.window))
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    path = os.path.join(args.out, name)
    fig.savefig(path, dpi=args.dpi)
    plt.close(fig)
    return path


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("inputs", nargs="+", help="[LABEL=]episodes.csv, directory or glob")
    p.add_argument("--out", required=True, help="output directory of the PNGs")
    p.add_argument("--window", type=int, default=20, help="moving-average window in episodes (1 = none)")
    p.add_argument("--spread", choices=["iqr", "minmax"], default="iqr")
    p.add_argument("--dpi", type=int, default=110)
    args = p.parse_args(argv)
    if args.window < 1:
        ec.fail("--window must be >= 1")
    try:
        groups = {label: [read_episodes(f) for f in files] for label, files in collect(args.inputs).items()}
    except ec.UsageError as e:
        ec.fail(str(e))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(args.out, exist_ok=True)
    written = [plot_watched(plt, label, runs, args) for label, runs in groups.items()]
    written.append(plot_metric(plt, groups, "total_reward", "return (total reward)", "return.png", args))
    written.append(plot_metric(plt, groups, "steps", "episode length (steps)", "length.png", args))
    written.append(plot_metric(plt, groups, "good_band_share", "share of steps in the good band",
                               "good_band.png", args))
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
