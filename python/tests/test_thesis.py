"""The thesis' example (section 5.4) from Python: Campbell at 0, 10 and 1000 rad/s."""

from __future__ import annotations

import numpy as np
import pytest

import gyrobeam
import reference

SPINS = [0.0, 10.0, 1000.0]
#: Agreement of two builds (debug command line, release package) of the same root finder.
RTOL_BUILDS = 1e-14


@pytest.fixture(scope="module")
def thesis() -> gyrobeam.CampbellResult:
    return gyrobeam.Model.thesis().campbell(SPINS, modes=10)


def test_equals_the_command_line(cli, thesis):
    # Reference: `gyrobeam campbell` JSON for the same spins (same library function; serde
    # prints shortest round-trip decimals). The command line in CI is a debug build and the
    # package a release build, whose floating point differs in the last bits (e.g. `powi`
    # is expanded differently); roots are polished to 4 eps relative (ROOT_RTOL), so the
    # two agree to a few units in the last place: RTOL_BUILDS.
    ref = {s: cli.json("campbell", "--spin", repr(s), "--modes", "10") for s in SPINS}
    for j, s in enumerate(SPINS):
        np.testing.assert_allclose(
            thesis.frequency_hz[j], ref[s]["frequency_hz"][0], rtol=RTOL_BUILDS, atol=0
        )
        assert list(thesis.whirl_names()[j]) == ref[s]["whirl"][0]


def test_readme_table(thesis):
    # Reference: the README's `gyrobeam campbell --spin 0:1000:5 --modes 5` table, printed
    # to 6 decimals (so agreement to half a unit of the last digit).
    table = {
        0.0: [0.000000, 0.940814, 2.600414, 4.886475, 5.100458],
        1000.0: [0.174075, 1.071181, 2.579854, 3.928182, 5.714750],
    }
    for s, row in table.items():
        got = thesis.frequency_hz[SPINS.index(s), :5]
        np.testing.assert_allclose(got, row, rtol=0, atol=5e-7 + 1e-12)
    # Whirl at 1000 rad/s: F F B B F (the same table).
    assert list(thesis.whirl[2, :5]) == [1, 1, -1, -1, 1]


def test_zero_spin_against_independent_closed_forms(thesis):
    # Reference: tests/reference.py, the decoupled bending and torsion problems at zero
    # spin solved from their own boundary conditions by bisection (no gyrobeam code).
    # Mode 1 is the rigid nutation branch, exactly 0 Hz at zero spin; the rest interleave.
    m = gyrobeam.Model.thesis()
    expected = sorted(
        reference.bending_hz(m.beam, m.rotor, 6) + reference.torsion_hz(m.beam, m.rotor, 4)
    )[:9]
    assert thesis.frequency_hz[0, 0] == 0.0
    np.testing.assert_allclose(thesis.frequency_hz[0, 1:], expected, rtol=1e-12, atol=0)
    assert list(thesis.whirl[0]) == [0] * 10


def test_spinning_against_the_finite_element_model(thesis):
    # Reference: an independent second method, 200 consistent Hermite elements (modal
    # reduction, exact root count). Its discretisation error at 200 elements is below
    # 2e-8 for these modes (`gyrobeam validate`, README); 1e-7 allows for that.
    fe = gyrobeam.Model.thesis().fe(elements=200).campbell(SPINS[1:], modes=6)
    np.testing.assert_allclose(fe.frequency_hz, thesis.frequency_hz[1:, :6], rtol=1e-7)
    np.testing.assert_array_equal(fe.whirl, thesis.whirl[1:, :6])


def test_nutation_rises_from_zero_with_spin(thesis):
    # Mode 1 (nutation) is 0 Hz at rest and forward at any positive spin; at 10 rad/s its
    # rigid-body estimate h / sqrt(I2 I3) (h = I_S spin, I2 I3 the system inertias about
    # the two axes normal to the rotor axis, from the FE model's rigid modes) is within
    # 1 % (the beam's flexibility lowers it).
    f10 = thesis.frequency_hz[1, 0]
    fe = gyrobeam.Model.thesis().fe(bodies=15)
    _, i2, i3 = fe.system_inertia_kg_m2
    rigid_hz = 0.2909 * 10.0 / np.sqrt(i2 * i3) / (2 * np.pi)
    assert 0.0 < f10 < rigid_hz
    assert abs(f10 - rigid_hz) / rigid_hz < 0.01
    assert thesis.whirl[1, 0] == gyrobeam.WHIRL_FORWARD


def test_critical_speeds():
    # Definition: omega_k(spin*) = n spin*, to the 1e-13 relative tolerance of the solve.
    # Independence of the grid: a 3x finer sweep finds the same crossings to 1e-12.
    m = gyrobeam.Model.thesis()
    coarse = m.campbell(np.linspace(0.0, 200.0, 101), modes=6).critical_speeds(orders=[1.0, 2.0])
    fine = m.campbell(np.linspace(0.0, 200.0, 301), modes=6).critical_speeds(orders=[1.0, 2.0])
    assert coarse["mode"].tolist() == fine["mode"].tolist()
    assert coarse["order"].tolist() == fine["order"].tolist()
    np.testing.assert_allclose(coarse["spin_rad_s"], fine["spin_rad_s"], rtol=1e-12)
    omega = 2 * np.pi * coarse["frequency_hz"]
    np.testing.assert_allclose(omega, coarse["order"] * coarse["spin_rad_s"], rtol=1e-12)
    # Below 200 rad/s the frequencies change little with spin (README table), so each mode
    # 2-6 meets the 1x line near its zero-spin frequency: once, within 2 %.
    one = coarse["order"] == 1.0
    assert coarse["mode"][one].tolist() == [2, 3, 4, 5, 6]
    f0 = m.campbell(0.0, modes=6).frequency_hz[0, 1:]
    np.testing.assert_allclose(coarse["spin_rad_s"][one], 2 * np.pi * f0, rtol=0.02)
    # The whirl reported is the mode's at that spin.
    for k, s, w in zip(coarse["mode"], coarse["spin_rad_s"], coarse["whirl"]):
        assert m.campbell(s, modes=k).whirl[0, k - 1] == w
    fe = m.fe(bodies=6).campbell([10.0], modes=2)
    with pytest.raises(ValueError, match="closed-form"):
        fe.critical_speeds()
    with pytest.raises(ValueError, match="orders must be finite and > 0, got 0"):
        m.campbell([1.0, 2.0], modes=2).critical_speeds(orders=[0.0])
