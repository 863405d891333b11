#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Exact restart: a run stopped midway (SIGKILL, or SIGTERM which checkpoints and exits) and
continued with --restart must produce the uninterrupted run's output bit for bit: every probe
file byte for byte, the XDMF index, every snapshot dataset, and every checkpoint both runs wrote
(which hold every registered field and every model's private state).

With --restart-np M the run stopped on --np N ranks continues on M ranks (another
decomposition: particle rows and per-particle state move to their new owners by gid, broken
bonds are matched by their end gids, partial sums are re-summed); it then cannot be bitwise
(sums are taken in another order), and every probe column must agree with the uninterrupted run
within --tol of its own scale (its quantity's largest magnitude, floored for columns that are round-off around zero:
tests/lib/probe_compare.py), the tolerance of the rank-invariance tests
(tests/mpi/CMakeLists.txt), integer columns such as broken-bond counts exactly.

usage: check_restart.py SPHFSI WORKDIR DECK --mode kill|term --every K [--np N]
       [--restart-np M --tol 1e-7] [--set k=v ...]
"""
import argparse
import glob
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from probe_compare import compare_dirs  # noqa: E402


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        fail("%s exited %d:\n%s%s" % (" ".join(cmd), p.returncode, p.stdout, p.stderr))
    return p


def latest_step(out):
    link = os.path.join(out, "checkpoints", "latest.h5")
    try:
        target = os.readlink(link)
    except OSError:
        return -1
    return int(target.rsplit("_", 1)[1].split(".")[0])


def datasets(path):
    """{name: array} of every dataset in an HDF5 file."""
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda n, o: out.__setitem__(n, o[()]) if isinstance(o, h5py.Dataset) else None)
        attrs = {k: f.attrs[k] for k in f.attrs}
    return out, attrs


def same_h5(a, b):
    da, aa = datasets(a)
    db, ab = datasets(b)
    if sorted(da) != sorted(db):
        fail("%s and %s hold different datasets: %s" % (a, b, sorted(set(da) ^ set(db))))
    for k in da:
        x, y = np.asarray(da[k]), np.asarray(db[k])
        if x.dtype != y.dtype or x.shape != y.shape or x.tobytes() != y.tobytes():
            diff = ""
            if x.shape == y.shape and x.dtype.kind == "f":
                diff = " (largest difference %.3e)" % np.max(np.abs(x - y))
            fail("%s: dataset %s differs from %s%s" % (b, k, a, diff))
    for k in aa:
        if str(aa[k]) != str(ab.get(k)):
            fail("%s: attribute %s = %s, uninterrupted %s" % (b, k, ab.get(k), aa[k]))
    return len(da)


def compare_within(ref, vic, tol, what):
    """Every probe column of vic against ref, each within tol of its own scale; the same rows."""
    worst, fails, n = compare_dirs(ref, vic, tol)
    if fails:
        fail("%s: %s" % (what, "; ".join(fails[:5])))
    if n == 0:
        fail("no probes to compare")
    print("PASS: %s: %d probe files agree with the uninterrupted run; worst %.3e (%s), "
          "tolerance %.1e" % (what, n, worst[0], worst[1], tol))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sphfsi")
    ap.add_argument("work")
    ap.add_argument("deck")
    ap.add_argument("--mode", choices=["kill", "term"], required=True)
    ap.add_argument("--every", type=int, required=True, help="checkpoint every K steps")
    ap.add_argument("--stop-at", type=int, default=0,
                    help="stop once a checkpoint at or after this step is in place (default 2K)")
    ap.add_argument("--np", type=int, default=1, help="ranks (mpirun --oversubscribe)")
    ap.add_argument("--mpirun", default="mpirun")
    ap.add_argument("--restart-np", type=int, default=0,
                    help="continue on this many ranks instead (compared within --tol)")
    ap.add_argument("--tol", type=float, default=1e-7)
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    sets = []
    for s in a.set + ["output.checkpoint_steps=%d" % a.every, "output.checkpoint_keep=16"]:
        sets += ["--set", s]
    ref, vic = os.path.join(a.work, "ref"), os.path.join(a.work, "vic")
    base = [a.sphfsi, "run", a.deck, "--quiet"] + sets
    if a.np > 1:
        base = [a.mpirun, "--oversubscribe", "-np", str(a.np)] + base

    t0 = time.time()
    run(base + ["--out", ref])
    t_ref = time.time() - t0
    n_ck = len(glob.glob(os.path.join(ref, "checkpoints", "*_*.h5")))
    if n_ck < 3:
        fail("the uninterrupted run wrote %d checkpoints; the test needs >= 3 (lower --every)" % n_ck)

    # the victim: stopped once its checkpoint of step stop_at is in place
    stop_at = a.stop_at if a.stop_at > 0 else 2 * a.every
    p = subprocess.Popen(base + ["--out", vic], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    while latest_step(vic) < stop_at:
        if p.poll() is not None:
            fail("the run ended (status %d) before its checkpoint of step %d:\n%s" %
                 (p.returncode, stop_at, p.stderr.read()))
        time.sleep(0.002)
    if a.mode == "kill":
        # every process of the run at once, as a node failure would: the ranks are not in
        # mpirun's process group (its daemon starts them in a session of their own), so they
        # are found by the run's unique output folder on their command line
        subprocess.run(["pkill", "-KILL", "-f", "--", "--out " + vic])
    else:
        p.send_signal(signal.SIGTERM)  # mpirun forwards it to the ranks
    out, err = p.communicate()
    for _ in range(500):  # no process of the stopped run may still write when it restarts
        if subprocess.run(["pgrep", "-f", "--", "--out " + vic], stdout=subprocess.DEVNULL).returncode:
            break
        time.sleep(0.01)
    else:
        fail("processes of the stopped run are still alive")
    if a.mode == "kill":
        if p.returncode == 0:
            fail("the run was not killed midway (status 0): make it longer")
    else:
        # one rank exits 143 itself; mpirun reports its ranks' stop as its own failure (1)
        if p.returncode != 128 + signal.SIGTERM and not (a.np > 1 and p.returncode != 0):
            fail("SIGTERM: exit status %d, expected %d\n%s" % (p.returncode, 128 + signal.SIGTERM, err))
        if "stopped by signal 15" not in err or "--restart" not in err:
            fail("SIGTERM: no stop message naming the checkpoint and the restart command:\n" + err)
        tmp = glob.glob(os.path.join(vic, "checkpoints", "*.tmp"))
        if tmp:
            fail("SIGTERM left temporary files: %s" % tmp)
    stopped = latest_step(vic)
    print("stopped (%s) after the checkpoint of step %d; uninterrupted run %.1f s, %d checkpoints"
          % (a.mode, stopped, t_ref, n_ck))

    again = base
    if a.restart_np and a.restart_np != a.np:
        again = [a.sphfsi, "run", a.deck, "--quiet"] + sets
        if a.restart_np > 1:
            again = [a.mpirun, "--oversubscribe", "-np", str(a.restart_np)] + again
    run(again + ["--out", vic, "--restart", os.path.join(vic, "checkpoints", "latest.h5")])
    if a.restart_np and a.restart_np != a.np:
        compare_within(ref, vic, a.tol, "%d ranks, continued on %d" % (a.np, a.restart_np))
        return

    n = 0
    for f in sorted(glob.glob(os.path.join(ref, "probes", "*.csv"))):
        g = os.path.join(vic, "probes", os.path.basename(f))
        if open(f, "rb").read() != open(g, "rb").read():
            fail("probe file %s differs from the uninterrupted run's" % g)
        n += 1
    for f in glob.glob(os.path.join(ref, "*.xdmf")):
        if open(f, "rb").read() != open(os.path.join(vic, os.path.basename(f)), "rb").read():
            fail("the XDMF index differs")
    snaps = sorted(glob.glob(os.path.join(ref, "snapshots", "*.h5")))
    if not snaps and n == 0:
        fail("no probes or snapshots to compare")
    nd = 0
    for f in snaps:
        g = os.path.join(vic, "snapshots", os.path.basename(f))
        if not os.path.exists(g):
            fail("snapshot %s missing after the restart" % g)
        nd += same_h5(f, g)
    later = 0
    for f in sorted(glob.glob(os.path.join(ref, "checkpoints", "*_*.h5"))):
        step = int(f.rsplit("_", 1)[1].split(".")[0])
        g = os.path.join(vic, "checkpoints", os.path.basename(f))
        if step > stopped:
            if not os.path.exists(g):
                fail("checkpoint %s missing after the restart" % g)
            nd += same_h5(f, g)
            later += 1
    if later == 0:
        fail("no checkpoint after the restart point to compare (stopped at %d)" % stopped)
    print("PASS: %d probe files, %d snapshots, %d later checkpoints, %d datasets bitwise equal"
          % (n, len(snaps), later, nd))


if __name__ == "__main__":
    main()
