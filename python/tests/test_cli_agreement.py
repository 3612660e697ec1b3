"""Every result equals the command line's JSON for the same input.

Both call the same library functions. The command line in CI is a debug build and the
package a release build; their floating point differs in the last bits, so numbers are
compared to a relative tolerance stated per test (strings, integers and keys exactly).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import gyrobeam

#: Roots polished to 4 eps relative (closed form): a few ulps between builds.
RTOL_ROOTS = 1e-14


def assert_close(got: Any, want: Any, rtol: float, atol: float = 0.0, path: str = "") -> None:
    """Recursive comparison of decoded JSON: same keys, lists, strings and integers, floats
    within `rtol` (relative) or `atol` (absolute)."""
    if isinstance(want, dict):
        assert isinstance(got, dict) and got.keys() == want.keys(), path
        for k in want:
            assert_close(got[k], want[k], rtol, atol, f"{path}.{k}")
    elif isinstance(want, list):
        assert isinstance(got, list) and len(got) == len(want), path
        for i, (g, w) in enumerate(zip(got, want)):
            assert_close(g, w, rtol, atol, f"{path}[{i}]")
    elif isinstance(want, float) or isinstance(got, float):
        g, w = float(got), float(want)
        if math.isinf(w) or math.isnan(w):
            assert g == w or (math.isnan(g) and math.isnan(w)), path
        else:
            assert abs(g - w) <= max(rtol * abs(w), atol), (path, g, w)
    else:
        assert got == want, (path, got, want)


@pytest.fixture(scope="module")
def custom_file(tmp_path_factory) -> Path:
    """A model unlike the thesis': shorter, stiffer, heavier rotor."""
    m = {
        "beam": {
            "length_m": 6.0,
            "mass_per_length_kg_m": 9.0,
            "ei_in_plane_n_m2": 30000.0,
            "ei_out_of_plane_n_m2": 25000.0,
            "gj_n_m2": 18000.0,
            "polar_inertia_per_length_kg_m": 1.2,
        },
        "rotor": {"mass_kg": 12.0, "spin_inertia_kg_m2": 0.9, "transverse_inertia_kg_m2": 0.5},
    }
    p = tmp_path_factory.mktemp("models") / "custom.json"
    p.write_text(json.dumps(m))
    return p


def test_campbell_sweep_with_events(cli):
    # A sweep long enough to run in parallel blocks, with veerings in it.
    spec = "0:3000:301"
    ref = cli.json("campbell", "--spin", spec, "--modes", "8")
    got = gyrobeam.Model.thesis().campbell(gyrobeam.spin_spec(spec), modes=8)
    np.testing.assert_array_equal(got.spin_rad_s, ref["spin_rad_s"])
    assert_close(json.loads(got.to_json()), ref, RTOL_ROOTS)
    # The arrays are what to_json() prints.
    np.testing.assert_allclose(got.frequency_hz, ref["frequency_hz"], rtol=RTOL_ROOTS, atol=0)
    assert got.whirl_names().tolist() == ref["whirl"]
    assert [e.kind for e in got.events] == [e["kind"] for e in ref["events"]]
    assert [e.lower for e in got.events] == [e["lower"] for e in ref["events"]]


def test_custom_model_file(cli, custom_file):
    ref = cli.json("campbell", "--spin", "-500:500:11", "--modes", "6", "--config", str(custom_file))
    model = gyrobeam.Model.from_json(custom_file)
    got = model.campbell(gyrobeam.spin_spec("-500:500:11"), modes=6)
    assert_close(json.loads(got.to_json()), ref, RTOL_ROOTS)
    # The same model built from keyword objects is the same model.
    d = json.loads(custom_file.read_text())
    assert gyrobeam.Model(beam=gyrobeam.Beam(**d["beam"]), rotor=gyrobeam.Rotor(**d["rotor"])) == model
    assert gyrobeam.Model(**d) == model


def test_modes(cli, custom_file):
    # Mode shapes are null vectors of the 3x3 boundary matrix at a root: a last-bit change
    # of the root moves them by about (condition of the null vector) x eps, ~1e-12 of the
    # largest amplitude here; atol 1e-10 of the unit-modal-mass shapes covers that.
    for args, model in [
        ([], gyrobeam.Model.thesis()),
        (["--config", str(custom_file)], gyrobeam.Model.from_json(custom_file)),
    ]:
        for spin in (0.0, 1000.0):
            ref = cli.json("modes", "--spin", repr(spin), "--modes", "4", "--points", "7", *args)
            got = model.modes(spin, modes=4, points=7)
            assert_close(json.loads(got.to_json()), ref, 1e-10, 1e-10)
            np.testing.assert_allclose(
                got.bending_m, [m["bending"] for m in ref["modes"]], rtol=0, atol=1e-10
            )
            np.testing.assert_allclose(got.frequency_hz, [m["frequency_hz"] for m in ref["modes"]], rtol=RTOL_ROOTS)


def test_fe_campbell(cli):
    # FE roots are bracketed by exact counts on eigenvalues from a dense symmetric
    # eigen-solve, whose last bits differ between builds: 1e-12 relative.
    for mesh in (["--elements", "40"], ["--bodies", "15"]):
        ref = cli.json("fe", "campbell", *mesh, "--spin", "10:3000:4", "--modes", "6")
        kw = {mesh[0][2:]: int(mesh[1])}
        got = gyrobeam.Model.thesis().fe(**kw).campbell(gyrobeam.spin_spec("10:3000:4"), modes=6)
        assert [e.kind for e in got.events] == [e["kind"] for e in ref["events"]]
        assert got.discretisation == {"elements": {"consistent": kw}, "bodies": {"lumped": kw}}[mesh[0][2:]]
        assert_close(json.loads(got.to_json()), ref, 1e-12)


def test_validate(cli):
    ref = cli.json("validate", "--elements", "40", "--spin", "10:3000:3", "--modes", "4", "--tol", "1e-3")
    got = gyrobeam.Model.thesis().validate(
        elements=40, spins=gyrobeam.spin_spec("10:3000:3"), modes=4, tol=1e-3
    )
    # rel_error is a difference of two nearly equal frequencies: compare it absolutely,
    # to 1e-12 (the FE frequencies' build-to-build agreement).
    assert_close(json.loads(got.to_json()), ref, 1e-12, 1e-12)
    assert got.passed == ref["pass"]
    np.testing.assert_array_equal(got.mode, [r["mode"] for r in ref["rows"]])


def test_model_file_round_trip(cli, custom_file):
    p = cli.run("model", "--config", str(custom_file))
    assert p.returncode == 0
    assert gyrobeam.Model.from_json(custom_file).to_json() + "\n" == p.stdout
    p = cli.run("model", "--default")
    assert gyrobeam.Model.thesis().to_json() + "\n" == p.stdout
