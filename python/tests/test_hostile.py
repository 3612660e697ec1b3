"""Hostile models and arguments through the Python API (issue 21): each is answered with
finite arrays or refused with an ordinary exception (ValueError, OSError) carrying one
line, never `PanicException` (a BaseException that `except Exception` does not catch) and
never the death of the interpreter."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pytest

import gyrobeam


ORDINARY = (ValueError, OSError, OverflowError)


def _refused(call: Callable[[], Any]) -> BaseException:
    """The exception `call` raises: ValueError or OSError with a one-line message
    (OverflowError where Python itself cannot convert an argument, an int above 2^63)."""
    try:
        call()
    except BaseException as e:  # noqa: BLE001 - PanicException must be seen, not skipped
        assert type(e).__name__ != "PanicException", repr(e)
        assert isinstance(e, ORDINARY), repr(e)
        assert str(e) and "\n" not in str(e), repr(e)
        return e
    raise AssertionError("accepted")


def _finite(x: Any) -> None:
    """Every number reachable from a result's arrays is finite."""
    for name in dir(x):
        if name.startswith("_"):
            continue
        try:
            v = getattr(x, name)
        except BaseException as e:  # noqa: BLE001
            assert type(e).__name__ != "PanicException", f"{name}: {e!r}"
            continue
        if isinstance(v, np.ndarray) and v.dtype.kind in "fc":
            assert np.all(np.isfinite(v)), f"{name}: {v}"


def _answered_or_refused(call: Callable[[], Any]) -> str:
    try:
        result = call()
    except BaseException as e:  # noqa: BLE001
        assert type(e).__name__ != "PanicException", repr(e)
        assert isinstance(e, (ValueError, OSError)), repr(e)
        assert str(e) and "\n" not in str(e), repr(e)
        return "refused"
    _finite(result)
    return "answered"


def _l_frame() -> dict:
    return json.loads(gyrobeam.Structure.example("l-frame").to_json())


def _structure(d: dict) -> gyrobeam.Structure:
    return gyrobeam.Structure.from_json_str(json.dumps(d))


ALL = ["ux", "uy", "uz", "rx", "ry", "rz"]


def _all_supported() -> dict:
    d = {
        "nodes": [
            {"name": "a", "position_m": [0.0, 0.0, 0.0]},
            {"name": "b", "position_m": [1.0, 0.0, 0.0]},
        ],
        "beams": [dict(_l_frame()["beams"][0], **{"from": "a", "to": "b", "elements": 1})],
        "rotors": [
            {"name": "w", "node": "b", "axis": [1.0, 0.0, 0.0], "mass_kg": 1.0,
             "spin_inertia_kg_m2": 0.1, "transverse_inertia_kg_m2": 0.06, "spin_rad_s": 10.0}
        ],
        "supports": [{"node": "a", "dofs": ALL}, {"node": "b", "dofs": ALL}],
    }
    return d


def _lone_body() -> dict:
    return {
        "nodes": [{"name": "hub", "position_m": [0.0, 0.0, 0.0]}],
        "rigid_bodies": [
            {"name": "body", "node": "hub", "mass_kg": 10.0,
             "inertia_kg_m2": [[2.0, 0.0, 0.0], [0.0, 3.0, 0.0], [0.0, 0.0, 4.0]]}
        ],
        "rotors": [
            {"name": "w", "node": "hub", "axis": [0.0, 0.0, 1.0], "mass_kg": 1.0,
             "spin_inertia_kg_m2": 0.1, "transverse_inertia_kg_m2": 0.06, "spin_rad_s": 50.0}
        ],
    }


CALLS = {
    "campbell exact": lambda s: s.campbell([0.0, 100.0], modes=3, method="exact"),
    "campbell fe": lambda s: s.campbell([0.0, 100.0], modes=3, method="fe"),
    "modes": lambda s: s.modes(10.0, modes=2),
    "statespace": lambda s: s.statespace(10.0, ["w.radial_torque"], [f"{s.nodes[-1]}.rx"]),
}


@pytest.mark.parametrize("call", sorted(CALLS))
@pytest.mark.parametrize("case", ["all supported", "lone rigid body"])
def test_degenerate_structures(case, call):
    # Every freedom supported: nothing moves, refused by the finite-element and response
    # paths naming the supports (the exact method, the default of `modes`, may answer an
    # empty spectrum); a lone free rigid body: its rigid motions.
    s = _structure(_all_supported() if case == "all supported" else _lone_body())
    verdict = _answered_or_refused(lambda: CALLS[call](s))
    if case == "all supported" and call in ("campbell fe", "statespace"):
        assert verdict == "refused"


