"""Shapes, dtypes and conventions of the arrays."""

from __future__ import annotations

import json

import numpy as np
import pytest

import gyrobeam

THESIS = gyrobeam.Model.thesis()


def test_campbell_shapes_and_dtypes():
    spins = np.linspace(0.0, 2000.0, 81)
    r = THESIS.campbell(spins, modes=7)
    assert len(r) == 81
    assert r.spin_rad_s.dtype == np.float64 and r.spin_rad_s.shape == (81,)
    assert r.frequency_hz.dtype == np.float64 and r.frequency_hz.shape == (81, 7)
    assert r.whirl.dtype == np.int8 and r.whirl.shape == (81, 7)
    assert r.frequency_hz.flags.c_contiguous
    np.testing.assert_array_equal(r.spin_rad_s, spins)
    assert r.whirl_names().shape == (81, 7)
    assert set(np.unique(r.whirl)) <= {-1, 0, 1}
    assert all(isinstance(e, gyrobeam.Event) for e in r.events)
    assert r.discretisation is None and r.model == THESIS
    # Ascending in each row (mode numbering), nonnegative.
    assert np.all(np.diff(r.frequency_hz, axis=1) >= 0.0)
    # The attribute is the same array each time (no copy on access).
    assert r.frequency_hz is r.frequency_hz or np.shares_memory(r.frequency_hz, r.frequency_hz)


def test_whirl_codes_and_names_agree():
    r = THESIS.campbell([-1000.0, 0.0, 1000.0], modes=6)
    names = r.whirl_names()
    for code, name in gyrobeam.WHIRL_NAMES.items():
        assert np.array_equal(names == name, r.whirl == code)
    assert json.loads(r.to_json())["whirl"] == names.tolist()
    # Frequencies are even in the spin and the labels flip with its sign (sign conventions);
    # each root is polished to 4 eps relative (ROOT_RTOL), so two of them agree to 8 eps.
    np.testing.assert_allclose(r.frequency_hz[0], r.frequency_hz[2], rtol=8 * np.finfo(float).eps)
    np.testing.assert_array_equal(r.whirl[0], -r.whirl[2])
    assert np.all(r.whirl[1] == gyrobeam.WHIRL_NONE)


@pytest.mark.parametrize(
    "spins",
    [
        10.0,
        [10.0],
        (10.0,),
        np.array([10.0]),
        np.array([10], dtype=np.int64),
        np.array([10.0], dtype=np.float32),
        np.array([10.0, 99.0])[::2],
    ],
)
def test_spins_accept_numbers_sequences_and_arrays(spins):
    r = THESIS.campbell(spins, modes=3)
    assert r.frequency_hz.shape == (1, 3)
    np.testing.assert_array_equal(r.frequency_hz, THESIS.campbell(10.0, modes=3).frequency_hz)


def test_modes_shapes_and_complex_form():
    r = THESIS.modes(1000.0, modes=4, points=9)
    assert len(r) == 4
    for a in (r.frequency_hz, r.omega_rad_s, r.period_s, r.tip_slope_rad, r.tip_twist_rad):
        assert a.dtype == np.float64 and a.shape == (4,)
    assert r.index.tolist() == [1, 2, 3, 4]
    assert r.whirl.dtype == np.int8
    assert r.z_m.shape == (9,) and r.z_m[0] == 0.0 and r.z_m[-1] == 10.0
    assert r.bending_m.shape == (4, 9) and r.torsion_rad.shape == (4, 9)
    np.testing.assert_allclose(r.omega_rad_s, 2 * np.pi * r.frequency_hz, rtol=1e-15)
    np.testing.assert_allclose(r.period_s, 1.0 / r.frequency_hz, rtol=1e-15)
    b, t = r.complex_shapes()
    assert b.dtype == np.complex128 and b.shape == (4, 9)
    # u1 = Re(f e^{iwt}) = f cos wt and psi = Re(-i g e^{iwt}) = g sin wt (eq. 5.68).
    wt = 0.3
    np.testing.assert_allclose((b * np.exp(1j * wt)).real, r.bending_m * np.cos(wt), atol=1e-15)
    np.testing.assert_allclose((t * np.exp(1j * wt)).real, r.torsion_rad * np.sin(wt), atol=1e-15)
    # The tip twist is the torsion shape at z = L.
    np.testing.assert_allclose(r.tip_twist_rad, r.torsion_rad[:, -1], rtol=1e-12)
    # Normalisation f(L) > 0.
    assert np.all(r.bending_m[:, -1] > 0.0)


