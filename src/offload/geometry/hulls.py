"""Parametric hulls of the MPLS20 vessels (SPEC S1, thesis Table 1.2) as Capytaine 3 panel meshes.

Three hulls: the FLNG terminal (barge-like, rounded bilges, raked spoon bow, Mooring Bay of two wings
at the stern), the LNGC (ship-shaped: fine entrance, parallel midbody, fuller run with a transom above
the waterline, bilge radius) and a box (the thesis's geometry variants). Vessel axes: x forward,
y to port, z up, origin on the centreline at the design waterline (z = 0).

How the meshes are built (docs/geometry.md): the hull is first a union of axis-aligned boxes on a
tensor grid (x stations, y and z lines, with a z line exactly at the waterline and at the bilge
tangents); the boundary faces of the occupied cells form a watertight, conforming quad surface with
outward normals. Every vertex is then moved by a smooth map: the square bilge corner onto a
quarter circle, and the ends onto the bow/stern shape (sections scaled by a waterline half-breadth
function, stations moved to follow the stem and stern profiles). A map of vertices keeps the
connectivity, so the surface stays watertight and conforming; panels that collapse on the stem line
become triangles or vanish. The waterline row is untouched (z = 0 exactly), so the wetted surface
is the set of faces below it, bounded by a closed waterline. One shape exponent (the fullness of the
ends) is tuned by a 1-D root find so that the mesh's displaced volume equals the required
displacement.
"""

from __future__ import annotations

import functools

import math
from abc import ABC, abstractmethod
from dataclasses import asdict, dataclass, field, fields
from typing import Callable

import capytaine as cpt
import numpy as np
from scipy.optimize import brentq

from offload.case.model import FIDELITY_LEVELS
from offload.errors import InputError, require_range
from offload.geometry.mesh_quality import merge_vertices, split_non_planar, surface_integrals

#: The wetted-panel counts (full hull, both halves) each fidelity level aims at; the levels are named
#: once, by the case schema (:data:`offload.case.model.FIDELITY_LEVELS`). "thesis" is the
#: thesis's discretisation (SPEC S1: 1,716 FLNG, 3,376 LNGC hull panels); the box uses the LNGC's.
FIDELITY_TARGET_PANELS: dict[str, dict[str, int]] = {
    "coarse": {"flng": 400, "lngc": 450, "box": 400},
    "standard": {"flng": 1550, "lngc": 2000, "box": 2000},
    "thesis": {"flng": 1716, "lngc": 3376, "box": 3376},
}

#: Relative tolerance of the displacement root find (the spec asks for 1 %).
_VOLUME_RTOL = 1e-6


def _check_positive(obj) -> None:
    for f in fields(obj):
        v = getattr(obj, f.name)
        if isinstance(v, (int, float)) and f.metadata.get("positive", False):
            require_range(f.name, v, 0.0, None, low_inclusive=False)


def _field(default: float, *, positive: bool = True):
    """Return a dataclass field with a default; ``positive`` marks it for the > 0 check of _check_positive."""
    return field(default=default, metadata={"positive": positive})


@dataclass(frozen=True)
class BoxHullParameters:
    """Rectangular box hull, origin at its middle on the waterline. Lengths in m.

    Defaults: the thesis's geometry variant 2, a box of the LNGC's outer dimensions (282 x 42 m,
    12 m draft, 26 m depth; 142,128 m3 displaced). ``bilge_radius`` 0 gives sharp edges and a
    displacement of exactly length x breadth x draft.
    """

    length: float = _field(282.0)
    breadth: float = _field(42.0)
    draft: float = _field(12.0)
    depth: float = _field(26.0)
    bilge_radius: float = _field(0.0, positive=False)

    def __post_init__(self):
        """Check the dimensions (positive, consistent)."""
        _check_positive(self)
        _check_common(self.breadth, self.draft, self.depth, self.bilge_radius)


