#!/usr/bin/env python3
"""Checks that scripts/lib.sh installs, and package.xml declares, everything the package uses.

A clean clone is not a clean machine: a package installed by hand once makes every later run on
that machine green although a fresh machine fails. This check asks dpkg which Debian package owns
each thing the package, its scripts and its tests use, and fails naming every owner that is not in
scripts/lib.sh's DEB_PACKAGES (or anything that is not installed at all):
  - every Python module imported by a script or test (stdlib and the package's own modules aside);
  - every ROS or catkin command a script, test, launch file or CI file calls (rosrun, rosbag, ...);
  - every <node>/<test> of another package named in a launch or rostest file;
  - every find_package / catkin component / pkg-config module of CMakeLists.txt.
It also checks that package.xml declares each ROS package among them (rosdep keys for Noetic users),
and each non-ROS Python module by its Debian name (the rosdep key, e.g. python3-numpy).

Usage: check_dependencies.py [--repo DIR] [--packages FILE]
  --packages FILE  one Debian package per line instead of lib.sh's list (for the check's own test).
Exit status: 0 when everything is covered, 1 naming what is missing, 2 on bad usage.
"""
import argparse
import ast
import functools
import glob
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

# Commands the scripts and tests may call; the check looks for each by name in their text.
COMMANDS = (
    "rosrun", "roslaunch", "rostest", "rosbag", "rostopic", "rosparam", "rospack", "roscore",
    "rosnode", "rosservice", "rosmsg", "catkin_make", "catkin_test_results", "catkin_find",
    "xvfb-run", "sshd", "ssh-keygen", "catkin_lint",
)
# Where the package's own code and tools live.
SCRIPT_GLOBS = ("scripts/*.sh", "scripts/*.py", ".ci/run", "test/*.py", "test/*.cpp", "test/*.hpp",
                "test/*.test", "launch/*.launch", "bench/*.launch", "bench/*.sh", "bench/*.py",
                "python/**/*.py", "test/**/*.py", "test/**/*.test", "test/**/*.cpp")
PYTHON_GLOBS = ("scripts/*.py", "test/*.py", "bench/*.py", "python/**/*.py", "test/**/*.py")
LAUNCH_GLOBS = ("launch/*.launch", "test/*.test", "bench/*.launch", "test/**/*.test")


def files(repo, patterns):
    seen = {os.path.abspath(__file__)}  # this check names every command it looks for
    for pattern in patterns:
        for path in glob.glob(os.path.join(repo, pattern), recursive=True):
            path = os.path.abspath(path)
            if os.path.isfile(path) and path not in seen:
                seen.add(path)
                yield path


def lib_sh_packages(repo):
    out = subprocess.run(
        ["bash", "-c", 'source "$1" >/dev/null 2>&1; printf "%s\\n" "${DEB_PACKAGES[@]}"', "_",
         os.path.join(repo, "scripts", "lib.sh")],
        check=True, capture_output=True, text=True).stdout
    return {p for p in out.split() if p}


@functools.lru_cache(maxsize=None)
def owner(path):
    """The Debian package that owns path, or None."""
    real = os.path.realpath(path)
    for candidate in (path, real):
        r = subprocess.run(["dpkg", "-S", candidate], capture_output=True, text=True)
        if r.returncode == 0:
            # "pkg[:arch][, pkg2]: /path"; diversions start with "diversion by".
            for line in r.stdout.splitlines():
                if not line.startswith("diversion"):
                    return line.split(": ")[0].split(",")[0].split(":")[0].strip()
    return None


@functools.lru_cache(maxsize=None)
def ros_package_of(deb):
    """The ROS package names whose package.xml this Debian package installs."""
    r = subprocess.run(["dpkg", "-L", deb], capture_output=True, text=True)
    return {m.group(1) for m in re.finditer(r"^/usr/share/([^/\n]+)/package\.xml$", r.stdout, re.M)}


def is_ros_package(name):
    return os.path.isfile("/usr/share/%s/package.xml" % name) or \
        os.path.isfile("/opt/ros/noetic/share/%s/package.xml" % name)


