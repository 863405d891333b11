#!/usr/bin/python3
"""Self-test of caselib's signal operations (centred_average, impulse): constant, linear and
step signals with their exact answers, the ends' one-sided windows, uneven sampling, the
errors; whole_periods on an offset sine; and of tools/elastica.py against the elliptic-integral values (Bisshopp & Drucker 1945)
and the small-load limit. usage: test_caselib.py (python unittest; ctest caselib_selftest)"""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import caselib as cl  # noqa: E402
import elastica  # noqa: E402


class CentredAverage(unittest.TestCase):
    def test_constant(self):
        t = np.linspace(0, 1, 101)
        np.testing.assert_allclose(cl.centred_average(t, np.full(101, 3.5), 0.2), 3.5, rtol=1e-15)

    def test_linear_interior_and_ends(self):
        t = np.arange(11.0)  # 0 .. 10 s, one sample a second
        a = cl.centred_average(t, 2 * t, 2.0)  # samples t-1, t, t+1
        np.testing.assert_allclose(a[1:-1], 2 * t[1:-1], rtol=1e-15)  # symmetric: exact
        self.assertAlmostEqual(a[0], 1.0, places=14)  # mean of 0, 2: one-sided
        self.assertAlmostEqual(a[-1], 19.0, places=14)  # mean of 18, 20

    def test_by_count_on_uneven_samples(self):
        t = np.array([0.0, 0.1, 0.2, 1.0, 2.0])
        y = np.array([1.0, 1.0, 1.0, 4.0, 0.0])
        a = cl.centred_average(t, y, 2.0)
        self.assertAlmostEqual(a[3], (1 + 1 + 1 + 4 + 0) / 5, places=14)  # all within 1 s
        self.assertAlmostEqual(a[0], (1 + 1 + 1 + 4) / 4, places=14)

    def test_no_window(self):
        y = np.array([1.0, -2.0, 5.0])
        np.testing.assert_array_equal(cl.centred_average([0, 1, 2], y, 0), y)

    def test_step(self):
        t = np.arange(0, 10.0, 0.5)
        y = np.where(t < 5, 0.0, 1.0)
        a = cl.centred_average(t, y, 1.0)  # samples t-0.5, t, t+0.5
        self.assertAlmostEqual(a[t == 4.5][0], 1 / 3, places=14)
        self.assertAlmostEqual(a[t == 5.0][0], 2 / 3, places=14)


class Impulse(unittest.TestCase):
    def test_constant_between_samples(self):
        t = np.linspace(0, 1, 11)
        self.assertAlmostEqual(cl.impulse(t, np.full(11, 7.0), 0.05, 0.83), 7.0 * 0.78, places=13)

    def test_linear_exact(self):
        t = np.sort(np.concatenate(([0.0, 2.0], np.random.default_rng(1).uniform(0, 2, 30))))
        y = 1.5 + 4 * t
        t0, t1 = 0.37, 1.91
        exact = 1.5 * (t1 - t0) + 2 * (t1 * t1 - t0 * t0)
        self.assertAlmostEqual(cl.impulse(t, y, t0, t1), exact, places=12)

    def test_whole_record_is_the_trapezoid(self):
        t = np.linspace(0, math.pi, 57)
        y = np.sin(t)
        trap = float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(t)))
        self.assertAlmostEqual(cl.impulse(t, y, 0, math.pi), trap, places=14)
        self.assertAlmostEqual(trap, 2.0, delta=1e-3)  # the rule's own error, about 5e-4

    def test_empty_interval_and_errors(self):
        t = np.array([0.0, 1.0])
        self.assertEqual(cl.impulse(t, [1.0, 3.0], 0.5, 0.5), 0.0)
        with self.assertRaises(ValueError):
            cl.impulse(t, [1.0, 3.0], -0.1, 0.5)
        with self.assertRaises(ValueError):
            cl.impulse(t, [1.0, 3.0], 0.6, 0.5)


class WholePeriods(unittest.TestCase):
    def test_offset_sine(self):
        t = np.linspace(0, 3.3, 3301)  # 3.3 periods of 1 s about 2.0
        y = 2.0 + 0.5 * np.sin(2 * math.pi * t + 0.3)
        w, n = cl.whole_periods(y)
        self.assertEqual(n, 2)  # upward crossings at 0.95, 1.95, 2.95 s
        self.assertAlmostEqual(float(np.mean(y[w])), 2.0, delta=1e-3)  # the plain mean is off
        self.assertGreater(abs(float(np.mean(y)) - 2.0), 5e-3)

    def test_too_short(self):
        self.assertEqual(cl.whole_periods(np.sin(np.linspace(0, 5, 50)))[1], 0)


class Elastica(unittest.TestCase):
    def test_bisshopp_drucker(self):
        # P L^2 / EI = 1: vertical and horizontal tip deflection 0.30172 L and 0.05643 L from
        # the elliptic integrals (Bisshopp & Drucker 1945; Mattiasson 1981, Int. J. Numer.
        # Meth. Eng. 17, to 5 digits)
        v, h = elastica.tip_deflection(1.0)
        self.assertAlmostEqual(v, 0.30172, delta=1e-5)
        self.assertAlmostEqual(h, 0.05643, delta=1e-5)

    def test_small_load_is_linear_theory(self):
        # alpha -> 0: v = alpha / 3 L (P L^3 / 3 EI); h is second order
        v, h = elastica.tip_deflection(1e-3)
        self.assertAlmostEqual(v / (1e-3 / 3), 1.0, delta=1e-5)
        self.assertLess(h, 1e-6)


if __name__ == "__main__":
    unittest.main()