def _imported(tmp_path: Path, size_line: str) -> Path:
    head = "%%MatrixMarket matrix coordinate real symmetric\n"
    (tmp_path / "K.mtx").write_text(head + size_line + "\n1 1 1.0\n")
    (tmp_path / "M.mtx").write_text(head + "1 1 1\n1 1 1.0\n")
    (tmp_path / "dofs.csv").write_text("node,dof,x_m,y_m,z_m\nn,ux,0,0,0\n")
    p = tmp_path / "model.json"
    p.write_text(json.dumps({"imported": {"mass_matrix": "M.mtx", "stiffness_matrix": "K.mtx",
                                          "dofs": "dofs.csv"}}))
    return p


def _in_subprocess(code: str) -> subprocess.CompletedProcess:
    """`code` in a fresh interpreter: a crash there cannot take this one down."""
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)


@pytest.mark.parametrize("size_line", ["246 246 1000000000", "32001 32001 1", "1 1 -5",
                                       "18446744073709551616 1 1"])
def test_lying_matrix_market_headers_leave_the_interpreter_alive(tmp_path, size_line):
    p = _imported(tmp_path, size_line)
    e = _refused(lambda: gyrobeam.Structure.from_json(p))
    assert "K.mtx" in str(e), e
    r = _in_subprocess(
        "import gyrobeam\n"
        "try:\n"
        f"    gyrobeam.Structure.from_json({str(p)!r})\n"
        "except (ValueError, OSError) as e:\n"
        "    print(type(e).__name__)\n")
    assert r.returncode == 0 and r.stdout.strip() in ("ValueError", "OSError"), r


def test_endless_input_file_is_refused():
    r = _in_subprocess(
        "import gyrobeam\n"
        "for f in (gyrobeam.Structure.from_json, gyrobeam.Model.from_json):\n"
        "    try:\n"
        "        f('/dev/zero')\n"
        "    except (ValueError, OSError) as e:\n"
        "        print(type(e).__name__)\n")
    assert r.returncode == 0 and r.stdout.split() == ["OSError", "OSError"], r


def test_duplicate_keys_are_refused_by_path():
    text = json.dumps(_l_frame())
    twice = text.replace('"mass_kg": 4.0', '"mass_kg": 4.0, "mass_kg": 40.0', 1)
    assert twice != text
    e = _refused(lambda: gyrobeam.Structure.from_json_str(twice))
    assert "mass_kg" in str(e) and "twice" in str(e), e
    beam = json.dumps(gyrobeam.Model.thesis().to_dict()).replace(
        '"length_m": 10.0', '"length_m": 10.0, "length_m": 5.0')
    e = _refused(lambda: gyrobeam.Model.from_json_str(beam))
    assert "beam.length_m" in str(e), e


def test_non_finite_results_raise():
    # A 1e308 kg rotor (the command line's JSON once wrote null for its results) and a
    # Rayleigh term of 1e308: an answer is finite, else a ValueError.
    d = _l_frame()
    d["rotors"][0]["mass_kg"] = 1e308
    verdicts = []
    try:
        s = _structure(d)
    except ValueError:
        verdicts.append("refused when read")
    else:
        verdicts.append(_answered_or_refused(lambda: s.modes(100.0, modes=3)))
        verdicts.append(_answered_or_refused(lambda: s.campbell([0.0, 10.0], modes=3)))
    l = gyrobeam.Structure.example("l-frame")
    verdicts.append(_answered_or_refused(lambda: l.statespace(
        100.0, ["wheel_tip.radial_torque"], ["tip.rx"], rayleigh_alpha=1e308)))
    beam = gyrobeam.Model.thesis()
    verdicts.append(_answered_or_refused(lambda: beam.statespace(
        100.0, ["wheel.radial_torque"], ["tip.ry"], rayleigh_beta=1e308)))
    print(verdicts)


def test_beam_statespace_takes_the_command_line_spin_limit(cli):
    # 1e4 x min(L sqrt(EI m), sqrt(GJ I_P)) / I_S = 1e4 x 250 / 0.2909 = 8.594e6 rad/s.
    beam = gyrobeam.Model.thesis()
    for spin in (1e300, -1e7, 8.7e6):
        e = _refused(lambda: beam.statespace(spin, ["wheel.radial_torque"], ["tip.ry"]))
        line = cli.error("statespace", "--spin", repr(spin), "--inputs", "wheel.radial_torque",
                         "--outputs", "tip.ry")
        assert line == f"gyrobeam: --{e}", (line, e)
    ss = beam.statespace(8.5e6, ["wheel.radial_torque"], ["tip.ry"], elements=4)
    assert np.all(np.isfinite(ss.A))


