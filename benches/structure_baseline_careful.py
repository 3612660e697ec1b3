"""Careful baseline for benches/structure.rs: dense eigh for the 60 lowest frozen modes
(generalized symmetric, rigid modes dropped by a cutoff), then at each of 1001 spins the
reduced gyroscopic state-space eigenproblem of size 120 (scipy.linalg.eig).
Same model and export as structure_baseline_naive.py. Run from the repository root:
    python3 benches/structure_baseline_careful.py   (needs numpy, scipy)
Not part of the test suite.
"""
import json
import sys
import time

import numpy as np
import scipy.linalg

from structure_baseline_naive import export


def main():
    M, K, G = export()
    t = time.perf_counter()
    cpu = time.process_time()
    lam, phi = scipy.linalg.eigh(K, M, subset_by_index=[0, 65])
    keep = lam > 1e-6 * lam[-1]
    lam, phi = lam[keep][:60], phi[:, keep][:, :60]
    Gr = [phi.T @ g @ phi for g in G]
    n = len(lam)
    spins = np.linspace(0.0, 3000.0, 1001)
    out = []
    for spin in spins:
        Gs = spin * sum(Gr)
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-np.diag(lam), -Gs]])
        w = scipy.linalg.eig(A, right=False)
        f = np.sort(np.abs(w.imag[w.imag > 1e-9]))[:20] / (2 * np.pi)
        out.append(f.tolist())
    dt = time.perf_counter() - t
    dcpu = time.process_time() - cpu
    print(json.dumps({"seconds": dt, "cpu_seconds": dcpu}), file=sys.stderr)
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
