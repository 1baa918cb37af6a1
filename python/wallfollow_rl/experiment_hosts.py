"""The hosts file of run_experiments.py --hosts: the machines that run the (algorithm, seed) runs.

    hosts:
      - name: here              # the <machine> name; each run records it in machine.yaml
        address: localhost      # a local address: roslaunch starts the nodes itself
        slots: 1                # runs at a time on this host (default 1)
      - name: box2
        address: box2.local     # any other address: roslaunch starts them over SSH
        user: ros               # optional (default: the SSH default, the current user)
        ssh_port: 22            # optional
        env_loader: /opt/wallfollow_ws/devel/env.sh   # default: this workspace's devel/env.sh
        timeout: 30             # optional, s for the remote roslaunch to register (default 30)
        slots: 2

Nothing here starts a process: each host becomes a roslaunch <machine> tag (the `machine`
dictionary), written with default="true" into the run's launch file, and roslaunch's own
machine mechanism (SSH with the user's keys and known_hosts, then the env-loader) runs the nodes
there. Whether an address is local is roslaunch's decision (roslaunch.core.is_machine_local).
"""
import os
import re

from wallfollow_rl import eval_common as ec

KEYS = ("name", "address", "user", "ssh_port", "env_loader", "timeout", "slots")
DEFAULT_TIMEOUT = 30.0


class Host:
    def __init__(self, name, slots, machine=None):
        self.name = name
        self.slots = slots
        # <machine> attributes, or None for the implicit local host of a run without --hosts.
        self.machine = machine

    def is_remote(self):
        if self.machine is None:
            return False
        import roslaunch.core
        m = roslaunch.core.Machine(self.name, self.machine["address"], user=self.machine.get("user"))
        return not roslaunch.core.is_machine_local(m)


def local_host(slots):
    """The launching host without a <machine> tag: what run_experiments.py does without --hosts."""
    return Host("localhost", slots)


def default_env_loader():
    """devel/env.sh (or install/env.sh) of the workspace this script runs from: catkin's
    env-loader, which sources setup.sh and runs its arguments."""
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(":"):
        path = os.path.join(prefix, "env.sh")
        if prefix and os.path.isfile(path):
            return path
    return ""


def load_hosts(path):
    """[Host] of a hosts file, checked key by key; UsageError naming the file and the entry."""
    data = ec.load_yaml(path, "hosts file")
    unknown = sorted(set(data) - {"hosts"})
    if unknown:
        raise ec.UsageError("hosts file %s: unknown key '%s' (expected 'hosts')" % (path, unknown[0]))
    entries = data.get("hosts")
    if not isinstance(entries, list) or not entries:
        raise ec.UsageError("hosts file %s: 'hosts' must be a non-empty list" % path)
    hosts = []
    for i, entry in enumerate(entries):
        where = "hosts file %s: hosts[%d]" % (path, i)
        if not isinstance(entry, dict):
            raise ec.UsageError("%s: expected a mapping" % where)
        unknown = sorted(set(entry) - set(KEYS))
        if unknown:
            raise ec.UsageError("%s: unknown key '%s' (known: %s)" % (where, unknown[0], ", ".join(KEYS)))
        address = entry.get("address")
        if not isinstance(address, str) or not address:
            raise ec.UsageError("%s: 'address' is required" % where)
        name = str(entry.get("name", address))
        if not re.match(r"^[A-Za-z0-9_.:-]+$", name):
            raise ec.UsageError("%s: name '%s' may hold only letters, digits and _ . : -" % (where, name))
        if any(h.name == name for h in hosts):
            raise ec.UsageError("%s: name '%s' is used twice" % (where, name))
        slots = entry.get("slots", 1)
        if not isinstance(slots, int) or isinstance(slots, bool) or slots < 1:
            raise ec.UsageError("%s: 'slots' must be an integer >= 1" % where)
        machine = {"address": address, "env_loader": str(entry.get("env_loader") or default_env_loader())}
        if "user" in entry:
            machine["user"] = str(entry["user"])
        if "ssh_port" in entry:
            port = entry["ssh_port"]
            if not isinstance(port, int) or isinstance(port, bool) or not 0 < port < 65536:
                raise ec.UsageError("%s: 'ssh_port' must be a port number" % where)
            machine["ssh_port"] = port
        timeout = entry.get("timeout", DEFAULT_TIMEOUT)
        if not isinstance(timeout, (int, float)) or isinstance(timeout, bool) or not timeout > 0:
            raise ec.UsageError("%s: 'timeout' must be > 0 s" % where)
        machine["timeout"] = float(timeout)
        host = Host(name, slots, machine)
        if host.is_remote():
            if not machine["env_loader"]:
                raise ec.UsageError("%s: a remote host needs 'env_loader' (no env.sh in CMAKE_PREFIX_PATH)" % where)
            try:
                import paramiko  # noqa: F401 (roslaunch's SSH client, only recommended by python3-roslaunch)
            except ImportError:
                raise ec.UsageError("%s: roslaunch reaches %s with paramiko: install python3-paramiko"
                                    % (where, address))
        hosts.append(host)
    return hosts


def round_robin(runs, hosts):
    """[(run, host)]: the runs dealt in turn to the hosts' slots (a host with 2 slots gets two runs
    per round), so each host is handed about its share before anything starts."""
    order = []
    for turn in range(max(h.slots for h in hosts)):
        order += [h for h in hosts if h.slots > turn]
    return [(run, order[i % len(order)]) for i, run in enumerate(runs)]


def machine_tag(host, indent="    "):
    """The <machine default="true"> line of `host` ('' for the implicit local host)."""
    if host.machine is None:
        return ""
    m = host.machine
    attrs = [("name", host.name), ("address", m["address"])]
    attrs += [(k.replace("_", "-"), m[k]) for k in ("user", "ssh_port", "env_loader") if m.get(k)]
    attrs += [("timeout", m["timeout"]), ("default", "true")]
    return indent + "<machine %s/>" % " ".join('%s="%s"' % (k, ec.xml_escape(str(v))) for k, v in attrs)
