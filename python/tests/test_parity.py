"""Python refuses exactly what the command line refuses (issue 22): both build the library's
requests (`CampbellRequest`, `ModesRequest`, the response checks), so over the hostile
corpus of `tests/hostile_release.sh` and `test_hostile.py` they answer or refuse alike, and
a refusal's words are the same apart from the parameter's name, which the library keeps
typed (`Param`) and each front end renders: `--rayleigh-alpha` on the command line,
`rayleigh_alpha` here."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any, Callable, List, Optional, Tuple

import numpy as np
import pytest

import gyrobeam


def python_names(cli_message: str) -> str:
    """A command-line message with each `--flag` written as Python's argument name."""
    return re.sub(r"--([a-z][a-z-]*)", lambda m: m.group(1).replace("-", "_"), cli_message)


def test_python_names():
    assert python_names("--spin/--modes: x") == "spin/modes: x"
    assert python_names("--rayleigh-alpha: must be >= 0, got -1") == "rayleigh_alpha: must be >= 0, got -1"
    assert python_names("--los[2]: a") == "los[2]: a"


GRID = np.linspace(0.0, 999.999, 1_000_000)

#: (case, Python call on the tripod, the command line's arguments after `--config FILE`).
STRUCTURE: List[Tuple[str, Callable[[Any], Any], List[str]]] = [
    ("campbell spin 1e25", lambda s: s.campbell([1e25], modes=4),
     ["campbell", "--spin", "1e25", "--modes", "4"]),
    ("campbell spin -1e300 fe", lambda s: s.campbell([-1e300], modes=4, method="fe"),
     ["campbell", "--spin=-1e300", "--modes", "4", "--method", "fe"]),
    ("campbell spin max f64 exact",
     lambda s: s.campbell([1.7976931348623157e308], modes=4, method="exact"),
     ["campbell", "--spin=1.7976931348623157e308", "--modes", "4", "--method", "exact"]),
    ("campbell spin 1e6 exact", lambda s: s.campbell([1e6], modes=4, method="exact"),
     ["campbell", "--spin", "1e6", "--modes", "4", "--method", "exact"]),
    ("campbell spin 1e12 fe", lambda s: s.campbell([1e12], modes=4, method="fe"),
     ["campbell", "--spin", "1e12", "--modes", "4", "--method", "fe"]),
    ("campbell unknown rotor", lambda s: s.campbell([1.0], modes=4, rotor="nope"),
     ["campbell", "--spin", "1", "--modes", "4", "--rotor", "nope"]),
    ("campbell rotor without spins", lambda s: s.campbell(modes=4, rotor="wheel_a"),
     ["campbell", "--modes", "4", "--rotor", "wheel_a"]),
    ("campbell keep with exact", lambda s: s.campbell([0.0], modes=4, method="exact", keep=5),
     ["campbell", "--spin", "0", "--modes", "4", "--method", "exact", "--keep", "5"]),
    ("campbell exact sweep of 1e6 speeds", lambda s: s.campbell(GRID, modes=10, method="exact"),
     ["campbell", "--spin", "0:999.999:1000000", "--modes", "10", "--method", "exact"]),
    ("campbell fe sweep of 1e6 speeds", lambda s: s.campbell(GRID, modes=10, method="fe"),
     ["campbell", "--spin", "0:999.999:1000000", "--modes", "10", "--method", "fe"]),
    ("campbell fe 100000 modes", lambda s: s.campbell([0.0], modes=100000, method="fe"),
     ["campbell", "--spin", "0", "--modes", "100000", "--method", "fe"]),
    ("modes spin 1e25", lambda s: s.modes(1e25, modes=4),
     ["modes", "--spin", "1e25", "--modes", "4"]),
    ("modes spin -1e6 fe", lambda s: s.modes(-1e6, modes=4, method="fe"),
     ["modes", "--spin=-1e6", "--modes", "4", "--method", "fe"]),
    ("modes rotor without spin", lambda s: s.modes(modes=4, rotor="wheel_a"),
     ["modes", "--modes", "4", "--rotor", "wheel_a"]),
    ("modes unknown rotor", lambda s: s.modes(1.0, modes=4, rotor="nope"),
     ["modes", "--spin", "1", "--modes", "4", "--rotor", "nope"]),
    ("modes shape samples", lambda s: s.modes(0.0, modes=300, points=1000000),
     ["modes", "--spin", "0", "--modes", "300", "--points", "1000000"]),
    ("modes keep with exact", lambda s: s.modes(0.0, modes=2, method="exact", keep=5),
     ["modes", "--spin", "0", "--modes", "2", "--method", "exact", "--keep", "5"]),
    ("statespace spin 1e300",
     lambda s: s.statespace(1e300, ["wheel_a.radial_force"], ["apex.ux"], rotor="wheel_a"),
     ["statespace", "--spin", "1e300", "--inputs", "wheel_a.radial_force", "--outputs", "apex.ux",
      "--rotor", "wheel_a"]),
    ("statespace unknown output",
     lambda s: s.statespace(10.0, ["wheel_a.radial_force"], ["nope.ux"], rotor="wheel_a"),
     ["statespace", "--spin", "10", "--inputs", "wheel_a.radial_force", "--outputs", "nope.ux",
      "--rotor", "wheel_a"]),
    ("statespace unknown input",
     lambda s: s.statespace(10.0, ["nope.radial_force"], ["apex.ux"], rotor="wheel_a"),
     ["statespace", "--spin", "10", "--inputs", "nope.radial_force", "--outputs", "apex.ux",
      "--rotor", "wheel_a"]),
    ("statespace damping 1.5",
     lambda s: s.statespace(10.0, ["wheel_a.radial_force"], ["apex.ux"], damping=1.5,
                            rotor="wheel_a"),
     ["statespace", "--spin", "10", "--inputs", "wheel_a.radial_force", "--outputs", "apex.ux",
      "--damping", "1.5", "--rotor", "wheel_a"]),
    ("statespace rayleigh alpha -1",
     lambda s: s.statespace(10.0, ["wheel_a.radial_force"], ["apex.ux"], rayleigh_alpha=-1.0,
                            rotor="wheel_a"),
     ["statespace", "--spin", "10", "--inputs", "wheel_a.radial_force", "--outputs", "apex.ux",
      "--rayleigh-alpha=-1", "--rotor", "wheel_a"]),
    ("statespace rayleigh beta 1e300",
     lambda s: s.statespace(10.0, ["wheel_a.radial_force"], ["apex.ux"], rayleigh_beta=1e300,
                            rotor="wheel_a"),
     ["statespace", "--spin", "10", "--inputs", "wheel_a.radial_force", "--outputs", "apex.ux",
      "--rayleigh-beta", "1e300", "--rotor", "wheel_a"]),
]


