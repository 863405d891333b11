"""Helpers for case check scripts: read a run's resolved deck and probes, report, assert."""
import os
import sys

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import probe  # noqa: E402

_failures = []


def _numbers(node):
    """PyYAML follows YAML 1.1, where 2.0e11 is a string; sphfsi reads such scalars as numbers."""
    if isinstance(node, dict):
        return {k: _numbers(v) for k, v in node.items()}
    if isinstance(node, list):
        return [_numbers(v) for v in node]
    if isinstance(node, str):
        try:
            return float(node)
        except ValueError:
            return node
    return node


def deck(out):
    """The resolved deck of the run in folder @out (every default filled in)."""
    with open(os.path.join(out, "deck.resolved.yml")) as f:
        return _numbers(yaml.safe_load(f))


def probes(out, name):
    return probe.read(os.path.join(out, "probes", name + ".csv"))


def check(label, value, ok, expect):
    """Print a measured number with its band; remember a failure."""
    status = "ok" if ok else "FAIL"
    print(f"{status}: {label} = {value:.6g} (expected {expect})")
    if not ok:
        _failures.append(label)


def done():
    if _failures:
        print("failed: " + ", ".join(_failures))
        sys.exit(1)
    sys.exit(0)
