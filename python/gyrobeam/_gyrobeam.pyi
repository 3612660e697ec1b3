"""Type stubs of the extension module (Rust, PyO3). Units are SI and in the names.

Conventions (the repository README, "Sign conventions"): z runs from the free end (0) to
the rotor (L); spin > 0 is right-handed about the rotor axis +b1; time dependence
e^{+i omega t}; real motion of a mode u1 = f(z) cos(omega t), psi = g(z) sin(omega t).
Whirl codes: +1 forward (the shaft tip travels counter-clockwise seen from +b1, the sense of
a positive spin), -1 backward, 0 none (zero spin or a degenerate ellipse). Mode 1 is the
nutation branch (0 Hz at zero spin).
"""

from os import PathLike
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

WHIRL_FORWARD: int
"""Whirl code +1: forward whirl."""
WHIRL_BACKWARD: int
"""Whirl code -1: backward whirl."""
WHIRL_NONE: int
"""Whirl code 0: no whirl (zero spin, or a tip ellipse degenerate to rounding)."""

Spins = Union[float, Sequence[float], npt.ArrayLike]
"""Spin rates [rad/s]: a number or a 1-D sequence (a float64 array is read in place)."""

def spin_spec(spec: str) -> npt.NDArray[np.float64]:
    """The spin rates [rad/s] of a command-line specification: ``"W"`` or
    ``"START:STOP:COUNT"`` (COUNT evenly spaced values, STOP included, descending allowed),
    exactly the values ``gyrobeam campbell --spin SPEC`` uses.

    Raises ``ValueError`` with the command line's message for a bad specification.
    """

class Model:
    """A free-free beam with a spinning rotor at its tip (thesis chapter 5), validated.

    ``Model(beam, rotor=None)``: ``beam`` and ``rotor`` are dicts with the model file's keys
    (or ``gyrobeam.Beam`` / ``gyrobeam.Rotor``)::

        beam:  length_m [m], mass_per_length_kg_m [kg/m], ei_in_plane_n_m2 [N m^2],
               ei_out_of_plane_n_m2 [N m^2], gj_n_m2 [N m^2],
               polar_inertia_per_length_kg_m [kg m]          (finite, > 0)
        rotor: mass_kg [kg], spin_inertia_kg_m2 [kg m^2],
               transverse_inertia_kg_m2 [kg m^2]             (finite, >= 0)

    ``rotor=None`` means no rotor. A bad value, a missing or unknown key raises
    ``ValueError`` naming the field, with the command line's message, e.g.
    ``beam.gj_n_m2 must be > 0, got -1``. Models compare equal by value and pickle.
    """

    def __init__(
        self,
        beam: Union[Mapping[str, float], Any],
        rotor: Optional[Union[Mapping[str, float], Any]] = None,
    ) -> None: ...
    @staticmethod
    def thesis() -> "Model":
        """The thesis' section 5.4 example, the command line's default model: L = 10 m,
        150 kg beam, EI = 11820 N m^2, GJ = 25000 N m^2, I_P = 2.5 kg m; rotor 5.236 kg,
        I_S = 0.2909 kg m^2, I_T = 0.5818 kg m^2."""
    @staticmethod
    def from_json(path: Union[str, "PathLike[str]"]) -> "Model":
        """Reads a model file (what ``--config`` takes). ``FileNotFoundError`` /
        ``OSError`` if it cannot be read; ``ValueError("PATH: MESSAGE")`` if it is invalid,
        where the command line prints ``gyrobeam: --config PATH: MESSAGE``."""
    @staticmethod
    def from_json_str(text: str) -> "Model":
        """Parses the text of a model file; ``ValueError`` naming the field."""
    def to_json(self) -> str:
        """The model file, pretty JSON (as ``gyrobeam model`` prints it)."""
    def to_dict(self) -> Dict[str, Dict[str, float]]:
        """``{"beam": {...}, "rotor": {...}}`` with the model file's keys."""
    @property
    def beam(self) -> Dict[str, float]:
        """The beam's parameters, model file keys (SI units in the names)."""
    @property
    def rotor(self) -> Dict[str, float]:
        """The rotor's parameters, model file keys (SI units in the names)."""
    def campbell(self, spins: Spins, modes: int = 10) -> "CampbellResult":
        """The first ``modes`` natural frequencies at each spin rate [rad/s], by the
        closed form with a guaranteed root count (``gyrobeam campbell``).

        Runs without the interpreter lock (threads run in parallel); a sweep of 64 spins
        or more stops on Ctrl-C with ``KeyboardInterrupt``. ``modes`` in 1..=100000.
        """
    def modes(self, spin: float, modes: int = 5, points: int = 21) -> "ModesResult":
        """The first ``modes`` complex modes at ``spin`` [rad/s], shapes sampled at
        ``points`` evenly spaced stations z = 0..L (``gyrobeam modes``)."""
    def fe(self, elements: Optional[int] = None, bodies: Optional[int] = None) -> "FeModel":
        """A finite-element model: ``elements`` consistent Hermite elements (1..=256) or
        ``bodies`` rigid bodies of the thesis' chain (2..=100); the 15-body chain if
        neither. The frozen-rotor modes are computed here, once."""
    def validate(
        self,
        elements: int = 200,
        spins: Optional[Spins] = None,
        modes: int = 6,
        tol: Optional[float] = None,
    ) -> "ValidationResult":
        """FE frequencies (``elements`` consistent elements) against the closed form at
        ``spins`` [rad/s] (default 5 spins from 10 to 3000), modes 1..=``modes``
        (``gyrobeam validate``)."""

