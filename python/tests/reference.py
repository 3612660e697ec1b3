"""Independent closed forms for the zero-spin frequencies of the thesis' model.

At zero spin the gyroscopic coupling vanishes and the problem splits (thesis section 5.4):

* bending, free at z = 0, tip mass M_R and rotary inertia I_T at z = L:
  EI f'''' = m omega^2 f, with f = A (sin bz + sinh bz) + B (cos bz + cosh bz) free at 0;
  stationarity of the Lagrangian gives at L: EI f''(L) = I_T omega^2 f'(L) and
  EI f'''(L) = -M_R omega^2 f(L) (derived here from the boundary terms of the variation, not
  taken from the thesis' printed equations);
* torsion, free at 0, tip inertia I_T about the beam axis:
  h = cos(b2 z), b2 = omega sqrt(I_P / GJ), GJ h'(L) = I_T omega^2 h(L), i.e.
  tan(x) = -x I_T / (I_P L) with x = b2 L.

The roots are found by sign changes and bisection in plain floating point; nothing here
uses the gyrobeam crates.
"""

from __future__ import annotations

import math
from typing import Callable, List


def _bisect(f: Callable[[float], float], a: float, b: float) -> float:
    fa = f(a)
    for _ in range(200):
        m = 0.5 * (a + b)
        fm = f(m)
        if fm == 0.0 or b - a <= 4e-16 * abs(m):
            return m
        if (fa < 0.0) == (fm < 0.0):
            a, fa = m, fm
        else:
            b = m
    return 0.5 * (a + b)


def _roots(f: Callable[[float], float], hi: float, n: int, steps: int = 20000) -> List[float]:
    """The first `n` sign changes of `f` on (0, hi], refined by bisection (a scan fine
    enough for the well-separated roots of these two problems)."""
    out: List[float] = []
    xs = [hi * (i + 1) / steps for i in range(steps)]
    prev_x, prev = xs[0], f(xs[0])
    for x in xs[1:]:
        v = f(x)
        if math.isfinite(v) and math.isfinite(prev) and (prev < 0.0) != (v < 0.0):
            out.append(_bisect(f, prev_x, x))
            if len(out) == n:
                break
        prev_x, prev = x, v
    return out


def bending_hz(beam: dict, rotor: dict, n: int) -> List[float]:
    """The first `n` elastic bending frequencies [Hz] at zero spin."""
    L, m, EI = beam["length_m"], beam["mass_per_length_kg_m"], beam["ei_in_plane_n_m2"]
    M, J = rotor["mass_kg"], rotor["transverse_inertia_kg_m2"]

    def det(bL: float) -> float:
        # The 2x2 determinant of the tip conditions in A, B, expanded by hand with
        # cosh^2 - sinh^2 = 1 and sin^2 + cos^2 = 1 (no cancellation at large bL), over
        # -2 cosh(bL):
        # (1 - c ch) - mu (c sh - s ch) + j (c sh + s ch) + j mu (1 + c ch),
        # mu = M_R b / m, j = I_T b^3 / m (b = bL / L).
        b = bL / L
        mu, j = M * b / m, J * b**3 / m
        s, c, ch, th = math.sin(bL), math.cos(bL), math.cosh(bL), math.tanh(bL)
        return (1.0 / ch - c) - mu * (c * th - s) + j * (c * th + s) + j * mu * (1.0 / ch + c)

    roots = _roots(det, 4.0 * n + 4.0, n)
    return [EI * (r / L) ** 2 / math.sqrt(EI * m) / (2.0 * math.pi) for r in roots]


def torsion_hz(beam: dict, rotor: dict, n: int) -> List[float]:
    """The first `n` elastic torsion frequencies [Hz] at zero spin."""
    L, GJ, IP = beam["length_m"], beam["gj_n_m2"], beam["polar_inertia_per_length_kg_m"]
    J = rotor["transverse_inertia_kg_m2"]
    k = J / (IP * L)
    # sin x + k x cos x = 0 (tan x = -k x without the poles of tan).
    roots = _roots(lambda x: math.sin(x) + k * x * math.cos(x), math.pi * (n + 0.5), n)
    return [x / L * math.sqrt(GJ / IP) / (2.0 * math.pi) for x in roots]
