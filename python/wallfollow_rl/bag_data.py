"""Reads plot inputs from a rosbag (docs/rosbag.md): the plot scripts accept a bag wherever they take a CSV.

episodes_from_bag(): the `episode` messages as the columns of episodes.csv (plot_learning.py).
trajectory_from_bag(): `ground_truth` poses as the rows of the evaluator's trajectory.csv
(plot_trajectory.py), with d_right from the recorded `transition` messages (or, without them, from
the scans' right sector) and the `collision` messages marked.
Topics are matched with or without a leading slash (record.launch stores relative names); `ns`
selects a namespace.
"""
import bisect
import math

from wallfollow_rl import eval_common as ec

ACTIONS = ec.ACTIONS
RIGHT_SECTOR_DEG = (245.0, 335.0)  # as the learner's default discretiser (docs/design.md, State)


def _open(path):
    try:
        import rosbag
    except ImportError:
        raise ec.UsageError("reading %s needs the rosbag Python module (python3-rosbag; put /usr/bin first in PATH)"
                            % path)
    try:
        return rosbag.Bag(path)
    except Exception as e:  # rosbag raises several types for a bad file
        raise ec.UsageError("cannot read bag %s: %s" % (path, e))


def _topics(ns, name):
    base = (ns.strip("/") + "/" + name) if ns.strip("/") else name
    return [base, "/" + base]


def episodes_from_bag(path, ns=""):
    """{column: list of floats} like plot_learning.read_episodes; UsageError without episodes."""
    cols = ["episode", "epsilon", "steps", "sim_time", "total_reward", "distance", "good_band_share",
            "mean_abs_error"] + ["watched_" + a for a in ACTIONS] + ["visits_" + a for a in ACTIONS]
    data = {c: [] for c in cols}
    with _open(path) as bag:
        for _, m, _ in bag.read_messages(topics=_topics(ns, "episode")):
            for c in cols[:8]:
                data[c].append(float(getattr(m, c)))
            ratios = dict(zip(m.watched_actions, m.watched_ratio))
            visits = dict(zip(m.watched_actions, m.watched_visits))
            for a in ACTIONS:
                data["watched_" + a].append(float(ratios.get(a, float("nan"))))
                data["visits_" + a].append(float(visits.get(a, 0)))
    if not data["episode"]:
        raise ec.UsageError("bag %s holds no episode messages" % path)
    return data


def _yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def _right_min(scan):
    best = scan.range_max
    for i, r in enumerate(scan.ranges):
        deg = math.degrees(scan.angle_min + i * scan.angle_increment) % 360.0
        if RIGHT_SECTOR_DEG[0] <= deg <= RIGHT_SECTOR_DEG[1] and scan.range_min <= r <= scan.range_max and r > 0:
            best = min(best, r)
    return best


def trajectory_from_bag(path, ns=""):
    """Rows [t, x, y, yaw, d_right, v, w, collision] like plot_trajectory.read_trajectory."""
    poses, d_stamps, d_values, hits = [], [], [], []
    scans = []
    with _open(path) as bag:
        topics = _topics(ns, "ground_truth") + _topics(ns, "transition") + _topics(ns, "collision") + \
            _topics(ns, "scan")
        for topic, m, _ in bag.read_messages(topics=topics):
            name = topic.strip("/").split("/")[-1]
            if name == "ground_truth":
                p = m.pose.pose
                poses.append((m.header.stamp.to_sec(), p.position.x, p.position.y, _yaw(p.orientation),
                              m.twist.twist.linear.x, m.twist.twist.angular.z))
            elif name == "transition":
                d_stamps.append(m.header.stamp.to_sec())
                d_values.append(m.d_right)
            elif name == "collision":
                hits.append(m.header.stamp.to_sec())
            elif name == "scan":
                scans.append((m.header.stamp.to_sec(), _right_min(m)))
    if not poses:
        raise ec.UsageError("bag %s holds no ground_truth messages" % path)
    if not d_stamps:
        d_stamps = [s for s, _ in scans]
        d_values = [d for _, d in scans]
    order = sorted(range(len(d_stamps)), key=d_stamps.__getitem__)
    d_stamps = [d_stamps[i] for i in order]
    d_values = [d_values[i] for i in order]
    poses.sort()
    pose_stamps = [p[0] for p in poses]
    hit_rows = set()
    for t in hits:
        i = bisect.bisect_left(pose_stamps, t)
        hit_rows.add(min(i, len(poses) - 1))
    rows = []
    for k, (t, x, y, yaw, v, w) in enumerate(poses):
        i = bisect.bisect_left(d_stamps, t)
        d = d_values[i] if i < len(d_values) and d_stamps[i] == t else (d_values[i - 1] if i > 0 else float("nan"))
        rows.append([t, x, y, yaw, d, v, w, 1.0 if k in hit_rows else 0.0])
    return rows
