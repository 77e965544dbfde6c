"""Turret mooring: lines spread around a turret, their total force on the vessel, stiffness, excursions.

Global axes: x forward, y to port, z up from the calm waterline; the sea bed is at z = -depth. The
vessel's reference point for forces, moments and the 6x6 stiffness is its centre of gravity G at
(0, 0, cog_z) in the undisplaced position. The turret centre lies ``turret_x`` forward of G (thesis:
192.5 m); each fairlead sits ``turret_radius`` from the turret centre towards its anchor, at the height
``fairlead_height`` above the sea bed. The thesis gives 121 m above the sea bed in 100 m of water
(SPEC S12), i.e. fairleads 21 m *above* the waterline; this is kept as given (the lines then run
through the turret shaft to a deck-level fairlead, and only the fairlead-anchor geometry matters
for the static forces).

Each line is solved with :mod:`offload.mooring.catenary` in the vertical plane through its anchor
and its displaced fairlead; its force on the vessel is H along the horizontal fairlead -> anchor
direction plus V downwards. The 6x6 stiffness is -dF/dq by central differences of the total
force/moment about the displaced G (q = surge, sway, heave [m], roll, pitch, yaw [rad]).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import optimize

from offload.errors import InputError
from offload.mooring.catenary import CatenarySolution, solve_catenary, solve_for_pretension, stiffness_3d
from offload.mooring.line import MooringLine, mpls20_line
from offload.mooring.safety import line_safety_factor


@dataclass(frozen=True)
class Turret:
    """A spread of identical lines from one turret (lengths in m, angles in rad)."""

    line: MooringLine
    azimuths: np.ndarray  #: horizontal direction of each line, fairlead -> anchor, from +x [rad]
    anchor_radius: float  #: horizontal fairlead -> anchor distance at zero offset [m]
    turret_x: float = 192.5  #: turret centre forward of the CoG [m]
    fairlead_height: float = 121.0  #: fairlead height above the sea bed [m]
    depth: float = 100.0  #: water depth [m]
    cog_z: float = 0.0  #: CoG height above the waterline [m]
    turret_radius: float = 0.0  #: fairlead distance from the turret axis [m]

    def __post_init__(self) -> None:
        """Check anchor radius, fairlead height and depth (> 0 m)."""
        for name in ("anchor_radius", "fairlead_height", "depth"):
            v = getattr(self, name)
            if not np.isfinite(v) or v <= 0:
                raise InputError(name, f"must be > 0, got {v!r}")

    @property
    def n_lines(self) -> int:
        """Number of lines."""
        return len(self.azimuths)

    def fairleads(self) -> np.ndarray:
        """Return the undisplaced fairlead positions (n, 3) in global axes [m]."""
        a = np.asarray(self.azimuths)
        z = -self.depth + self.fairlead_height
        return np.column_stack([self.turret_x + self.turret_radius * np.cos(a),
                                self.turret_radius * np.sin(a), np.full(a.shape, z)])

    def anchors(self) -> np.ndarray:
        """Return the anchor positions (n, 3) on the sea bed [m]."""
        a = np.asarray(self.azimuths)
        f = self.fairleads()
        return np.column_stack([f[:, 0] + self.anchor_radius * np.cos(a), f[:, 1] + self.anchor_radius * np.sin(a),
                                np.full(a.shape, -self.depth)])


def group_azimuths(n_groups: int = 4, lines_per_group: int = 3, group_spacing_deg: float = 90.0,
                   line_spacing_deg: float = 15.0, first_group_deg: float = 45.0) -> np.ndarray:
    """Return the line azimuths [rad] of a grouped spread (thesis: 4 groups of 3, 90 deg and 15 deg apart).

    The thesis does not give the groups' orientation; the default puts them on the diagonals (45
    deg).

    Parameters
    ----------
    n_groups : int, optional
        Number of groups.
    lines_per_group : int, optional
        Lines per group.
    group_spacing_deg : float, optional
        Angle between groups [deg].
    line_spacing_deg : float, optional
        Angle between the lines of a group [deg].
    first_group_deg : float, optional
        Azimuth of the first group's centre [deg].

    Returns
    -------
    np.ndarray
        Azimuths [rad].
    """
    offs = (np.arange(lines_per_group) - (lines_per_group - 1) / 2) * line_spacing_deg
    centres = first_group_deg + group_spacing_deg * np.arange(n_groups)
    return np.deg2rad((centres[:, None] + offs[None, :]).ravel())


def mpls20_turret(pretension: float, *, kind: str = "fairlead", seabed_friction: float = 0.0,
                  first_group_deg: float = 45.0, cog_z: float = 0.0) -> Turret:
    """Return the MPLS20 turret with the anchor radius that gives each line the given pretension [N].

    SPEC S12, thesis Table 3.2.

    Parameters
    ----------
    pretension : float
        The pretension [N] at zero offset.
    kind : str, optional
        ``"fairlead"``: fairlead tension magnitude; ``"horizontal"``: horizontal tension.
    seabed_friction : float, optional
        Sea-bed friction coefficient mu.
    first_group_deg : float, optional
        Azimuth of the first line group [deg].
    cog_z : float, optional
        Height of the CoG [m] the turret is built about.

    Returns
    -------
    Turret
        The turret.
    """
    line = mpls20_line(seabed_friction)
    sol = solve_for_pretension(line, 121.0, pretension, kind=kind)
    return Turret(line=line, azimuths=group_azimuths(first_group_deg=first_group_deg),
                  anchor_radius=sol.span, cog_z=cog_z)


def rotation_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Return R = Rz(yaw) Ry(pitch) Rx(roll), body -> global (x forward, y port, z up).

    Parameters
    ----------
    roll, pitch, yaw : float
        Angles [rad].

    Returns
    -------
    np.ndarray
        R (3, 3).
    """
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


