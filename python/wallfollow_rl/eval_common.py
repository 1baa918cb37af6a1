"""Shared helpers of the evaluation scripts: package paths, a private ROS master, namespaced
roslaunch runs, world files and result tables. Imported by evaluate_behaviours, run_experiments
(with experiment_hosts), plot_learning and the scripts in scripts/.
"""
import csv
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import time

import yaml

PACKAGE = "wallfollow_rl"
BEHAVIOUR_WORLDS = ["straight", "inside_corner", "outside_corner", "i_turn", "u_turn"]
# The five actions in the learner's index order (include/wallfollow_rl/actions.hpp).
ACTIONS = ["hard_left", "slight_left", "straight", "slight_right", "hard_right"]
LAP_WORLD = "paper"


class UsageError(Exception):
    """A bad input (file, field, argument): reported as one line, exit status 2."""


def fail(message):
    sys.stderr.write("error: %s\n" % message)
    sys.exit(2)


def source_dir():
    """The package's source tree, when this module is run from one (python/wallfollow_rl/)."""
    return os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))


def package_dir():
    """The package's share directory (source tree in devel space)."""
    try:
        out = subprocess.run(["rospack", "find", PACKAGE], capture_output=True, text=True, check=True)
        path = out.stdout.strip()
        if path:
            return path
    except (OSError, subprocess.CalledProcessError):
        pass
    here = source_dir()
    if os.path.isdir(os.path.join(here, "worlds")):
        return here
    raise UsageError("cannot find package %s (source its workspace's setup.bash)" % PACKAGE)


def resolve_world(world):
    """A bare name ("paper") means worlds/<name>.yaml of the package; anything else is a path."""
    if os.sep not in world and not world.endswith(".yaml"):
        path = os.path.join(package_dir(), "worlds", world + ".yaml")
    else:
        path = os.path.abspath(world)
    if not os.path.isfile(path):
        raise UsageError("world file %s does not exist" % path)
    return path


def load_yaml(path, what="file"):
    if not os.path.isfile(path):
        raise UsageError("%s %s does not exist" % (what, path))
    try:
        with open(path) as f:
            data = yaml.safe_load(f)
    except yaml.YAMLError as e:
        raise UsageError("%s %s is not valid YAML: %s" % (what, path, str(e).replace("\n", " ")))
    if not isinstance(data, dict):
        raise UsageError("%s %s: expected a mapping at the top level" % (what, path))
    return data


def load_evaluation(path):
    """evaluation.yaml written by the evaluator node; checks the sections every reader uses."""
    data = load_yaml(path, "evaluation")
    for section in ("evaluated", "behaviour", "metrics", "messages"):
        if not isinstance(data.get(section), dict):
            raise UsageError("evaluation %s: missing section '%s'" % (path, section))
    return data


# ---- a private ROS master -------------------------------------------------------------------

