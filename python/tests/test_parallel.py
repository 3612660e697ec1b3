"""Parallel maps over models give the serial results; Ctrl-C stops a long sweep."""

from __future__ import annotations

import multiprocessing
import json
import os
import pickle
import subprocess
import sys
import textwrap
import threading
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest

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


# Fork after the extension's threads exist (Python >= 3.12 warns about it; the extension
# builds a new thread pool in the child), and spawn (models travel by pickle).
@pytest.mark.filterwarnings("ignore:This process .* is multi-threaded:DeprecationWarning")
@pytest.mark.parametrize(
    "start", [m for m in ("fork", "spawn") if m in multiprocessing.get_all_start_methods()]
)
def test_process_pool_equals_serial(start):
    models = _models()[:4]
    assert pickle.loads(pickle.dumps(models[0])) == models[0]
    serial = [_frequencies(m) for m in models]
    ctx = multiprocessing.get_context(start)
    pool = ProcessPoolExecutor(max_workers=2, mp_context=ctx)
    try:
        parallel = list(pool.map(_frequencies, models, timeout=300))
    except BaseException:
        # A worker stuck in a dead thread pool must fail the test, not hang the suite.
        for proc in list(pool._processes.values()):
            proc.kill()
        raise
    finally:
        pool.shutdown(wait=True)
    for s, p in zip(serial, parallel):
        np.testing.assert_array_equal(s, p)


def test_ctrl_c_stops_a_long_sweep_and_leaves_the_module_usable():
    # A sweep of a second or more (200,000 spins x 10 modes, the most one sweep computes, on
    # two threads) in a child process, and
    # a timer thread in that child that sends SIGINT 0.2 s into it. The timer can only run
    # if the sweep released the interpreter; the KeyboardInterrupt must come out of the
    # call (the cancel path unwinds through the parallel sweep without crashing or
    # hanging), and the module must compute correctly afterwards.
    code = textwrap.dedent(
        """
        import os, signal, threading, time
        import numpy as np
        import gyrobeam
        # A parent that ignores SIGINT (a shell's background job) passes SIG_IGN on, and
        # Python then installs no KeyboardInterrupt handler: install it explicitly.
        signal.signal(signal.SIGINT, signal.default_int_handler)
        m = gyrobeam.Model.thesis()
        spins = np.linspace(0.0, 1000.0, 200_000)
        sent = []
        def interrupt():
            sent.append(time.perf_counter())
            os.kill(os.getpid(), signal.SIGINT)
        threading.Timer(0.2, interrupt).start()
        try:
            m.campbell(spins, modes=10)
            print("finished", flush=True)
        except KeyboardInterrupt:
            print(f"interrupted {time.perf_counter() - sent[0]:.3f} s after SIGINT", flush=True)
        r = m.campbell([0.0, 1000.0], modes=2)
        print("after", repr(float(r.frequency_hz[0, 1])), repr(float(r.frequency_hz[1, 0])), flush=True)
        """
    )
    env = dict(os.environ, RAYON_NUM_THREADS="2")
    child = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=300, env=env
    )
    assert child.returncode == 0, child.stderr
    lines = child.stdout.splitlines()
    assert lines[0].startswith("interrupted"), child.stdout
    print(lines[0])
    # Mode 2 at rest and the nutation mode at 1000 rad/s, as in test_thesis.
    ref = gyrobeam.Model.thesis().campbell([0.0, 1000.0], modes=2).frequency_hz
    assert lines[1] == f"after {float(ref[0, 1])!r} {float(ref[1, 0])!r}"


def _cantilevers():
    base = gyrobeam.Structure.example("cantilever-rotor").to_dict()
    out = []
    for ei in (3.0e4, 5.0e4, 7.0e4):
        d = json.loads(json.dumps(base))
        for b in d["beams"]:
            b["ei_y_n_m2"] = ei
        out.append(gyrobeam.Structure.from_json_str(json.dumps(d)))
    return out


def _structure_frequencies(s: gyrobeam.Structure) -> np.ndarray:
    return s.campbell(np.linspace(0.0, 800.0, 9), modes=6).frequency_hz


def test_structure_thread_pool_equals_serial():
    serial = [_structure_frequencies(s) for s in _cantilevers()]
    # Fresh structures: the threads also build their analyses concurrently.
    with ThreadPoolExecutor(max_workers=3) as pool:
        threaded = list(pool.map(_structure_frequencies, _cantilevers()))
    for s, t in zip(serial, threaded):
        np.testing.assert_array_equal(s, t)
    # Stiffer beams, higher frequencies: the three results are distinct.
    assert serial[0][0, -1] < serial[1][0, -1] < serial[2][0, -1]


def test_structure_calls_release_the_interpreter():
    # While a fresh structure is assembled and solved on a worker thread, this thread
    # keeps running Python; an extension holding the interpreter lock would let it run
    # only between the call's start and end (a handful of loop iterations at most).
    s = _cantilevers()[0]
    done = []
    worker = threading.Thread(target=lambda: done.append(s.campbell([0.0, 400.0], modes=20)))
    ticks = 0
    worker.start()
    while worker.is_alive():
        ticks += 1
    worker.join()
    assert done and done[0].frequency_hz.shape == (2, 20)
    assert ticks > 1000


@pytest.mark.parametrize("method", ["fe", "exact"])
def test_ctrl_c_stops_a_long_structure_sweep(method):
    # 2,000 speeds of the L-frame in a child process (just inside both methods' work
    # limits, which Python obeys as the command line does: the finite-element sweep
    # 2000 x 75^3 = 8.4e8 of 1e9, the exact 2000 x 10 x 40^3 = 1.3e9 of 1.5e9; seconds
    # on two threads), SIGINT 0.3 s into the call: the cancel flag is checked between
    # speeds inside the library's parallel sweep, so the KeyboardInterrupt comes out
    # before the sweep could finish; the structure computes correctly afterwards.
    code = textwrap.dedent(
        f"""
        import os, signal, threading, time
        import numpy as np
        import gyrobeam
        signal.signal(signal.SIGINT, signal.default_int_handler)
        s = gyrobeam.Structure.example("l-frame")
        spins = np.linspace(0.0, 600.0, 2_000)
        sent = []
        def interrupt():
            sent.append(time.perf_counter())
            os.kill(os.getpid(), signal.SIGINT)
        threading.Timer(0.3, interrupt).start()
        try:
            s.campbell(spins, modes=10, method={method!r})
            print("finished", flush=True)
        except KeyboardInterrupt:
            print(f"interrupted {{time.perf_counter() - sent[0]:.3f}} s after SIGINT", flush=True)
        r = s.campbell([0.0, 600.0], modes=3, method={method!r})
        print("after", repr(r.frequency_hz.tolist()), flush=True)
        """
    )
    env = dict(os.environ, RAYON_NUM_THREADS="2")
    child = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=600, env=env
    )
    assert child.returncode == 0, child.stderr
    lines = child.stdout.splitlines()
    assert lines[0].startswith("interrupted"), child.stdout
    print(method, lines[0])
    s = gyrobeam.Structure.example("l-frame")
    ref = s.campbell([0.0, 600.0], modes=3, method=method).frequency_hz
    # This process' pool may have another size (the exact sweep's chunks follow it):
    # roots agree to their polishing tolerance, 1e-15 relative, not bit for bit.
    assert lines[1].startswith("after ")
    np.testing.assert_allclose(json.loads(lines[1][6:]), ref, rtol=1e-13, atol=0)