@dataclass(frozen=True)
class TurretState:
    """Line solutions and the total mooring load for one vessel displacement."""

    displacement: np.ndarray  #: (6,) surge, sway, heave [m], roll, pitch, yaw [rad] of G
    fairleads: np.ndarray  #: (n, 3) displaced fairlead positions [m]
    lines: tuple[CatenarySolution, ...]
    line_forces: np.ndarray  #: (n, 3) force of each line on the vessel [N]
    load: np.ndarray  #: (6,) total force [N] and moment about the displaced G [N m]


def turret_state(turret: Turret, displacement=(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
                 initial: TurretState | None = None) -> TurretState:
    """Solve every line for the vessel displaced by ``displacement`` (6,) and sum their loads.

    Parameters
    ----------
    turret : Turret
        The turret.
    displacement
        Surge, sway, heave [m] and roll, pitch, yaw [rad] of the CoG.
    initial : TurretState | None, optional
        A nearby state whose tensions start the solves.

    Returns
    -------
    TurretState
        Each line's solution and the total load [N, N m] on the vessel.

    Raises
    ------
    InputError
        If ``displacement`` does not have 6 components, or a line cannot be solved.
    """
    q = np.asarray(displacement, dtype=float)
    if q.shape != (6,):
        raise InputError("displacement", f"needs 6 components, got shape {q.shape}")
    G0 = np.array([0.0, 0.0, turret.cog_z])
    G = G0 + q[:3]
    R = rotation_matrix(*q[3:])
    P = G + (turret.fairleads() - G0) @ R.T
    A = turret.anchors()
    d = A[:, :2] - P[:, :2]
    spans = np.hypot(d[:, 0], d[:, 1])
    heights = P[:, 2] - A[:, 2]
    guesses = [None] * turret.n_lines if initial is None else [(s.H, s.V_fairlead) for s in initial.lines]
    sols = tuple(solve_catenary(turret.line, x, z, initial=g)
                 for x, z, g in zip(spans.tolist(), heights.tolist(), guesses))
    H = np.array([s.H for s in sols])
    F = np.column_stack([H * (d[:, 0] / spans), H * (d[:, 1] / spans), [-s.V_fairlead for s in sols]])
    load = np.concatenate([F.sum(axis=0), np.cross(P - G, F).sum(axis=0)])
    return TurretState(displacement=q, fairleads=P, lines=sols, line_forces=F, load=load)


def horizontal_stiffness(state: TurretState) -> np.ndarray:
    """Return the analytic 2x2 horizontal translational stiffness [N/m] of the spread in the given state.

    From each line's analytic in-plane stiffness and its geometric term H/X.

    Parameters
    ----------
    state : TurretState
        :func:`turret_state`'s result.

    Returns
    -------
    np.ndarray
        (kxx, kxy; kyx, kyy) [N/m].
    """
    K = np.zeros((2, 2))
    for s, f in zip(state.lines, state.line_forces):
        e = f[:2] / np.hypot(*f[:2])  # towards the anchor
        t = np.array([-e[1], e[0]])
        K3 = stiffness_3d(s)
        # moving the fairlead by +u along e shortens the span: dH = -K_uu u along e
        K += K3[0, 0] * np.outer(e, e) + K3[1, 1] * np.outer(t, t)
    return K


def stiffness_matrix(turret: Turret, displacement=(0.0,) * 6, steps=(0.05, 0.05, 0.05, 1e-4, 1e-4, 1e-4),
                     symmetric: bool = True) -> np.ndarray:
    """Return the 6x6 mooring stiffness about the displaced CoG, -d load / d q by central differences.

    Parameters
    ----------
    turret : Turret
        The turret.
    displacement
        The CoG's displacement (6,) [m, rad].
    steps
        Steps of the differences [m, rad].
    symmetric : bool, optional
        Return (K + K^T)/2 (the antisymmetric remainder comes from the moment of the
        pretension, which is not a potential force in these coordinates).

    Returns
    -------
    np.ndarray
        K (6, 6) [N/m, N, N m/rad].
    """
    q0 = np.asarray(displacement, dtype=float)
    base = turret_state(turret, q0)
    K = np.zeros((6, 6))
    for j in range(6):
        dq = np.zeros(6)
        dq[j] = steps[j]
        Fp = turret_state(turret, q0 + dq, initial=base).load
        Fm = turret_state(turret, q0 - dq, initial=base).load
        K[:, j] = -(Fp - Fm) / (2 * steps[j])
    return 0.5 * (K + K.T) if symmetric else K


def linear_stiffness_matrix(turret: Turret, displacement=(0.0,) * 6, symmetric: bool = True,
                            initial: TurretState | None = None) -> np.ndarray:
    """Return the 6x6 linearised mooring stiffness about the displaced CoG [N/m, N, N m/rad].

    Each line's analytic fairlead stiffness (:func:`offload.mooring.catenary.stiffness_3d`,
    turned into global axes) is assembled as point loads at their lever arms
    (:func:`offload.motions.point_loads.point_load_stiffness`: the moment of each line's force
    at the turning fairlead included). Checked against the central differences of
    :func:`stiffness_matrix` (tests/mooring).

    Parameters
    ----------
    turret : Turret
        The turret.
    displacement
        The CoG's displacement (6,) [m, rad].
    symmetric : bool, optional
        Return (K + K^T)/2, the Hessian of the lines' potential energy
        (:mod:`offload.motions.connections`).
    initial : TurretState | None, optional
        A nearby state whose tensions start the lines' solves (:func:`turret_state`).

    Returns
    -------
    np.ndarray
        K (6, 6), units N/m, N, N m/rad.
    """
    from offload.motions.point_loads import point_load_stiffness

    st = turret_state(turret, displacement, initial=initial)
    G = np.array([0.0, 0.0, turret.cog_z]) + st.displacement[:3]
    K = np.zeros((6, 6))
    for s, f, P in zip(st.lines, st.line_forces, st.fairleads):
        u = -f[:2] / np.hypot(*f[:2])  # anchor -> fairlead, horizontal
        E = np.array([[u[0], -u[1], 0.0], [u[1], u[0], 0.0], [0.0, 0.0, 1.0]])  # columns u, v, z
        K += point_load_stiffness(E @ stiffness_3d(s) @ E.T, P - G, f)
    return 0.5 * (K + K.T) if symmetric else K


@dataclass(frozen=True)
class ExcursionCurve:
    """Restoring force and tangent stiffness along a horizontal excursion of the vessel."""

    offset: np.ndarray  #: excursion of G along ``direction`` [m]
    restoring_force: np.ndarray  #: mooring force opposing the excursion, along ``direction`` [N]
    stiffness: np.ndarray  #: tangent stiffness d(restoring)/d(offset) [N/m], analytic
    max_fairlead_tension: np.ndarray  #: largest fairlead tension among the lines [N]
    max_anchor_uplift: np.ndarray  #: largest vertical anchor force among the lines [N] (> 0: a drag anchor lifts)
    #: smallest MBL / tension over the lines and their segments [-] (:func:`offload.mooring.safety.line_safety_factor`;
    #: NaN when the line gives no MBL)
    min_safety_factor: np.ndarray
    direction: float  #: excursion direction from +x [rad]


def excursion_curve(turret: Turret, offsets, direction: float = 0.0) -> ExcursionCurve:
    """Return the restoring force and tangent stiffness for offsets [m] along ``direction`` [rad].

    The vessel is translated (no rotation) by each offset (SPEC S12, thesis Fig. 3.44).

    Parameters
    ----------
    turret : Turret
        The turret.
    offsets
        Offsets [m].
    direction : float, optional
        Direction [rad, 0 = surge forward].

    Returns
    -------
    ExcursionCurve
        Restoring force [N] and analytic tangent stiffness [N/m] at each offset.
    """
    offsets = np.asarray(offsets, dtype=float)
    u = np.array([np.cos(direction), np.sin(direction)])
    F, k, tmax, vmax, sf = [], [], [], [], []
    prev = None
    for x in offsets:
        st = turret_state(turret, [x * u[0], x * u[1], 0, 0, 0, 0], initial=prev)
        prev = st
        F.append(-float(st.load[:2] @ u))
        k.append(float(u @ horizontal_stiffness(st) @ u))
        tmax.append(max(s.fairlead_tension for s in st.lines))
        vmax.append(max(s.anchor_V for s in st.lines))
        sf.append(float(np.min([line_safety_factor(s) for s in st.lines])))
    return ExcursionCurve(offsets, np.array(F), np.array(k), np.array(tmax), np.array(vmax), np.array(sf),
                          float(direction))


def offset_for_force(turret: Turret, force: float, direction: float = 0.0, max_offset: float = 100.0) -> float:
    """Return the static excursion [m] of G along ``direction`` under a steady horizontal force [N].

    The root of restoring(x) = force (vessel not rotated).

    Parameters
    ----------
    turret : Turret
        The turret.
    force : float
        Steady force [N] in that direction (mean drift, wind, current).
    direction : float, optional
        Direction [rad, 0 = surge forward].
    max_offset : float, optional
        Largest excursion searched [m].

    Returns
    -------
    float
        The excursion [m].

    Raises
    ------
    InputError
        If the force moves the vessel more than ``max_offset``.
    """
    if force == 0.0:
        return 0.0
    u = np.array([np.cos(direction), np.sin(direction)])

    def resid(x: float) -> float:
        return -float(turret_state(turret, [x * u[0], x * u[1], 0, 0, 0, 0]).load[:2] @ u) - force

    hi = np.sign(force) * 1.0
    while resid(hi) * np.sign(force) < 0.0:
        hi *= 2.0
        if abs(hi) > max_offset:
            raise InputError("force", f"{force:.4g} N moves the vessel more than {max_offset:g} m")
    return float(optimize.brentq(resid, 0.0, hi, xtol=1e-9))
