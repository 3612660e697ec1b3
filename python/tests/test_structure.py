"""Structure model files from Python: the same library calls as `gyrobeam campbell|modes
--config FILE --method fe`, so the JSON agrees with the command line's exactly; the arrays
carry it. (The exact method, the default, is compared in test_cli_agreement.py.)"""

from __future__ import annotations

import json
import pickle
from pathlib import Path

import numpy as np
import pytest

import gyrobeam

# The smallest examples keep the debug-built command line fast: the clamped cantilever
# (144 coordinates, two wheels) and the L-frame (free-free, offset bus, two wheels, a CMG).
CANTILEVER = gyrobeam.Structure.example("cantilever-rotor")
LFRAME = gyrobeam.Structure.example("l-frame")
CODES = {"forward": 1, "backward": -1, "none": 0}


def _file(tmp_path: Path, s: gyrobeam.Structure, name: str = "structure.json") -> Path:
    p = tmp_path / name
    p.write_text(s.to_json())
    return p


def test_examples_and_files_read_alike(cli, tmp_path):
    assert gyrobeam.Structure.example_names() == ["thesis-beam", "l-frame", "tripod", "cantilever-rotor"]
    for name in gyrobeam.Structure.example_names():
        text = cli.run("model", "--example", name).stdout
        s = gyrobeam.Structure.from_json_str(text)
        assert s == gyrobeam.Structure.example(name)
        p = tmp_path / f"{name}.json"
        p.write_text(text)
        assert gyrobeam.Structure.from_json(p) == s
        assert pickle.loads(pickle.dumps(s)) == s
    assert LFRAME.nodes == ["bus", "elbow", "tip"]
    assert LFRAME.rotors == ["wheel_elbow", "wheel_tip", "cmg_bus"]
    assert LFRAME.file_spins_rad_s == [300.0, 400.0, 600.0]
    assert LFRAME.free_free and not CANTILEVER.free_free


def test_campbell_equals_the_command_line(cli, tmp_path):
    path = _file(tmp_path, LFRAME)
    expected = cli.json("campbell", "--config", str(path), "--method", "fe", "--spin", "0:200:3", "--modes", "6")
    r = LFRAME.campbell(gyrobeam.spin_spec("0:200:3"), modes=6, method="fe")
    assert json.loads(r.to_json()) == expected
    # The arrays are the JSON's numbers, not a recomputation.
    assert r.spin_rad_s.dtype == np.float64 and r.spin_rad_s.shape == (3,)
    assert r.frequency_hz.dtype == np.float64 and r.frequency_hz.shape == (3, 6)
    np.testing.assert_array_equal(r.frequency_hz, np.array(expected["frequency_hz"]))
    assert r.whirl.dtype == np.int8 and r.whirl.shape == (3, 6)
    np.testing.assert_array_equal(r.whirl, [[CODES[w] for w in row] for row in expected["whirl"]])
    assert sorted(r.whirl_by_rotor) == sorted(expected["whirl_by_rotor"])
    for name, rows in expected["whirl_by_rotor"].items():
        w = r.whirl_by_rotor[name]
        assert w.dtype == np.int8 and w.shape == (3, 6)
        np.testing.assert_array_equal(w, [[CODES[x] for x in row] for row in rows])
    assert r.branch.dtype == np.int64
    np.testing.assert_array_equal(r.branch, expected["branch"])
    assert r.driven == expected["driven"] == LFRAME.rotors
    assert r.frozen_modes == expected["frozen_modes"] and r.method == "fe"
    assert r.whirl_names().tolist() == expected["whirl"]
    assert len(r) == 3 and r.structure == LFRAME


def test_driven_rotor_and_keep_equal_the_command_line(cli, tmp_path):
    path = _file(tmp_path, LFRAME)
    expected = cli.json(
        "campbell", "--config", str(path), "--method", "fe", "--spin", "0:300:2", "--modes", "4",
        "--rotor", "wheel_tip", "--keep", "40",
    )
    r = LFRAME.campbell([0.0, 300.0], modes=4, rotor="wheel_tip", keep=40)
    assert json.loads(r.to_json()) == expected
    # keep=40 frozen modes plus the attachment vectors at the rotor nodes.
    assert r.driven == ["wheel_tip"] and r.frozen_modes == expected["frozen_modes"] > 40
    # A list of names is the comma-separated flag.
    r2 = LFRAME.campbell([0.0, 300.0], modes=4, rotor=["wheel_tip"], keep=40)
    np.testing.assert_array_equal(r2.frequency_hz, r.frequency_hz)


