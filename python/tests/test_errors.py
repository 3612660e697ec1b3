"""Bad input raises ValueError (OSError for an unreadable file) with the command line's
one-line message: the message after `gyrobeam: --config PATH: ` for model files, and the
flag's message with the flag named as the Python argument for arguments."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import gyrobeam

THESIS = gyrobeam.Model.thesis()


def _file(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "model.json"
    p.write_text(text)
    return p


def _with(section: str, key: str, value) -> dict:
    d = THESIS.to_dict()
    d[section][key] = value
    return d


BAD_MODELS = {
    "negative": _with("beam", "gj_n_m2", -1.0),
    "zero length": _with("beam", "length_m", 0.0),
    "negative rotor": _with("rotor", "mass_kg", -5.0),
    "unknown field": _with("beam", "gj_nm2", 1.0),
    "string": _with("rotor", "spin_inertia_kg_m2", "x"),
    "bool": _with("beam", "ei_in_plane_n_m2", True),
    "missing": {"beam": {"length_m": 1.0}, "rotor": THESIS.rotor},
    "no rotor key": {"beam": THESIS.beam},
}


@pytest.mark.parametrize("case", sorted(BAD_MODELS))
def test_model_file_errors_equal_the_command_line(cli, tmp_path, case):
    path = _file(tmp_path, json.dumps(BAD_MODELS[case]))
    line = cli.error("campbell", "--spin", "10", "--modes", "3", "--config", str(path))
    with pytest.raises(ValueError) as e:
        gyrobeam.Model.from_json(path)
    assert line == f"gyrobeam: --config {e.value}"
    assert str(e.value).startswith(f"{path}: ")


@pytest.mark.parametrize("case", sorted(c for c in BAD_MODELS if c != "no rotor key"))
def test_dict_errors_equal_the_model_file_errors(cli, tmp_path, case):
    # Model(beam=..., rotor=...) names the field exactly as the model file's message does.
    path = _file(tmp_path, json.dumps(BAD_MODELS[case]))
    line = cli.error("campbell", "--spin", "10", "--modes", "3", "--config", str(path))
    with pytest.raises(ValueError) as e:
        gyrobeam.Model(**BAD_MODELS[case])
    assert line == f"gyrobeam: --config {path}: {e.value}"


def test_malformed_json_and_unknown_top_level_key(cli, tmp_path):
    for text in ('{"beam": {', '{"beam": {}, "rotor": {}, "hub": 1}', "[1, 2]"):
        path = _file(tmp_path, text)
        line = cli.error("modes", "--spin", "0", "--modes", "2", "--config", str(path))
        with pytest.raises(ValueError) as e:
            gyrobeam.Model.from_json(path)
        assert line == f"gyrobeam: --config {e.value}"
        with pytest.raises(ValueError) as e2:
            gyrobeam.Model.from_json_str(text)
        assert str(e.value) == f"{path}: {e2.value}"


def test_missing_file(cli, tmp_path):
    path = tmp_path / "absent.json"
    line = cli.error("campbell", "--spin", "10", "--modes", "3", "--config", str(path))
    with pytest.raises(FileNotFoundError) as e:
        gyrobeam.Model.from_json(path)
    assert line == f"gyrobeam: --config {e.value}"


def test_non_finite_values_name_the_field():
    # JSON has no NaN or infinity, so these have no model-file twin; the message is the
    # library's parameter check (PdeError::InvalidParameter), as for any other bad value.
    with pytest.raises(ValueError, match=r"^beam\.gj_n_m2 must be > 0, got NaN$"):
        gyrobeam.Model(**_with("beam", "gj_n_m2", math.nan))
    with pytest.raises(ValueError, match=r"^rotor\.mass_kg must be >= 0, got inf$"):
        gyrobeam.Model(**_with("rotor", "mass_kg", math.inf))
    with pytest.raises(ValueError, match=r"^beam\.length_m must be > 0, got -inf$"):
        gyrobeam.Model(**_with("beam", "length_m", -math.inf))


def _flag_message(line: str) -> str:
    """`gyrobeam: invalid value 'V' for '--flag <FLAG>': MESSAGE` -> MESSAGE."""
    assert line.startswith("gyrobeam: invalid value "), line
    return line.split("': ", 1)[1]


@pytest.mark.parametrize(
    "cli_args, call, name",
    [
        (["campbell", "--spin", "10", "--modes", "0"], lambda: THESIS.campbell(10.0, modes=0), "modes"),
        (["campbell", "--spin", "10", "--modes", "100001"], lambda: THESIS.campbell(10.0, modes=100001), "modes"),
        (["modes", "--spin", "10", "--modes", "3", "--points", "1"], lambda: THESIS.modes(10.0, 3, points=1), "points"),
        (["modes", "--spin", "10", "--modes", "10001"], lambda: THESIS.modes(10.0, 10001), "modes"),
        (["fe", "modes", "--elements", "5000"], lambda: THESIS.fe(elements=5000), "elements"),
        (["fe", "modes", "--elements", "0"], lambda: THESIS.fe(elements=0), "elements"),
        (["fe", "modes", "--bodies", "1"], lambda: THESIS.fe(bodies=1), "bodies"),
        (["validate", "--modes", "1001"], lambda: THESIS.validate(elements=4, modes=1001), "modes"),
    ],
)
def test_argument_bounds_equal_the_command_line(cli, cli_args, call, name):
    line = cli.error(*cli_args)
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == f"{name}: {_flag_message(line)}"


def test_negative_count_is_a_value_error():
    with pytest.raises(ValueError, match=r"^modes: -3 is not in 1\.\.=100000$"):
        THESIS.campbell(10.0, modes=-3)


def test_spin_spec_errors_equal_the_command_line(cli):
    for spec in ("0:1000:0", "0:x:3", "1:2", "5:6:1"):
        line = cli.error("campbell", "--spin", spec, "--modes", "2")
        with pytest.raises(ValueError) as e:
            gyrobeam.spin_spec(spec)
        assert str(e.value) == _flag_message(line)


def test_fe_mode_count_and_tolerance_equal_the_command_line(cli):
    # The command line says `--modes 40: ...`; Python names the argument `modes 40: ...`.
    line = cli.error("fe", "campbell", "--bodies", "15", "--spin", "10", "--modes", "40")
    with pytest.raises(ValueError) as e:
        THESIS.fe(bodies=15).campbell(10.0, modes=40)
    assert line == f"gyrobeam: --{e.value}"
    line = cli.error("validate", "--elements", "4", "--modes", "2", "--tol=-1")
    with pytest.raises(ValueError) as e:
        THESIS.validate(elements=4, modes=2, tol=-1.0)
    assert line == f"gyrobeam: --{e.value}"


def test_spins_must_be_finite_and_one_dimensional():
    with pytest.raises(ValueError, match=r"^spin must be finite, got NaN$"):
        THESIS.campbell([0.0, math.nan], modes=2)
    with pytest.raises(ValueError, match=r"^spin_rad_s must be finite, got inf$"):
        THESIS.fe(bodies=4).campbell([math.inf], modes=2)
    with pytest.raises(ValueError, match="1-D"):
        THESIS.campbell(np.zeros((2, 2)), modes=2)
    with pytest.raises(ValueError, match="1-D"):
        THESIS.campbell("fast", modes=2)


def test_exclusive_mesh_and_wrong_types():
    with pytest.raises(ValueError, match="elements and bodies"):
        THESIS.fe(elements=10, bodies=10)
    with pytest.raises(TypeError, match="beam must be a dict"):
        gyrobeam.Model(beam=5)
