"""Connections between bodies (hawsers, fenders, lines, springs), linearised about a mean configuration.

A connection is a point-to-point element between attachment point A (body-fixed on a body, or a
fixed earth point) and attachment point B. Its axial force N (tension positive) is a function of
the distance L = |x_B - x_A|; the force on B is -N e and on A is +N e, e = (x_B - x_A) / L. A
hawser or a line carries only tension (N >= 0, slack otherwise), a fender only compression
(N <= 0, lifted off otherwise), a spring both.

Linearisation (small displacement u of each attachment point, u = xi + theta x r for a body with
reference-point translation xi, small rotation theta and lever arm r = x - O): the force on B is

    dF_B = -K_t (u_B - u_A),   K_t = k e e^T + (N / L) (I - e e^T)

with k = dN/dL the axial (tangent) stiffness and N/L the geometric stiffness of the rotating line
of action (the pretensioned string's transverse stiffness T/L; e.g. Przemieniecki 1968, *Theory of
Matrix Structural Analysis*, sect. 15.2, the pin-jointed bar's geometric stiffness; Faltinsen 1990,
*Sea Loads on Ships and Offshore Structures*, sect. 8.2, the pendulum-like restoring T/l of a line).
On a body the generalised force is (F, r x F); its rotation turns the lever arm, d(r x F) =
r x dF + (theta x r) x F, which adds the "load stiffness" -[F]x[r]x (the moment terms of a force
at a lever arm). The resulting 6N x 6N stiffness K = -dQ/dq is

    K = H + 1/2 sum_bodies [M_0]x     (in each body's rotation block),

H the (symmetric) Hessian of the element's potential energy V = int N dL in rotation-vector
coordinates and M_0 = r x F the element's mean moment on the body: the antisymmetric part is the
usual non-commutativity of finite rotations (e.g. Argyris 1982, CMAME 32, "An excursion into large
rotations"). At the mean equilibrium the moments of all the loads on a body sum to zero, so those
antisymmetric parts cancel between the connections, the mooring and the hull's restoring; the hull
restoring of the equations of motion is the symmetric potential one, so the consistent connection
matrix is H = (K + K^T) / 2 (:func:`linearise`, ``symmetric=True``, the default; the same choice as
:func:`offload.mooring.turret.stiffness_matrix`). H does zero work over a cycle; K does not.

A linear dashpot along the element (``damping_N_s_per_m``) adds c e e^T in the same assembly,
while the element is active (taut or compressed). A force-elongation table is interpolated by a
monotone cubic (Fritsch & Carlson 1980, SIAM J. Numer. Anal. 17, PCHIP), whose slope at the mean
length is the tangent stiffness; beyond the table's last point it is extended linearly.

Axes: global x forward, y to port, z up (docs/conventions.md); a body's attachment point is given
in its own axes (parallel to the global ones in the mean position), relative to its reference point.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from scipy.interpolate import PchipInterpolator

from offload.errors import InputError, PhysicsWarning
from offload.mooring.turret import rotation_matrix
from offload.motions.mass_matrix import skew
from offload.motions.point_loads import point_transform

#: The kinds of connection and the side of the force each can carry.
KINDS = ("hawser", "fender", "line", "spring")
TENSION_ONLY = ("hawser", "line")
COMPRESSION_ONLY = ("fender",)
#: The name of a fixed earth point in an attachment.
EARTH = "earth"


@dataclass(frozen=True)
class Attachment:
    """One end of a connection.

    ``body`` a body name (``point`` in its axes, from its reference point [m]) or :data:`EARTH`
    (``point`` in global axes [m]).
    """

    body: str
    point: tuple[float, float, float]


@dataclass(frozen=True)
class Connection:
    """A connection element.

    ``kind`` one of :data:`KINDS`; ``ends`` its two attachments; ``mean_force`` the axial force
    [N] at the arranged (zero-offset) geometry, tension positive (a fender's is <= 0);
    ``stiffness`` a linear law dN/dL [N/m] or ``table`` (n, 2) of [elongation_m, force_N] (for a
    fender [deflection_m, reaction_N], both >= 0; for a hawser or line [elongation_m, tension_N]
    from the slack length, both >= 0; for a spring signed, from its free length); ``damping`` a
    linear dashpot [N s/m] along the element.
    """

    name: str
    kind: str
    ends: tuple[Attachment, Attachment]
    mean_force: float
    stiffness: float | None = None
    table: np.ndarray | None = None
    damping: float = 0.0

    def __post_init__(self) -> None:
        """Check the kind, the law (stiffness or table), the damping and the sign of the mean force."""
        if self.kind not in KINDS:
            raise InputError(f"{self.name}.kind", f"must be one of {list(KINDS)}, got {self.kind!r}")
        if (self.stiffness is None) == (self.table is None):
            raise InputError(f"{self.name}", "give either stiffness_N_per_m or a table, not both or neither")
        if self.stiffness is not None and not (np.isfinite(self.stiffness) and self.stiffness >= 0):
            raise InputError(f"{self.name}.stiffness_N_per_m", f"must be finite and >= 0, got {self.stiffness!r}")
        if not (np.isfinite(self.damping) and self.damping >= 0):
            raise InputError(f"{self.name}.damping_N_s_per_m", f"must be finite and >= 0, got {self.damping!r}")
        if not np.isfinite(self.mean_force):
            raise InputError(f"{self.name}.pretension_N", f"must be finite, got {self.mean_force!r}")
        if self.kind in TENSION_ONLY and self.mean_force < 0:
            raise InputError(f"{self.name}.pretension_N", f"a {self.kind} carries only tension: must be >= 0, "
                                                          f"got {self.mean_force:g}")
        if self.kind in COMPRESSION_ONLY and self.mean_force > 0:
            raise InputError(f"{self.name}.compression_N", f"a fender only pushes: its mean force must be a "
                                                           f"compression >= 0, got a tension of {self.mean_force:g} N")
        if self.ends[0].body == EARTH and self.ends[1].body == EARTH:
            raise InputError(f"{self.name}.between", "at least one end must be on a body")
        if self.table is not None:
            _check_table(self)


def _check_table(c: Connection) -> None:
    field = f"{c.name}.table"
    t = np.asarray(c.table, float)
    if t.ndim != 2 or t.shape[1] != 2 or t.shape[0] < 2:
        raise InputError(field, f"needs rows [elongation_m, force_N], at least 2, got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise InputError(field, "every value must be finite")
    if np.any(np.diff(t[:, 0]) <= 0):
        raise InputError(field, "the elongations must increase strictly")
    if np.any(np.diff(t[:, 1]) < 0):
        raise InputError(field, "the force must not decrease with the elongation (negative stiffness)")
    if c.kind != "spring" and (t[0, 0] != 0.0 or t[0, 1] != 0.0 or np.any(t < 0)):
        raise InputError(field, f"a {c.kind}'s table starts at [0, 0] and holds values >= 0 "
                                f"({'deflection, reaction' if c.kind == 'fender' else 'elongation, tension'})")
    if c.kind == "spring" and not t[0, 0] <= 0.0 <= t[-1, 0]:
        raise InputError(field, "a spring's table must span its free length (elongation 0)")


@dataclass(frozen=True)
class _Law:
    """N(L) and dN/dL of an element.

    ``linear`` N = N0 + k (L - L0) (clipped to its side), or a table in the signed extension s =
    L - L_free (tension positive).
    """

    kind: str
    length0: float
    force0: float
    stiffness: float | None
    free_length: float | None
    s: np.ndarray | None
    f: np.ndarray | None

    @cached_property
    def _interpolant(self) -> tuple[PchipInterpolator, PchipInterpolator, float, float]:
        """Return the table's PCHIP, its derivative and the end slopes.

        Built once per law: the mean position's Newton evaluates the law thousands of times.
        """
        p = PchipInterpolator(self.s, self.f, extrapolate=False)
        dp = p.derivative()
        return p, dp, float(dp(self.s[0])), float(dp(self.s[-1]))

    def _table(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        p, dp, k_lo, k_hi = self._interpolant
        lo, hi = self.s[0], self.s[-1]
        inside = (s >= lo) & (s <= hi)
        n = np.where(inside, p(np.clip(s, lo, hi)),
                     np.where(s > hi, self.f[-1] + k_hi * (s - hi), self.f[0] + k_lo * (s - lo)))
        k = np.where(inside, dp(np.clip(s, lo, hi)), np.where(s > hi, k_hi, k_lo))
        return n, k

    def __call__(self, length) -> tuple[np.ndarray, np.ndarray]:
        """(N, dN/dL) at ``length`` [m]."""
        L = np.asarray(length, float)
        if self.stiffness is not None:
            n = self.force0 + self.stiffness * (L - self.length0)
            k = np.full(L.shape, self.stiffness)
        else:
            n, k = self._table(L - self.free_length)
        if self.kind in TENSION_ONLY:
            k, n = np.where(n > 0, k, 0.0), np.maximum(n, 0.0)
        elif self.kind in COMPRESSION_ONLY:
            k, n = np.where(n < 0, k, 0.0), np.minimum(n, 0.0)
        return n, k


def law_for(c: Connection, length0: float) -> _Law:
    """Return the law N(L) of ``c`` whose force at the arranged length ``length0`` [m] is ``c.mean_force``.

    A linear law passes through (length0, mean_force); a table is shifted (its free or slack
    length L_free = length0 - s(mean_force), s the table's inverse).

    Parameters
    ----------
    c : Connection
        The connection.
    length0 : float
        Its length in the arranged geometry [m].

    Returns
    -------
    _Law
        The law N(L) [N] and dN/dL [N/m].
    """
    if c.stiffness is not None:
        return _Law(c.kind, float(length0), float(c.mean_force), float(c.stiffness), None, None, None)
    t = np.asarray(c.table, float)
    s, f = (t[:, 0], t[:, 1]) if c.kind != "fender" else (-t[::-1, 0], -t[::-1, 1])
    target = c.mean_force
    if not f[0] <= target <= f[-1]:
        raise InputError(f"{c.name}.table", f"the mean force {target:g} N lies outside the table's forces "
                                            f"[{f[0]:g}, {f[-1]:g}] N")
    law = _Law(c.kind, float(length0), float(target), None, 0.0, s, f)
    # the signed extension at the mean force: monotone table -> bisection on the interpolant
    lo, hi = s[0], s[-1]
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if law._table(np.array(mid))[0] < target:
            lo = mid
        else:
            hi = mid
    s0 = 0.5 * (lo + hi)
    if c.kind in COMPRESSION_ONLY and target == 0.0:
        s0 = 0.0
    return _Law(c.kind, float(length0), float(target), None, float(length0 - s0), s, f)


@dataclass(frozen=True)
class Linearised:
    """One element about a mean configuration.

    ``length`` [m], ``direction`` e (A -> B), ``force`` the axial force N [N] (tension positive),
    ``stiffness_axial`` dN/dL [N/m], ``state`` "taut" | "compressed" | "slack" | "lifted off" |
    "free" (a spring at zero force), ``slack_amplitude`` the dynamic elongation amplitude [m] at
    which the element would go slack or lift off (|N| / k; inf for a spring or an element without
    axial stiffness), ``stiffness`` and ``damping`` (6N x 6N) over ``bodies``.
    """

    name: str
    kind: str
    length: float
    direction: np.ndarray
    force: float
    stiffness_axial: float
    state: str
    slack_amplitude: float
    stiffness: np.ndarray
    damping: np.ndarray


def _state(kind: str, n: float) -> str:
    if kind in TENSION_ONLY:
        return "taut" if n > 0 else "slack"
    if kind in COMPRESSION_ONLY:
        return "compressed" if n < 0 else "lifted off"
    return "taut" if n > 0 else "compressed" if n < 0 else "free"


def _geometry(c: Connection, bodies: Sequence[str], positions: Mapping[str, Sequence[float]],
              offsets: np.ndarray) -> list[tuple[int | None, np.ndarray, np.ndarray]]:
    """Return per end its body index, the point's global position [m] and its lever arm [m].

    Per end: (body index or None, global position of the point [m], lever arm r from the displaced
    reference point [m]) with each body displaced by its 6 ``offsets`` (finite rotation R(roll,
    pitch, yaw), :func:`offload.mooring.turret.rotation_matrix`).
    """
    out = []
    for i, end in enumerate(c.ends):
        p = np.asarray(end.point, float)
        if end.body == EARTH:
            out.append((None, p, np.zeros(3)))
            continue
        if end.body not in bodies:
            raise InputError(f"{c.name}.between[{i}]", f"unknown body {end.body!r}; the system has "
                                                       f"{list(bodies)} (or {EARTH!r} for a fixed point)")
        j = list(bodies).index(end.body)
        q = offsets[6 * j:6 * j + 6]
        r = rotation_matrix(*q[3:]) @ p
        out.append((j, np.asarray(positions[end.body], float) + q[:3] + r, r))
    return out


def arranged_length(c: Connection, positions: Mapping[str, Sequence[float]]) -> float:
    """Return the distance between the two attachment points in the arranged geometry [m].

    Parameters
    ----------
    c : Connection
        The connection.
    positions : Mapping[str, Sequence[float]]
        Each body's reference point in the arranged geometry [m].

    Returns
    -------
    float
        The length [m].
    """
    bodies = [e.body for e in c.ends if e.body != EARTH]
    g = _geometry(c, bodies, positions, np.zeros(6 * len(bodies)))
    return float(np.linalg.norm(g[1][1] - g[0][1]))


def _span(c: Connection, bodies: Sequence[str], positions: Mapping[str, Sequence[float]], q: np.ndarray):
    """Return the two attachments of :func:`_geometry`, the element's length [m] and its unit vector.

    The two attachments' (body index, point, lever arm) of :func:`_geometry`, the element's length
    [m] and its unit vector from the first attachment to the second.
    """
    a, b = _geometry(c, bodies, positions, q)
    d = b[1] - a[1]
    length = float(np.linalg.norm(d))
    if length == 0.0:
        raise InputError(f"{c.name}.between", "the two attachment points coincide")
    return a, b, length, d / length


def element_loads(c: Connection, law: _Law, bodies: Sequence[str], positions: Mapping[str, Sequence[float]],
                  offsets=None) -> tuple[np.ndarray, float, float]:
    """Return the generalised loads (6N) of the element on the bodies displaced by ``offsets``.

    Parameters
    ----------
    c : Connection
        The connection.
    law : _Law
        Its law (:func:`law_for`).
    bodies : Sequence[str]
        The bodies' names.
    positions : Mapping[str, Sequence[float]]
        Each body's reference point in the arranged geometry [m].
    offsets
        The bodies' displacements (6N) [m, rad], finite rotations; default none.

    Returns
    -------
    loads : np.ndarray
        Forces [N] and moments about each displaced reference point [N m] (6N).
    length : float
        The element's length [m].
    force : float
        Its axial force [N] (tension positive).
    """
    q = np.zeros(6 * len(bodies)) if offsets is None else np.asarray(offsets, float)
    (ja, _, ra), (jb, _, rb), length, e = _span(c, bodies, positions, q)
    n = float(law(length)[0])
    out = np.zeros(6 * len(bodies))
    for j, r, f in ((ja, ra, n * e), (jb, rb, -n * e)):
        if j is not None:
            out[6 * j:6 * j + 3] += f
            out[6 * j + 3:6 * j + 6] += skew(r) @ f  # r x f (np.cross costs 6x more on one 3-vector)
    return out, length, n


def linearise(c: Connection, bodies: Sequence[str], positions: Mapping[str, Sequence[float]], offsets=None,
              *, law: _Law | None = None, symmetric: bool = True) -> Linearised:
    """Return the element's 6N x 6N stiffness and damping about the bodies displaced by ``offsets``.

    With its force and state (module docstring for the formulas).

    Parameters
    ----------
    c : Connection
        The connection.
    bodies : Sequence[str]
        The bodies' names.
    positions : Mapping[str, Sequence[float]]
        Each body's reference point in the arranged geometry [m].
    offsets
        The bodies' displacements (6N) [m, rad]; default the arranged geometry.
    law : _Law | None, optional
        Default the element's law through its mean force at the arranged length
        (:func:`law_for`).
    symmetric : bool, optional
        The conservative H = (K + K^T)/2 (default) or the raw K = -dQ/dq.

    Returns
    -------
    Linearised
        The element's length [m], force [N], state, axial stiffness [N/m] and its 6N x 6N
        stiffness and damping.
    """
    if law is None:
        law = law_for(c, arranged_length(c, positions))
    n_dof = 6 * len(bodies)
    q = np.zeros(n_dof) if offsets is None else np.asarray(offsets, float)
    (ja, _, ra), (jb, _, rb), length, e = _span(c, bodies, positions, q)
    n, k = (float(v) for v in law(length))
    ee = np.outer(e, e)
    kt = k * ee + (n / length) * (np.eye(3) - ee)
    active = n != 0.0 or (c.kind == "spring")
    ct = c.damping * ee if active else np.zeros((3, 3))
    # u_B - u_A = D q, D = [-T_A at A's dofs, +T_B at B's dofs]
    D = np.zeros((3, n_dof))
    for j, r, sign in ((ja, ra, -1.0), (jb, rb, 1.0)):
        if j is not None:
            D[:, 6 * j:6 * j + 6] += sign * point_transform(r)
    K = D.T @ kt @ D
    B = D.T @ ct @ D
    for j, r, f in ((ja, ra, n * e), (jb, rb, -n * e)):  # the lever arm turning with the body
        if j is not None:
            K[6 * j + 3:6 * j + 6, 6 * j + 3:6 * j + 6] -= skew(f) @ skew(r)
    if symmetric:
        K = 0.5 * (K + K.T)
    slack = abs(n) / k if (c.kind != "spring" and k > 0) else np.inf
    return Linearised(c.name, c.kind, length, e, n, k, _state(c.kind, n), float(slack), K, B)


@dataclass(frozen=True)
class ConnectionMatrices:
    """What the coupled equations take from a system's connections.

    ``stiffness`` and ``damping`` (6N x 6N, the system's body order) added to the hulls' restoring
    and viscous damping, and the ``names`` of the elements, a ``summary`` of their mean state (for
    the results' attributes) and each element's mean state, ``linearised`` (:class:`Linearised` by
    name).
    """

    stiffness: np.ndarray
    damping: np.ndarray
    names: tuple[str, ...] = ()
    summary: str = ""
    linearised: dict = field(default_factory=dict)


def connection_matrices(connections: Sequence[Connection], bodies: Sequence[str],
                        positions: Mapping[str, Sequence[float]], offsets=None,
                        *, dynamic_amplitudes: Mapping[str, float] | None = None
                        ) -> tuple[np.ndarray, np.ndarray, list[Linearised]]:
    """Return the summed 6N x 6N stiffness [N/m, N, N m/rad] and damping of ``connections``.

    A :class:`~offload.errors.PhysicsWarning` names an element slack or lifted off at the mean
    position, and one whose dynamic elongation exceeds its :attr:`Linearised.slack_amplitude`
    (the linearisation then does not hold: the element goes slack or lifts off in part of the
    cycle).

    Parameters
    ----------
    connections : Sequence[Connection]
        The connections.
    bodies : Sequence[str]
        The bodies' names.
    positions : Mapping[str, Sequence[float]]
        Each body's reference point in the arranged geometry [m].
    offsets
        The bodies' displacements (6N) [m, rad]; default the arranged geometry.
    dynamic_amplitudes : Mapping[str, float] | None, optional
        Per element name the amplitude of its dynamic elongation [m].

    Returns
    -------
    stiffness : np.ndarray
        (6N, 6N) [N/m, N, N m/rad].
    damping : np.ndarray
        (6N, 6N) [N s/m, ...].
    linearised : list[Linearised]
        Each element's linearisation.
    """
    n_dof = 6 * len(bodies)
    K = np.zeros((n_dof, n_dof))
    B = np.zeros((n_dof, n_dof))
    out = []
    for c in connections:
        lin = linearise(c, bodies, positions, offsets)
        if lin.state in ("slack", "lifted off"):
            warnings.warn(f"connection {c.name!r} ({c.kind}) is {lin.state} at the mean position: it adds "
                          "nothing to the linear equations", PhysicsWarning, stacklevel=2)
        amp = (dynamic_amplitudes or {}).get(c.name)
        if amp is not None and amp > lin.slack_amplitude:
            side = "go slack" if c.kind in TENSION_ONLY else "lift off"
            warnings.warn(f"connection {c.name!r}: a dynamic elongation of {amp:.3g} m exceeds the "
                          f"{lin.slack_amplitude:.3g} m at which it would {side}; the linearisation does not hold",
                          PhysicsWarning, stacklevel=2)
        K += lin.stiffness
        B += lin.damping
        out.append(lin)
    return K, B, out


def elongation_vector(lin: Linearised, bodies: Sequence[str], positions: Mapping[str, Sequence[float]],
                      connection: Connection) -> np.ndarray:
    """Return g (6N), the element's dynamic elongation dL = e . (u_B - u_A) = g . q per body motion.

    For small body motions q (6N, translations [m] and rotations [rad] about the arranged
    geometry); the element's dynamic axial force is ``lin.stiffness_axial`` g . q.

    Parameters
    ----------
    lin : Linearised
        The element's linearisation (its direction e).
    bodies : Sequence[str]
        The bodies' names.
    positions : Mapping[str, Sequence[float]]
        Each body's reference point in the arranged geometry [m].
    connection : Connection
        The connection.

    Returns
    -------
    np.ndarray
        g (6N) [m/m, m/rad].
    """
    (ja, _, ra), (jb, _, rb) = _geometry(connection, bodies, positions, np.zeros(6 * len(bodies)))
    g = np.zeros(6 * len(bodies))
    for j, r, sign in ((ja, ra, -1.0), (jb, rb, 1.0)):
        if j is not None:
            g[6 * j:6 * j + 6] += sign * point_transform(r).T @ lin.direction
    return g


def elongation_amplitude(lin: Linearised, bodies: Sequence[str], positions: Mapping[str, Sequence[float]],
                         connection: Connection, motions: np.ndarray) -> np.ndarray:
    """Return |e . (u_B - u_A)| [m], the amplitude of the element's dynamic elongation.

    Parameters
    ----------
    lin : Linearised
        The element's linearisation (its direction e).
    bodies : Sequence[str]
        The bodies' names.
    positions : Mapping[str, Sequence[float]]
        Each body's reference point in the arranged geometry [m].
    connection : Connection
        The connection.
    motions : np.ndarray
        Complex body motions (..., 6N) about the arranged geometry [m, rad] (e.g. RAO x wave
        amplitude).

    Returns
    -------
    np.ndarray
        Amplitudes [m] (...).
    """
    return np.abs(np.asarray(motions) @ elongation_vector(lin, bodies, positions, connection))