class Event:
    """A veering or crossing of modes ``lower`` and ``lower + 1`` along a sweep."""

    @property
    def kind(self) -> str:
        """``"veering"`` (a local minimum of the gap, below 2 %) or ``"crossing"``
        (a double root)."""
    @property
    def lower(self) -> int:
        """The lower mode number (1-based)."""
    @property
    def upper(self) -> int:
        """The upper mode number, ``lower + 1``."""
    @property
    def spin_rad_s(self) -> float:
        """Spin rate of the closest approach on the sweep grid [rad/s]."""
    @property
    def gap_hz(self) -> float:
        """The frequency gap there [Hz]."""
    @property
    def relative_gap(self) -> float:
        """The gap relative to the upper frequency."""

class CampbellResult:
    """A Campbell diagram: the first ``modes`` natural frequencies at ``n`` spin rates.

    The arrays are NumPy arrays owned by the result (no copy on access).
    """

    @property
    def spin_rad_s(self) -> npt.NDArray[np.float64]:
        """Spin rates [rad/s], shape (n,)."""
    @property
    def frequency_hz(self) -> npt.NDArray[np.float64]:
        """Natural frequencies [Hz], shape (n, modes): ``frequency_hz[j, k]`` is mode
        k + 1 at spin j."""
    @property
    def whirl(self) -> npt.NDArray[np.int8]:
        """Whirl codes, shape (n, modes): +1 forward, -1 backward, 0 none
        (``gyrobeam.WHIRL_NAMES``)."""
    @property
    def events(self) -> List[Event]:
        """Veerings and crossings between neighbouring modes (the same rule for the
        closed form and FE results)."""
    @property
    def model(self) -> Model:
        """The model the diagram belongs to."""
    @property
    def discretisation(self) -> Optional[Dict[str, Dict[str, int]]]:
        """``None`` for the closed form; ``{"consistent": {"elements": N}}`` or
        ``{"lumped": {"bodies": N}}`` for FE results."""
    def whirl_names(self) -> npt.NDArray[np.str_]:
        """The whirl labels, ``"forward"``, ``"backward"`` or ``"none"``, shape (n, modes)."""
    def critical_speeds(
        self, orders: Sequence[float] = (1.0,)
    ) -> Dict[str, npt.NDArray[Any]]:
        """Critical speeds: spins [rad/s] where mode k's frequency equals ``order`` times
        the spin rate, omega_k(spin) = order |spin| (1 for unbalance). Found as sign
        changes on this diagram's spin grid (two crossings within one grid step can be
        missed; spin 0 is skipped), solved by zeroin on the closed form to 1e-13.

        Returns 1-D arrays ``{"order": float64, "mode": int64, "spin_rad_s": float64,
        "frequency_hz": float64, "whirl": int8}``, one entry per crossing, by order,
        mode and spin. ``ValueError`` for FE results or an order not finite and > 0.
        """
    def to_json(self) -> str:
        """The JSON the command line prints for the same input (``gyrobeam campbell
        --format json``, or ``gyrobeam fe campbell --format json`` for FE results)."""
    def plot(self, ax: Any = None, **kwargs: Any) -> Any:
        """Frequency [Hz] against spin [rad/s] with matplotlib (forward whirl solid,
        backward dashed) on ``ax`` or a new figure; returns the axes. ``ImportError``
        if matplotlib is not installed."""
    def __len__(self) -> int: ...

