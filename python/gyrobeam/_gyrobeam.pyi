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
    def statespace(
        self,
        spin: float,
        inputs: Sequence[str],
        outputs: Sequence[str],
        elements: int = 20,
        modes: Optional[int] = None,
        damping: float = 0.0,
        rayleigh_alpha: float = 0.0,
        rayleigh_beta: float = 0.0,
        static_correction: bool = True,
    ) -> "StateSpaceResult":
        """A state-space model of this beam's consistent FE model (``elements``
        elements, 1..=256) at wheel speed ``spin`` [rad/s] (``gyrobeam statespace``).

        ``inputs``: ``wheel.radial_force``, ``wheel.radial_torque``, ``wheel.axial_force``,
        ``wheel.motor_torque`` or ``NODE.fx|fy|fz|tx|ty|tz`` [N, N m]; ``outputs``:
        ``NODE.ux|ry|rz`` [m, rad] (nodes ``root`` (z = 0), ``n1`` ..., ``tip``). ``modes``:
        elastic modes kept (all if None), the rest as a static correction in D when
        ``static_correction``. ``damping``: modal ratio in [0, 1); Rayleigh
        ``rayleigh_alpha`` [1/s], ``rayleigh_beta`` [s]. ``ValueError`` with the command
        line's message for an unknown name or a bad value.
        """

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

class _CampbellArrays:
    """What both Campbell results have (not a runtime class: documents the shared part)."""

    @property
    def spin_rad_s(self) -> npt.NDArray[np.float64]:
        """Spin rates [rad/s] (of the driven parts, for a structure), shape (n,)."""
    @property
    def frequency_hz(self) -> npt.NDArray[np.float64]:
        """Natural frequencies [Hz], shape (n, modes): ``frequency_hz[j, k]`` is mode
        k + 1 at spin j, ascending in each row."""
    @property
    def whirl(self) -> npt.NDArray[np.int8]:
        """Whirl codes, shape (n, modes): +1 forward, -1 backward, 0 none
        (``gyrobeam.WHIRL_NAMES``); for a structure about the first driven part's axis
        (forward: the shaft tip counter-clockwise seen from +axis)."""
    @property
    def events(self) -> List[Event]:
        """Veerings and crossings between neighbouring modes (one rule for every
        solver)."""
    def whirl_names(self) -> npt.NDArray[np.str_]:
        """The whirl labels, ``"forward"``, ``"backward"`` or ``"none"``, shape (n, modes)."""
    def critical_speeds(
        self, orders: Sequence[float] = (1.0,)
    ) -> Dict[str, npt.NDArray[Any]]:
        """Critical speeds: spins [rad/s] where mode k's frequency (k by ascending
        frequency) equals ``order`` times the spin, omega_k(spin) = order |spin| (1 for
        unbalance). Found as sign changes on this diagram's spin grid (two crossings
        within one grid step can be missed; spin 0 is skipped), solved by zeroin, every
        evaluation a certified spectrum by the diagram's solver (the closed form to
        1e-13; a structure's solver to 1e-12).

        Returns 1-D arrays ``{"order": float64, "mode": int64, "spin_rad_s": float64,
        "frequency_hz": float64, "whirl": int8}``, one entry per crossing. ``ValueError``
        for an order not finite and > 0, and for beam FE results (closed form only).
        """
    def to_json(self) -> str:
        """The JSON the command line prints for the same input (``gyrobeam campbell
        [--config FILE] --format json``, or ``gyrobeam fe campbell --format json`` for
        beam FE results)."""
    def plot(self, ax: Any = None, **kwargs: Any) -> Any:
        """Frequency [Hz] against spin [rad/s] with matplotlib (forward whirl solid,
        backward dashed) on ``ax`` or a new figure; returns the axes. ``ImportError``
        if matplotlib is not installed."""
    def __len__(self) -> int: ...

class CampbellResult(_CampbellArrays):
    """A Campbell diagram of the beam model: the first ``modes`` natural frequencies at
    ``n`` spin rates.

    The arrays are NumPy arrays owned by the result (no copy on access).
    """

    @property
    def model(self) -> Model:
        """The model the diagram belongs to."""
    @property
    def discretisation(self) -> Optional[Dict[str, Dict[str, int]]]:
        """``None`` for the closed form; ``{"consistent": {"elements": N}}`` or
        ``{"lumped": {"bodies": N}}`` for FE results."""

