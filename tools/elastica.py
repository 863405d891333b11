#!/usr/bin/python3
"""The elastica of a cantilever under a dead tip load (Euler-Bernoulli, inextensible).

A cantilever of length L clamped horizontally at s = 0, loaded at its free end by a vertical
force P (fixed direction). With theta(s) the slope, EI theta' = P (x_tip - x(s)) gives
    theta'' = -alpha cos(theta) / L^2,   theta(0) = 0,   theta'(L) = 0,   alpha = P L^2 / (EI),
solved here by shooting on theta'(0) (scipy's solve_ivp and brentq, tolerances 1e-12), and the
tip's displacement from x' = cos(theta), y' = sin(theta). Bisshopp & Drucker (1945) solved the
same problem by elliptic integrals; Mattiasson (1981) tabulates it to 5 digits: alpha = 1 gives a
vertical deflection 0.30172 L and a horizontal 0.05643 L (tests/cases/test_caselib.py checks
this module against them).

usage: elastica.py ALPHA...   (prints alpha, vertical and horizontal tip deflection / L)
"""
import sys

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq


def _shoot(alpha, k0):
    """theta'(1) (L = 1) and the solution for the initial curvature k0."""
    def rhs(s, y):
        th, k = y[0], y[1]
        return [k, -alpha * np.cos(th), np.cos(th), np.sin(th)]
    sol = solve_ivp(rhs, (0.0, 1.0), [0.0, k0, 0.0, 0.0], rtol=1e-12, atol=1e-14)
    return sol.y[1, -1], sol


def tip_deflection(alpha):
    """(vertical, horizontal) deflection of the tip over L for alpha = P L^2 / EI >= 0: the
    tip's fall below the clamp's line and how much closer it comes to the clamp."""
    if alpha == 0:
        return 0.0, 0.0
    # theta'(0) = alpha x_tip / L in [0, alpha]: bracket the root of theta'(1)
    k0 = brentq(lambda k: _shoot(alpha, k)[0], 1e-12, alpha, xtol=1e-14, rtol=1e-14)
    sol = _shoot(alpha, k0)[1]
    # the bending direction is the sign convention's; the deflection is its size
    return abs(float(sol.y[3, -1])), float(1.0 - sol.y[2, -1])


if __name__ == "__main__":
    for s in sys.argv[1:]:
        a = float(s)
        v, h = tip_deflection(a)
        print(f"alpha {a:g}: vertical {v:.5f} L, horizontal {h:.5f} L")