@dataclass(frozen=True)
class LNGCHullParameters:
    """Ship-shaped LNG carrier (thesis Table 1.2). Lengths in m, volumes in m3.

    ``length``: length over all, from the stern (transom at deck) to the stem at deck; the bow lies
    ``bow_to_origin`` ahead of the origin (x = +134.62 m, stern at x = -147.38 m for MPLS20).
    ``entrance_length`` / ``run_length``: lengths of the fore and aft bodies whose waterlines narrow
    towards the stem / stern; between them the parallel midbody. ``stem_rake``: how far the stem at
    the keel lies aft of the stem at the deck (straight raked stem). ``stern_cutup``: how far the
    stern contour at the keel lies forward of the transom; ``transom_height``: lower edge of the
    transom above the waterline (the transom is dry at the design draft);
    ``transom_breadth_fraction``: transom half-breadth at deck as a fraction of breadth / 2.
    ``displacement``: volume below z = 0 that the fullness of the ends is tuned to.
    ``keel_fineness`` c in [0, 1): how much finer the end waterlines get from the waterline to the
    keel (the ends' fullness exponent scales with 1 + c z/T): with the displacement fixed, a larger c
    gives V-shaped end sections under a fuller waterplane, so a larger BM. ``flare`` f in [0, 1]: how much
    fuller the end waterlines get from the waterline to the deck (exponent x (1 + f z/freeboard)).

    The defaults are the MPLS20 carrier. The hull lines are not published; the fine, V-shaped ends
    under a full waterplane (C_wp 0.87, KM 18.9 m; 19.3 m on the coarse mesh) were chosen because
    they reproduce both roll figures of the thesis's RAOs with Table A.3's mass data (solid filling 0.43 rad/s, thesis 0.44;
    30 % fresh water 0.34, thesis 0.32), where the earlier U-shaped ends (c = 0.4, KM 17.2 m) gave
    0.30 and 0.15 rad/s (docs/mpls20-results.md). No flare above the full waterline, so that the bow
    clears the FLNG's 40 m Mooring Bay notch by 5 m (:func:`mooring_bay_clearance`).
    """

    length: float = _field(282.0)
    breadth: float = _field(42.0)
    draft: float = _field(12.0)
    depth: float = _field(26.0)
    displacement: float = _field(103921.0)
    bow_to_origin: float = _field(134.62)
    bilge_radius: float = _field(2.5, positive=False)
    entrance_length: float = _field(110.0)
    run_length: float = _field(90.0)
    stem_rake: float = _field(8.0, positive=False)
    stern_cutup: float = _field(10.0, positive=False)
    transom_height: float = _field(2.0)
    transom_breadth_fraction: float = _field(0.75, positive=False)
    keel_fineness: float = _field(0.9, positive=False)
    flare: float = _field(0.0, positive=False)

    def __post_init__(self):
        """Check the dimensions (positive, consistent)."""
        _check_positive(self)
        _check_common(self.breadth, self.draft, self.depth, self.bilge_radius)
        require_range("keel_fineness", self.keel_fineness, 0.0, 1.0, high_inclusive=False)
        require_range("flare", self.flare, 0.0, 1.0)
        if self.entrance_length + self.run_length >= self.length:
            raise InputError("entrance_length", f"entrance_length + run_length must be < length "
                                                f"({self.length:g} m), got {self.entrance_length + self.run_length:g} m")
        require_range("bow_to_origin", self.bow_to_origin, 0.0, self.length, low_inclusive=False,
                      high_inclusive=False)
        require_range("stem_rake", self.stem_rake, 0.0, 0.5 * self.entrance_length)
        require_range("stern_cutup", self.stern_cutup, 0.0, 0.5 * self.run_length)
        require_range("transom_height", self.transom_height, 0.0, self.depth - self.draft,
                      low_inclusive=False, high_inclusive=False)
        require_range("transom_breadth_fraction", self.transom_breadth_fraction, 0.0, 1.0, high_inclusive=False)


@dataclass(frozen=True)
class FLNGHullParameters:
    """Barge-like FLNG terminal with a spoon bow and the Mooring Bay (thesis Table 1.2, Fig. 1.5).

    ``length``: hull length at deck from the stern (x = -length/2) to the bow (x = +length/2); the
    origin is in its middle. ``bow_length``: length of the bow (at deck) over which the waterlines
    round off; ``forefoot_fraction``: length of the flat bottom's rounded nose as a fraction of
    ``bow_length`` (the spoon profile rises from it, elliptically, to the stem at deck).
    The Mooring Bay: two wings of full depth reaching ``mooring_bay_length`` aft of the stern, one on
    each side, leaving a notch ``notch_width`` wide on the centreline for the LNGC's bow.
    ``displacement``: volume below z = 0 (wings included) that the bow's fullness is tuned to.

    The bow's form (all dimensionless; the defaults are the MPLS20 bow of the bundled case, its mesh
    unchanged to the bit). ``stem_profile`` n >= 1: the profile of the stem from the forefoot's nose
    at the keel to the stem at deck is the superellipse quadrant (1 - eta^n)^(1/n) (2: elliptic
    spoon, tangent to the bottom; 1: a straight stem raked atan((1 - k0) L_bow / depth) from the
    vertical). ``entrance_sharpness`` e in [0, 1]: the waterlines are y = B/2 (1 - u^p)^(q/p) with
    q = 1 + e (p - 1): 0 a superellipse, which meets the centreline square (a blunt, round nose);
    1 the parabola-like y = B/2 (1 - u^p), which meets it at the finite half-angle
    atan(p B / (2 L_tip)) (a fine entrance). ``keel_fineness`` c in (-1, 1): the waterlines' exponent
    scales with 1 + c z/T below the waterline (c > 0 finer towards the keel, V-shaped bow sections;
    c < 0 fuller towards the keel, the sections flared inwards under the waterline, bulb-like).
    ``flare`` f in [0, 5]: the exponent scales with 1 + f z/freeboard above the waterline (fuller
    waterlines towards the deck: the bow sections flare outwards).
    """

    length: float = _field(360.0)
    breadth: float = _field(65.0)
    draft: float = _field(12.0)
    depth: float = _field(33.0)
    displacement: float = _field(275087.0)
    bilge_radius: float = _field(3.0, positive=False)
    bow_length: float = _field(45.0)
    forefoot_fraction: float = _field(0.4, positive=False)
    mooring_bay_length: float = _field(40.0, positive=False)
    notch_width: float = _field(40.0)
    stem_profile: float = _field(2.0)
    entrance_sharpness: float = _field(0.0, positive=False)
    keel_fineness: float = _field(0.3, positive=False)
    flare: float = _field(0.5, positive=False)

    def __post_init__(self):
        """Check the dimensions (positive, consistent)."""
        _check_positive(self)
        _check_common(self.breadth, self.draft, self.depth, self.bilge_radius)
        require_range("bow_length", self.bow_length, 0.0, 0.5 * self.length, low_inclusive=False)
        require_range("forefoot_fraction", self.forefoot_fraction, 0.0, 1.0, high_inclusive=False)
        require_range("mooring_bay_length", self.mooring_bay_length, 0.0, None)
        require_range("stem_profile", self.stem_profile, 1.0, 8.0)
        require_range("entrance_sharpness", self.entrance_sharpness, 0.0, 1.0)
        require_range("keel_fineness", self.keel_fineness, -1.0, 1.0, low_inclusive=False, high_inclusive=False)
        require_range("flare", self.flare, 0.0, 5.0)
        if self.mooring_bay_length > 0:
            require_range("notch_width", self.notch_width, 0.0,
                          self.breadth - 2.0 * self.bilge_radius - 2.0, low_inclusive=False,
                          high_inclusive=False)


