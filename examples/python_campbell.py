"""The thesis' Campbell diagram and a custom model from Python.

    python3 -m venv .venv && .venv/bin/pip install ./python
    .venv/bin/python examples/python_campbell.py [--out campbell.png]

Prints the thesis' first five modes at a few spin rates (the README's table), the veerings
of the sweep, a custom model's diagram checked against its finite-element model, a
structure file's diagram (the L-frame example written to a file and read back), and, with
matplotlib installed and --out given, draws the diagrams.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np

import gyrobeam


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", help="PNG file for the two Campbell diagrams (needs matplotlib)")
    args = ap.parse_args()

    # The thesis' section 5.4 example, 0 to 1000 rad/s.
    thesis = gyrobeam.Model.thesis()
    c = thesis.campbell(gyrobeam.spin_spec("0:1000:201"), modes=10)
    print("thesis model: spin [rad/s], modes 1-5 [Hz] (F/B = forward/backward whirl)")
    mark = {1: "F", -1: "B", 0: " "}
    for j in range(0, 201, 50):
        row = "  ".join(f"{f:9.6f} {mark[int(w)]}" for f, w in zip(c.frequency_hz[j, :5], c.whirl[j, :5]))
        print(f"{c.spin_rad_s[j]:8.1f}  {row}")
    for e in c.events:
        print(f"  {e.kind} of modes {e.lower} and {e.upper} near {e.spin_rad_s:g} rad/s, gap {e.gap_hz:.3e} Hz")

    # A custom model: a shorter, stiffer boom with a bigger momentum wheel.
    custom = gyrobeam.Model(
        beam=gyrobeam.Beam(
            length_m=6.0,
            mass_per_length_kg_m=9.0,
            ei_in_plane_n_m2=30000.0,
            ei_out_of_plane_n_m2=25000.0,
            gj_n_m2=18000.0,
            polar_inertia_per_length_kg_m=1.2,
        ),
        rotor=gyrobeam.Rotor(mass_kg=12.0, spin_inertia_kg_m2=0.9, transverse_inertia_kg_m2=0.5),
    )
    spins = np.linspace(0.0, 3000.0, 301)
    cc = custom.campbell(spins, modes=6)
    fe = custom.fe(elements=100).campbell(spins[::30], modes=6)
    # Relative error away from zero spin (mode 1 is 0 Hz there).
    err = np.abs(fe.frequency_hz[1:] / cc.frequency_hz[::30][1:] - 1.0).max()
    print(f"custom model: mode 2 from {cc.frequency_hz[0, 1]:.4f} Hz at rest to "
          f"{cc.frequency_hz[-1, 1]:.4f} Hz at 3000 rad/s; FE (100 elements) agrees to {err:.1e}")
    m = custom.modes(3000.0, modes=3, points=11)
    for k in range(3):
        print(f"  mode {m.index[k]}: {m.frequency_hz[k]:.4f} Hz, {m.whirl_names()[k]}, "
              f"tip ellipse {abs(m.tip_twist_rad[k]):.3e} x {abs(m.tip_slope_rad[k]):.3e} rad")

    # A structure model file: the L-frame example (bus, two arms, two wheels, a CMG).
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "l-frame.json"
        path.write_text(gyrobeam.Structure.example("l-frame").to_json())
        frame = gyrobeam.Structure.from_json(path)
    sc = frame.campbell(np.linspace(0.0, 600.0, 61), modes=6, rotor="wheel_tip")
    print("l-frame, wheel_tip from 0 to 600 rad/s (the other parts at their file speeds):")
    for k in range(6):
        print(f"  mode {k + 1}: {sc.frequency_hz[0, k]:.4f} -> {sc.frequency_hz[-1, k]:.4f} Hz")
    cs = sc.critical_speeds(orders=[1.0])
    for k, w in zip(cs["mode"], cs["spin_rad_s"]):
        print(f"  1X critical speed of mode {k}: {w:.3f} rad/s")

    if args.out:
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            raise SystemExit("--out needs matplotlib: pip install matplotlib")
        fig, (a, b, d) = plt.subplots(1, 3, figsize=(18, 5))
        c.plot(ax=a)
        a.set_title("thesis model")
        cc.plot(ax=b)
        b.set_title("custom model")
        sc.plot(ax=d)
        d.set_title("l-frame structure (wheel_tip driven)")
        fig.tight_layout()
        fig.savefig(args.out, dpi=100)
        print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