def local_modules(repo):
    names = {"wallfollow_rl"}  # the messages this package generates
    for path in files(repo, PYTHON_GLOBS):
        names.add(os.path.splitext(os.path.basename(path))[0])
    for init in glob.glob(os.path.join(repo, "python", "*", "__init__.py")):
        names.add(os.path.basename(os.path.dirname(init)))
    return names


def python_imports(repo):
    """{top-level module: first file that imports it}"""
    found = {}
    for path in sorted(files(repo, PYTHON_GLOBS)):
        with open(path, encoding="utf-8") as f:
            tree = ast.parse(f.read(), path)
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names = [node.module]
            else:
                continue
            for n in names:
                found.setdefault(n.split(".")[0], os.path.relpath(path, repo))
    local = local_modules(repo)
    return {m: f for m, f in found.items()
            if m not in sys.stdlib_module_names and m not in local}


def commands_used(repo):
    found = {}
    pattern = re.compile(r"(?<![\w/.-])(%s)(?![\w.-])" % "|".join(re.escape(c) for c in COMMANDS))
    for path in sorted(files(repo, SCRIPT_GLOBS)):
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        if path.endswith((".launch", ".test")):
            # In launch XML only attribute values that run commands count (launch-prefix, $(eval)),
            # not tag names such as <rosparam>.
            text = " ".join(re.findall(r'launch-prefix="([^"]*)"', text))
        for m in pattern.finditer(text):
            found.setdefault(m.group(1), os.path.relpath(path, repo))
    return found


def launch_nodes(repo):
    """{(pkg, type): file} for nodes and tests of other packages."""
    found = {}
    for path in sorted(files(repo, LAUNCH_GLOBS)):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as e:
            raise SystemExit("%s: not XML: %s" % (path, e))
        for el in root.iter():
            if el.tag in ("node", "test") and el.get("pkg") not in (None, "wallfollow_rl"):
                pkg, exe = el.get("pkg"), el.get("type")
                if "$(" in pkg:
                    # Chosen by an argument, e.g. $(eval 'nodelet' if arg('nodelet') else 'wallfollow_rl'):
                    # every quoted alternative, paired in order with the type's.
                    pairs = zip(re.findall(r"'([\w.-]+)'", pkg), re.findall(r"'([\w.-]+)'", exe or ""))
                else:
                    pairs = [(pkg, exe)]
                for p, t in pairs:
                    if p != "wallfollow_rl":
                        found.setdefault((p, t), os.path.relpath(path, repo))
    return found


def find_launch_executable(pkg, exe):
    for base in ("/usr/lib/%s" % pkg, "/usr/share/%s" % pkg, "/usr/share/%s/scripts" % pkg,
                 "/usr/lib/%s/scripts" % pkg, "/opt/ros/noetic/lib/%s" % pkg):
        p = os.path.join(base, exe)
        if os.path.isfile(p):
            return p
    return None


def cmake_dependencies(repo):
    """{name: kind} of find_package(catkin COMPONENTS ...), other find_package and pkg-config."""
    with open(os.path.join(repo, "CMakeLists.txt"), encoding="utf-8") as f:
        text = re.sub(r"#[^\n]*", "", f.read())
    deps = {}
    for m in re.finditer(r"find_package\s*\(([^)]*)\)", text):
        words = m.group(1).split()
        if not words:
            continue
        if words[0] == "catkin" and "COMPONENTS" in words:
            for w in words[words.index("COMPONENTS") + 1:]:
                deps[w] = "catkin component"
        elif words[0] not in ("catkin", "PkgConfig"):
            deps[words[0]] = "find_package"
    for m in re.finditer(r"pkg_check_modules\s*\(\s*\w+\s+([^)]*)\)", text):
        for w in m.group(1).split():
            if w not in ("REQUIRED", "QUIET", "IMPORTED_TARGET"):
                deps[w] = "pkg-config"
    deps["gtest"] = "catkin_add_gtest"  # catkin builds GoogleTest from its sources
    return deps


