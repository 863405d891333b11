# SPDX-License-Identifier: MIT
"""Probe files of two runs compared column by column (rank invariance, restart across rank
counts).

Each column is judged against its own quantity's scale, the time column excluded: the largest
magnitude over the reference run of the quantity it belongs to (u_x, u_y, u_z are one quantity,
so a component that is round-off around zero in a symmetric case is measured against the
vector's size; a column without a component suffix is its own quantity), floored at 1e-6 of the
largest magnitude among the file's columns, so that a scalar column that is round-off around
zero in the reference (a contact residual before any contact, an angular momentum that stays
zero) is not measured against its own noise. Columns of other units in the same file are then
no longer each other's scale, as they were when the file's largest value scaled every column.
A balance column (an energy probe's `total` = kinetic + strain + hourglass - external work,
near zero when the work balances the energies) is a difference of the file's other columns: it
is scaled by the file's largest magnitude, the size of the terms its round-off comes from.
"""
import glob
import os

import numpy as np

SUFFIXES = {"x", "y", "z", "xx", "yy", "zz", "xy", "xz", "yz", "yx", "zx", "zy"}
BALANCES = {"total"}
FLOOR = 1e-6


def quantity(col):
    """The quantity a column belongs to: its name less a component suffix."""
    head, _, tail = col.rpartition("_")
    return head if head and tail in SUFFIXES else col


def column_scales(A):
    """{column: scale} for the structured array A (np.genfromtxt(..., names=True)), no 't'."""
    size = {}
    for c in A.dtype.names:
        if c != "t":
            q = quantity(c)
            size[q] = max(size.get(q, 0.0), float(np.max(np.abs(A[c]))) if A[c].size else 0.0)
    largest = max(size.values(), default=0.0)
    floor = FLOOR * largest
    return {c: largest if c in BALANCES else max(size[quantity(c)], floor)
            for c in A.dtype.names if c != "t"}


def compare_dirs(ref, other, tol, exact=("broken",)):
    """Compare every probe file of run folder @p ref with @p other's.

    Returns (worst relative difference, where, list of failure messages, files compared). Rows
    must match in number; columns named in @p exact (counters) must be equal; the time column
    must agree within @p tol of the end time (a fluid's step comes from reduced sums: the same
    steps, their sizes equal to round-off)."""
    worst, fails, n = (0.0, ""), [], 0
    for f in sorted(glob.glob(os.path.join(ref, "probes", "*.csv"))):
        name = os.path.basename(f)
        g = os.path.join(other, "probes", name)
        if not os.path.exists(g):
            fails.append("%s: missing" % g)
            continue
        A = np.genfromtxt(f, delimiter=",", names=True)
        B = np.genfromtxt(g, delimiter=",", names=True)
        n += 1
        if A.shape != B.shape:
            fails.append("%s: %s rows, the reference %s" % (name, B.shape, A.shape))
            continue
        if A.dtype.names != B.dtype.names:
            fails.append("%s: columns %s, the reference %s" % (name, B.dtype.names, A.dtype.names))
            continue
        scales = column_scales(A)
        for c in A.dtype.names:
            x, y = np.atleast_1d(A[c]), np.atleast_1d(B[c])
            if c in exact:
                if not np.array_equal(x, y):
                    fails.append("%s column %s differs (%s against %s at the end)"
                                 % (name, c, y[-1], x[-1]))
                continue
            if c == "t":
                d = np.max(np.abs(x - y)) / max(np.max(np.abs(x)), 1e-300) if x.size else 0.0
                if d > tol:
                    fails.append("%s: times differ by %.3e of the end time" % (name, d))
                continue
            if not x.size:
                continue
            s = scales[c]
            d = float(np.max(np.abs(x - y)))
            rel = d / s if s > 0 else (0.0 if d == 0 else np.inf)
            if rel > worst[0]:
                worst = (rel, "%s:%s" % (name, c))
            if rel > tol:
                fails.append("%s column %s differs by %.3e of its scale %.3e (tolerance %.1e)"
                             % (name, c, rel, s, tol))
    return worst, fails, n