class _ModeArrays:
    """What both modes results have (not a runtime class: documents the shared part)."""

    @property
    def spin_rad_s(self) -> float:
        """Spin rate [rad/s] (of the driven parts, for a structure)."""
    @property
    def index(self) -> npt.NDArray[np.int64]:
        """Mode numbers (1-based, ascending frequency; 1 = nutation branch of the beam
        model), shape (modes,)."""
    @property
    def frequency_hz(self) -> npt.NDArray[np.float64]:
        """Natural frequencies [Hz], shape (modes,)."""
    @property
    def omega_rad_s(self) -> npt.NDArray[np.float64]:
        """Circular frequencies [rad/s], shape (modes,)."""
    @property
    def period_s(self) -> npt.NDArray[np.float64]:
        """Periods [s] (inf for a 0 Hz entry), shape (modes,)."""
    @property
    def whirl(self) -> npt.NDArray[np.int8]:
        """Whirl codes, shape (modes,): +1 forward, -1 backward, 0 none (for a structure
        about the first driven part's axis)."""
    @property
    def normalisation(self) -> str:
        """How the shapes are scaled."""
    def whirl_names(self) -> List[str]:
        """The whirl labels, one per mode."""
    def to_json(self) -> str:
        """The JSON ``gyrobeam modes [--config FILE] --format json`` prints for the same
        input."""
    def __len__(self) -> int: ...

class ModesResult(_ModeArrays):
    """The first modes of the beam model at one spin rate (``gyrobeam modes``).

    Real motion of mode k: u1(z, t) = bending_m[k] cos(omega t) [m],
    psi(z, t) = torsion_rad[k] sin(omega t) [rad]. Normalisation: ``normalisation``
    (unit modal mass, f(L) > 0).
    """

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
    def plot(self, axes: Any = None, **kwargs: Any) -> Any:
        """Bending and torsion shapes against z with matplotlib (two axes, given or new);
        returns the axes. ``ImportError`` if matplotlib is not installed."""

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