def free_port():
    s = socket.socket()
    s.bind(("localhost", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def master_is_up(uri, timeout=1.0):
    import xmlrpc.client
    try:
        proxy = xmlrpc.client.ServerProxy(uri)
        socket.setdefaulttimeout(timeout)
        code, _, _ = proxy.getPid("/eval_common")
        return code == 1
    except (OSError, xmlrpc.client.Error):
        return False
    finally:
        socket.setdefaulttimeout(None)


class Master:
    """Uses $ROS_MASTER_URI when a master answers there, else starts `roscore -p <port>` and stops
    it on close(). Every roslaunch started through run_launch() talks to this master."""

    def __init__(self, port=None, log_dir=None, host="localhost"):
        """host: the name in the URI; nodes on other machines need one that reaches this one."""
        self.proc = None
        env_uri = os.environ.get("ROS_MASTER_URI")
        if port is None and env_uri and master_is_up(env_uri):
            self.uri = env_uri
            return
        port = port or free_port()
        self.uri = "http://%s:%d" % (host, port)
        if master_is_up(self.uri):
            return
        log = open(os.path.join(log_dir, "roscore.log"), "a") if log_dir else subprocess.DEVNULL
        self.proc = subprocess.Popen(["roscore", "-p", str(port)], stdout=log, stderr=subprocess.STDOUT,
                                     start_new_session=True)
        deadline = time.time() + 30.0
        while not master_is_up(self.uri):
            if self.proc.poll() is not None or time.time() > deadline:
                self.close()
                raise RuntimeError("could not start roscore on port %d" % port)
            time.sleep(0.2)

    def env(self):
        env = dict(os.environ)
        env["ROS_MASTER_URI"] = self.uri
        env["PATH"] = "/usr/bin:/bin:" + env.get("PATH", "")
        env["PYTHONNOUSERSITE"] = "1"
        return env

    def close(self):
        if self.proc is not None and self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGINT)
            try:
                self.proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait()
        self.proc = None


def namespaced_launch(path, ns, launch_file, args, machine_tag=""):
    """Writes a launch file that runs `launch_file` with `args` inside namespace `ns`, with /clock
    remapped into it so that simulators in other namespaces do not drive its clock. `machine_tag`,
    a <machine default="true"/> line (experiment_hosts.machine_tag), sends every node to that host."""
    lines = ['<launch>', '  <group ns="%s">' % ns] + ([machine_tag] if machine_tag else []) + [
             '    <remap from="/clock" to="clock"/>', '    <include file="%s">' % launch_file]
    for key, value in args.items():
        lines.append('      <arg name="%s" value="%s"/>' % (key, xml_escape(str(value))))
    lines += ['    </include>', '  </group>', '</launch>', '']
    with open(path, "w") as f:
        f.write("\n".join(lines))


def xml_escape(text):
    return (text.replace("&", "&amp;").replace('"', "&quot;").replace("<", "&lt;").replace(">", "&gt;"))


def run_launch(master, launch_path, log_path, timeout):
    """Runs roslaunch to completion (a required node exits), with a wall-clock timeout. Returns
    the exit status (None on timeout)."""
    with open(log_path, "a") as log:
        log.write("# roslaunch %s (master %s)\n" % (launch_path, master.uri))
        log.flush()
        proc = subprocess.Popen(["roslaunch", "--wait", launch_path], stdout=log, stderr=subprocess.STDOUT,
                                env=master.env(), start_new_session=True)
        try:
            return proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGINT)
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
            return None


def safe_ns(text):
    return "".join(c if c.isalnum() or c == "_" else "_" for c in text)


# ---- tables ---------------------------------------------------------------------------------

def fmt(value, digits=3):
    """Readable cell: n/a for missing or NaN, yes/no for booleans, `digits` decimals for floats."""
    if value is None:
        return "n/a"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        if math.isnan(value):
            return "n/a"
        return ("%." + str(digits) + "f") % value
    return str(value)


def write_table(rows, columns, stem, title):
    """rows: list of dicts; columns: (key, heading[, decimals]); writes <stem>.csv and <stem>.md."""
    with open(stem + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow([c[0] for c in columns])
        for r in rows:
            w.writerow([r.get(c[0], "") for c in columns])
    with open(stem + ".md", "w") as f:
        f.write("# %s\n\n" % title)
        f.write("| " + " | ".join(c[1] for c in columns) + " |\n")
        f.write("|" + "|".join("---" for _ in columns) + "|\n")
        for r in rows:
            f.write("| " + " | ".join(fmt(r.get(c[0]), c[2] if len(c) > 2 else 3) for c in columns) + " |\n")


def write_yaml(path, data):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        yaml.safe_dump(data, f, sort_keys=False, default_flow_style=False)
    os.replace(tmp, path)


def which(name, extra_dirs=()):
    for d in extra_dirs:
        p = os.path.join(d, name)
        if os.path.isfile(p) and os.access(p, os.X_OK):
            return p
    return shutil.which(name)