def test_modes_equal_the_command_line(cli, tmp_path):
    path = _file(tmp_path, CANTILEVER)
    expected = cli.json("modes", "--config", str(path), "--method", "fe", "--spin", "150", "--modes", "4")
    m = CANTILEVER.modes(150.0, modes=4, method="fe")
    assert json.loads(m.to_json()) == expected
    assert m.nodes == [n["name"] for n in CANTILEVER.to_dict()["nodes"]]
    assert m.displacement_m.dtype == np.complex128
    assert m.displacement_m.shape == m.rotation_rad.shape == (4, len(m.nodes), 3)
    for k, mode in enumerate(expected["modes"]):
        assert m.frequency_hz[k] == mode["frequency_hz"]
        assert m.index[k] == mode["index"]
        assert m.whirl[k] == CODES[mode["whirl"]]
        for i, node in enumerate(mode["nodes"]):
            assert node["node"] == m.nodes[i]
            np.testing.assert_array_equal(m.displacement_m[k, i], [complex(*z) for z in node["displacement_m"]])
            np.testing.assert_array_equal(m.rotation_rad[k, i], [complex(*z) for z in node["rotation_rad"]])
        for name, e in mode["ellipses"].items():
            assert m.ellipse_major_rad[name][k] == e["semi_major_rad"]
            assert m.ellipse_minor_rad[name][k] == e["semi_minor_rad"]
            assert m.whirl_by_rotor[name][k] == CODES[mode["whirl_by_rotor"][name]]
        shares = m.kinetic_energy_share
        for group in ("by_member", "by_rigid_body", "by_rotor"):
            for name, v in mode["kinetic_energy_share"][group].items():
                assert shares[group][name][k] == v
    assert m.spins_rad_s == expected["spins_rad_s"]
    assert m.whirl_names() == [x["whirl"] for x in expected["modes"]]


@pytest.mark.parametrize("method", ["fe", "exact"])
def test_modes_and_campbell_list_the_same_frequencies(method):
    # Two library entry points on one solver (for FE one reduced model): the same roots.
    c = LFRAME.campbell([250.0], modes=5, method=method)
    m = LFRAME.modes(250.0, modes=5, method=method)
    assert c.method == m.method == method
    np.testing.assert_allclose(m.frequency_hz, c.frequency_hz[0], rtol=1e-12, atol=0.0)
    # Energy shares of every mode sum to one (fractions of x^H M x).
    total = sum(v for g in m.kinetic_energy_share.values() for v in g.values())
    np.testing.assert_allclose(total, np.ones(5), rtol=1e-10)


@pytest.mark.parametrize("method", ["fe", "exact"])
def test_critical_speeds_meet_the_order_lines(method):
    r = LFRAME.campbell(np.linspace(0.0, 60.0, 13), modes=6, rotor="wheel_tip", method=method)
    cs = r.critical_speeds(orders=[1.0, 2.0])
    assert set(cs) == {"order", "mode", "spin_rad_s", "frequency_hz", "whirl"}
    assert cs["mode"].dtype == np.int64 and cs["whirl"].dtype == np.int8
    assert len(cs["spin_rad_s"]) > 0
    for h, k, spin, f in zip(cs["order"], cs["mode"], cs["spin_rad_s"], cs["frequency_hz"]):
        # The definition, checked by an independent call at the reported spin:
        # omega_k(spin) = h |spin| to the solver's tolerance.
        again = LFRAME.campbell([spin], modes=int(k), rotor="wheel_tip", method=method).frequency_hz[0, k - 1]
        assert again == pytest.approx(f, rel=1e-12)
        assert 2 * np.pi * f == pytest.approx(h * abs(spin), rel=1e-9)
        assert 0.0 < spin <= 60.0
    # Every sign change of omega_k - h spin on the grid gives one crossing.
    grid, w = r.spin_rad_s, 2 * np.pi * r.frequency_hz
    for h in (1.0, 2.0):
        g = w - h * np.abs(grid)[:, None]
        changes = int(np.sum(np.sign(g[1:]) * np.sign(g[:-1]) < 0))
        assert changes == int(np.sum(cs["order"] == h))
    with pytest.raises(ValueError, match=r"^orders must be finite and > 0, got -1$"):
        r.critical_speeds(orders=[-1.0])