def _python(call: Callable[[], Any]) -> Optional[str]:
    """Python's refusal (its one-line ValueError), or None if it answered."""
    try:
        call()
    except ValueError as e:
        return str(e)
    return None


def _cli(cli, args: List[str]) -> Optional[str]:
    p = cli.run(*args)
    if p.returncode == 0:
        return None
    assert p.returncode == 2, (p.returncode, p.stderr)
    lines = p.stderr.strip().splitlines()
    line = lines[-1]
    assert line.startswith("gyrobeam: "), p.stderr
    return line[len("gyrobeam: "):]


@pytest.fixture(scope="module")
def tripod_file(tmp_path_factory) -> Path:
    p = tmp_path_factory.mktemp("parity") / "tripod.json"
    p.write_text(gyrobeam.Structure.example("tripod").to_json())
    return p


@pytest.mark.parametrize("case", [c[0] for c in STRUCTURE])
def test_python_refuses_what_the_command_line_refuses(cli, tripod_file, case):
    _, call, args = next(c for c in STRUCTURE if c[0] == case)
    s = gyrobeam.Structure.from_json(tripod_file)
    want = _cli(cli, [args[0], "--config", str(tripod_file), *args[1:]])
    got = _python(lambda: call(s))
    if want is None:
        assert got is None, got
    else:
        assert got == python_names(want)


def test_campbell_above_the_spin_limit_is_refused_as_on_the_command_line(cli, tripod_file):
    # The example: `Structure.campbell(spins=[1e25])` ran; it is refused with the
    # command line's words (its limit: 1e10 x the structure's frequency scale x I_T/I_S).
    s = gyrobeam.Structure.from_json(tripod_file)
    with pytest.raises(ValueError) as e:
        s.campbell(spins=[1e25])
    assert str(e.value).startswith("spin: |1e25| rad/s exceeds the limit of ")
    assert str(e.value) == python_names(
        _cli(cli, ["campbell", "--config", str(tripod_file), "--spin", "1e25", "--modes", "10"]))


#: The beam model's statespace: (case, Python call on the thesis model, CLI arguments).
BEAM: List[Tuple[str, Callable[[Any], Any], List[str]]] = [
    ("spin 1e300", lambda m: m.statespace(1e300, ["wheel.radial_force"], ["tip.ux"]),
     ["statespace", "--spin", "1e300", "--inputs", "wheel.radial_force", "--outputs", "tip.ux"]),
    ("damping 1", lambda m: m.statespace(100.0, ["wheel.radial_force"], ["tip.ux"], damping=1.0),
     ["statespace", "--spin", "100", "--inputs", "wheel.radial_force", "--outputs", "tip.ux",
      "--damping", "1"]),
    ("unknown output", lambda m: m.statespace(100.0, ["wheel.radial_force"], ["tip.zz"]),
     ["statespace", "--spin", "100", "--inputs", "wheel.radial_force", "--outputs", "tip.zz"]),
]


@pytest.mark.parametrize("case", [c[0] for c in BEAM])
def test_beam_statespace_refuses_as_the_command_line(cli, case):
    _, call, args = next(c for c in BEAM if c[0] == case)
    want = _cli(cli, args)
    got = _python(lambda: call(gyrobeam.Model.thesis()))
    if want is None:
        assert got is None, got
    else:
        assert got == python_names(want)


def test_beam_model_files_are_read_with_the_command_line_s_checks(cli, tmp_path):
    # `Model.from_json` skipped the check `gyrobeam --config` adds (the characteristic
    # function's frequency scale): a 1e-200 m beam, whose sqrt(EI/m)/L^2 is about 1e402
    # rad/s, was read by Python and refused by the command line.
    d = gyrobeam.Model.thesis().to_dict()
    d["beam"]["length_m"] = 1e-200
    p = tmp_path / "tiny.json"
    p.write_text(json.dumps(d))
    line = _cli(cli, ["model", "--config", str(p)])
    assert line is not None and line.startswith(f"--config {p}: ")
    with pytest.raises(ValueError) as e:
        gyrobeam.Model.from_json(p)
    assert str(e.value) == line[len("--config "):]
    with pytest.raises(ValueError) as e:
        gyrobeam.Model.from_json_str(p.read_text())
    assert f"{p}: {e.value}" == line[len("--config "):]
    with pytest.raises(ValueError) as e:
        gyrobeam.Model(d["beam"], d["rotor"])
    assert f"{p}: {e.value}" == line[len("--config "):]
