"""Mean wave drift force and yaw moment by direct (near-field) pressure integration, from solved Capytaine problems.

Pinkster's method (Pinkster 1980, *Low frequency second order wave exciting forces on floating
structures*, PhD thesis TU Delft, eq. 4.36; Faltinsen 1990, *Sea Loads on Ships and Offshore
Structures*, section 5.4): the mean horizontal force is the sum of

1. the relative wave elevation at the waterline,  -(rho g / 4) oint |zeta_r|^2 n dl,
2. the velocity-squared (Bernoulli) term,          (rho / 4) iint |grad phi|^2 n dS,
3. the first-order pressure at the displaced body, (rho / 2) iint Re{i omega X . conj(grad phi)} n dS,
4. the rotated first-order force,                  (1/2) Re{alpha x conj(F^(1))},

all on the mean wetted surface S0 with the normal n pointing out of the body into the fluid
(Capytaine's convention), time averages of products of complex amplitudes (e^{-i omega t}):
<Re(a e^{-iwt}) Re(b e^{-iwt})> = Re(a conj b)/2. Here phi is the total first-order potential
(incident + diffraction + sum_j xi_j phi_j with phi_j per unit motion amplitude), zeta_r the wave
elevation (i omega / g) phi minus the body's vertical displacement at the waterline,
X = xi + alpha x (r - r0) the first-order displacement of a hull point, alpha the rotation
amplitudes and F^(1) the first-order fluid force in the inertial frame (pressure force on S0 plus the
tilt of the buoyancy, alpha x F_hs, F_hs = rho g V e_z). For a fixed body only terms 1 and 2 remain.

The mean yaw moment about the rotation centre r0 takes the same terms with n replaced by
(r - r0) x n in 1-3, and in 4 the moment's first-order geometric change on the moving hull,
(1/2) Re{alpha x conj(M^(1)) + xi x conj(F^(1))}, with M^(1) the first-order moment about r0 in the
inertial frame: the pressure moment on S0 plus xi x F_hs + alpha x M_hs, M_hs = rho g iint z (r - r0)
x n dS the hydrostatic moment. These follow from expanding -iint_{S(t)} p (r - r0) x n dS with
r = r_b + X and n(t) = n + alpha x n to second order, as Pinkster does for the force. The moment is
reported about the origin of the global axes, M_O = M_r0 + (r0 x F)_z, like the far field's.
Verified on fixed bodies and by exact invariants; on a moving non-axisymmetric body it disagrees
with the far field's yaw (up to a factor 2 at heave resonance, cause not found, docs/mooring.md):
use the far-field yaw there.

The waterline term assumes a wall-sided hull at the waterline (it uses the horizontal part of the
panel normals). Velocities on the hull: tangential part from Capytaine's source distribution at the
panel centres, normal part replaced by the exact body boundary condition (0 for the diffraction flow,
-i omega n_j per unit motion for radiation). (Evaluating the tangential part off the hull and
extrapolating to the wall was tried: better on the wall-sided bottom-mounted cylinder, but 17 % off
at the floating cylinder's heave resonance, where the flow round the bilge corner is singular.)

The influence operators that turn a source distribution into these velocities and waterline
potentials depend on the body, the frequency and the water depth only, not on the heading or the
radiating dof: :func:`flow_operators` builds them once per (body, frequency), with rows on the hull
panels only (the sources stay on the hull and the lid), of the first half only on a y = 0
symmetric mesh, and every result of that frequency reuses them
(:func:`offload.drift.mean_drift.mean_drift_from_results` groups the results so).
"""

from __future__ import annotations

import weakref
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from offload.bem.flow import (
    green_parameters,
    incident_potential,
    incident_velocity,
    source_potential_operator,
    source_velocity_operator,
)
from offload.errors import InputError
from offload.geometry.hulls import exact_full_mesh

_ROTATIONS = ("Roll", "Pitch", "Yaw")
_TRANSLATIONS = ("Surge", "Sway", "Heave")


