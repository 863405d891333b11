#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Rank invariance: run a deck on 1 rank and on each of the given rank counts (mpirun
--oversubscribe) and compare every probe column with the one-rank run.

A decomposed run computes the same sums in another order (each rank's bonds come in the order of
its own cell grid, and probes add the ranks' shares), so results agree to round-off, amplified by
the number of steps. The test asserts  max |a - b| <= tol * max |A|  per column, A being all
columns of that probe file (tol from the
command line, default 1e-9, with the reason given where it is registered), that particle counts
and step counts are identical, and that counters (broken bonds) match exactly.

usage: check_ranks.py SPHFSI WORKDIR DECK --ranks 2 4 [--tol 1e-9] [--set k=v ...]
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys

import numpy as np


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
    worst = (0.0, "")
    for n in a.ranks:
        out, steps = outs[n]
        if steps != ref_steps:
            fail("%d ranks: '%s', one rank '%s'" % (n, steps, ref_steps))
        for f in sorted(glob.glob(os.path.join(ref, "probes", "*.csv"))):
            g = os.path.join(out, "probes", os.path.basename(f))
            A = np.genfromtxt(f, delimiter=",", names=True)
            B = np.genfromtxt(g, delimiter=",", names=True)
            if A.shape != B.shape:
                fail("%s: %s rows on %d ranks, %s on one" % (os.path.basename(f), B.shape, n, A.shape))
            for c in A.dtype.names:
                x, y = A[c], B[c]
                if c == "broken":
                    if not np.array_equal(x, y):
                        fail("%d ranks: broken bonds differ (%s vs %s at the end)" % (n, y[-1], x[-1]))
                    continue
                # relative to the probe's largest value: a column that is round-off noise
                # in the one-rank run (a transverse displacement of a symmetric case) has no
                # scale of its own
                scale = max(np.max(np.abs(A[k])) for k in A.dtype.names if k != "t")
                d = np.max(np.abs(x - y))
                rel = d / scale if scale > 0 else d
                if rel > worst[0]:
                    worst = (rel, "%s:%s on %d ranks" % (os.path.basename(f), c, n))
                if rel > a.tol:
                    fail("%d ranks: %s column %s differs by %.3e of its range (tolerance %.1e)"
                         % (n, os.path.basename(f), c, rel, a.tol))
    print("PASS: ranks %s agree with one rank; worst %.3e (%s), tolerance %.1e, %s"
          % (a.ranks, worst[0], worst[1], a.tol, ref_steps))


if __name__ == "__main__":
    main()
