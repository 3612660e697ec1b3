"""Matplotlib drawings of gyrobeam results (matplotlib is optional: imported on use)."""

from __future__ import annotations

from typing import Any

import numpy as np


def _pyplot() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - exercised by hiding matplotlib
        raise ImportError(
            "plotting needs matplotlib, which is not installed: "
            "pip install matplotlib (or pip install 'gyrobeam[plot]')"
        ) from e
    return plt


def _runs(mask: np.ndarray) -> np.ndarray:
    """`mask` widened by one sample each side, so that drawn segments meet."""
    out = mask.copy()
    out[1:] |= mask[:-1]
    out[:-1] |= mask[1:]
    return out


def campbell(result: Any, ax: Any = None, **kwargs: Any) -> Any:
    """Frequency [Hz] against spin [rad/s], one colour per mode; forward whirl solid,
    backward dashed. Extra keyword arguments go to ``Axes.plot``."""
    plt = _pyplot()
    if ax is None:
        _, ax = plt.subplots()
    spin = np.asarray(result.spin_rad_s)
    freq = np.asarray(result.frequency_hz)
    whirl = np.asarray(result.whirl)
    for k in range(freq.shape[1]):
        colour = f"C{k % 10}"
        backward = whirl[:, k] < 0
        forward = ~backward
        if forward.any():
            y = np.where(_runs(forward), freq[:, k], np.nan)
            ax.plot(spin, y, "-", color=colour, label=f"mode {k + 1}", **kwargs)
        if backward.any():
            y = np.where(_runs(backward), freq[:, k], np.nan)
            label = None if forward.any() else f"mode {k + 1}"
            ax.plot(spin, y, "--", color=colour, label=label, **kwargs)
    ax.set_xlabel("spin [rad/s]")
    ax.set_ylabel("frequency [Hz]")
    ax.set_title("Campbell diagram (solid: forward whirl, dashed: backward)")
    ax.legend(fontsize="small")
    return ax


def modes(result: Any, axes: Any = None, **kwargs: Any) -> Any:
    """Bending f(z) [m] and torsion g(z) [rad] against z [m], one line per mode, on two
    axes (given or new); returns them."""
    plt = _pyplot()
    if axes is None:
        _, axes = plt.subplots(2, 1, sharex=True)
    ax_f, ax_g = axes
    z = np.asarray(result.z_m)
    for k, (f, g) in enumerate(zip(result.bending_m, result.torsion_rad)):
        label = f"mode {result.index[k]}: {result.frequency_hz[k]:.4f} Hz"
        ax_f.plot(z, f, label=label, **kwargs)
        ax_g.plot(z, g, label=label, **kwargs)
    ax_f.set_ylabel("bending f [m]")
    ax_g.set_ylabel("torsion g [rad]")
    ax_g.set_xlabel("z [m] (rotor at z = L)")
    ax_f.set_title(f"modes at {result.spin_rad_s} rad/s")
    ax_f.legend(fontsize="small")
    return axes