def test_zero_spin_rigid_mode():
    r = THESIS.modes(0.0, modes=2, points=5)
    assert r.frequency_hz[0] == 0.0 and np.isinf(r.period_s[0])
    assert r.whirl_names() == ["none", "none"]


def test_tip_ellipse_turns_with_the_whirl():
    # The signed area of the tip path (b2, b3) is positive for a counter-clockwise path,
    # i.e. forward whirl (sign conventions); its semi-axes are |g(L)| and |f'(L)|.
    for spin in (500.0, -500.0):
        r = THESIS.modes(spin, modes=5, points=3)
        e = r.tip_ellipse(samples=401)
        assert e.shape == (5, 401, 2)
        x, y = e[..., 0], e[..., 1]
        area = 0.5 * np.sum(x[:, :-1] * y[:, 1:] - x[:, 1:] * y[:, :-1], axis=1)
        np.testing.assert_array_equal(np.sign(area), r.whirl)
        np.testing.assert_allclose(np.abs(x).max(axis=1), np.abs(r.tip_twist_rad), rtol=1e-4)
        np.testing.assert_allclose(np.abs(y).max(axis=1), np.abs(r.tip_slope_rad), rtol=1e-12)
        # Area of an ellipse: pi a b.
        np.testing.assert_allclose(
            np.abs(area), np.pi * np.abs(r.tip_twist_rad * r.tip_slope_rad), rtol=1e-3
        )


def test_fe_model_arrays():
    fe = THESIS.fe(bodies=15)
    assert fe.discretisation == {"lumped": {"bodies": 15}}
    # 15 bodies: 16 bending and 15 torsion degrees of freedom less 2 and 1 rigid modes.
    assert fe.bending_hz.shape == (14,) and fe.torsion_hz.shape == (14,)
    # The natural frequencies: the nutation branch plus one per elastic frozen mode.
    assert fe.mode_count == 1 + 14 + 14
    mats = fe.matrices()
    for fam in ("bending", "torsion"):
        m, k = mats[fam]
        assert m.shape == k.shape and m.shape[0] == m.shape[1]
        np.testing.assert_allclose(m, m.T, atol=1e-12 * np.abs(m).max())
        np.testing.assert_allclose(k, k.T, atol=1e-12 * np.abs(k).max())
    r = fe.campbell(np.array([10.0, 20.0]), modes=5)
    assert r.frequency_hz.shape == (2, 5) and r.whirl.dtype == np.int8
    assert isinstance(r.events, list)


def test_plot_needs_matplotlib_or_draws(monkeypatch):
    r = THESIS.campbell(np.linspace(0, 1000, 11), modes=3)
    try:
        import matplotlib
    except ImportError:
        with pytest.raises(ImportError, match="pip install matplotlib"):
            r.plot()
        return
    matplotlib.use("Agg")
    ax = r.plot()
    assert ax.get_xlabel() == "spin [rad/s]"
    axes = THESIS.modes(100.0, modes=2).plot()
    assert len(axes) == 2
    # Without matplotlib importable, the error says how to get it.
    import sys

    monkeypatch.setitem(sys.modules, "matplotlib", None)
    monkeypatch.setitem(sys.modules, "matplotlib.pyplot", None)
    with pytest.raises(ImportError, match="pip install matplotlib"):
        r.plot()
