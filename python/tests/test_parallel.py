"""Parallel maps over models give the serial results; Ctrl-C stops a long sweep."""

from __future__ import annotations

import os
import pickle
import signal
import subprocess
import sys
import textwrap
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np

import gyrobeam

SPINS = np.linspace(0.0, 1500.0, 151)


def _models():
    base = gyrobeam.Model.thesis().to_dict()
    out = []
    for gj in (15000.0, 20000.0, 25000.0, 30000.0):
        for i_s in (0.1, 0.2909):
            d = {"beam": dict(base["beam"], gj_n_m2=gj), "rotor": dict(base["rotor"], spin_inertia_kg_m2=i_s)}
            out.append(gyrobeam.Model(**d))
    return out


def _frequencies(model: gyrobeam.Model) -> np.ndarray:
    return model.campbell(SPINS, modes=6).frequency_hz


def test_thread_pool_equals_serial():
    models = _models()
    serial = [_frequencies(m) for m in models]
    with ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(_frequencies, models))
    for s, t in zip(serial, threaded):
        np.testing.assert_array_equal(s, t)


def test_process_pool_equals_serial():
    models = _models()[:4]
    assert pickle.loads(pickle.dumps(models[0])) == models[0]
    serial = [_frequencies(m) for m in models]
    with ProcessPoolExecutor(max_workers=2) as pool:
        parallel = list(pool.map(_frequencies, models))
    for s, p in zip(serial, parallel):
        np.testing.assert_array_equal(s, p)


def test_ctrl_c_stops_a_long_sweep_and_leaves_the_module_usable():
    # A sweep of several seconds in a child process; SIGINT once it has started. The
    # child must raise KeyboardInterrupt out of the call (not crash or hang: the cancel
    # path unwinds through the parallel sweep), then compute correctly again.
    code = textwrap.dedent(
        """
        import sys, time
        import numpy as np
        import gyrobeam
        m = gyrobeam.Model.thesis()
        spins = np.linspace(0.0, 1000.0, 1_000_000)
        print("ready", flush=True)
        t0 = time.perf_counter()
        try:
            m.campbell(spins, modes=10)
            print("finished", flush=True)
        except KeyboardInterrupt:
            print(f"interrupted after {time.perf_counter() - t0:.3f} s", flush=True)
        r = m.campbell([0.0, 1000.0], modes=2)
        print("after", repr(float(r.frequency_hz[0, 1])), repr(float(r.frequency_hz[1, 0])), flush=True)
        """
    )
    child = subprocess.Popen(
        [sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    assert child.stdout.readline().strip() == "ready"
    import time

    time.sleep(0.3)
    os.kill(child.pid, signal.SIGINT)
    out, err = child.communicate(timeout=120)
    assert child.returncode == 0, err
    lines = out.splitlines()
    assert lines[0].startswith("interrupted after"), out
    print(lines[0])
    # Mode 2 at rest and the nutation mode at 1000 rad/s, as in test_thesis.
    ref = gyrobeam.Model.thesis().campbell([0.0, 1000.0], modes=2).frequency_hz
    assert lines[1] == f"after {float(ref[0, 1])!r} {float(ref[1, 0])!r}"
