#!/usr/bin/python3
"""Mean neighbour count per fluid particle: fluid and wall particles within the kernel support
2h of each fluid particle (itself excluded), so both codes are counted the same way.
usage: neighbours.py sphfsi SNAPSHOT.h5 FLUID WALL H
       neighbours.py pysph-db3d DX HDX      (PySPH's DamBreak3DGeometry, initial lattice)"""
import sys

import numpy as np
from scipy.spatial import cKDTree


def count(xf, xall, rc):
    tree = cKDTree(xall)
    n = tree.query_ball_point(xf, rc, return_length=True)
    return float(np.mean(n)) - 1.0  # minus the particle itself


if sys.argv[1] == "sphfsi":
    import h5py
    fn, fl, wl, h = sys.argv[2], sys.argv[3], sys.argv[4], float(sys.argv[5])
    with h5py.File(fn, "r") as f:
        xf, xw = f[f"{fl}/position"][:], f[f"{wl}/position"][:]
        t = float(f.attrs["time"])
    nb = count(xf, np.concatenate([xf, xw]), 2 * h * (1 - 1e-9))
    nff = count(xf, xf, 2 * h * (1 - 1e-9))
    print(f"sphfsi t = {t:g} s: {len(xf)} fluid, {len(xw)} wall; "
          f"neighbours per fluid particle within 2h: {nb:.1f} (fluid only {nff:.1f})")
else:
    dx, hdx = float(sys.argv[2]), float(sys.argv[3])
    from pysph.examples._db_geometry import DamBreak3DGeometry
    geom = DamBreak3DGeometry(dx=dx, nboundary_layers=1, hdx=hdx, rho0=1000.0)
    pas = {pa.name: pa for pa in geom.create_particles()}
    X = {k: np.stack([p.x, p.y, p.z], 1) for k, p in pas.items()}
    xf = X["fluid"]
    xall = np.concatenate([X[k] for k in X])
    nb = count(xf, xall, 2 * hdx * dx * (1 - 1e-9))
    nff = count(xf, xf, 2 * hdx * dx * (1 - 1e-9))
    print(f"PySPH DamBreak3DGeometry dx = {dx:g}: " + ", ".join(f"{k} {len(v)}" for k, v in X.items()) +
          f", total {len(xall)}; neighbours per fluid particle within 2h: {nb:.1f} (fluid only {nff:.1f})")
