"""The Python side of the speed comparison with `examples/sweep_timing.rs` (same inputs).

    python benches/bench_campbell.py

Prints, in ms: the 1001-spin x 10-mode sweep through `Model.campbell` (min and median of
200 runs after 20 warm-up runs), and 10,000 single-spin calls with 10 modes and with 1 mode
(best of 5 totals).
"""

from __future__ import annotations

import time

import gyrobeam


def main() -> None:
    model = gyrobeam.Model.thesis()
    spins = gyrobeam.spin_spec("0:1000:1001")
    times = []
    for i in range(220):
        t = time.perf_counter()
        model.campbell(spins, modes=10)
        dt = (time.perf_counter() - t) * 1e3
        if i >= 20:
            times.append(dt)
    times.sort()
    print(
        f"sweep 1001 x 10: min {times[0]:.3f} ms, median {times[len(times) // 2]:.3f} ms "
        f"({len(times)} runs)"
    )
    single = [float(s) for s in gyrobeam.spin_spec("0:1000:10000")]
    for modes in (10, 1):
        best = float("inf")
        for _ in range(5):
            t = time.perf_counter()
            for s in single:
                model.campbell(s, modes=modes)
            best = min(best, (time.perf_counter() - t) * 1e3)
        print(
            f"10,000 single-spin calls x {modes} modes: {best:.1f} ms (best of 5), "
            f"{best / 10.0:.2f} us per call"
        )


if __name__ == "__main__":
    main()