def test_structure_errors_equal_the_command_line(cli, tmp_path):
    d = LFRAME.to_dict()
    d["beams"][1]["ei_y_n_m2"] = -1.0
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(d))
    line = cli.error("campbell", "--config", str(bad), "--spin", "10", "--modes", "3")
    with pytest.raises(ValueError) as e:
        gyrobeam.Structure.from_json(bad)
    assert line == f"gyrobeam: --config {e.value}"
    assert str(e.value).startswith(f"{bad}: beams[1].")
    with pytest.raises(ValueError) as e2:
        gyrobeam.Structure.from_json_str(json.dumps(d))
    assert str(e.value) == f"{bad}: {e2.value}"

    path = _file(tmp_path, CANTILEVER)
    line = cli.error("campbell", "--config", str(path), "--method", "fe", "--spin", "10", "--modes", "3", "--rotor", "nope")
    with pytest.raises(ValueError) as e:
        CANTILEVER.campbell(10.0, modes=3, rotor="nope")
    assert line == f"gyrobeam: --{e.value}"
    line = cli.error("modes", "--config", str(path), "--spin", "10", "--modes", "3", "--keep", "0")
    with pytest.raises(ValueError) as e:
        CANTILEVER.modes(10.0, modes=3, keep=0)
    assert str(e.value) == "keep: " + line.split("': ", 1)[1]
    line = cli.error("campbell", "--config", str(path), "--spin", "10", "--modes", "100001")
    with pytest.raises(ValueError) as e:
        CANTILEVER.campbell(10.0, modes=100001)
    assert str(e.value) == "modes: " + line.split("': ", 1)[1]
    with pytest.raises(FileNotFoundError):
        gyrobeam.Structure.from_json(tmp_path / "absent.json")
    with pytest.raises(ValueError, match="spin must be finite"):
        CANTILEVER.campbell([0.0, np.nan], modes=2)
    with pytest.raises(ValueError, match='^example: unknown example "x"'):
        gyrobeam.Structure.example("x")
    with pytest.raises(ValueError, match="beam model file"):
        gyrobeam.Structure.from_json_str(gyrobeam.Model.thesis().to_json())
    with pytest.raises(ValueError, match='^method: unknown method "FE"'):
        CANTILEVER.campbell(10.0, modes=2, method="FE")


def test_file_speeds_without_spins(cli, tmp_path):
    """``spins=None`` / ``spin=None``: every rotor and CMG at its file speed, as the command
    line without ``--spin``; that is also driving one part at its own file speed."""
    path = _file(tmp_path, LFRAME)
    expected = cli.json("campbell", "--config", str(path), "--method", "fe", "--modes", "6")
    r = LFRAME.campbell(modes=6, method="fe")
    assert json.loads(r.to_json()) == expected
    assert expected["driven"] == [] and expected["spin_rad_s"] == [300.0]
    one = LFRAME.campbell([300.0], modes=6, method="fe", rotor="wheel_elbow")
    np.testing.assert_array_equal(r.frequency_hz, one.frequency_hz)
    m = LFRAME.modes(modes=3, method="fe")
    m1 = LFRAME.modes(300.0, modes=3, method="fe", rotor="wheel_elbow")
    assert [x["frequency_hz"] for x in json.loads(m.to_json())["modes"]] == [
        x["frequency_hz"] for x in json.loads(m1.to_json())["modes"]
    ]
    with pytest.raises(ValueError, match="rotor"):
        LFRAME.campbell(modes=6, rotor="wheel_tip")


def test_an_unpickled_imported_model_reads_its_own_files(cli, tmp_path, monkeypatch):
    """A pickle carries the absolute folder of the imported matrices: unpickled in a folder
    holding a decoy export with the same file names, it still answers for its own files."""
    real, decoy = tmp_path / "real", tmp_path / "decoy"
    spec = json.loads(CANTILEVER.to_json())
    spec["beams"][0]["ei_y_n_m2"] *= 1.3
    stiff = json.dumps(spec)
    for folder, text in [(real, CANTILEVER.to_json()), (decoy, stiff)]:
        folder.mkdir()
        (folder / "in.json").write_text(text)
        cli.run("matrices", "--config", str(folder / "in.json"), "--out", str(folder), "--structure-only")
    s = gyrobeam.Structure.from_json(real / "model.json")
    blob = pickle.dumps(s)
    monkeypatch.chdir(decoy)
    again = pickle.loads(blob)
    mine = s.campbell([0.0, 100.0], modes=4).frequency_hz
    np.testing.assert_array_equal(again.campbell([0.0, 100.0], modes=4).frequency_hz, mine)
    theirs = gyrobeam.Structure.from_json_str((decoy / "model.json").read_text()).campbell([0.0, 100.0], modes=4)
    assert not np.array_equal(theirs.frequency_hz, mine)
