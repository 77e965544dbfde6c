"""Mean position of connected bodies.

The static equilibrium under steady loads, then the linear connection and mooring matrices about
it.

The unknowns are the bodies' mean offsets q (6 per body: translation of the reference point [m],
roll, pitch, yaw [rad] as in :func:`offload.mooring.turret.rotation_matrix`). The residual

    R(q) = F_mean + sum_c Q_c(q) + [Q_T(q) - Q_T(0)] - C q = 0

holds the steady loads F_mean (mean drift, wind, current, a tug's pull: forces [N] and moments
about each reference point [N m]), the connections' exact nonlinear loads Q_c
(:func:`offload.motions.connections.element_loads`: their laws, slack and lift-off included), the
turret mooring's exact load Q_T (:func:`offload.mooring.turret.turret_state`, the catenary solver;
its zero-offset load, the lines' weight and pretension, is taken as balanced in the hydrostatic
condition, which is defined with the mooring on) and the hulls' linear restoring C (zero in surge,
sway and yaw). It is solved by Newton's method with the tangent stiffness of every term (a
least-squares step: a free-floating direction with no load stays at zero), to a residual below
``tol`` of the largest load. Each evaluation of the turret starts its lines from the previous one's
tensions (warm start: the same solutions to 4e-10 of a tension, docs/mooring.md).
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from offload.errors import InputError, PhysicsWarning
from offload.motions.connections import (Connection, Linearised, arranged_length, connection_matrices,
                                         element_loads, law_for, linearise)


@dataclass(frozen=True)
class TurretOn:
    """A turret mooring on body ``body``, built about the body's reference point.

    A turret mooring (:class:`offload.mooring.turret.Turret`, built about the body's reference
    point: ``cog_z`` 0 and ``turret_x`` measured from it) on body ``body``.
    """

    body: str
    turret: object


@dataclass(frozen=True)
class Equilibrium:
    """The mean position and the linear matrices about it.

    ``offsets`` (6N) of each body [m, rad]; ``forces`` each connection's axial force [N] (tension
    positive) by name; ``linearised`` each connection's :class:`Linearised` about the offsets;
    ``stiffness`` and ``damping`` (6N x 6N) of the connections plus the turret (symmetric);
    ``iterations`` of Newton's method.
    """

    bodies: tuple[str, ...]
    offsets: np.ndarray
    forces: dict
    linearised: tuple[Linearised, ...]
    stiffness: np.ndarray
    damping: np.ndarray
    iterations: int


def _turret_parts(turret: TurretOn | None, bodies: Sequence[str]):
    if turret is None:
        return None
    if turret.body not in bodies:
        raise InputError("turret.vessel", f"unknown body {turret.body!r}; the system has {list(bodies)}")
    if turret.turret.cog_z != 0.0:
        raise InputError("turret.cog_z", "build the turret about the body's reference point (cog_z = 0)")
    return list(bodies).index(turret.body)


def static_equilibrium(bodies: Sequence[str], positions: Mapping[str, Sequence[float]],
                       restoring: Mapping[str, np.ndarray], connections: Sequence[Connection],
                       mean_loads: Mapping[str, Sequence[float]] | None = None, *, turret: TurretOn | None = None,
                       tol: float = 1e-9, max_iterations: int = 60) -> Equilibrium:
    """Solve the mean position (module docstring) and linearise the connections and the turret about it.

    The connections' laws pass through their mean forces at the arranged geometry
    (:func:`offload.motions.connections.law_for`).

    Parameters
    ----------
    bodies : Sequence[str]
        Body names.
    positions : Mapping[str, Sequence[float]]
        Each body's reference point in the arranged geometry [m].
    restoring : Mapping[str, np.ndarray]
        Each body's 6x6 hull restoring [SI].
    connections : Sequence[Connection]
        The connections between the bodies (and the earth).
    mean_loads : Mapping[str, Sequence[float]] | None, optional
        Per body 6 steady loads [N, N m] (missing: none).
    turret : TurretOn | None, optional
        A turret mooring on one body, built about its reference point.
    tol : float, optional
        Tolerance of Newton's method.
    max_iterations : int, optional
        Newton steps.

    Returns
    -------
    Equilibrium
        The offsets [m, rad], the connections' forces [N] and the linear matrices about the
        mean position.

    Raises
    ------
    InputError
        When no equilibrium is found (e.g. a steady load that no connection or mooring
        holds), or a body of ``mean_loads`` or the turret is unknown.
    """
    from offload.mooring.turret import linear_stiffness_matrix, turret_state

    bodies = tuple(bodies)
    n = 6 * len(bodies)
    C = np.zeros((n, n))
    for j, b in enumerate(bodies):
        C[6 * j:6 * j + 6, 6 * j:6 * j + 6] = np.asarray(restoring[b], float)
    F = np.zeros(n)
    for b, f in (mean_loads or {}).items():
        if b not in bodies:
            raise InputError(f"mean_loads.{b}", f"unknown body; the system has {list(bodies)}")
        F[6 * bodies.index(b):6 * bodies.index(b) + 6] = np.asarray(f, float)
    laws = [law_for(c, arranged_length(c, positions)) for c in connections]
    jt = _turret_parts(turret, bodies)
    # the latest turret state: its lines' tensions start the next solves (the iteration moves the
    # fairleads little between two evaluations; at the same displacement the solves return at once)
    latest = [turret_state(turret.turret)] if jt is not None else [None]
    t0 = latest[0].load if jt is not None else None

    def turret_load(qt):
        latest[0] = turret_state(turret.turret, qt, initial=latest[0])
        return latest[0].load

    def residual(q):
        r = F - C @ q
        for c, law in zip(connections, laws):
            r += element_loads(c, law, bodies, positions, q)[0]
        if jt is not None:
            r[6 * jt:6 * jt + 6] += turret_load(q[6 * jt:6 * jt + 6]) - t0
        return r

    def tangent(q):
        K = C.copy()
        for c, law in zip(connections, laws):
            K += linearise(c, bodies, positions, q, law=law, symmetric=False).stiffness
        if jt is not None:
            s = slice(6 * jt, 6 * jt + 6)
            K[s, s] += linear_stiffness_matrix(turret.turret, q[s], symmetric=False, initial=latest[0])
        return K

    q = np.zeros(n)
    r = residual(q)
    scale = max(np.abs(F).max(), max((abs(c.mean_force) for c in connections), default=0.0), 1.0)
    it = 0
    while np.abs(r).max() > tol * scale:
        it += 1
        if it > max_iterations:
            raise InputError("mean_loads", f"no static equilibrium found in {max_iterations} Newton steps "
                                           f"(residual {np.abs(r).max():.3g} of {scale:.3g}): is every steady "
                                           "load held by a connection, the mooring or the hull?")
        step = np.linalg.lstsq(tangent(q), r, rcond=1e-12)[0]
        for _ in range(30):  # halve the step until the residual falls (slack elements, catenaries)
            try:
                r_new = residual(q + step)
            except (RuntimeError, InputError):  # a catenary unsolvable that far out
                step = 0.5 * step
                continue
            if np.abs(r_new).max() < np.abs(r).max():
                break
            step = 0.5 * step
        q, r = q + step, r_new
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", PhysicsWarning)
        K, B, lins = connection_matrices(connections, bodies, positions, q)
    for w in caught:
        warnings.warn(str(w.message), PhysicsWarning, stacklevel=2)
    if jt is not None:
        s = slice(6 * jt, 6 * jt + 6)
        K[s, s] += linear_stiffness_matrix(turret.turret, q[s], initial=latest[0])
    return Equilibrium(bodies, q, {lin.name: lin.force for lin in lins}, tuple(lins), K, B, it)
