"""Mooring-line data: segments (chain, wire) from the anchor to the fairlead, validated.

A line is a chain of homogeneous elastic segments numbered from the anchor (segment 1) to the
fairlead, as in thesis Table 3.2 (bundled ``data/mpls20/mooring_line_segments.csv``). Each segment has an unstretched
length [m], a submerged weight per unit length w [N/m] (weight in water, > 0), an axial stiffness
EA [N], optionally its minimum breaking load MBL [N] (column ``MBL_N``: the strength the safety
factors of :mod:`offload.mooring.safety` use) and, for information, its diameter, mass in air and
added mass per unit length. The line may
rest on a flat sea bed with Coulomb friction coefficient ``seabed_friction`` (ratio of the axial
friction force to the weight of the laid line, dimensionless, 0 = frictionless).
"""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from functools import cached_property
from importlib import resources
from pathlib import Path

import numpy as np

from offload.errors import InputError


#: Largest Coulomb sea-bed friction coefficient (chain on clay or sand: about 0.7-1.1); larger
#: values describe no sea bed (and 1e308 overflows the laid line's friction force)
MAX_SEABED_FRICTION = 5.0

@dataclass(frozen=True)
class Segment:
    """One homogeneous segment of a mooring line (SI units)."""

    length: float  #: unstretched length [m]
    weight: float  #: submerged weight per unit length w [N/m]
    EA: float  #: axial stiffness [N]
    kind: str = ""  #: "chain", "wire", ... (information only)
    diameter: float = float("nan")  #: equivalent diameter [m]
    mass: float = float("nan")  #: mass in air per unit length [kg/m]
    added_mass: float = float("nan")  #: added mass per unit length [kg/m]
    mbl: float = float("nan")  #: minimum breaking load [N] (NaN: not given; no safety factor then)


@dataclass(frozen=True)
class MooringLine:
    """Segments from the anchor (index 0) to the fairlead, and the sea-bed friction coefficient."""

    segments: tuple[Segment, ...]
    seabed_friction: float = 0.0
    name: str = field(default="line")

    def __post_init__(self) -> None:
        """Check the segments (at least one; finite length, weight and EA > 0) and the sea-bed friction."""
        if len(self.segments) == 0:
            raise InputError("segments", "a mooring line needs at least one segment")
        for i, s in enumerate(self.segments, start=1):
            for attr, label in (("length", "length_m"), ("weight", "submerged_weight_N_m"), ("EA", "EA_N")):
                v = getattr(s, attr)
                if not np.isfinite(v) or v <= 0.0:
                    raise InputError(f"segment {i}.{label}",
                                     f"must be a finite number > 0, got {v!r} (buoyant or massless "
                                     "segments are not supported by the catenary solver)")
            if not (np.isnan(s.mbl) or (np.isfinite(s.mbl) and s.mbl > 0.0)):
                raise InputError(f"segment {i}.MBL_N", f"must be a finite number > 0 or empty, got {s.mbl!r}")
        f = self.seabed_friction
        if not np.isfinite(f) or not 0.0 <= f <= MAX_SEABED_FRICTION:
            raise InputError("seabed_friction", f"must be in [0, {MAX_SEABED_FRICTION:g}], got {f!r}")

    @property
    def lengths(self) -> np.ndarray:
        """Unstretched segment lengths [m], anchor first."""
        return np.array([s.length for s in self.segments])

    @property
    def weights(self) -> np.ndarray:
        """Submerged weights per unit length [N/m], anchor first."""
        return np.array([s.weight for s in self.segments])

    @property
    def stiffnesses(self) -> np.ndarray:
        """Axial stiffnesses EA [N], anchor first."""
        return np.array([s.EA for s in self.segments])

    @property
    def mbls(self) -> np.ndarray:
        """Minimum breaking loads [N], anchor first (NaN where not given)."""
        return np.array([s.mbl for s in self.segments])

    @cached_property
    def total_length(self) -> float:
        """Unstretched length of the whole line [m]."""
        return float(self.lengths.sum())

    @cached_property
    def total_weight(self) -> float:
        """Submerged weight of the whole line [N]."""
        return float((self.lengths * self.weights).sum())

    @cached_property
    def segment_constants(self) -> tuple[tuple[float, float, float], ...]:
        """Per segment (length [m], weight w [N/m], EA [N]) as Python floats, anchor first.

        Computed once per line (the segments are frozen): the catenary solver's inner loop reads
        them thousands of times per equilibrium, where numpy's small-array overhead would dominate.
        """
        return tuple((float(s.length), float(s.weight), float(s.EA)) for s in self.segments)

    def with_friction(self, seabed_friction: float) -> "MooringLine":
        """Return the same segments with another sea-bed friction coefficient."""
        return MooringLine(self.segments, seabed_friction, self.name)


