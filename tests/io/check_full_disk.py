#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A full disk during output: a run writing snapshots and checkpoints into a small tmpfs must
stop with exit status 1 and an error naming the file it could not write, and leave everything
under a final name readable: every snapshot the XDMF index lists opens and holds positions,
no temporary file is left, and checkpoints/latest.h5 (if any) is a complete checkpoint a
restart accepts. Needs root (mount); exits 77 (skipped) where tmpfs cannot be mounted.

usage: check_full_disk.py SPHFSI WORKDIR DECK SIZE_KB [--set k=v ...]
"""
import glob
import os
import re
import subprocess
import sys

import h5py


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def main():
    sphfsi, work, deck, size = sys.argv[1:5]
    sets = sys.argv[5:]
    mnt = os.path.join(work, "mnt")
    subprocess.run(["umount", mnt], stderr=subprocess.DEVNULL)
    os.makedirs(mnt, exist_ok=True)
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=%sk" % size, "tmpfs", mnt]).returncode:
        print("SKIP: cannot mount a tmpfs here")
        sys.exit(77)
    try:
        out = os.path.join(mnt, "out")
        os.makedirs(out)
        p = subprocess.run([sphfsi, "run", deck, "--out", out, "--quiet"] + sets,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        err = p.stderr
        print(err.splitlines()[0] if err else "(no message)")
        if p.returncode != 1:
            fail("exit status %d, expected 1 (the disk was meant to fill):\n%s" % (p.returncode, err))
        if "No space left on device" not in err and "space" not in err.lower():
            fail("the error does not say the disk is full:\n" + err)
        if not re.search(r"'[^']*%s[^']*'" % re.escape(out), err):
            fail("the error does not name the file it could not write:\n" + err)
        left = glob.glob(os.path.join(out, "**", "*.tmp"), recursive=True)
        if left:
            fail("temporary files left behind: %s" % left)
        xdmf = glob.glob(os.path.join(out, "*.xdmf"))
        listed = []
        if xdmf:
            listed = re.findall(r"snapshots/([^:<]+\.h5):", open(xdmf[0]).read())
        listed = sorted(set(listed))
        on_disk = sorted(os.path.basename(f) for f in glob.glob(os.path.join(out, "snapshots", "*.h5")))
        if not listed:
            fail("the index lists no snapshot (the case should fill the disk later)")
        for f in listed:
            with h5py.File(os.path.join(out, "snapshots", f), "r") as h:
                groups = [g for g in h if "position" in h[g]]
                if not groups or h[groups[0]]["position"].shape[0] == 0:
                    fail("listed snapshot %s holds no positions" % f)
        if not set(listed) <= set(on_disk):
            fail("the index lists files that are not there: %s" % (set(listed) - set(on_disk)))
        ck = os.path.join(out, "checkpoints", "latest.h5")
        note = "no checkpoint"
        if os.path.lexists(ck):
            with h5py.File(ck, "r") as h:
                if h.attrs["format"] != b"sphfsi-checkpoint" and h.attrs["format"] != "sphfsi-checkpoint":
                    fail("latest.h5 is not a checkpoint")
                note = "latest checkpoint at step %d readable" % h.attrs["step"]
        print("PASS: %d snapshots listed and readable, %s, no temporary files" % (len(listed), note))
    finally:
        subprocess.run(["umount", mnt])


if __name__ == "__main__":
    main()
