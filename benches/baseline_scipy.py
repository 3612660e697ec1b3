"""The straightforward baseline the README's speed claim is measured against.

What a user would write with numpy + scipy: evaluate the characteristic determinant
(eq. 5.61 expanded, as in gyrobeam's docs) on a frequency grid, bracket the sign changes,
polish each with scipy.optimize.brentq, keep the first 10, for 1001 spins 0..1000 rad/s,
and write JSON. Run: python3 benches/baseline_scipy.py > /dev/null (needs numpy, scipy).
Not part of the test suite.
"""
import json
import sys
import time

import numpy as np
from scipy.optimize import brentq

L, m, EI, GJ, IP = 10.0, 15.0, 11820.0, 25000.0, 2.5
MR, IS, IT = 5.236, 0.2909, 0.5818


def delta(w, spin):
    b = (m * w * w / EI) ** 0.25
    b2 = w * np.sqrt(IP / GJ)
    x, y = b * L, b2 * L
    c, s, ch, sh = np.cos(x), np.sin(x), np.cosh(x), np.sinh(x)
    B = (EI * m * w**2 * (1 - c * ch) + EI * b**3 * w**2 * IT * (s * ch + c * sh)
         + EI * b * w**2 * MR * (s * ch - c * sh) + w**4 * MR * IT * (1 + c * ch))
    Q = EI * b**3 * (s * ch + c * sh) + w**2 * MR * (1 + c * ch)
    T = GJ * b2 * np.sin(y) + w**2 * IT * np.cos(y)
    return (B * T - (w * IS * spin) ** 2 * np.cos(y) * Q) / w**6


def roots(spin, n=10):
    grid = np.concatenate([np.geomspace(1e-6, 1.0, 200), np.linspace(1.0, 130.0, 2000)[1:]])
    f = delta(grid, spin)
    idx = np.nonzero(np.sign(f[:-1]) != np.sign(f[1:]))[0]
    out = [0.0] if spin == 0 else []
    for i in idx:
        out.append(brentq(delta, grid[i], grid[i + 1], args=(spin,), xtol=1e-14, rtol=1e-15))
        if len(out) == n:
            break
    return [w / (2 * np.pi) for w in out]


t0 = time.perf_counter()
spins = np.linspace(0.0, 1000.0, 1001)
freqs = [roots(s) for s in spins]
json.dump({"spin_rad_s": spins.tolist(), "frequency_hz": freqs}, sys.stdout)
print(f"baseline: {time.perf_counter() - t0:.3f} s", file=sys.stderr)
