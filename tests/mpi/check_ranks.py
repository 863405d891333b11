#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Rank invariance: run a deck on 1 rank and on each of the given rank counts (mpirun
--oversubscribe) and compare every probe column with the one-rank run.

A decomposed run computes the same sums in another order (each rank's bonds come in the order of
its own cell grid, and probes add the ranks' shares), so results agree to round-off, amplified by
the number of steps. The test asserts, for every probe column, max |a - b| <= tol * its scale (the
largest magnitude of its quantity in the one-rank run, floored for columns that are round-off around zero:
tests/lib/probe_compare.py; tol from the command line, default 1e-9, with the reason given where
it is registered), that particle counts and step counts are identical, that counters (broken
bonds) match exactly, and that the decomposition split every body: each rank owned particles of
each of them (summary.json's ranks_owning), or the comparison would not test decomposition.

usage: check_ranks.py SPHFSI WORKDIR DECK --ranks 2 4 [--tol 1e-9] [--set k=v ...]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from probe_compare import compare_dirs  # noqa: E402


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(cmd, env):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    if p.returncode != 0:
        fail("%s exited %d:\n%s%s" % (" ".join(cmd), p.returncode, p.stdout[-3000:], p.stderr[-3000:]))
    return p.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sphfsi")
    ap.add_argument("work")
    ap.add_argument("deck")
    ap.add_argument("--ranks", type=int, nargs="+", required=True)
    ap.add_argument("--tol", type=float, default=1e-9)
    ap.add_argument("--mpirun", default="mpirun")
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    # FSI_CHECK_RANKS="2": the rank counts to compare with one rank, of those the test names
    # (scripts/test.sh's CI tier compares 2 ranks only; the 4-rank runs oversubscribe 2 cores)
    only = os.environ.get("FSI_CHECK_RANKS")
    if only:
        keep = [n for n in a.ranks if str(n) in only.split()]
        a.ranks = keep or a.ranks[:1]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    sets = []
    for s in a.set:
        sets += ["--set", s]
    outs = {}
    for n in [1] + a.ranks:
        out = os.path.join(a.work, "np%d" % n)
        cmd = [a.sphfsi, "run", a.deck, "--out", out] + sets
        if n > 1:
            cmd = [a.mpirun, "--oversubscribe", "-np", str(n)] + cmd
        log = run(cmd, env)
        done = [l for l in log.splitlines() if l.startswith("sphfsi: done")]
        outs[n] = (out, done[0].split(" steps")[0] if done else "")
    ref, ref_steps = outs[1]
    with open(os.path.join(ref, "summary.json")) as f:
        ref_count = {b["name"]: b["particles"] for b in json.load(f)["bodies"]}
    worst = (0.0, "")
    for n in a.ranks:
        out, steps = outs[n]
        if steps != ref_steps:
            fail("%d ranks: '%s', one rank '%s'" % (n, steps, ref_steps))
        with open(os.path.join(out, "summary.json")) as f:
            bodies = json.load(f)["bodies"]
        count = {b["name"]: b["particles"] for b in bodies}
        if count != ref_count:
            fail("%d ranks: particles per body %s, one rank %s" % (n, count, ref_count))
        empty = ["%s (%d of %d ranks)" % (b["name"], b["ranks_owning"], n)
                 for b in bodies if b["ranks_owning"] != n]
        if empty:
            fail("%d ranks: not every rank owned particles of %s" % (n, ", ".join(empty)))
        w, fails, nf = compare_dirs(ref, out, a.tol)
        if fails:
            fail("%d ranks: %s" % (n, "; ".join(fails[:5])))
        if nf == 0:
            fail("no probe files to compare")
        if w[0] >= worst[0]:
            worst = (w[0], "%s on %d ranks" % (w[1], n))
    print("PASS: ranks %s agree with one rank; worst %.3e (%s), tolerance %.1e, %s"
          % (a.ranks, worst[0], worst[1], a.tol, ref_steps))


if __name__ == "__main__":
    main()
