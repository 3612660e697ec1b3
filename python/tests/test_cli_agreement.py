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


def _structure_file(tmp_path: Path, name: str) -> Path:
    p = tmp_path / f"{name}.json"
    p.write_text(gyrobeam.Structure.example(name).to_json())
    return p


#: Exact roots are polished to ROOT_RTOL = 1e-15 relative above zeroin's 4 eps floor
#: (crates/exact/src/spectrum.rs); a last-bit change of D(omega) between the debug and
#: release builds moves them by a few of those: 1e-13.
RTOL_EXACT_ROOTS = 1e-13


def test_structure_campbell_default_is_the_command_lines_exact_method(cli, tmp_path):
    # The command line's default for a model of uniform members is the exact method;
    # Python's default (method=None) is the same choice, and method="exact" the same run.
    path = _structure_file(tmp_path, "l-frame")
    s = gyrobeam.Structure.from_json(path)
    ref = cli.json("campbell", "--config", str(path), "--spin", "0:600:7", "--modes", "6")
    assert ref["method"] == "exact"
    for method in (None, "exact"):
        got = s.campbell(gyrobeam.spin_spec("0:600:7"), modes=6, method=method)
        assert got.method == "exact" and got.frozen_modes == 0
        assert_close(json.loads(got.to_json()), ref, RTOL_EXACT_ROOTS)
        np.testing.assert_allclose(got.frequency_hz, ref["frequency_hz"], rtol=RTOL_EXACT_ROOTS, atol=0)
        assert got.whirl_names().tolist() == ref["whirl"]
    # With keep= the default is finite elements, as with --keep.
    ref = cli.json("campbell", "--config", str(path), "--spin", "0:600:3", "--modes", "4", "--keep", "30")
    got = s.campbell(gyrobeam.spin_spec("0:600:3"), modes=4, keep=30)
    assert ref["method"] == got.method == "fe"
    assert json.loads(got.to_json()) == ref


def test_structure_modes_by_the_exact_method(cli, tmp_path):
    # Shapes are null vectors of D(omega) at a root: a last-bit change of the root moves
    # them by about (condition of the null vector) x eps; atol 1e-9 of the unit-mass
    # shapes (largest entries of order 1e-1) covers that, as for the beam's shapes.
    path = _structure_file(tmp_path, "cantilever-rotor")
    s = gyrobeam.Structure.from_json(path)
    ref = cli.json("modes", "--config", str(path), "--spin", "150", "--modes", "4", "--points", "5")
    assert ref["method"] == "exact"
    got = s.modes(150.0, modes=4, points=5)
    assert got.method == "exact"
    assert_close(json.loads(got.to_json()), ref, 1e-9, 1e-9)
    np.testing.assert_allclose(got.frequency_hz, [m["frequency_hz"] for m in ref["modes"]], rtol=RTOL_EXACT_ROOTS)
    # The member interiors are the JSON's, as arrays.
    for k, mode in enumerate(ref["member_points"]):
        for name, shape in mode.items():
            pts = got.member_points[name]
            np.testing.assert_array_equal(pts["s"], shape["s"])
            assert pts["displacement_m"].shape == (4, len(shape["s"]), 3)
            np.testing.assert_allclose(
                pts["displacement_m"][k], [[complex(*z) for z in row] for row in shape["displacement_m"]],
                rtol=0, atol=1e-9,
            )
    assert s.modes(150.0, modes=4, method="fe").member_points == {}


def test_structure_method_errors_are_the_command_lines(cli, tmp_path):
    path = _structure_file(tmp_path, "cantilever-rotor")
    s = gyrobeam.Structure.from_json(path)
    line = cli.error("campbell", "--config", str(path), "--method", "exact", "--keep", "40", "--spin", "10", "--modes", "3")
    with pytest.raises(ValueError) as e:
        s.campbell(10.0, modes=3, keep=40, method="exact")
    # Two parameters in one message: each rendered by its front end.
    assert line == "gyrobeam: --keep: only for --method fe (the exact method has no frozen modes)"
    assert str(e.value) == "keep: only for method fe (the exact method has no frozen modes)"
    line = cli.error("modes", "--config", str(path), "--spin", "10", "--modes", "2000", "--points", "1000")
    with pytest.raises(ValueError) as e:
        s.modes(10.0, modes=2000, points=1000)
    assert line == ("gyrobeam: --modes 2000 x --points 1000 x 2 beams = 4000000 shape samples "
                    "exceeds the limit of 1000000")
    assert str(e.value) == ("modes 2000 x points 1000 x 2 beams = 4000000 shape samples exceeds "
                            "the limit of 1000000")
    with pytest.raises(ValueError, match=r'^method: unknown method "x" \(one of: exact, fe\)$'):
        s.campbell(10.0, modes=2, method="x")
    # An imported-matrix model (the structure alone as `gyrobeam matrices --structure-only`
    # writes it, and the model.json that attaches the rest): the exact method refuses it
    # with one line naming the field; the default is finite elements.
    out = tmp_path / "export"
    assert cli.run("matrices", "--config", str(path), "--out", str(out), "--structure-only").returncode == 0
    imported = out / "model.json"
    line = cli.error("campbell", "--config", str(imported), "--method", "exact", "--spin", "10", "--modes", "3")
    s = gyrobeam.Structure.from_json(imported)
    with pytest.raises(ValueError) as e:
        s.campbell(10.0, modes=3, method="exact")
    assert line == f"gyrobeam: --{e.value}"
    assert str(e.value).startswith("method exact: imported")
    ref = cli.json("campbell", "--config", str(imported), "--spin", "0:300:2", "--modes", "3")
    got = s.campbell([0.0, 300.0], modes=3)
    assert ref["method"] == got.method == "fe"
    assert json.loads(got.to_json()) == ref
