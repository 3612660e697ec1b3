"""`Structure.matrices()` (SciPy sparse, as `gyrobeam matrices` writes them) and
`statespace(...)` (as `gyrobeam statespace` prints it), with python-control optional."""

from __future__ import annotations

import csv
import json
import sys

import numpy as np
import pytest

import gyrobeam

LFRAME = gyrobeam.Structure.example("l-frame")
CANTILEVER = gyrobeam.Structure.example("cantilever-rotor")


def _total_mass_kg(d: dict) -> float:
    """Beams m L, rigid bodies, rotors and CMGs, from the model file (positions in m)."""
    pos = {n["name"]: np.array(n["position_m"]) for n in d["nodes"]}
    m = sum(b["mass_per_length_kg_m"] * np.linalg.norm(pos[b["to"]] - pos[b["from"]]) for b in d["beams"])
    for key in ("rigid_bodies", "rotors", "cmgs"):
        m += sum(x["mass_kg"] for x in d.get(key, []))
    return float(m)


def test_matrices_equal_the_command_line_export(cli, tmp_path):
    scipy_io = pytest.importorskip("scipy.io")
    path = tmp_path / "l-frame.json"
    path.write_text(LFRAME.to_json())
    out = tmp_path / "out"
    p = cli.run("matrices", "--config", str(path), "--out", str(out))
    assert p.returncode == 0, p.stderr
    mats = LFRAME.matrices()
    n = len(mats["dofs"]["node"])
    for key in ("M", "K"):
        a = mats[key]
        assert a.shape == (n, n) and a.dtype == np.float64 and a.format == "csr"
        # Matrix Market writes the shortest round-trip decimal: equal to the last bit.
        np.testing.assert_array_equal(a.toarray(), scipy_io.mmread(str(out / f"{key}.mtx")).toarray())
    assert sorted(mats["G"]) == sorted(LFRAME.rotors)
    for name, g in mats["G"].items():
        np.testing.assert_array_equal(g.toarray(), scipy_io.mmread(str(out / f"G_{name}.mtx")).toarray())
    assert mats["D"] is None and not (out / "D.mtx").exists()
    with open(out / "dofs.csv") as f:
        rows = list(csv.DictReader(f))
    assert [r["node"] for r in rows] == mats["dofs"]["node"]
    assert [r["dof"] for r in rows] == mats["dofs"]["dof"]
    pos = mats["dofs"]["position_m"]
    assert pos.shape == (n, 3) and pos.dtype == np.float64
    np.testing.assert_array_equal(pos, [[float(r["x_m"]), float(r["y_m"]), float(r["z_m"])] for r in rows])


def test_matrices_are_physical():
    pytest.importorskip("scipy.sparse")
    mats = LFRAME.matrices()
    m, k = mats["M"].toarray(), mats["K"].toarray()
    dof, pos = mats["dofs"]["dof"], mats["dofs"]["position_m"]
    np.testing.assert_array_equal(m, m.T)
    np.testing.assert_array_equal(k, k.T)
    for g in mats["G"].values():
        np.testing.assert_array_equal(g.toarray(), -g.toarray().T)
    # Rigid motions from geometry: translation t_x and rotation about z (u = e_z x r,
    # r_z = 1) strain nothing, and t_x^T M t_x is the total mass from the model file.
    tx = np.array([1.0 if d == "ux" else 0.0 for d in dof])
    rz = np.zeros(len(dof))
    for i, d in enumerate(dof):
        if d == "ux":
            rz[i] = -pos[i, 1]
        elif d == "uy":
            rz[i] = pos[i, 0]
        elif d == "rz":
            rz[i] = 1.0
    scale = np.abs(k).max()
    assert np.abs(k @ tx).max() <= 1e-12 * scale
    assert np.abs(k @ rz).max() <= 1e-10 * scale * np.abs(pos).max()
    assert tx @ m @ tx == pytest.approx(_total_mass_kg(LFRAME.to_dict()), rel=1e-12)


def test_matrices_without_scipy_say_how_to_get_it(monkeypatch):
    # A missing SciPy: the import fails (None in sys.modules makes `import` raise).
    monkeypatch.setitem(sys.modules, "scipy.sparse", None)
    monkeypatch.setitem(sys.modules, "scipy", None)
    with pytest.raises(ImportError, match=r"needs SciPy.*pip install scipy"):
        LFRAME.matrices()


STATESPACE = ["--spin", "25", "--elements", "6", "--inputs", "wheel.motor_torque,wheel.radial_force",
              "--outputs", "tip.ry,tip.rz,root.ux", "--modes", "8", "--damping", "0.01"]


def test_beam_statespace_equals_the_command_line(cli):
    expected = cli.json("statespace", *STATESPACE)
    ss = gyrobeam.Model.thesis().statespace(
        25.0, ["wheel.motor_torque", "wheel.radial_force"], ["tip.ry", "tip.rz", "root.ux"],
        elements=6, modes=8, damping=0.01,
    )
    assert json.loads(ss.to_json()) == expected
    n, m, p = len(expected["states"]), len(expected["inputs"]), len(expected["outputs"])
    for name, shape in (("A", (n, n)), ("B", (n, m)), ("C", (p, n)), ("D", (p, m))):
        a = getattr(ss, name)
        assert a.shape == shape and a.dtype == np.float64
        np.testing.assert_array_equal(a, np.array(expected[name.lower()]).reshape(shape))
    assert ss.states == expected["states"] and ss.inputs == expected["inputs"]
    assert ss.outputs == expected["outputs"]
    np.testing.assert_array_equal(ss.spins_rad_s, [25.0])
    ranking = ss.mode_ranking()
    assert ranking["controllability"].shape == (8, m)
    np.testing.assert_array_equal(ranking["frequency_hz"], [r["frequency_hz"] for r in expected["modes"]])
    np.testing.assert_array_equal(ss.mode_frequency_hz, ranking["frequency_hz"])