class Structure:
    """A structure model file, validated: 3-D frames of uniform beams, rigid bodies with
    offset centres of mass, rotors and single-gimbal CMGs on any node and axis, supports
    (the schema of ``gyrobeam model --example NAME``). Global right-handed axes; SI units.

    Analyses choose their solver as the command line does (``method=None``): the exact
    dynamic-stiffness method (every root certified by the Wittrick-Williams count) where
    every member is uniform and no ``keep`` is given, else finite elements (assembly,
    rigid motions from geometry and mass deflated exactly, frozen-rotor modes, the
    reduced gyroscopic problem). The exact model is prepared once and the finite-element
    model once per (modes, keep), both reused. Calls run without the interpreter lock
    (threads run in parallel); Ctrl-C stops a sweep. Structures compare equal by their
    model file and pickle as it.
    """

    @staticmethod
    def from_json(path: Union[str, "PathLike[str]"]) -> "Structure":
        """Reads a structure model file. ``FileNotFoundError`` / ``OSError`` if it cannot
        be read; ``ValueError("PATH: FIELD: ...")`` naming the field if it is invalid,
        where the command line prints ``gyrobeam: --config PATH: FIELD: ...``."""
    @staticmethod
    def from_json_str(
        text: str, dir: Optional[Union[str, "PathLike[str]"]] = None
    ) -> "Structure":
        """Parses the text of a structure model file; ``ValueError`` naming the field.
        Its ``imported`` matrix files are read relative to ``dir`` (default: the working
        directory); a pickle carries that folder as an absolute path."""
    @staticmethod
    def example(name: str) -> "Structure":
        """A ready model (``gyrobeam model --example NAME``): ``"thesis-beam"``,
        ``"l-frame"``, ``"tripod"`` or ``"cantilever-rotor"``."""
    @staticmethod
    def example_names() -> List[str]:
        """The names ``example`` accepts."""
    def to_json(self) -> str:
        """The model file, pretty JSON."""
    def to_dict(self) -> Dict[str, Any]:
        """The model file as a dict."""
    @property
    def nodes(self) -> List[str]:
        """Node names, in file order."""
    @property
    def beams(self) -> List[str]:
        """Beam member names, in file order."""
    @property
    def rotors(self) -> List[str]:
        """The spinning parts, rotors then CMGs (file order): the names ``rotor=`` takes."""
    @property
    def file_spins_rad_s(self) -> List[float]:
        """The file spin of each spinning part [rad/s], in the order of ``rotors``."""
    @property
    def free_free(self) -> bool:
        """True if no degree of freedom is supported."""
    def campbell(
        self,
        spins: Optional[Spins] = None,
        modes: int = 10,
        rotor: Union[None, str, Sequence[str]] = None,
        keep: Optional[int] = None,
        method: Optional[str] = None,
    ) -> "StructureCampbellResult":
        """The first ``modes`` natural frequencies at each spin [rad/s] of the driven
        parts (``rotor``: a name, several, or all if None; the others keep their file
        speed), each speed certified by an inertia count; ``gyrobeam campbell --config
        FILE [--rotor ...] [--keep N] [--method M]``. ``spins=None``: every rotor and
        CMG at its file speed (one row, no part driven; ``rotor`` must then be None). ``method``: ``"exact"``, ``"fe"``
        or None (exact where the model allows it and ``keep`` is None, else FE); a
        model the exact method cannot take (imported matrices, a damped or free CMG
        gimbal) with ``"exact"`` is a ``ValueError`` naming the field. ``keep``: frozen
        modes in the reduced FE problem (default 3 x modes, at least 60; 1..=100000).
        ``modes`` in 1..=100000. ``KeyboardInterrupt`` on Ctrl-C."""
    def modes(
        self,
        spin: Optional[float] = None,
        modes: int = 5,
        rotor: Union[None, str, Sequence[str]] = None,
        keep: Optional[int] = None,
        method: Optional[str] = None,
        points: int = 21,
    ) -> "StructureModesResult":
        """The first ``modes`` complex modes (1..=2000) with the driven parts at ``spin``
        [rad/s] (None: every rotor and CMG at its file speed); ``gyrobeam modes --config
        FILE``. ``method`` and ``keep`` as in
        ``campbell``; ``points``: samples along each member of the exact method's
        ``member_points`` (2..=1000000, ``--points``)."""
    def matrices(self) -> Dict[str, Any]:
        """The assembled system M q'' + (D + sum_r Omega_r G_r) q' + K q = 0 as SciPy
        sparse CSR matrices, what ``gyrobeam matrices`` writes: ``"M"`` [kg, kg m,
        kg m^2], ``"K"`` [N/m, N, N m], ``"G"``: ``{part: G_r per unit speed [kg m^2]}``
        (skew), ``"D"``: the CMG servo damping or None, and ``"dofs"``: ``{"node":
        [str], "dof": [str] ("ux" ... "rz", "gimbal"), "position_m": (n, 3) float64}``,
        one row per matrix row (points inside a member named ``<member>#<k>``).
        ``ImportError`` if SciPy is not installed."""
    def statespace(
        self,
        spin: float,
        inputs: Sequence[str],
        outputs: Sequence[str],
        modes: Optional[int] = None,
        damping: Optional[float] = None,
        rayleigh_alpha: Optional[float] = None,
        rayleigh_beta: Optional[float] = None,
        rotor: Union[None, str, Sequence[str]] = None,
        static_correction: bool = True,
    ) -> "StateSpaceResult":
        """A state-space model at ``spin`` [rad/s] of the driven parts (``rotor``; all if
        None), from the assembled structure. A free structure's rigid states are the
        Tisserand frame coordinates: ``rigid.x_cm``, ``rigid.y_cm``, ``rigid.z_cm`` [m] and
        ``rigid.theta_x``, ``rigid.theta_y``, ``rigid.theta_z`` [rad] (centre of mass and
        small frame angles), then their ``.rate``; a supported structure has none (or
        ``rigid1`` ..., M-normalised, for motions its supports leave free). ``inputs``: ``PART.radial_force|radial_torque|axial_force|
        motor_torque`` or ``NODE.fx|fy|fz|tx|ty|tz`` [N, N m]; ``outputs``:
        ``NODE.ux`` ... ``NODE.rz`` [m, rad], NODE a model node or a point inside a member
        as ``matrices()["dofs"]`` names it (``<member>#<k>``). As ``gyrobeam statespace``
        on the file: the sparse reduction with ``modes`` frozen elastic modes (60 if None)
        and the static correction of the rest; ``damping`` (modal ratio) and
        ``rayleigh_alpha``/``rayleigh_beta`` replace the model file's damping, which is kept
        when all three are None. Other arguments as ``Model.statespace``."""

class StructureCampbellResult(_CampbellArrays):
    """A structure's Campbell diagram: the first ``modes`` frequencies at ``n`` spins
    (0 Hz entries first where the rigid motions give them)."""

    @property
    def whirl_by_rotor(self) -> Dict[str, npt.NDArray[np.int8]]:
        """``{part: whirl codes (n, modes)}`` about each part's own axis."""
    @property
    def branch(self) -> npt.NDArray[np.int64]:
        """Mode identity carried across spins by shape correlation (MAC), shape
        (n, modes): equal numbers are the same mode."""
    @property
    def driven(self) -> List[str]:
        """The spinning parts the sweep drives."""
    @property
    def frozen_modes(self) -> int:
        """Frozen elastic modes kept in the reduced problem (0 for ``"exact"``)."""
    @property
    def method(self) -> str:
        """The solver, ``"exact"`` or ``"fe"``."""
    @property
    def structure(self) -> Structure:
        """The structure."""

