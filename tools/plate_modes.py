#!/usr/bin/python3
"""Reference periods of the clamped plate of cases/oscillating_plate (Gray, Monaghan & Swift 2001).

thin_plate_period: plane-strain Euler-Bernoulli, omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)),
  k = kL / L, kL = 1.8751041 (first root of cos kL cosh kL = -1; T = 0.254032 s for the case;
  the initial profile uses the rounded 1.875 like PySPH, which would give T 0.011 % longer).
fe_period: first eigenperiod of the 2D plane-strain continuum (linear elasticity, small
  amplitude) of the L x H strip clamped (u = 0) on x = 0, by biquadratic (Q9) finite elements
  with consistent mass and 3x3 Gauss points. This is the exact target of a converged plane-strain
  SPH run: it contains the thick-plate effects (shear, rotary inertia, clamp flexibility of the
  2D solid) that thin-plate theory leaves out. The clamp corners are singular, so the mesh
  converges slowly: 40x4, 80x8, 160x16, 320x32 give 0.254895, 0.255104, 0.255180, 0.255211 s for
  the case, extrapolated 0.25523 s (+0.47 % vs thin plate); the default 160 x 16 is 0.02 % low.
usage: plate_modes.py [L H E nu rho]   prints both periods (defaults: the case's values)
"""
import sys

import numpy as np


def thin_plate_period(L, H, E, nu, rho, kL=1.8751041):
    k = kL / L
    omega = np.sqrt(E * H**2 * k**4 / (12 * rho * (1 - nu**2)))
    return 2 * np.pi / omega


def fe_period(L, H, E, nu, rho, nx=160, ny=16):
    import scipy.sparse as sp
    import scipy.sparse.linalg as sla

    lam = E * nu / ((1 + nu) * (1 - 2 * nu))
    mu = E / (2 * (1 + nu))
    D = np.array([[lam + 2 * mu, lam, 0], [lam, lam + 2 * mu, 0], [0, 0, mu]])
    NY = 2 * ny + 1
    NX = 2 * nx + 1
    hx, hy = L / nx, H / ny
    gp, gw = np.polynomial.legendre.leggauss(3)

    def shape(s):  # 1D quadratic Lagrange on nodes -1, 0, 1 and its derivative
        return (np.array([s * (s - 1) / 2, 1 - s * s, s * (s + 1) / 2]),
                np.array([s - 0.5, -2 * s, s + 0.5]))

    Ke = np.zeros((18, 18))
    Me = np.zeros((18, 18))
    for a, wa in zip(gp, gw):
        for b, wb in zip(gp, gw):
            Na, dNa = shape(a)
            Nb, dNb = shape(b)
            N = np.outer(Na, Nb).ravel()
            dx = np.outer(dNa, Nb).ravel() * 2 / hx
            dy = np.outer(Na, dNb).ravel() * 2 / hy
            B = np.zeros((3, 18))
            B[0, 0::2], B[1, 1::2], B[2, 0::2], B[2, 1::2] = dx, dy, dy, dx
            Nm = np.zeros((2, 18))
            Nm[0, 0::2], Nm[1, 1::2] = N, N
            J = hx * hy / 4 * wa * wb
            Ke += B.T @ D @ B * J
            Me += rho * Nm.T @ Nm * J
    rows, cols = [], []
    for ex in range(nx):
        for ey in range(ny):
            nodes = [(2 * ex + p) * NY + 2 * ey + q for p in range(3) for q in range(3)]
            dofs = np.array([[2 * n, 2 * n + 1] for n in nodes]).ravel()
            rows.append(np.repeat(dofs, 18))
            cols.append(np.tile(dofs, 18))
    rows, cols = np.concatenate(rows), np.concatenate(cols)
    nd = 2 * NX * NY
    K = sp.csr_matrix((np.tile(Ke.ravel(), nx * ny), (rows, cols)), shape=(nd, nd))
    M = sp.csr_matrix((np.tile(Me.ravel(), nx * ny), (rows, cols)), shape=(nd, nd))
    free = np.arange(2 * NY, nd)  # every node off x = 0
    K, M = K[free][:, free], M[free][:, free]
    w2 = sla.eigsh(K, k=1, M=M, sigma=0, which="LM", return_eigenvectors=False)[0]
    return 2 * np.pi / np.sqrt(w2)



def continuum_period(L, H, E, nu, rho):
    """fe_period on the mesh the plate-period checks use: 8 elements through H and 8 per H
    along L (about 0.05 % low)."""
    return fe_period(L, H, E, nu, rho, nx=max(8, int(round(8 * L / H))), ny=8)

if __name__ == "__main__":
    case = [0.2, 0.02, 2e6, 0.3975, 1000]
    args = [float(a) for a in sys.argv[1:6]] if len(sys.argv) >= 6 else case
    print(f"thin plate (plane-strain Euler-Bernoulli): T = {thin_plate_period(*args):.6f} s")
    for nx, ny in [(20, 2), (40, 4), (80, 8), (160, 16)]:
        print(f"2D plane-strain FE, Q9 {nx} x {ny}: T = {fe_period(*args, nx=nx, ny=ny):.6f} s")