HULL_KINDS: dict[str, type] = {}  # filled below: "flng", "lngc", "box" -> parameter dataclass


def hull_parameters(kind: str, values: dict | None = None, *, prefix: str = ""):
    """Return the parameter dataclass of hull ``kind`` from a mapping of field names.

    Omitted fields keep their MPLS20 defaults.

    Parameters
    ----------
    kind : str
        ``"flng"``, ``"lngc"`` or ``"box"``.
    values : dict | None, optional
        Field name -> value (lengths in m, form factors dimensionless), e.g. a case-file TOML table.
    prefix : str, optional
        Prefix of the field names in errors.

    Returns
    -------
    object
        The hull's parameters.

    Raises
    ------
    InputError
        Whose field is ``prefix + name``, for an unknown kind, an unknown or invalid field.
    """
    if kind not in HULL_KINDS:
        raise InputError(f"{prefix}kind", f"must be one of {', '.join(HULL_KINDS)}, got {kind!r}")
    cls = HULL_KINDS[kind]
    values = dict(values or {})
    known = {f.name for f in fields(cls)}
    unknown = sorted(set(values) - known)
    if unknown:
        raise InputError(f"{prefix}{unknown[0]}", f"unknown field for a {kind} hull; allowed: {', '.join(sorted(known))}")
    try:
        return cls(**values)
    except InputError as exc:
        raise InputError(f"{prefix}{exc.field}", str(exc).split(": ", 1)[1]) from None


def _check_common(breadth: float, draft: float, depth: float, bilge_radius: float) -> None:
    require_range("bilge_radius", bilge_radius, 0.0, None)
    if depth <= draft:
        raise InputError("depth", f"must exceed the draft ({draft:g} m), got {depth:g} m")
    if bilge_radius >= min(draft, 0.5 * breadth):
        raise InputError("bilge_radius", f"must be < min(draft, breadth/2) = {min(draft, 0.5 * breadth):g} m, "
                                         f"got {bilge_radius:g} m")


HULL_KINDS.update(flng=FLNGHullParameters, lngc=LNGCHullParameters, box=BoxHullParameters)


@dataclass(frozen=True)
class HullParticulars:
    """Main particulars of a meshed hull at its design draft (all from the wetted mesh).

    Lengths in m, areas in m2, volume in m3. ``block_coefficient`` = displacement /
    (length_waterline x breadth x draft), ``length_waterline`` the overall x extent of the waterplane
    (for the FLNG including the Mooring Bay wings). ``center_of_buoyancy`` and ``center_of_flotation``
    are in vessel axes; ``keel_to_buoyancy`` (KB) = z_B + draft. ``fullness``: the tuned shape
    exponent of the ends (None for the box). Panel counts: ``wetted_panels`` for the full hull (both
    halves), ``wetted_panels_half`` for the stored half, ``closed_panels`` for the full closed hull;
    ``split_cells``: wetted grid cells (full hull) warped out of plane by the end map and split into
    two flat triangles, so that ``wetted_panels - split_cells`` is the number of grid cells, which the
    fidelity levels target.
    """

    displacement: float
    block_coefficient: float
    waterplane_area: float
    center_of_buoyancy: tuple[float, float, float]
    center_of_flotation: tuple[float, float]
    keel_to_buoyancy: float
    wetted_surface_area: float
    length_overall: float
    length_waterline: float
    breadth: float
    draft: float
    depth: float
    wetted_panels: int
    wetted_panels_half: int
    closed_panels: int
    fullness: float | None
    split_cells: int = 0

    def as_dict(self) -> dict:
        """Return the parameters as a plain-Python dict (JSON-serialisable)."""
        d = asdict(self)
        d["center_of_buoyancy"] = list(self.center_of_buoyancy)
        d["center_of_flotation"] = list(self.center_of_flotation)
        return d


@dataclass(frozen=True)
class HullMesh:
    """A meshed hull.

    ``wetted``: the surface below z = 0, no lid, a ReflectionSymmetricMesh about y = 0 storing the
    port half. ``closed``: the full hull up to the deck, a plain Mesh (large-angle stability).
    ``lid``: the waterplane z = 0 inside the waterline, panelled on the same grid so that it meets
    the waterline exactly, normals down; pass it as ``lid_mesh`` for irregular-frequency removal
    (it covers the whole waterplane, unlike ``Mesh.generate_lid``, which leaves out a margin about
    one lid panel wide along the waterline). Every panel is flat: grid cells that the end map warps
    are split into two triangles (:func:`~offload.geometry.mesh_quality.split_non_planar`). Plus the
    :class:`HullParticulars`, the parameters it was built from and the target panel size [m].
    """

    name: str
    wetted: cpt.ReflectionSymmetricMesh
    closed: cpt.Mesh
    lid: cpt.ReflectionSymmetricMesh
    particulars: HullParticulars
    parameters: BoxHullParameters | LNGCHullParameters | FLNGHullParameters
    panel_size: float


# --------------------------------------------------------------------------------------------------
# grid of boxes and its boundary surface
# --------------------------------------------------------------------------------------------------

def _divide(a: float, b: float, h: float, n_min: int = 1) -> np.ndarray:
    """Points from a to b (inclusive) with spacing at most h."""
    n = max(n_min, int(math.ceil((b - a) / h - 1e-9)))
    return np.linspace(a, b, n + 1)


def _join(*parts: np.ndarray) -> np.ndarray:
    """Concatenate consecutive point sets sharing their end points."""
    out = [parts[0]]
    for p in parts[1:]:
        out.append(p[1:])
    return np.concatenate(out)


