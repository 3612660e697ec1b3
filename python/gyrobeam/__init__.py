"""gyrobeam: vibration of a free-free beam carrying a spinning tip rotor (Canavin 1976).

Closed-form Campbell diagrams with a guaranteed root count, complex modes and whirl, and
finite-element models, computed by the Rust crates of the gyrobeam command line and returned
as NumPy arrays. Units are SI and in the names (``_m``, ``_rad_s``, ``_hz``, ``_kg_m2``).

>>> import gyrobeam
>>> model = gyrobeam.Model.thesis()
>>> result = model.campbell([0.0, 10.0, 1000.0], modes=3)
>>> result.frequency_hz.shape
(3, 3)
>>> round(float(result.frequency_hz[0, 1]), 6)   # mode 2 at zero spin [Hz]
0.940814

Whirl is coded in the ``whirl`` arrays as +1 forward, -1 backward, 0 none (``WHIRL_NAMES``);
``whirl_names()`` gives the strings the command line prints.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Dict

from ._gyrobeam import (
    WHIRL_BACKWARD,
    WHIRL_FORWARD,
    WHIRL_NONE,
    CampbellResult,
    Event,
    FeModel,
    Model,
    ModesResult,
    StateSpaceResult,
    Structure,
    StructureCampbellResult,
    StructureModesResult,
    ValidationResult,
    spin_spec,
)

__version__ = "0.1.0"

#: The whirl codes of the ``whirl`` arrays and the labels of the command line's JSON.
WHIRL_NAMES: Dict[int, str] = {
    WHIRL_FORWARD: "forward",
    WHIRL_BACKWARD: "backward",
    WHIRL_NONE: "none",
}


@dataclass(frozen=True)
class Beam:
    """The beam section of a model file (thesis section 5.2), SI units in the names.

    Pass it (or a dict with the same keys) to ``Model(beam=..., rotor=...)``, which
    validates: every value finite and > 0.
    """

    length_m: float
    """Length L [m]."""
    mass_per_length_kg_m: float
    """Mass per unit length m [kg/m]."""
    ei_in_plane_n_m2: float
    """Flexural rigidity EI_1 in the plane of beam and rotor axis [N m^2]."""
    ei_out_of_plane_n_m2: float
    """Flexural rigidity EI_2 out of that plane [N m^2]."""
    gj_n_m2: float
    """Torsional stiffness GJ [N m^2]."""
    polar_inertia_per_length_kg_m: float
    """Polar mass moment of inertia per unit length I_P (eq. 5.10) [kg m]."""

    def to_dict(self) -> Dict[str, float]:
        """The model file's ``beam`` object."""
        return asdict(self)


@dataclass(frozen=True)
class Rotor:
    """The rotor section of a model file: an axisymmetric rotor at the beam tip.

    Every value finite and >= 0 (all zero: no rotor).
    """

    mass_kg: float
    """Mass M_R [kg]."""
    spin_inertia_kg_m2: float
    """Moment of inertia about the spin axis I_S [kg m^2]."""
    transverse_inertia_kg_m2: float
    """Transverse moment of inertia I_T [kg m^2]."""

    def to_dict(self) -> Dict[str, float]:
        """The model file's ``rotor`` object."""
        return asdict(self)


__all__ = [
    "Beam",
    "CampbellResult",
    "Event",
    "FeModel",
    "Model",
    "ModesResult",
    "Rotor",
    "StateSpaceResult",
    "Structure",
    "StructureCampbellResult",
    "StructureModesResult",
    "ValidationResult",
    "WHIRL_BACKWARD",
    "WHIRL_FORWARD",
    "WHIRL_NAMES",
    "WHIRL_NONE",
    "spin_spec",
]