@pytest.mark.parametrize("damping", [None, 0.01])
def test_structure_statespace_equals_the_command_line(cli, tmp_path, damping):
    """The same sparse reduction (60 modes by default, here 20) and damping rule as
    `gyrobeam statespace --config`: the file's damping unless an argument replaces it."""
    path = tmp_path / "l-frame.json"
    path.write_text(LFRAME.to_json())
    args = ["statespace", "--config", str(path), "--rotor", "wheel_tip", "--spin", "400",
            "--modes", "20", "--inputs", "wheel_tip.radial_torque", "--outputs", "tip.rz,tip.ux"]
    if damping is not None:
        args += ["--damping", str(damping)]
    expected = cli.json(*args)
    ss = LFRAME.statespace(400.0, ["wheel_tip.radial_torque"], ["tip.rz", "tip.ux"], modes=20,
                           damping=damping, rotor="wheel_tip")
    assert json.loads(ss.to_json()) == expected
    assert ss.states[:2] == ["rigid.x_cm", "rigid.y_cm"]


def test_statespace_errors_equal_the_command_line(cli):
    model = gyrobeam.Model.thesis()
    base = ["statespace", "--spin", "25", "--elements", "6"]
    line = cli.error(*base, "--inputs", "nope", "--outputs", "tip.ry")
    with pytest.raises(ValueError) as e:
        model.statespace(25.0, ["nope"], ["tip.ry"], elements=6)
    assert line == f"gyrobeam: --{e.value}"
    line = cli.error(*base, "--inputs", "wheel.motor_torque", "--outputs", "tip.uz")
    with pytest.raises(ValueError) as e:
        model.statespace(25.0, ["wheel.motor_torque"], ["tip.uz"], elements=6)
    assert line == f"gyrobeam: --{e.value}"
    line = cli.error(*base, "--inputs", "wheel.motor_torque", "--outputs", "tip.ry", "--damping", "1.5")
    with pytest.raises(ValueError) as e:
        model.statespace(25.0, ["wheel.motor_torque"], ["tip.ry"], elements=6, damping=1.5)
    assert line == f"gyrobeam: --{e.value}"
    with pytest.raises(ValueError, match=r"^rotor: unknown rotor"):
        CANTILEVER.statespace(10.0, ["tip.fx"], ["tip.ux"], rotor="nope")


def test_structure_statespace_poles_are_the_campbell_frequencies():
    # Undamped, all wheels at 120 rad/s: the poles of A are +-i omega with omega the
    # structure's gyroscopic frequencies. Two independent reductions: the response
    # crate's dense modal model of every elastic mode, the structure crate's reduced
    # model (frozen modes + attachment vectors); they agree to 1e-6 here (the reduced
    # model's truncation error), the defective rigid poles at 0 are left out.
    ss = CANTILEVER.statespace(120.0, ["tip.fx", "overhung.motor_torque"], ["tip.ux", "mid.ry"])
    assert ss.B.shape == (len(ss.states), 2) and ss.C.shape == (2, len(ss.states))
    assert ss.inputs == ["tip.fx", "overhung.motor_torque"]
    np.testing.assert_array_equal(ss.spins_rad_s, [120.0, 120.0])
    poles = np.linalg.eigvals(ss.A)
    w = np.sort(poles.imag[poles.imag > 1e-3]) / (2 * np.pi)
    c = CANTILEVER.campbell([120.0], modes=6, method="fe").frequency_hz[0]
    np.testing.assert_allclose(w[:6], c, rtol=1e-6)
    assert np.abs(poles.real).max() <= 1e-9 * np.abs(poles).max()


def test_dof_table_names_are_statespace_outputs():
    # Points inside a member are `<member>#<k>` (k along that member) in the dof table and
    # in the outputs (the Rust test every_dof_table_name_is_a_response_output_of_that_
    # coordinate checks that each selects its own coordinate).
    pytest.importorskip("scipy.sparse")
    dofs = LFRAME.matrices()["dofs"]
    names = [f"{n}.{d}" for n, d in zip(dofs["node"], dofs["dof"]) if "#" in n]
    assert "arm2#1.uy" in names and "arm1#19.rz" in names
    ss = LFRAME.statespace(0.0, ["tip.fx"], names[:3] + ["arm2#1.uy"], modes=6)
    assert ss.outputs == names[:3] + ["arm2#1.uy"]
    assert ss.C.shape == (4, len(ss.states)) and np.abs(ss.C).max() > 0.0
    with pytest.raises(ValueError, match="arm2#99"):
        LFRAME.statespace(0.0, ["tip.fx"], ["arm2#99.uy"], modes=6)


def test_to_control_carries_matrices_and_names():
    control = pytest.importorskip("control")
    ss = gyrobeam.Model.thesis().statespace(10.0, ["wheel.motor_torque"], ["tip.ry"], elements=4, modes=3)
    sys_ = ss.to_control()
    assert isinstance(sys_, control.StateSpace)
    np.testing.assert_array_equal(sys_.A, ss.A)
    np.testing.assert_array_equal(sys_.D, ss.D)
    assert sys_.input_labels == ["wheel_motor_torque"]
    assert sys_.output_labels == ["tip_ry"]
    assert sys_.state_labels == [s.replace(".", "_") for s in ss.states]


def test_to_control_without_control_says_how_to_get_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "control", None)
    ss = gyrobeam.Model.thesis().statespace(10.0, ["wheel.motor_torque"], ["tip.ry"], elements=4, modes=3)
    with pytest.raises(ImportError, match=r"needs python-control.*pip install control"):
        ss.to_control()