_REQUIRED = ("length_m", "submerged_weight_N_m", "EA_N")


def read_segments_csv(path: str | Path, seabed_friction: float = 0.0) -> MooringLine:
    """Read a line from a CSV like ``data/mpls20/mooring_line_segments.csv``.

    Parameters
    ----------
    path : str | Path
        The CSV: '#' comments; columns segment, type, length_m, diameter_m,
        mass_in_air_kg_m, added_mass_kg_m, submerged_weight_N_m, EA_N and optionally MBL_N
        (minimum breaking load [N]); segments numbered from the anchor.
    seabed_friction : float, optional
        Sea-bed friction coefficient mu.

    Returns
    -------
    MooringLine
        The mooring line.

    Raises
    ------
    InputError
        If the file is missing, holds no segment, lacks required columns or a value is not a
        number.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError("mooring file", f"{path} does not exist")
    with path.open(newline="") as fh:
        rows = [r for r in csv.DictReader(line for line in fh if not line.lstrip().startswith("#"))]
    return _line_from_rows(rows, str(path), seabed_friction)


def _line_from_rows(rows: list[dict], source: str, seabed_friction: float) -> MooringLine:
    if not rows:
        raise InputError(source, "no segment rows")
    missing = [c for c in _REQUIRED if c not in rows[0]]
    if missing:
        raise InputError(source, f"missing column(s) {', '.join(missing)}")
    if "segment" in rows[0]:
        rows = sorted(rows, key=lambda r: int(r["segment"]))

    def num(r: dict, key: str) -> float:
        try:
            return float(r.get(key, "nan") or "nan")
        except ValueError:
            raise InputError(f"{source}: {key}", f"not a number: {r.get(key)!r}") from None

    segs = tuple(Segment(length=num(r, "length_m"), weight=num(r, "submerged_weight_N_m"), EA=num(r, "EA_N"),
                         kind=r.get("type", ""), diameter=num(r, "diameter_m"),
                         mass=num(r, "mass_in_air_kg_m"), added_mass=num(r, "added_mass_kg_m"),
                         mbl=num(r, "MBL_N"))
                 for r in rows)
    return MooringLine(segs, seabed_friction, name=Path(source).stem)


#: The bundled line ``offload mooring`` uses when none is named (thesis Table 3.2).
DEFAULT_LINE = "mpls20"


def bundled_lines() -> list[str]:
    """Return the names of the bundled mooring lines: the data folders holding a ``mooring_line_segments.csv``.

    Returns
    -------
    list[str]
        The names.
    """
    root = resources.files("offload.data")
    return sorted(d.name for d in root.iterdir() if d.is_dir() and d.joinpath("mooring_line_segments.csv").is_file())


def bundled_line(name: str, seabed_friction: float = 0.0) -> MooringLine:
    """Return the bundled mooring line ``name`` (``data/NAME/mooring_line_segments.csv``; :func:`bundled_lines`).

    Parameters
    ----------
    name : str
        The line's name.
    seabed_friction : float, optional
        Sea-bed friction coefficient mu.

    Returns
    -------
    MooringLine
        The mooring line.

    Raises
    ------
    InputError
        If no bundled line has that name.
    """
    if name not in bundled_lines():
        raise InputError("line", f"unknown bundled line {name!r}; bundled: {bundled_lines()}, or give a CSV file "
                                 "of line segments")
    ref = resources.files("offload.data").joinpath(f"{name}/mooring_line_segments.csv")
    with resources.as_file(ref) as p:
        return read_segments_csv(p, seabed_friction)


def mpls20_line(seabed_friction: float = 0.0) -> MooringLine:
    """Return the MPLS20 turret line of thesis Table 3.2 (bundled ``data/mpls20/mooring_line_segments.csv``).

    Parameters
    ----------
    seabed_friction : float, optional
        Sea-bed friction coefficient mu.

    Returns
    -------
    MooringLine
        The mooring line.
    """
    return bundled_line(DEFAULT_LINE, seabed_friction)