def test_imported_matrices_with_model_file_beams(tmp_path, cli):
    # The l-frame's structure-only export with a boom added in the model file.
    out = tmp_path / "split"
    src = tmp_path / "l.json"
    src.write_text(gyrobeam.Structure.example("l-frame").to_json())
    cli.run("matrices", "--config", str(src), "--out", str(out), "--structure-only")
    m = json.loads((out / "model.json").read_text())
    m["nodes"] = [{"name": "ext", "position_m": [5.0, 6.0, 0.0]}]
    m["beams"] = [dict(_l_frame()["beams"][1], **{"name": "boom", "from": "tip", "to": "ext"})]
    m["lines_of_sight"] = [{"name": "los", "terms": [{"node": "tip", "dof": "rz",
                                                       "weight": 1.0}]}]
    p = out / "ext.json"
    p.write_text(json.dumps(m))
    s = gyrobeam.Structure.from_json(p)
    c = s.campbell([0.0, 300.0], modes=4)
    assert np.all(np.isfinite(c.frequency_hz))
    ss = s.statespace(300.0, ["wheel_tip.radial_torque"], ["los", "ext.uz"])
    assert np.all(np.isfinite(ss.C))


@pytest.mark.parametrize("scale", [1e200, 1e-200])
def test_axes_of_any_magnitude(scale):
    d = _l_frame()
    d["rotors"][1]["axis"] = [scale, 0.0, 0.0]
    base = _l_frame()
    a = _structure(d).campbell([300.0], modes=4).frequency_hz
    b = _structure(base).campbell([300.0], modes=4).frequency_hz
    assert np.array_equal(a, b)


def test_far_positions_name_the_coordinate():
    d = _l_frame()
    for n in d["nodes"]:
        n["position_m"] = [x + 1e15 for x in n["position_m"]]
    e = _refused(lambda: _structure(d))
    assert str(e).startswith("nodes[1].position_m[0]: ") and "rounding" in str(e), e


L_FRAME = gyrobeam.Structure.example("l-frame")
THESIS = gyrobeam.Model.thesis()

HOSTILE_ARGUMENTS = {
    "modes 0": lambda: L_FRAME.campbell([0.0], modes=0),
    "modes 1e20": lambda: L_FRAME.campbell([0.0], modes=10**20),
    "modes -1": lambda: L_FRAME.modes(0.0, modes=-1),
    "keep 0": lambda: L_FRAME.campbell([0.0], modes=3, keep=0),
    "spin nan": lambda: L_FRAME.campbell([math.nan], modes=3),
    "spin inf": lambda: L_FRAME.modes(math.inf, modes=3),
    "spin 1e300": lambda: L_FRAME.campbell([1e300], modes=3),
    "rotor unknown": lambda: L_FRAME.campbell([0.0], modes=3, rotor="nowhere"),
    "method unknown": lambda: L_FRAME.campbell([0.0], modes=3, method="bogus"),
    "points 1e9": lambda: L_FRAME.modes(0.0, modes=3, method="exact", points=10**9),
    "input unknown": lambda: L_FRAME.statespace(100.0, ["nowhere.fx"], ["tip.ux"]),
    "output unknown": lambda: L_FRAME.statespace(100.0, ["tip.fx"], ["tip"]),
    "damping 1": lambda: L_FRAME.statespace(100.0, ["tip.fx"], ["tip.ux"], damping=1.0),
    "damping nan": lambda: THESIS.statespace(100.0, ["tip.fx"], ["tip.ux"], damping=math.nan),
    "elements 1e9": lambda: THESIS.statespace(100.0, ["tip.fx"], ["tip.ux"], elements=10**9),
    "beam spin 1e300": lambda: THESIS.statespace(1e300, ["tip.fx"], ["tip.ux"]),
    "beam modes 1e9": lambda: THESIS.modes(0.0, modes=10**9),
    "beam points 0": lambda: THESIS.modes(0.0, modes=3, points=0),
}


@pytest.mark.parametrize("case", sorted(HOSTILE_ARGUMENTS))
def test_hostile_arguments_raise_ordinary_exceptions(case):
    _refused(HOSTILE_ARGUMENTS[case])