def cmake_config_file(name, kind):
    if kind == "pkg-config":
        r = subprocess.run(["pkg-config", "--variable=pcfiledir", name], capture_output=True, text=True)
        p = os.path.join(r.stdout.strip(), name + ".pc")
        return p if r.returncode == 0 and os.path.isfile(p) else None
    if name == "gtest":
        return "/usr/src/googletest/CMakeLists.txt" if os.path.isfile(
            "/usr/src/googletest/CMakeLists.txt") else None
    for d in ("/usr/share/%s/cmake" % name, "/usr/lib/x86_64-linux-gnu/cmake/%s" % name,
              "/usr/lib/cmake/%s" % name, "/usr/share/cmake/%s" % name,
              "/opt/ros/noetic/share/%s/cmake" % name):
        for f in ("%sConfig.cmake" % name, "%s-config.cmake" % name):
            if os.path.isfile(os.path.join(d, f)):
                return os.path.join(d, f)
    return None


def declared_keys(repo):
    root = ET.parse(os.path.join(repo, "package.xml")).getroot()
    return {el.text.strip() for el in root if el.tag.endswith("depend") and el.text}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repo", default=os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
    ap.add_argument("--packages", help="file with one Debian package per line (default: lib.sh's list)")
    args = ap.parse_args(argv)
    repo = args.repo
    if args.packages:
        with open(args.packages, encoding="utf-8") as f:
            listed = {line.strip() for line in f if line.strip()}
    else:
        listed = lib_sh_packages(repo)
    declared = declared_keys(repo)

    problems = []
    ros_packages = {}   # ROS package name -> why it is needed
    checked = 0

    def need(what, where, path, ros_name=None, deb_is_rosdep_key=False):
        """Checks that `path` comes from a listed package; records the ROS package it stands for
        (ros_name, or the ROS packages its Debian package installs) for the package.xml check, or,
        for a non-ROS Python module, that package.xml declares its Debian name."""
        nonlocal checked
        checked += 1
        if path is None:
            problems.append("%s (used in %s) is not installed on this machine" % (what, where))
            return
        deb = owner(path)
        if deb is None:
            problems.append("%s (used in %s): %s belongs to no Debian package" % (what, where, path))
            return
        if deb not in listed:
            problems.append("%s (used in %s) comes from Debian package %s, which scripts/lib.sh "
                            "does not install" % (what, where, deb))
        names = {ros_name} if ros_name else ros_package_of(deb)
        for n in names:
            ros_packages.setdefault(n, "%s (%s)" % (what, where))
        if deb_is_rosdep_key and not names and deb not in declared:
            problems.append("%s (used in %s): package.xml declares no <exec_depend>%s</exec_depend>"
                            % (what, where, deb))

    for module, where in sorted(python_imports(repo).items()):
        spec = importlib.util.find_spec(module)
        path = None
        if spec is not None:
            path = spec.origin if spec.origin not in (None, "namespace") else \
                next(iter(spec.submodule_search_locations or []), None)
        need("Python module %s" % module, where, path,
             ros_name=module if is_ros_package(module) else None, deb_is_rosdep_key=True)
    for cmd, where in sorted(commands_used(repo).items()):
        need("command %s" % cmd, where, shutil.which(cmd))
    for (pkg, exe), where in sorted(launch_nodes(repo).items()):
        need("node %s/%s" % (pkg, exe), where, find_launch_executable(pkg, exe), ros_name=pkg)
    for name, kind in sorted(cmake_dependencies(repo).items()):
        path = cmake_config_file(name, kind)
        need("%s %s" % (kind, name), "CMakeLists.txt", path,
             ros_name=name if kind == "catkin component" or name == "rostest" else None)

    for name, why in sorted(ros_packages.items()):
        if name and name not in declared and name != "wallfollow_rl":
            problems.append("ROS package %s is used by %s but package.xml does not declare it"
                            % (name, why))

    if problems:
        print("check_dependencies: %d of %d things the package uses are not covered:"
              % (len(problems), checked))
        for p in problems:
            print("  - " + p)
        return 1
    print("check_dependencies: all %d modules, commands, nodes and CMake packages come from "
          "scripts/lib.sh's %d packages and are declared in package.xml" % (checked, len(listed)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
