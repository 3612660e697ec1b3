"""Baseline for benches/response.rs: the straightforward numpy FRF a user would write on
the exported state-space model (`gyrobeam statespace ... --npz ss.npz`): one dense complex
solve (i w I - A) x = B per frequency, y = C x + D.

    gyrobeam statespace --elements 100 --modes 100 --spin 1000 --damping 0.005 \
        --inputs wheel.radial_torque --outputs tip.rz --npz ss.npz
    python3 benches/response_baseline_numpy.py ss.npz
"""
import sys
import time

import numpy as np


def main(path):
    z = np.load(path)
    a, b, c, d = z["A"], z["B"], z["C"], z["D"]
    f = np.logspace(np.log10(0.01), np.log10(100.0), 2000)
    n = a.shape[0]
    eye = np.eye(n)
    t0 = time.perf_counter()
    out = []
    for hz in f:
        x = np.linalg.solve(2j * np.pi * hz * eye - a, b)
        out.append(c @ x + d)
    t1 = time.perf_counter()
    print(f"{n} states, {len(f)} frequencies: {t1 - t0:.3f} s")
    # A Bode point to compare with `gyrobeam frf` (rotating input = u - i v columns).
    h = out[1000]
    print("f = %.6g Hz: H(u) = %s, H(v) = %s" % (f[1000], h[0, 0], h[0, 1]))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "ss.npz")
