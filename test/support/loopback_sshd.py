"""A second "machine" on this one: Debian's OpenSSH server on a loopback port, as the current user,
with its own host key, config and authorized key, and a client HOME that trusts it.

roslaunch starts a <machine>'s nodes itself, without SSH, when the address is a 127.x one and the
user is the current one (roslaunch.core.is_machine_local). ADDRESS, the IPv4-mapped IPv6 form of
127.0.0.1, reaches the same loopback sshd while roslaunch sees an address that is not local, so
it connects with paramiko as it would to another host. Used by test_run_experiments_hosts and
bench/scaleout_bench.py.

    with LoopbackSshd(directory) as sshd:
        env = sshd.client_env()      # HOME with the key and known_hosts roslaunch reads
        sshd.host_entry(name, env_loader, slots)   # a hosts-file entry for run_experiments.py
"""
import os
import shutil
import signal
import socket
import subprocess
import time

ADDRESS = "::ffff:127.0.0.1"
SSHD = "/usr/sbin/sshd"


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


class LoopbackSshd:
    def __init__(self, directory):
        self.dir = os.path.abspath(directory)
        self.home = os.path.join(self.dir, "home")
        self.log = os.path.join(self.dir, "sshd.log")
        self.port = None
        self.proc = None
        self.made_privsep_dir = False

    def __enter__(self):
        self.start()
        return self

    def __exit__(self, *exc):
        self.stop()

    def _keygen(self, path):
        subprocess.run(["ssh-keygen", "-q", "-t", "ed25519", "-N", "", "-C", "wallfollow_rl test", "-f", path],
                       check=True, stdout=subprocess.DEVNULL)

    def start(self, timeout=20.0):
        ssh_dir = os.path.join(self.home, ".ssh")
        os.makedirs(ssh_dir, mode=0o700, exist_ok=True)
        host_key = os.path.join(self.dir, "host_key")
        client_key = os.path.join(ssh_dir, "id_ed25519")
        for key in (host_key, client_key):
            if not os.path.isfile(key):
                self._keygen(key)
        shutil.copyfile(client_key + ".pub", os.path.join(self.dir, "authorized_keys"))
        config = os.path.join(self.dir, "sshd_config")
        with open(config, "w") as f:
            f.write("\n".join([
                "ListenAddress 127.0.0.1",
                "AuthorizedKeysFile %s" % os.path.join(self.dir, "authorized_keys"),
                "PasswordAuthentication no", "KbdInteractiveAuthentication no", "UsePAM no",
                # the key files live in a temporary directory that sshd's owner checks would refuse
                "StrictModes no",
                "PidFile none", "PermitRootLogin prohibit-password", ""]))
        # Running as root, sshd wants its privilege separation directory, which Debian creates at boot.
        if os.geteuid() == 0 and not os.path.isdir("/run/sshd"):
            os.makedirs("/run/sshd", mode=0o755)
            self.made_privsep_dir = True
        self.port = free_port()
        with open(host_key + ".pub") as f:
            key = " ".join(f.read().split()[:2])
        # roslaunch looks the bare address up before connecting; paramiko then asks for [address]:port.
        with open(os.path.join(ssh_dir, "known_hosts"), "w") as f:
            f.write("%s %s\n[%s]:%d %s\n" % (ADDRESS, key, ADDRESS, self.port, key))
        self.proc = subprocess.Popen([SSHD, "-D", "-p", str(self.port), "-f", config, "-h", host_key,
                                      "-E", self.log], start_new_session=True)
        deadline = time.monotonic() + timeout
        while True:
            try:
                socket.create_connection(("127.0.0.1", self.port), timeout=1.0).close()
                return
            except OSError:
                if self.proc.poll() is not None or time.monotonic() > deadline:
                    self.stop()
                    raise RuntimeError("sshd did not come up on port %s: %s" % (self.port, self.log_text()))
                time.sleep(0.1)

    def stop(self):
        if self.proc is not None and self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGTERM)
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait()
        self.proc = None
        if self.made_privsep_dir:
            try:
                os.rmdir("/run/sshd")
            except OSError:
                pass
            self.made_privsep_dir = False

    def log_text(self):
        try:
            with open(self.log, errors="replace") as f:
                return f.read()
        except OSError:
            return ""

    def client_env(self, env=None):
        """The environment for run_experiments.py: HOME holds the key and known_hosts roslaunch
        reads; no agent, so only that key is offered."""
        env = dict(os.environ if env is None else env, HOME=self.home)
        env.pop("SSH_AUTH_SOCK", None)
        return env

    def host_entry(self, name, env_loader, slots=1):
        import getpass
        return {"name": name, "address": ADDRESS, "user": getpass.getuser(), "ssh_port": self.port,
                "env_loader": env_loader, "slots": slots}

    def write_env_loader(self, path, calls_log):
        """An env-loader that notes each command roslaunch runs through it, then hands over to
        catkin's env.sh of this workspace (the remote roslaunch child runs with its environment)."""
        from wallfollow_rl import experiment_hosts
        env_sh = experiment_hosts.default_env_loader()
        if not env_sh:
            raise RuntimeError("no env.sh in CMAKE_PREFIX_PATH (source the workspace's setup.bash)")
        with open(path, "w") as f:
            f.write("#!/bin/sh\necho \"$*\" >> '%s'\nexport ROS_LOG_DIR='%s'\nexport PATH=/usr/bin:$PATH\n"
                    "exec '%s' \"$@\"\n" % (calls_log, os.path.join(self.dir, "remote_ros_log"), env_sh))
        os.chmod(path, 0o755)
        return path