class StructureModesResult(_ModeArrays):
    """A structure's complex modes at one spin (``gyrobeam modes --config FILE``).

    Motion of mode k: Re(x e^{i omega t}); shapes scaled to x^H M x = 1 with the largest
    coordinate real and positive (``normalisation``).
    """

    @property
    def spins_rad_s(self) -> Dict[str, float]:
        """Spin of every spinning part [rad/s]."""
    @property
    def whirl_by_rotor(self) -> Dict[str, npt.NDArray[np.int8]]:
        """``{part: whirl codes (modes,)}`` about each part's own axis."""
    @property
    def ellipse_major_rad(self) -> Dict[str, npt.NDArray[np.float64]]:
        """``{part: semi-major axis [rad] (modes,)}`` of each shaft-tip ellipse."""
    @property
    def ellipse_minor_rad(self) -> Dict[str, npt.NDArray[np.float64]]:
        """``{part: semi-minor axis [rad] (modes,)}`` of each shaft-tip ellipse."""
    @property
    def gimbal_rad(self) -> Dict[str, npt.NDArray[np.complex128]]:
        """``{cmg: complex gimbal angle amplitude [rad] (modes,)}``."""
    @property
    def nodes(self) -> List[str]:
        """Model node names: the second axis of ``displacement_m`` and ``rotation_rad``."""
    @property
    def displacement_m(self) -> npt.NDArray[np.complex128]:
        """Complex node displacements [m], shape (modes, nodes, 3), global x, y, z."""
    @property
    def rotation_rad(self) -> npt.NDArray[np.complex128]:
        """Complex small node rotations [rad], shape (modes, nodes, 3), global x, y, z."""
    @property
    def kinetic_energy_share(self) -> Dict[str, Dict[str, npt.NDArray[np.float64]]]:
        """``{"by_member" | "by_rigid_body" | "by_rotor": {name: share (modes,)}}``:
        fractions of each mode's kinetic energy x^H M x (they sum to 1)."""
    @property
    def method(self) -> str:
        """The solver, ``"exact"`` or ``"fe"``."""
    @property
    def member_points(self) -> Dict[str, Dict[str, npt.NDArray[Any]]]:
        """``{member: {"s": fractions of the length from its first node (points,)
        float64, "displacement_m": [m] and "rotation_rad": [rad] (modes, points, 3)
        complex128, global x, y, z}}``: the motion inside each member from its exact
        solution, same scaling; empty for ``"fe"``."""

class StateSpaceResult:
    """A labelled state-space model x' = A x + B u, y = C x + D u.

    States: the rigid frame coordinates and their rates (``rigid.<label>``,
    ``rigid.<label>.rate``), then the kept elastic modal coordinates (``mode<j>.q``,
    ``mode<j>.v``, unit modal mass). Inputs are real load patterns [N, N m]; a rotating
    load gives two (``NAME.u``, ``NAME.v``). Outputs [m, rad] as named.
    """

    @property
    def A(self) -> npt.NDArray[np.float64]:
        """A, shape (states, states) [1/s, 1/s^2 blocks]."""
    @property
    def B(self) -> npt.NDArray[np.float64]:
        """B, shape (states, inputs)."""
    @property
    def C(self) -> npt.NDArray[np.float64]:
        """C, shape (outputs, states)."""
    @property
    def D(self) -> npt.NDArray[np.float64]:
        """D, shape (outputs, inputs): the static residual of the modes not kept."""
    @property
    def states(self) -> List[str]:
        """State labels."""
    @property
    def inputs(self) -> List[str]:
        """Input labels."""
    @property
    def outputs(self) -> List[str]:
        """Output labels."""
    @property
    def spins_rad_s(self) -> npt.NDArray[np.float64]:
        """Rotor speeds [rad/s], one per rotor / CMG."""
    @property
    def mode_frequency_hz(self) -> npt.NDArray[np.float64]:
        """Frozen frequencies of the kept elastic modes [Hz], shape (modes,)."""
    def mode_ranking(self) -> Dict[str, npt.NDArray[Any]]:
        """Per elastic mode: ``{"mode", "frequency_hz", "controllability" (modes,
        inputs), "observability" (modes, outputs), "gyroscopic_coupling"}``."""
    def to_json(self) -> str:
        """The JSON ``gyrobeam statespace --format json`` prints for the same input."""
    def to_control(self) -> Any:
        """A python-control ``StateSpace`` of the same matrices, the labels as signal
        names with ``.`` written ``_``; ``ImportError`` if python-control is missing."""