def _box_union_surface(xg: np.ndarray, yg: np.ndarray, zg: np.ndarray, occupied: np.ndarray,
                       skip_y0: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Boundary quads of the union of occupied grid cells, oriented outward.

    ``occupied[i, j, k]`` marks cell [xg[i], xg[i+1]] x [yg[j], yg[j+1]] x [zg[k], zg[k+1]]. Faces on
    the plane y = yg[0] are omitted when ``skip_y0`` (the symmetry plane of a half hull). Returns the
    grid-point coordinates (n, 3) and faces (m, 4); the right-hand rule on each face's vertex order
    gives the outward normal.
    """
    nx, ny, nz = occupied.shape
    sy, sz = nz + 1, 1
    sx = (ny + 1) * (nz + 1)
    occ = np.pad(occupied, 1, constant_values=False)
    faces = []
    # x-faces: between cells i-1 and i along x, at grid plane i
    d = occ[1:, 1:-1, 1:-1].astype(int) - occ[:-1, 1:-1, 1:-1].astype(int)  # (nx+1, ny, nz)
    for sign in (-1, 1):  # -1: occupied behind (normal +x); +1: occupied ahead (normal -x)
        i, j, k = np.nonzero(d == sign)
        v0 = i * sx + j * sy + k * sz
        quad = np.stack([v0, v0 + sy, v0 + sy + sz, v0 + sz], axis=1)  # normal +x
        faces.append(quad if sign == -1 else quad[:, ::-1])
    d = occ[1:-1, 1:, 1:-1].astype(int) - occ[1:-1, :-1, 1:-1].astype(int)  # (nx, ny+1, nz)
    for sign in (-1, 1):
        i, j, k = np.nonzero(d == sign)
        keep = j > 0 if skip_y0 else np.ones_like(j, dtype=bool)
        i, j, k = i[keep], j[keep], k[keep]
        v0 = i * sx + j * sy + k * sz
        quad = np.stack([v0, v0 + sz, v0 + sz + sx, v0 + sx], axis=1)  # normal +y
        faces.append(quad if sign == -1 else quad[:, ::-1])
    d = occ[1:-1, 1:-1, 1:].astype(int) - occ[1:-1, 1:-1, :-1].astype(int)  # (nx, ny, nz+1)
    for sign in (-1, 1):
        i, j, k = np.nonzero(d == sign)
        v0 = i * sx + j * sy + k * sz
        quad = np.stack([v0, v0 + sx, v0 + sx + sy, v0 + sy], axis=1)  # normal +z
        faces.append(quad if sign == -1 else quad[:, ::-1])
    faces = np.concatenate(faces)
    X, Y, Z = np.meshgrid(xg, yg, zg, indexing="ij")
    points = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
    return points, faces


def _lid_faces(occupied: np.ndarray, zg: np.ndarray) -> np.ndarray:
    """Return the quads of the grid plane z = 0 over the occupied columns, normals pointing down.

    Normals point down (-z), as Capytaine expects of a lid (``Mesh.with_normal_vector_going_down``).
    """
    nx, ny, nz = occupied.shape
    k0 = int(np.flatnonzero(zg == 0.0)[0])
    sy, sx = nz + 1, (ny + 1) * (nz + 1)
    i, j = np.nonzero(occupied[:, :, k0 - 1])
    v0 = i * sx + j * sy + k0
    return np.stack([v0, v0 + sy, v0 + sx + sy, v0 + sx], axis=1)


def _round_corner(y: np.ndarray, z: np.ndarray, half_breadth: float, keel: float, r: float):
    """Map the square bilge corner [hb - r, hb] x [keel, keel + r] onto a quarter disc of radius r.

    Points on the square's outer L (bottom and side) go to the quarter circle, at the same fraction
    of girth; inner points on smaller L's go to smaller concentric arcs; the map is the identity on
    the square's inner edges, so it is continuous with the unmapped surface.
    """
    if r <= 0:
        return y, z
    yc, zc = half_breadth - r, keel + r
    a = np.abs(y) - yc  # outward from the bilge centre
    c = zc - z  # downward from the bilge centre
    inside = (a > 0) & (c > 0)
    if not np.any(inside):
        return y, z
    aa, cc = a[inside], c[inside]
    rho = np.maximum(aa, cc)
    s = np.where(cc >= aa, aa, 2.0 * rho - cc)  # girth from the bottom end of the L of size rho
    theta = 0.5 * np.pi * s / (2.0 * rho)
    y = y.copy()
    z = z.copy()
    y[inside] = np.sign(y[inside]) * (yc + rho * np.sin(theta))
    z[inside] = zc - rho * np.cos(theta)
    return y, z


def _finish(points: np.ndarray, faces: np.ndarray, mapping: Callable[[np.ndarray], np.ndarray]):
    """Map grid points, merge coincident vertices, turn collapsed quads into triangles, drop empty faces.

    Returns vertices (n, 3) and faces (m, 4) (a triangle repeats its last vertex).
    """
    vertices, faces = merge_vertices(mapping(points), faces, tol=1e-9)
    # rotate each face so that a repeated vertex pair, if any, sits at positions 2-3
    f = faces.copy()
    for _ in range(3):
        rep = (f == np.roll(f, -1, axis=1))
        need = rep.any(axis=1) & ~rep[:, 2]
        f[need] = np.roll(f[need], 1, axis=1)
    srt = np.sort(f, axis=1)
    n_unique = 1 + np.count_nonzero(np.diff(srt, axis=1), axis=1)
    f = f[n_unique >= 3]
    p = vertices[f]
    area = 0.5 * (np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
                  + np.linalg.norm(np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]), axis=1))
    scale = np.max(np.ptp(vertices, axis=0))
    # faces lying in the centreline plane come from an end face collapsed onto a curved stem or
    # stern contour: they are not part of the hull (their mirror image would duplicate them)
    on_centreline = np.abs(p[:, :, 1]).max(axis=1) <= 1e-9
    keep = (area > 1e-12 * scale**2) & ~on_centreline
    return merge_vertices(vertices, f[keep], tol=1e-9)


def _to_capytaine(vertices: np.ndarray, faces: np.ndarray, name: str) -> cpt.Mesh:
    face_list = [row[:3] if row[2] == row[3] else row for row in faces.tolist()]
    return cpt.Mesh(vertices, face_list, name=name, auto_clean=False, auto_check=False)


def _mirror(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Both halves of a port half-surface (mirrored about y = 0, orientation restored).

    A mirrored face is reversed about its first vertex, (0, 3, 2, 1) for a quad and (0, 2, 1, 1) for a
    triangle, so that a non-planar quad keeps its 0-2 diagonal and the mirror image of its
    triangulated surface is exact.
    """
    mv = vertices * np.array([1.0, -1.0, 1.0])
    tri = faces[:, 2] == faces[:, 3]
    mf = np.where(tri[:, None], faces[:, [0, 2, 1, 1]], faces[:, [0, 3, 2, 1]])
    return merge_vertices(np.concatenate([vertices, mv]), np.concatenate([faces, mf + len(vertices)]), tol=1e-9)


def exact_full_mesh(mesh) -> cpt.Mesh:
    """Return the plain Capytaine ``Mesh`` of a y = 0 ``ReflectionSymmetricMesh``.

    Its half and the half's exact mirror image, each mirrored face reversed about its first
    vertex (:func:`_mirror`).

    Not ``mesh.merged()``: Capytaine 3.0 mirrors a face as ``face[::-1]``, which starts it at
    its last vertex, and measures a panel's radius (its switch between exact and one-point
    integration of the Green function) from face[0], and a warped quad's centre from the
    face[0]-face[2] split: the merged mesh is then not the discretisation the symmetric solve
    uses (1e-4-1e-3 of the coarse LNGC's coefficients with flat panels, docs/geometry.md). With
    flat panels this mesh solves to round-off as the symmetric one does
    (tests/geometry/test_mesh_quality.py).

    Parameters
    ----------
    mesh
        A Capytaine mesh.

    Returns
    -------
    cpt.Mesh
        The full mesh; a mesh without the y = 0 symmetry is returned as it is.
    """
    if getattr(mesh, "plane", None) != "xOz":
        return mesh
    half = mesh.half
    vertices, faces = _mirror(np.asarray(half.vertices, float), np.asarray(half.faces, np.int64))
    return _to_capytaine(vertices, faces, f"full_{mesh.name}")


# --------------------------------------------------------------------------------------------------
# the three hull shapes: grid + vertex map with one fullness parameter
# --------------------------------------------------------------------------------------------------

def _z_grid(draft: float, freeboard: float, r: float, h: float, extra_above: tuple[float, ...] = ()) -> np.ndarray:
    nb = max(2, int(math.ceil(0.25 * math.pi * r / h))) if r > 0 else 0
    below = (_join(np.linspace(-draft, -draft + r, nb + 1), _divide(-draft + r, 0.0, h))
             if r > 0 else _divide(-draft, 0.0, h))
    marks = sorted({0.0, *[e for e in extra_above if 0 < e < freeboard], freeboard})
    above = [np.array([0.0])]
    for a, b in zip(marks[:-1], marks[1:]):
        above.append(_divide(a, b, 1.5 * h)[1:])
    return np.concatenate([below, *above])


def _y_grid(half_breadth: float, r: float, h: float, marks: tuple[float, ...] = ()) -> np.ndarray:
    nb = max(2, int(math.ceil(0.25 * math.pi * r / h))) if r > 0 else 0
    inner = sorted({0.0, *[m for m in marks if 0 < m < half_breadth - r], half_breadth - r})
    parts = [_divide(a, b, h) for a, b in zip(inner[:-1], inner[1:])]
    if r > 0:
        parts.append(np.linspace(half_breadth - r, half_breadth, nb + 1))
    return _join(*parts)


class _Shape(ABC):
    """A hull as grid + vertex map; ``points(h)`` and ``mapped(points, fullness)``."""

    kind: str
    bracket: tuple[float, float] | None = None  # range of the fullness parameter
    nominal: float | None = None  # a typical fullness, for counting panels

    @abstractmethod
    def grid(self, h: float):
        """Return the box grid of the hull at panel size ``h`` [m]."""

    @abstractmethod
    def mapping(self, fullness: float | None) -> Callable[[np.ndarray], np.ndarray]:
        """Return the map of grid vertices onto the hull surface at a fullness."""


class _BoxShape(_Shape):
    kind = "box"

    def __init__(self, p: BoxHullParameters):
        self.p = p

    def grid(self, h):
        p = self.p
        xg = _divide(-0.5 * p.length, 0.5 * p.length, h)
        yg = _y_grid(0.5 * p.breadth, p.bilge_radius, h)
        zg = _z_grid(p.draft, p.depth - p.draft, p.bilge_radius, h)
        occ = np.ones((len(xg) - 1, len(yg) - 1, len(zg) - 1), bool)
        return (*_box_union_surface(xg, yg, zg, occ), _lid_faces(occ, zg))

    def mapping(self, fullness):
        p = self.p

        def m(pts):
            y, z = _round_corner(pts[:, 1], pts[:, 2], 0.5 * p.breadth, -p.draft, p.bilge_radius)
            return np.stack([pts[:, 0], y, z], axis=1)
        return m


class _LNGCShape(_Shape):
    """LNGC: waterline half-breadth b = B/2 * s(t, z).

    Entrance (t from 0 at the stem to 1 at the parallel midbody): s = 1 - (1 - t)^p_e(z). Run (t from
    0 at the stern contour to 1 at the midbody): s = tau(z) + (1 - tau(z)) (1 - (1 - t)^p_r(z)), tau
    the transom's half-breadth fraction (0 below the transom). Exponents p = fullness x p0 x (1 +
    c z/T) below the waterline (c = ``keel_fineness``: finer towards the keel) and x (1 + f
    z/freeboard) above it (f = ``flare``: fuller towards the deck), at least 1. The stem is
    straight and raked by ``stem_rake``; the stern contour below the
    transom curves forward by up to ``stern_cutup`` at the keel.
    """

    kind = "lngc"
    bracket = (0.3, 6.0)
    nominal = 1.0
    P_ENTRANCE = 1.75  # base exponents: the run is fuller than the entrance at the waterline
    P_RUN = 2.25

    def __init__(self, p: LNGCHullParameters):
        self.p = p
        self.x_fwd = p.bow_to_origin
        self.x_aft = p.bow_to_origin - p.length
        self.x_m1 = self.x_aft + p.run_length
        self.x_m2 = self.x_fwd - p.entrance_length
        self.freeboard = p.depth - p.draft

    def grid(self, h):
        p = self.p
        xg = _join(_divide(self.x_aft, self.x_m1, h), _divide(self.x_m1, self.x_m2, h),
                   _divide(self.x_m2, self.x_fwd, h))
        yg = _y_grid(0.5 * p.breadth, p.bilge_radius, h)
        zg = _z_grid(p.draft, self.freeboard, p.bilge_radius, h, extra_above=(p.transom_height,))
        occ = np.ones((len(xg) - 1, len(yg) - 1, len(zg) - 1), bool)
        return (*_box_union_surface(xg, yg, zg, occ), _lid_faces(occ, zg))

    def _exponent(self, p0: float, fullness: float, z: np.ndarray) -> np.ndarray:
        T, F = self.p.draft, self.freeboard
        factor = np.where(z < 0, 1.0 + self.p.keel_fineness * z / T, 1.0 + self.p.flare * z / F)
        return np.maximum(1.0, fullness * p0 * factor)

    def mapping(self, fullness):
        p = self.p
        hb = 0.5 * p.breadth
        height = p.depth  # keel to deck

        def m(pts):
            X = pts[:, 0]
            y, z = _round_corner(pts[:, 1], pts[:, 2], hb, -p.draft, p.bilge_radius)
            deck = self.freeboard
            stem = self.x_fwd - p.stem_rake * (deck - z) / height
            zt = p.transom_height
            under = np.clip((zt - z) / (zt + p.draft), 0.0, 1.0)
            stern = self.x_aft + p.stern_cutup * np.sqrt(under)
            tau = np.where(z > zt, p.transom_breadth_fraction * np.sqrt(np.clip((z - zt) / (deck - zt), 0, 1)), 0.0)
            x = X.copy()
            s = np.ones_like(X)
            ent = X > self.x_m2
            t = (self.x_fwd - X[ent]) / p.entrance_length
            x[ent] = self.x_m2 + (1.0 - t) * (stem[ent] - self.x_m2)
            s[ent] = 1.0 - (1.0 - t) ** self._exponent(self.P_ENTRANCE, fullness, z[ent])
            run = X < self.x_m1
            t = (X[run] - self.x_aft) / p.run_length
            x[run] = self.x_m1 - (1.0 - t) * (self.x_m1 - stern[run])
            tr = tau[run]
            s[run] = tr + (1.0 - tr) * (1.0 - (1.0 - t) ** self._exponent(self.P_RUN, fullness, z[run]))
            return np.stack([x, y * s, z], axis=1)
        return m


class _FLNGShape(_Shape):
    """FLNG: box hull with the Mooring Bay wings; spoon bow over ``bow_length``.

    In the bow (u from 0 at its start to 1 at the stem) the waterline is y = B/2 (1 - u^p)^(q/p),
    q = 1 + e (p - 1) (e = ``entrance_sharpness``; 0: a superellipse), ending at x_tip(z) = x_b +
    L_bow [k0 + (1 - k0) (1 - eta^n)^(1/n)], eta = (deck - z) / depth: a spoon profile from the flat
    bottom's nose (k0 = forefoot fraction) up to the stem at deck (n = ``stem_profile``; 2:
    elliptic). p = fullness x (1 + c z/T) below the waterline (c = ``keel_fineness``, 0.3) and
    x (1 + f z/freeboard) above it (f = ``flare``, 0.5: rounder waterlines higher up), at least 1.
    """

    kind = "flng"
    bracket = (1.0, 12.0)
    nominal = 2.0

    def __init__(self, p: FLNGHullParameters):
        self.p = p
        self.x_stern = -0.5 * p.length
        self.x_bow_start = 0.5 * p.length - p.bow_length
        self.freeboard = p.depth - p.draft

    def grid(self, h):
        p = self.p
        hb = 0.5 * p.breadth
        # bow stations clustered towards the stem: u = sin(pi/2 s), equal arc length on an ellipse
        quarter = 0.25 * math.pi * (0.8 * p.bow_length + hb)
        n_bow = max(3, int(math.ceil(quarter / h)))
        u = np.sin(0.5 * np.pi * np.linspace(0.0, 1.0, n_bow + 1))
        x_bow = self.x_bow_start + p.bow_length * u
        parts = []
        if p.mooring_bay_length > 0:
            parts.append(_divide(self.x_stern - p.mooring_bay_length, self.x_stern, h))
        parts += [_divide(self.x_stern, self.x_bow_start, h), x_bow]
        xg = _join(*parts)
        w_in = 0.5 * p.notch_width
        yg = _y_grid(hb, p.bilge_radius, h, marks=(w_in,) if p.mooring_bay_length > 0 else ())
        zg = _z_grid(p.draft, self.freeboard, p.bilge_radius, h)
        occ = np.ones((len(xg) - 1, len(yg) - 1, len(zg) - 1), bool)
        if p.mooring_bay_length > 0:
            xc = 0.5 * (xg[1:] + xg[:-1])
            yc = 0.5 * (yg[1:] + yg[:-1])
            notch = (xc[:, None] < self.x_stern) & (yc[None, :] < w_in)
            occ[notch] = False
        return (*_box_union_surface(xg, yg, zg, occ), _lid_faces(occ, zg))

    def mapping(self, fullness):
        p = self.p
        hb = 0.5 * p.breadth
        deck = self.freeboard

        def m(pts):
            X = pts[:, 0]
            y, z = _round_corner(pts[:, 1], pts[:, 2], hb, -p.draft, p.bilge_radius)
            x = X.copy()
            s = np.ones_like(X)
            bow = X > self.x_bow_start
            u = (X[bow] - self.x_bow_start) / p.bow_length
            zb = z[bow]
            eta = np.clip((deck - zb) / p.depth, 0.0, 1.0)
            n = p.stem_profile
            # numpy's ** takes its square and square-root paths for n = 2: the default bow is the
            # elliptic spoon to the bit (tests/geometry/test_hulls.py holds its mesh's hash)
            tip = p.bow_length * (p.forefoot_fraction + (1 - p.forefoot_fraction) * (1.0 - eta**n) ** (1.0 / n))
            x[bow] = self.x_bow_start + u * tip
            expo = np.maximum(1.0, fullness * np.where(zb < 0, 1.0 + p.keel_fineness * zb / p.draft,
                                                       1.0 + p.flare * zb / deck))
            outer = (1.0 + p.entrance_sharpness * (expo - 1.0)) / expo
            s[bow] = np.clip(1.0 - u**expo, 0.0, 1.0) ** outer
            return np.stack([x, y * s, z], axis=1)
        return m


def _shape_for(params) -> _Shape:
    if isinstance(params, FLNGHullParameters):
        return _FLNGShape(params)
    if isinstance(params, LNGCHullParameters):
        return _LNGCShape(params)
    if isinstance(params, BoxHullParameters):
        return _BoxShape(params)
    raise InputError("hull", f"unknown hull parameters type {type(params).__name__}")


def _wetted(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    zc = vertices[faces][:, :, 2].max(axis=1)
    return merge_vertices(vertices, faces[zc <= 1e-9], tol=1e-9)


def _wetted_area_estimate(params) -> float:
    L = params.length + getattr(params, "mooring_bay_length", 0.0)
    return L * (params.breadth + 2.0 * params.draft)


def panel_size_for(params, fidelity: str | float) -> float:
    """Return the target panel size [m] for a fidelity level ("coarse", "standard", "thesis") or a size in m.

    A level is turned into a size whose mesh has about :data:`FIDELITY_TARGET_PANELS` wetted
    panels (full hull): a first guess from the wetted area, then two corrections by the measured
    count (the count scales as 1/size^2).

    Parameters
    ----------
    params
        The hull's parameters.
    fidelity : str | float
        A level name or a panel size [m].

    Returns
    -------
    float
        Panel size [m].

    Raises
    ------
    InputError
        If ``fidelity`` is neither a level nor a positive size.
    """
    shape = _shape_for(params)
    if not isinstance(fidelity, str):
        return require_range("panel_size", fidelity, 0.05 * params.draft, params.length / 4.0,
                             low_inclusive=True)
    if fidelity not in FIDELITY_TARGET_PANELS:
        raise InputError("fidelity", f"must be one of {', '.join(FIDELITY_LEVELS)} or a panel size in m, got {fidelity!r}")
    target = FIDELITY_TARGET_PANELS[fidelity][shape.kind]
    h = math.sqrt(_wetted_area_estimate(params) / target)
    for _ in range(3):
        pts, faces, _ = shape.grid(h)
        v, f = _finish(pts, faces, shape.mapping(shape.nominal))
        count = 2 * len(_wetted(v, f)[1])
        h *= math.sqrt(count / target)
    return h


@functools.lru_cache(maxsize=32)
def build_hull(params: BoxHullParameters | LNGCHullParameters | FLNGHullParameters,
               fidelity: str | float = "standard", *, name: str | None = None) -> HullMesh:
    """Mesh a parametric hull at a fidelity level or target panel size [m]; see :class:`HullMesh`.

    For the LNGC and FLNG the fullness exponent of the ends is tuned (Brent's method) until the
    wetted mesh displaces ``params.displacement`` to a relative 1e-6. Kept per (parameters,
    fidelity, name), like :func:`offload.sloshing.hydrodynamics.solve_tank`: a run meshes each hull
    once instead of at every stage (64 times at standard fidelity, 0.6 s each); the meshes are not
    changed in place anywhere.

    Parameters
    ----------
    params : BoxHullParameters | LNGCHullParameters | FLNGHullParameters
        The hull's parameters.
    fidelity : str | float, optional
        A level name or a panel size [m].
    name : str | None, optional
        The hull's name; default its kind.

    Returns
    -------
    HullMesh
        The closed and wetted meshes, the lid and the hull's particulars.

    Raises
    ------
    InputError
        On field ``displacement`` if no fullness in the allowed range reaches it, or for an
        unknown parameters type or fidelity.
    """
    shape = _shape_for(params)
    name = name or shape.kind
    h = panel_size_for(params, fidelity)
    pts, faces, lid_faces = shape.grid(h)

    def half_volume(fullness):
        wv, wf = _wetted(*split_non_planar(*_finish(pts, faces, shape.mapping(fullness))))
        return 2.0 * surface_integrals(wv, wf).volume

    fullness = None
    if shape.bracket is not None:
        target = params.displacement
        lo, hi = shape.bracket
        v_lo, v_hi = half_volume(lo), half_volume(hi)
        if not (v_lo <= target <= v_hi):
            raise InputError("displacement", f"{target:g} m3 cannot be reached with these main dimensions: the "
                                             f"hull shape gives {v_lo:.6g} to {v_hi:.6g} m3")
        fullness = brentq(lambda q: half_volume(q) / target - 1.0, lo, hi, xtol=1e-10, rtol=1e-12,
                          maxiter=200)
        if abs(half_volume(fullness) / target - 1.0) > _VOLUME_RTOL:
            raise InputError("displacement", "fullness root find did not converge")

    v_cells, f_cells = _finish(pts, faces, shape.mapping(fullness))
    # flat panels only: Capytaine's mirror of a warped quad is another discretisation of it
    v_half, f_half = split_non_planar(v_cells, f_cells)
    wv, wf = _wetted(v_half, f_half)
    full_v, full_f = _mirror(v_half, f_half)
    wet_full_v, wet_full_f = _mirror(wv, wf)

    lv, lf = _finish(pts, lid_faces, shape.mapping(fullness))
    lid = cpt.ReflectionSymmetricMesh(_to_capytaine(lv, lf, f"{name}_lid_half"), plane="xOz", name=f"{name}_lid")
    wetted = cpt.ReflectionSymmetricMesh(_to_capytaine(wv, wf, f"{name}_wetted_half"), plane="xOz",
                                         name=f"{name}_wetted")
    closed = _to_capytaine(full_v, full_f, f"{name}_closed")

    integ = surface_integrals(wet_full_v, wet_full_f)
    wl = wet_full_v[np.abs(wet_full_v[:, 2]) < 1e-9]
    lwl = float(wl[:, 0].max() - wl[:, 0].min())
    loa = float(full_v[:, 0].max() - full_v[:, 0].min())
    cob = integ.volume_centroid
    part = HullParticulars(
        displacement=integ.volume,
        block_coefficient=integ.volume / (lwl * params.breadth * params.draft),
        waterplane_area=integ.waterplane_area,
        center_of_buoyancy=(float(cob[0]), 0.0, float(cob[2])),
        center_of_flotation=(float(integ.waterplane_centroid[0]), 0.0),
        keel_to_buoyancy=float(cob[2] + params.draft),
        wetted_surface_area=integ.area,
        length_overall=loa,
        length_waterline=lwl,
        breadth=float(full_v[:, 1].max() - full_v[:, 1].min()),
        draft=float(-full_v[:, 2].min()),
        depth=float(full_v[:, 2].max() - full_v[:, 2].min()),
        wetted_panels=2 * len(wf),
        wetted_panels_half=len(wf),
        closed_panels=len(full_f),
        fullness=None if fullness is None else float(fullness),
        split_cells=2 * (len(wf) - len(_wetted(v_cells, f_cells)[1])),
    )
    return HullMesh(name=name, wetted=wetted, closed=closed, lid=lid, particulars=part, parameters=params,
                    panel_size=h)


def flng_hull(fidelity: str | float = "standard", **overrides) -> HullMesh:
    """Return the MPLS20 FLNG terminal (defaults of :class:`FLNGHullParameters`, any field overridable).

    Parameters
    ----------
    fidelity : str | float, optional
        A level name or a panel size [m].
    **overrides
        Fields of :class:`FLNGHullParameters` (lengths in m, form factors such as ``stem_profile`` dimensionless).

    Returns
    -------
    HullMesh
        The hull (:func:`build_hull`).
    """
    return build_hull(FLNGHullParameters(**overrides), fidelity, name="flng")


def lngc_hull(fidelity: str | float = "standard", **overrides) -> HullMesh:
    """Return the MPLS20 LNG carrier (defaults of :class:`LNGCHullParameters`, any field overridable).

    Parameters
    ----------
    fidelity : str | float, optional
        A level name or a panel size [m].
    **overrides
        Fields of :class:`LNGCHullParameters` (lengths in m, form factors dimensionless).

    Returns
    -------
    HullMesh
        The hull (:func:`build_hull`).
    """
    return build_hull(LNGCHullParameters(**overrides), fidelity, name="lngc")


def box_hull(fidelity: str | float = "standard", **overrides) -> HullMesh:
    """Return a box hull (defaults of :class:`BoxHullParameters`: the LNGC's outer dimensions).

    Parameters
    ----------
    fidelity : str | float, optional
        A level name or a panel size [m].
    **overrides
        Fields of :class:`BoxHullParameters` [m].

    Returns
    -------
    HullMesh
        The hull (:func:`build_hull`).
    """
    return build_hull(BoxHullParameters(**overrides), fidelity, name="box")


def mooring_bay_clearance(flng: HullMesh, lngc: HullMesh, gap: float = 10.0) -> float:
    """Return the smallest lateral clearance [m] between the LNGC hull and the Mooring Bay wings in tandem.

    The LNGC lies on the FLNG's centreline with its bow ``gap`` m behind the FLNG's stern (SPEC
    S1); every LNGC hull vertex (keel to deck) inside the bay's x range must stay within the
    notch: clearance = notch_width / 2 - max |y|.

    Parameters
    ----------
    flng : HullMesh
        The FLNG hull (with a Mooring Bay).
    lngc : HullMesh
        The LNGC hull.
    gap : float, optional
        Distance from the FLNG's stern to the LNGC's bow [m].

    Returns
    -------
    float
        Clearance [m]; +inf if the LNGC does not reach into the bay.

    Raises
    ------
    InputError
        If the FLNG hull has no Mooring Bay.
    """
    fp = flng.parameters
    if not isinstance(fp, FLNGHullParameters) or fp.mooring_bay_length <= 0:
        raise InputError("flng", "needs an FLNG hull with a Mooring Bay")
    v = lngc.closed.vertices
    shift = -0.5 * fp.length - gap - float(v[:, 0].max())  # LNGC bow to x = stern - gap
    x = v[:, 0] + shift
    inside = x >= -0.5 * fp.length - fp.mooring_bay_length
    if not np.any(inside):
        return math.inf
    return float(0.5 * fp.notch_width - np.abs(v[inside, 1]).max())
