#!/usr/bin/env python3
"""Checks that docs/nodes.md documents exactly the private parameters each node reads.

For each node, the names its parameter-reading code asks for (`params.get("name", ...)`,
`getIfSet("name", ...)`, and the names of a `for (const char* key : {...})` list read with
getIfSet) are compared with the `~name` entries of the first column of the node's parameter table
in docs/nodes.md. A parameter read but not documented, or documented but never read, is named.

Usage: check_node_params.py [--repo DIR]
Exit status: 0 when they agree, 1 naming each difference.
"""
import argparse
import os
import re
import sys

# node -> (its section in nodes.md, the parameter table's heading, the files that read its ~params)
NODES = {
    "simulator": ("## simulator", "### Parameters", ["src/ros/simulator/simulator_params.cpp"]),
    "learner": ("## learner", "### Parameters of the node", ["src/ros/learner/learner_params.cpp"]),
    "evaluator": ("## evaluator", "### Parameters", ["src/ros/evaluator/evaluator_ros.cpp"]),
    "pd_follower": ("## pd_follower", "### Parameters", ["src/ros/pd_follower/pd_follower_ros.cpp"]),
}
READ = re.compile(r'(?:params|private_params_)\.(?:get|getIfSet)\(\s*"([a-z_]+)"')
KEY_LIST = re.compile(r'for \(const char\* key : \{([^}]*)\}\)')


def read_names(repo, files):
    names = set()
    for f in files:
        with open(os.path.join(repo, f), encoding="utf-8") as fh:
            text = fh.read()
        names.update(READ.findall(text))
        for keys in KEY_LIST.findall(text):
            names.update(re.findall(r'"([a-z_]+)"', keys))
    return names


def documented_names(doc, section, heading):
    start = doc.find("\n" + section + "\n")
    if start < 0:
        raise ValueError("docs/nodes.md has no section '%s'" % section)
    end = doc.find("\n## ", start + 1)
    part = doc[start:end if end > 0 else len(doc)]
    table_at = part.find("\n" + heading + "\n")
    if table_at < 0:
        raise ValueError("docs/nodes.md, %s: no '%s'" % (section, heading))
    names = set()
    for line in part[table_at + len(heading) + 2:].split("\n"):
        if line.startswith("### "):
            break
        if line.startswith("| `~"):
            first = line.split("|")[1]
            names.update(re.findall(r"`~([a-z_]+)`", first))
    return names


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repo", default=os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
    args = ap.parse_args(argv)
    with open(os.path.join(args.repo, "docs", "nodes.md"), encoding="utf-8") as fh:
        doc = fh.read()
    problems = []
    checked = 0
    for node, (section, heading, files) in NODES.items():
        read = read_names(args.repo, files)
        documented = documented_names(doc, section, heading)
        checked += len(read)
        for name in sorted(read - documented):
            problems.append("%s reads ~%s (%s), which docs/nodes.md does not document" % (node, name, ", ".join(files)))
        for name in sorted(documented - read):
            problems.append("docs/nodes.md documents ~%s of %s, which %s never reads" % (name, node, ", ".join(files)))
    if problems:
        print("check_node_params: %d differences:" % len(problems))
        for p in problems:
            print("  - " + p)
        return 1
    print("check_node_params: the %d parameters the 4 nodes read are the ones docs/nodes.md documents" % checked)
    return 0


if __name__ == "__main__":
    sys.exit(main())
