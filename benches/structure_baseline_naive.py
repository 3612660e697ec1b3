"""Straightforward baseline for benches/structure.rs: what a user would write on the
exported matrices. Builds the bench model (l-frame example, CMG removed, 250 elements per
member), exports it with `gyrobeam matrices`, then at each of 1001 spins 0..3000 rad/s
solves the full state-space eigenproblem with scipy.linalg.eig and keeps the 20 lowest
positive frequencies above a cutoff (the rigid-body zeros smear, so a cutoff is needed).
Run from the repository root after `cargo build --release`:
    python3 benches/structure_baseline_naive.py [SPINS]   (needs numpy, scipy)
SPINS (default 1001) solves only the first SPINS spins; the time is also reported scaled
linearly to 1001 (each spin costs the same full eigen-solve).
Not part of the test suite.
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import scipy.io
import scipy.linalg

BIN = os.environ.get("GYROBEAM", "target/release/gyrobeam")


def export():
    text = subprocess.run([BIN, "model", "--example", "l-frame"], check=True, capture_output=True, text=True).stdout
    model = json.loads(text)
    model.pop("cmgs", None)
    for b in model["beams"]:
        b["elements"] = 250
    d = tempfile.mkdtemp()
    path = os.path.join(d, "model.json")
    with open(path, "w") as f:
        json.dump(model, f)
    subprocess.run([BIN, "matrices", "--config", path, "--out", d], check=True, capture_output=True)
    M = scipy.io.mmread(os.path.join(d, "M.mtx")).toarray()
    K = scipy.io.mmread(os.path.join(d, "K.mtx")).toarray()
    G = [scipy.io.mmread(os.path.join(d, f"G_{r['name']}.mtx")).toarray() for r in model["rotors"]]
    return M, K, G


def main():
    M, K, G = export()
    n = M.shape[0]
    spins = np.linspace(0.0, 3000.0, 1001)
    count = int(sys.argv[1]) if len(sys.argv) > 1 else len(spins)
    Minv = np.linalg.inv(M)
    t = time.perf_counter()
    cpu = time.process_time()
    out = []
    for spin in spins[:count]:
        Gs = spin * sum(G)
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ Gs]])
        w = scipy.linalg.eig(A, right=False)
        f = np.sort(np.abs(w.imag[w.imag > 1e-6]))[:20] / (2 * np.pi)
        out.append(f.tolist())
    dt = time.perf_counter() - t
    dcpu = time.process_time() - cpu
    print(json.dumps({"spins": count, "seconds": dt, "seconds_per_1001": dt * 1001 / count, "cpu_seconds": dcpu, "cpu_seconds_per_1001": dcpu * 1001 / count}), file=sys.stderr)
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
