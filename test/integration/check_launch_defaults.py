#!/usr/bin/env python3
"""Checks that an empty launch argument means the same as its word default.

An optional argument of the package's launch files has a non-empty default, so that
`roslaunch --ros-args` lists it as optional: a number, a path, or a word that stands for "nothing
given" (none, preset, first, task, config; docs/nodes.md, Launch arguments). For every launch
file in launch/ and every argument with such a word default, the launch is loaded twice as
roslaunch would load it (the required arguments set to placeholders): once with the defaults, once
with each of those arguments given empty. On the command line roslaunch drops an empty value
(`alpha:=` leaves the default), so the empty values are given the way that reaches the file: from
an including launch file, `<arg name="alpha" value=""/>`. The two must start the same nodes with
the same parameters, arguments and remappings; any difference is named with the file and the
arguments. Each file is also loaded with the variations that switch on its other branches
(nodelet, record, evaluate, controller:=table).

Usage: check_launch_defaults.py [--repo DIR]   (the package must be on ROS_PACKAGE_PATH)
Exit status: 0 when they agree, 1 naming each difference, 2 when a launch file does not load.
"""
import argparse
import glob
import io
import os
import sys
import tempfile
from contextlib import redirect_stdout
from xml.sax.saxutils import escape

import roslaunch.arg_dump
import roslaunch.config
import roslaunch.xmlloader

WORD_DEFAULTS = ("none", "preset", "first", "task", "config")
QUOTE = {'"': "&quot;"}

# Argument sets that reach the branches an empty value could change (the defaults come first).
VARIATIONS = {
    "train.launch": [[], ["nodelet:=true"], ["record:=true"]],
    "sim.launch": [[], ["nodelet:=true"]],
    "evaluate.launch": [[], ["controller:=table", "record:=true"]],
    "play.launch": [[], ["evaluate:=true"]],
    "run.launch": [[], ["record:=true"]],
}


def describe(path, given, scratch):
    """Everything the launch would start with the arguments `given` (name -> value), included from
    another launch file, as sorted text lines."""
    wrapper = os.path.join(scratch, "include.launch")
    with open(wrapper, "w", encoding="utf-8") as fh:
        fh.write('<launch>\n  <include file="%s">\n' % escape(path, QUOTE))
        for name, value in given:
            fh.write('    <arg name="%s" value="%s"/>\n' % (name, escape(value, QUOTE)))
        fh.write("  </include>\n</launch>\n")
    loader = roslaunch.xmlloader.XmlLoader(resolve_anon=False)
    config = roslaunch.config.ROSLaunchConfig()
    with redirect_stdout(io.StringIO()):
        loader.load(wrapper, config, argv=["roslaunch"], verbose=False)
    lines = ["param %s = %r" % (name, p.value) for name, p in config.params.items()]
    for n in config.nodes:
        lines.append("node %s%s: %s/%s args=%r required=%s prefix=%r remaps=%r output=%s" % (
            n.namespace, n.name, n.package, n.type, n.args, n.required, n.launch_prefix,
            sorted(n.remap_args), n.output))
    return sorted(lines)


def check_file(path, scratch):
    """The differences for one launch file, and how many word defaults it has."""
    docs = roslaunch.arg_dump.get_args([path])
    required = [(name, "required_" + name) for name, (_, default) in docs.items() if not default]
    words = sorted(name for name, (_, default) in docs.items() if default in WORD_DEFAULTS)
    problems = []
    if not words:
        return problems, 0
    empties = [(name, "") for name in words]
    for variation in VARIATIONS.get(os.path.basename(path), [[]]):
        given = required + [tuple(v.split(":=")) for v in variation]
        default_run = describe(path, given, scratch)
        empty_run = describe(path, given + empties, scratch)
        if default_run != empty_run:
            only_default = sorted(set(default_run) - set(empty_run))
            only_empty = sorted(set(empty_run) - set(default_run))
            problems.append("%s %s: %s given empty differ from their defaults:\n  defaults: %s\n  empty:    %s" % (
                os.path.basename(path), " ".join(variation) or "(defaults)", ", ".join(words),
                "\n            ".join(only_default), "\n            ".join(only_empty)))
    return problems, len(words)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repo", default=os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
    args = ap.parse_args(argv)
    files = sorted(glob.glob(os.path.join(args.repo, "launch", "*.launch")))
    problems, words = [], 0
    with tempfile.TemporaryDirectory() as scratch:
        for path in files:
            try:
                found, n = check_file(path, scratch)
            except Exception as e:  # roslaunch raises many types; each names the file's fault
                print("%s does not load: %s" % (path, e))
                return 2
            problems += found
            words += n
    for p in problems:
        print(p)
    print("%d launch files, %d arguments with a word default: %s" % (
        len(files), words, "%d differences" % len(problems) if problems else "an empty value means the same"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