class ModesResult:
    """The first modes at one spin rate (``gyrobeam modes``).

    Real motion of mode k: u1(z, t) = bending_m[k] cos(omega t) [m],
    psi(z, t) = torsion_rad[k] sin(omega t) [rad]. Normalisation: ``normalisation``.
    """

    @property
    def spin_rad_s(self) -> float:
        """Spin rate [rad/s]."""
    @property
    def index(self) -> npt.NDArray[np.int64]:
        """Mode numbers (1 = nutation branch), shape (modes,)."""
    @property
    def frequency_hz(self) -> npt.NDArray[np.float64]:
        """Natural frequencies [Hz], shape (modes,)."""
    @property
    def omega_rad_s(self) -> npt.NDArray[np.float64]:
        """Circular frequencies [rad/s], shape (modes,)."""
    @property
    def period_s(self) -> npt.NDArray[np.float64]:
        """Periods [s], shape (modes,); inf for the 0 Hz mode at zero spin."""
    @property
    def whirl(self) -> npt.NDArray[np.int8]:
        """Whirl codes, shape (modes,): +1 forward, -1 backward, 0 none."""
    @property
    def tip_slope_rad(self) -> npt.NDArray[np.float64]:
        """f'(L) [rad]: tip bending slope, the tip ellipse's semi-axis along b3."""
    @property
    def tip_twist_rad(self) -> npt.NDArray[np.float64]:
        """g(L) [rad]: tip twist, the tip ellipse's semi-axis along b2."""
    @property
    def z_m(self) -> npt.NDArray[np.float64]:
        """Stations z [m], shape (points,), from the free end (0) to the rotor (L)."""
    @property
    def bending_m(self) -> npt.NDArray[np.float64]:
        """f(z) [m], shape (modes, points)."""
    @property
    def torsion_rad(self) -> npt.NDArray[np.float64]:
        """g(z) [rad], shape (modes, points)."""
    @property
    def normalisation(self) -> str:
        """How the shapes are scaled (unit modal mass, f(L) > 0)."""
    @property
    def model(self) -> Model:
        """The model."""
    def complex_shapes(
        self,
    ) -> Tuple[npt.NDArray[np.complex128], npt.NDArray[np.complex128]]:
        """``(bending, torsion)``, complex128 of shape (modes, points): f(z) [m] and
        -i g(z) [rad], so u1 = Re(bending e^{i omega t}), psi = Re(torsion e^{i omega t})."""
    def tip_ellipse(self, samples: int = 65) -> npt.NDArray[np.float64]:
        """The rotor-shaft tip's path over one period, shape (modes, samples, 2):
        (along b2, along b3) = (g(L) sin(omega t), -f'(L) cos(omega t)) [rad, i.e. m per m
        of shaft], at omega t = 2 pi i / (samples - 1). Forward whirl runs
        counter-clockwise in this plane."""
    def whirl_names(self) -> List[str]:
        """The whirl labels, one per mode."""
    def to_json(self) -> str:
        """The JSON ``gyrobeam modes --format json`` prints for the same input."""
    def plot(self, axes: Any = None, **kwargs: Any) -> Any:
        """Bending and torsion shapes against z with matplotlib (two axes, given or new);
        returns the axes. ``ImportError`` if matplotlib is not installed."""
    def __len__(self) -> int: ...

class FeModel:
    """A discretised beam (consistent elements or the thesis' rigid-body chain) with its
    frozen-rotor modes; ``campbell`` costs one exact rank-2 root count per spin."""

    def campbell(self, spins: Spins, modes: int = 10) -> CampbellResult:
        """The first ``modes`` natural frequencies at each spin [rad/s] (``gyrobeam fe
        campbell``), with branch events. Stops on Ctrl-C between chunks of spins.
        ``ValueError`` if the discretisation has fewer modes."""
    def validate(
        self,
        spins: Optional[Spins] = None,
        modes: int = 6,
        tol: Optional[float] = None,
    ) -> "ValidationResult":
        """These FE frequencies against the closed form (``gyrobeam validate``)."""
    @property
    def model(self) -> Model:
        """The continuum model discretised."""
    @property
    def discretisation(self) -> Dict[str, Dict[str, int]]:
        """``{"consistent": {"elements": N}}`` or ``{"lumped": {"bodies": N}}``."""
    @property
    def bending_hz(self) -> npt.NDArray[np.float64]:
        """Elastic frozen-rotor (zero-spin) bending frequencies [Hz], ascending."""
    @property
    def torsion_hz(self) -> npt.NDArray[np.float64]:
        """Elastic frozen-rotor torsion frequencies [Hz], ascending."""
    @property
    def system_inertia_kg_m2(self) -> Tuple[float, float, float]:
        """System moments of inertia (I1, I2, I3) about the centre of mass [kg m^2]."""
    @property
    def mode_count(self) -> int:
        """How many natural frequencies the discretisation has (nutation + elastic)."""
    def matrices(
        self,
    ) -> Dict[str, Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]]:
        """Dense mass and stiffness matrices, ``{"bending": (M, K), "torsion": (M, K)}``,
        in the structural model's coordinates (SI units)."""

class ValidationResult:
    """FE frequencies against the closed form, one row per (spin, mode)."""

    @property
    def spin_rad_s(self) -> npt.NDArray[np.float64]:
        """Spin rate of each row [rad/s]."""
    @property
    def mode(self) -> npt.NDArray[np.int64]:
        """Mode number of each row (1-based)."""
    @property
    def fe_hz(self) -> npt.NDArray[np.float64]:
        """FE frequency [Hz]."""
    @property
    def closed_form_hz(self) -> npt.NDArray[np.float64]:
        """Closed-form frequency [Hz]."""
    @property
    def rel_error(self) -> npt.NDArray[np.float64]:
        """|fe - closed| / closed (absolute [Hz] where the closed form is 0 Hz)."""
    @property
    def max_rel_error(self) -> float:
        """The largest relative error."""
    @property
    def tol(self) -> Optional[float]:
        """The tolerance checked, if any."""
    @property
    def passed(self) -> bool:
        """``max_rel_error <= tol`` (true without a tolerance)."""
    def to_json(self) -> str:
        """The JSON ``gyrobeam validate --format json`` prints for the same input."""