# Capytaine computes a new mesh's panel centres, areas and radii in Python loops over the faces
# (about 0.2 s each on the standard FLNG): a body's plain mesh and its flow geometry are built once
# per mesh object, not per result and frequency (docs/bem-levers.md (i))
_PLAIN: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
_GEOMETRY: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _plain_mesh(mesh):
    """Return the full plain mesh.

    A symmetric one's exact mirror (Capytaine's ``merged()`` stores mirrored triangles with the
    repeated vertex in another slot and integrates them differently, 0.2-0.4 % at 8 m;
    docs/geometry.md), in the panel order of the symmetric solve's sources. The same object for
    the same ``mesh`` (its panel geometry computed once).
    """
    if mesh in _PLAIN:
        return _PLAIN[mesh]
    full = exact_full_mesh(mesh)
    plain = full.merged() if hasattr(full, "merged") else full  # other symmetries: Capytaine's
    _PLAIN[mesh] = plain
    return plain


def waterline_edges(mesh, tol: float = 1e-6) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return the edges of the hull mesh lying on z = 0.

    Parameters
    ----------
    mesh
        The hull mesh.
    tol : float, optional
        Distance [m] from z = 0 within which a vertex is on the waterline.

    Returns
    -------
    starts
        Start points (n, 3) [m].
    ends
        End points (n, 3) [m].
    normals
        Unit horizontal normals (n, 2) out of the body, taken from the adjacent panel.

    Raises
    ------
    InputError
        If the mesh has no wall-sided waterline at z = 0.
    """
    mesh = _plain_mesh(mesh)
    V, F = mesh.vertices, mesh.faces
    starts, ends, normals = [], [], []
    nrm = mesh.faces_normals
    for k in range(F.shape[1]):
        a, b = F[:, k], F[:, (k + 1) % F.shape[1]]
        on = (np.abs(V[a, 2]) <= tol) & (np.abs(V[b, 2]) <= tol) & (a != b)
        starts.append(V[a[on]])
        ends.append(V[b[on]])
        normals.append(nrm[on, :2])
    s, e, n = np.concatenate(starts), np.concatenate(ends), np.concatenate(normals)
    nh = np.linalg.norm(n, axis=1)
    if s.shape[0] == 0 or np.any(nh < 1e-6):
        raise InputError("mesh", "the hull mesh has no wall-sided waterline at z = 0 (needed for near-field drift)")
    return s, e, n / nh[:, None]


def _body_displacement(points: np.ndarray, motion: dict[str, complex], r0: np.ndarray) -> np.ndarray:
    xi = np.array([motion.get(d, 0.0) for d in _TRANSLATIONS], dtype=complex)
    al = np.array([motion.get(d, 0.0) for d in _ROTATIONS], dtype=complex)
    return xi[None, :] + np.cross(al[None, :], points - r0[None, :])


def _moment_arm(points: np.ndarray, normals: np.ndarray, r0: np.ndarray) -> np.ndarray:
    """Return the z component of (r - r0) x n [m] for points r (n, 3) and horizontal normals n (n, 2)."""
    d = points - r0[None, :]
    return d[:, 0] * normals[:, 1] - d[:, 1] * normals[:, 0]


@dataclass(frozen=True)
class FlowOperators:
    """Influence operators of one body at one frequency and water depth.

    Shared by every diffraction and radiation result solved there (:func:`flow_operators`).

    A body whose joined mesh of hull and lid is mirror-symmetric (Capytaine's
    ``ReflectionSymmetricMesh`` about y = 0, reflection R; its plain mesh the exact full mesh, the
    second half the exact mirror image of the first face by face: :func:`_reflection`) has rows on
    its first half only: the Green function of a free surface over a flat bed keeps its value when
    R moves both points, so grad G(R p, q) = R grad G(p, R q), and the velocity at the mirror image
    R p of a panel centre p is R times the velocity at p of the mirrored source distribution (its
    two halves swapped); the same for the potential at the mirrored waterline points.

    Attributes
    ----------
    body : object
        The Capytaine ``FloatingBody`` they were built for.
    wavenumber : float
        Wavenumber k of the Green function [rad/m].
    water_depth : float
        Water depth [m] (``inf`` for deep water); free_surface: its z [m].
    columns : np.ndarray
        Face of the joined hull and lid mesh (``body.mesh_including_lid``, merged) carried by each
        column: the rows' hull faces first (Capytaine adds the self-influence term on the leading
        diagonal; a symmetric body's joined mesh interleaves halves of hull and lid), then the
        lid's; with a symmetry, the first half so ordered, then its mirror image face by face.
    reflection : np.ndarray | None
        Diagonal of R (3,) for a mirror-symmetric body, None otherwise.
    gradient : np.ndarray
        (3 n_rows, n_sources) gradient of the Green function's source integrals at the hull panel
        centres of the rows [1/m]: row 3 i + k its component k at panel i; the rows all hull panels
        in the order of ``body.mesh``'s faces, or those of the first half.
    waterline_starts, waterline_ends : np.ndarray
        (n_edges, 3) end points of the hull's waterline edges [m] (with a symmetry: the first half's
        edges, then their mirror images).
    waterline_normals : np.ndarray
        (n_edges, 2) unit horizontal normals of those edges, out of the body.
    waterline_points : np.ndarray
        (3 n_edges, 3) Simpson points: all starts, all midpoints, all ends [m].
    waterline_potential : np.ndarray
        (n_points, n_sources) source integrals of the Green function at the distinct Simpson points
        of the rows' edges [m]; waterline_index: the distinct point of each of those edges' Simpson
        points (starts, midpoints, ends).
    """

    body: object
    wavenumber: float
    water_depth: float
    free_surface: float
    columns: np.ndarray
    reflection: np.ndarray | None
    gradient: np.ndarray
    waterline_starts: np.ndarray
    waterline_ends: np.ndarray
    waterline_normals: np.ndarray
    waterline_points: np.ndarray
    waterline_potential: np.ndarray
    waterline_index: np.ndarray

    def serves(self, result) -> bool:
        """Return whether ``result`` was solved at this wavenumber, depth and free surface on this body.

        The same object, or one with the same panels.
        """
        body = result.problem.body
        same_body = body is self.body or np.array_equal(
            _plain_mesh(body.mesh_including_lid).faces_centers, _plain_mesh(self.body.mesh_including_lid).faces_centers)
        return (same_body and result.free_surface == self.free_surface and result.water_depth == self.water_depth
                and bool(np.isclose(result.encounter_wavenumber, self.wavenumber, rtol=1e-12, atol=0.0)))

    def flow(self, result) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Return the velocity and potential of ``result``'s source distribution on the hull and waterline.

        (velocity (n_hull, 3) [m/s] at the hull panel centres, potential on the hull panels
        (n_hull,) [m^2/s], both in the order of ``body.mesh``'s faces; potential at
        ``waterline_points`` (3 n_edges,) [m^2/s]) of ``result``'s source distribution, per unit
        wave or motion amplitude as the result.
        """
        if not self.serves(result):
            raise InputError("operators", "built for another body, frequency or water depth than the result "
                                          f"(omega {result.omega!r} rad/s); build them with "
                                          "flow_operators(solver, result)")
        sigma = np.asarray(result.sources)[self.columns]
        vel = (self.gradient @ sigma).reshape(-1, 3)
        wl = (self.waterline_potential @ sigma)[self.waterline_index]
        if self.reflection is not None:
            mirrored = np.roll(sigma, sigma.size // 2)  # the two halves swapped
            vel = np.concatenate([vel, (self.gradient @ mirrored).reshape(-1, 3) * self.reflection])
            wl_mirrored = (self.waterline_potential @ mirrored)[self.waterline_index]
            # starts, midpoints, ends: the first half's edges', each followed by their mirrors'
            wl = np.concatenate([wl.reshape(3, -1), wl_mirrored.reshape(3, -1)], axis=1).ravel()
        phi = np.asarray(result.potential)[np.asarray(self.body.hull_mask)]
        return vel, phi, wl


def _simpson_points(starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """All starts, all midpoints, all ends of the edges, on z = 0 [m] (3 n, 3)."""
    points = np.concatenate([starts, 0.5 * (starts + ends), ends])
    points[:, 2] = 0.0
    return points


def _reflection(mesh, mask: np.ndarray) -> np.ndarray | None:
    """Return the diagonal of the reflection R about y = 0 for a y = 0 ``ReflectionSymmetricMesh``.

    The mesh is the joined hull and lid, whose hull ``mask`` is alike in both halves; None for any
    other mesh (every hull row is then built). Its plain mesh (:func:`_plain_mesh`, i.e.
    :func:`offload.geometry.hulls.exact_full_mesh`) is the first half, then that half's exact mirror
    image face by face, which the identity needs to hold to round-off: Capytaine's own merged()
    would integrate the mirrored triangles differently (1.4e-4 of the FLNG's drift |F|,
    docs/bem-levers.md (d)).
    """
    if getattr(mesh, "plane", None) != "xOz":
        return None
    half = mask.size // 2
    if 2 * half != mask.size or not np.array_equal(mask[:half], mask[half:]):
        return None
    return np.array([1.0, -1.0, 1.0])


def flow_operators(solver, result) -> FlowOperators:
    """Build the :class:`FlowOperators` of ``result``'s body at its frequency and water depth.

    With ``solver``'s Green function: its gradient (as Capytaine's ``build_fullK_matrix``, with
    the far pairs by the series, :func:`offload.bem.near_far.influence_block`) with rows on the
    hull panels only (the lid's rows are never used), and of the first half only for a y = 0
    symmetric mesh whose mirrored half is exact (:func:`_reflection`; the second half's by the
    reflection in :meth:`FlowOperators.flow`, about 5x faster on the standard FLNG,
    docs/bem-levers.md (d)), and its potential at the distinct Simpson points of the waterline
    edges of those panels; columns on the hull and the lid, where the sources live.

    Parameters
    ----------
    solver
        The Capytaine solver used.
    result
        Any diffraction or radiation result of that body and frequency.

    Returns
    -------
    FlowOperators
        The operators, shared by every result solved there.
    """
    body = result.problem.body
    g = _flow_geometry(body)
    gf = green_parameters(result)
    gradient = source_velocity_operator(solver, g.rows, g.sources, gf)
    S_wl = source_potential_operator(solver, g.distinct, g.sources, gf)
    return FlowOperators(body=body, wavenumber=float(result.encounter_wavenumber),
                         water_depth=float(result.water_depth), free_surface=float(result.free_surface),
                         columns=g.columns, reflection=g.reflection, gradient=gradient, waterline_starts=g.starts,
                         waterline_ends=g.ends, waterline_normals=g.normals, waterline_points=g.points,
                         waterline_potential=S_wl, waterline_index=g.index)


@dataclass(frozen=True)
class _FlowGeometry:
    """What :func:`flow_operators` needs of a body at every frequency: its rows, sources and waterline.

    ``starts``, ``ends``, ``normals`` and ``points`` as :class:`FlowOperators`' waterline (with a
    symmetry the mirror images after the rows' edges); ``distinct`` the distinct Simpson points of
    the rows' edges, ``index`` each of those edges' points among them.
    """

    columns: np.ndarray
    reflection: np.ndarray | None
    sources: object  # Capytaine Mesh: the hull and lid faces in the order of ``columns``
    rows: object  # Capytaine Mesh: the hull faces of the rows
    starts: np.ndarray
    ends: np.ndarray
    normals: np.ndarray
    points: np.ndarray
    distinct: np.ndarray
    index: np.ndarray


def _flow_geometry(body) -> _FlowGeometry:
    """Return the :class:`_FlowGeometry` of ``body`` (:func:`flow_operators`), once per joined mesh."""
    key = body.mesh_including_lid
    if key in _GEOMETRY:
        return _GEOMETRY[key]
    full = _plain_mesh(key)
    mask = np.asarray(body.hull_mask)
    reflection = _reflection(key, mask)
    part = mask if reflection is None else mask[:mask.size // 2]
    order = np.concatenate([np.flatnonzero(part), np.flatnonzero(~part)])
    columns = order if reflection is None else np.concatenate([order, order + part.size])
    sources = full if np.array_equal(columns, np.arange(full.nb_faces)) else full.extract_faces(columns)
    rows = sources.extract_faces(np.arange(np.count_nonzero(part)))
    s, e, nw = waterline_edges(rows)
    # an edge's start is its neighbour's end: evaluate each distinct point once
    distinct, index = np.unique(_simpson_points(s, e), axis=0, return_inverse=True)
    if reflection is not None:
        s, e, nw = (np.concatenate([s, s * reflection]), np.concatenate([e, e * reflection]),
                    np.concatenate([nw, nw * reflection[:2]]))
    geometry = _FlowGeometry(columns, reflection, sources, rows, s, e, nw, _simpson_points(s, e), distinct,
                             index.ravel())
    _GEOMETRY[key] = geometry
    return geometry


def near_field_mean_drift(solver, diffraction, radiation: Sequence = (), motion: dict[str, complex] | None = None,
                          rotation_center=None, return_terms: bool = False,
                          operators: FlowOperators | None = None):
    """Return the near-field mean drift (Fx, Fy [N/m^2], Mz [N m/m^2]) on one body in one regular wave.

    Mean drift (Fx [N/m^2], Fy [N/m^2], Mz [N m/m^2]) per unit wave amplitude squared on one body
    in one regular wave, by Pinkster's near-field pressure integration (terms in the module
    docstring); Mz about the origin of the global axes (as the far field's).

    Parameters
    ----------
    solver
        The ``capytaine.BEMSolver`` that solved the problems (its engine evaluates the flow).
    diffraction
        The ``DiffractionResult`` (indirect method, ``keep_details=True``).
    radiation : Sequence, optional
        ``RadiationResult`` objects of the same body and frequency, one per rigid-body dof present
        in ``motion`` (Capytaine dof names Surge..Yaw); empty for a fixed body.
    motion : dict[str, complex] | None, optional
        Complex motion amplitudes per unit wave amplitude {dof: value} [m/m, rad/m] (e^{-i omega t},
        phases relative to the incident wave at the origin); None = fixed body.
    rotation_center
        Point about which the rotations are defined [m]; default the body's ``rotation_center``
        (Capytaine's rigid-body dofs), else the origin.
    return_terms : bool, optional
        Also return the four terms as a (4, 3) array (Mz about the origin, the transfer r0 x F
        counted with each term).
    operators : FlowOperators | None, optional
        The body's :class:`FlowOperators` at this frequency, to share one build between the results
        of a frequency (e.g. its headings); None: built here from ``diffraction``.
    """
    motion = dict(motion or {})
    body = diffraction.problem.body
    if rotation_center is None:
        rotation_center = getattr(body, "rotation_center", None)
    r0 = np.zeros(3) if rotation_center is None else np.asarray(rotation_center, dtype=float)
    if not np.all(np.isfinite(r0)):  # Capytaine reports NaN for a body without rigid-body dofs
        r0 = np.zeros(3)
    omega, rho, g = diffraction.omega, diffraction.rho, diffraction.g
    if diffraction.sources is None:
        raise InputError("diffraction", "needs the source distribution: solve with method='indirect', keep_details=True")
    rad_by_dof = {r.radiating_dof: r for r in radiation}
    missing = [d for d, v in motion.items() if v != 0 and d not in rad_by_dof]
    if missing:
        raise InputError("radiation", f"no radiation result for moving dof(s) {missing}")
    unknown = [d for d in motion if d not in _TRANSLATIONS + _ROTATIONS]
    if unknown:
        raise InputError("motion", f"unknown dof name(s) {unknown}; use {_TRANSLATIONS + _ROTATIONS}")
    ops = flow_operators(solver, diffraction) if operators is None else operators
    hull = _plain_mesh(body.mesh)
    c, n, A = hull.faces_centers, hull.faces_normals, hull.faces_areas
    pb = diffraction.problem
    s, e, nw, wl_pts = ops.waterline_starts, ops.waterline_ends, ops.waterline_normals, ops.waterline_points
    length = np.linalg.norm(e - s, axis=1)
    moving = [(d, a) for d, a in motion.items() if a != 0]

    def flow(result):
        vel, phi, phi_wl = ops.flow(result)
        vel -= np.sum(vel * n, axis=1)[:, None] * n  # tangential part; normal part set exactly below
        return vel, phi, phi_wl

    v, phi_hull, phi_wl = flow(diffraction)
    v_inc = incident_velocity(c, pb)
    v = v + v_inc - np.sum(v_inc * n, axis=1)[:, None] * n  # incident + diffraction: no flow through the hull
    phi_hull = phi_hull + incident_potential(c, pb)
    phi_wl = phi_wl + incident_potential(wl_pts, pb)
    for dof, amp in moving:
        vr, pr, wr = flow(rad_by_dof[dof])
        v, phi_hull, phi_wl = v + amp * vr, phi_hull + amp * pr, phi_wl + amp * wr
    X = _body_displacement(c, motion, r0)
    v = v + np.sum(-1j * omega * X * n, axis=1)[:, None] * n  # normal velocity = that of the hull

    arms = np.cross(c - r0[None, :], n)

    def on_hull(q):
        """Return (Fx, Fy, Mz about r0) of iint q n dS for a scalar q per panel."""
        qa = q * A
        return np.array([qa @ n[:, 0], qa @ n[:, 1], qa @ arms[:, 2]])

    # 1. relative wave elevation along the waterline (Simpson's rule on each edge; the moment arm
    # varies along the edge, so it goes into the integrand at each Simpson point)
    zr = 1j * omega / g * phi_wl - _body_displacement(wl_pts, motion, r0)[:, 2]
    zs, zm, ze = np.split(np.abs(zr) ** 2, 3)
    a_s, a_m, a_e = np.split(_moment_arm(wl_pts, np.tile(nw, (3, 1)), r0), 3)
    q_edge = (zs + 4 * zm + ze) / 6 * length
    m_edge = (zs * a_s + 4 * zm * a_m + ze * a_e) / 6 * length
    term1 = -0.25 * rho * g * np.array([q_edge @ nw[:, 0], q_edge @ nw[:, 1], m_edge.sum()])
    # 2. velocity squared
    term2 = 0.25 * rho * on_hull(np.sum(np.abs(v) ** 2, axis=1))
    # 3. first-order pressure gradient times the displacement of the hull point
    term3 = 0.5 * rho * on_hull(np.real(1j * omega * np.sum(X * np.conj(v), axis=1)))
    # 4. rotation (and, for the moment, translation) of the first-order load; F^(1), M^(1) in the
    # inertial frame: pressure load on S0 (dynamic + hydrostatic change at the displaced point) plus
    # the hydrostatic load carried with the moving hull
    xi = np.array([motion.get(d, 0.0) for d in _TRANSLATIONS], dtype=complex)
    al = np.array([motion.get(d, 0.0) for d in _ROTATIONS], dtype=complex)
    p1 = 1j * omega * rho * phi_hull - rho * g * X[:, 2]
    F_hs = np.array([0.0, 0.0, rho * g * float(np.sum(c[:, 2] * n[:, 2] * A))])  # divergence theorem
    M_hs = rho * g * ((c[:, 2] * A) @ arms)  # the waterplane (z = 0) adds nothing to either
    F1 = -(p1 * A) @ n + np.cross(al, F_hs)
    M1 = -(p1 * A) @ arms + np.cross(xi, F_hs) + np.cross(al, M_hs)
    term4 = np.array([*(0.5 * np.real(np.cross(al, np.conj(F1)))[:2]),
                      0.5 * np.real(np.cross(al, np.conj(M1)) + np.cross(xi, np.conj(F1)))[2]])
    terms = np.array([term1, term2, term3, term4])
    terms[:, 2] += r0[0] * terms[:, 1] - r0[1] * terms[:, 0]  # about the origin: M_O = M_r0 + (r0 x F)_z
    total = terms.sum(axis=0)
    if return_terms:
        return total, terms
    return total
