"""The flow of solved Capytaine problems, for the modules outside ``bem/`` that post-process it.

Used by :mod:`offload.drift` and :mod:`offload.checks`: the incident wave, the source distribution's
potential and velocity at points, Kochin functions, and the radiation potentials with the incident
flow of one frequency (Haskind's relation).

Keeping these here keeps Capytaine's solver side (solvers, problems, Green functions, engines) in
``bem/``: the callers pass and receive results and plain arrays. Conventions are Capytaine's:
e^{-i omega t}, potentials per unit wave amplitude or unit motion amplitude, normals out of the
body into the fluid.
"""

from __future__ import annotations

from collections.abc import Sequence

import capytaine as cpt
import numpy as np
from capytaine.bem.airy_waves import airy_waves_potential, airy_waves_velocity
from capytaine.post_pro import compute_kochin

from offload.bem.bodies import capytaine_system
from offload.bem.near_far import influence_block
from offload.errors import InputError


def incident_potential(points: np.ndarray, problem) -> np.ndarray:
    """Return the potential [m^2/s per m of wave] of ``problem``'s incident (Airy) wave at ``points`` (n, 3).

    Parameters
    ----------
    points : np.ndarray
        Points (n, 3) [m].
    problem
        A Capytaine diffraction problem (frequency, heading, depth).

    Returns
    -------
    np.ndarray
        Complex potential (n,), e^{-i omega t}.
    """
    return airy_waves_potential(points, problem)


def incident_velocity(points: np.ndarray, problem) -> np.ndarray:
    """Return the velocity (n, 3) [m/s per m of wave] of ``problem``'s incident (Airy) wave at ``points``.

    Parameters
    ----------
    points : np.ndarray
        Points (n, 3) [m].
    problem
        A Capytaine diffraction problem.

    Returns
    -------
    np.ndarray
        Complex velocity (n, 3), e^{-i omega t}.
    """
    return airy_waves_velocity(points, problem)


def kochin(result, theta: np.ndarray) -> np.ndarray:
    """Return the Kochin function H(theta) of a solved diffraction or radiation ``result``.

    Parameters
    ----------
    result
        A Capytaine result (Capytaine's ``compute_kochin``: per unit wave or motion
        amplitude).
    theta : np.ndarray
        Angles [rad].

    Returns
    -------
    np.ndarray
        H(theta), complex.
    """
    return compute_kochin(result, theta)


def green_parameters(result) -> dict:
    """Return the Green function's parameters of the frequency and depth ``result`` was solved at."""
    return dict(free_surface=result.free_surface, water_depth=result.water_depth,
                wavenumber=result.encounter_wavenumber)


def source_velocity_operator(solver, rows, sources, gf: dict) -> np.ndarray:
    """Return the gradient of the source integrals over ``sources`` at the centres of ``rows`` [1/m].

    (3 n, m) matrix of the gradient of the Green function's source integrals over the panels
    ``sources`` at the centres of the panels ``rows`` [1/m] (row 3 i + k: component k at panel i),
    with the self-influence term on the leading diagonal, as Capytaine's ``build_fullK_matrix``
    (far pairs by the series, :func:`offload.bem.near_far.influence_block`); ``gf``:
    :func:`green_parameters`.
    """
    gradient = influence_block(solver.engine.green_function, rows, sources, dict(gf, adjoint_double_layer=True),
                               diagonal=True, early_dot_product=False)[1]
    # the (3, n, m) gradient as one (3 n, m) matrix, row 3 i + k (Fortran order): one product per
    # flow (each component of the 3-D array as a strided view multiplies 12x slower: measured at
    # standard, 1,624 x 2,608)
    return gradient.reshape((3 * gradient.shape[1], gradient.shape[2]), order="F")


def source_potential_operator(solver, points: np.ndarray, sources, gf: dict) -> np.ndarray:
    """Return the source integrals over the panels ``sources`` at ``points`` [m].

    (n, m) matrix of the Green function's source integrals over the panels ``sources`` (a plain
    Capytaine ``Mesh``, not a symmetric one) at ``points`` (n, 3) [m] (Capytaine's S matrix with
    points as rows).

    Raises
    ------
    InputError
        If the Green function returned NaN (as Capytaine's ``build_S_matrix`` checks).
    """
    # the Green function's own evaluate, as Capytaine's build_S_matrix does row by row: that one
    # copies the mesh (mesh.merged()) and so recomputes its panel geometry in Python loops on every
    # call, and above 500 points returns a LazyMatrix that rebuilds its rows on every product
    S = np.asarray(solver.engine.green_function.evaluate(np.asarray(points, float), sources, **gf)[0])
    if np.isnan(S).any():
        raise InputError("points", "the Green function is NaN at some of the points (a point on a panel?)")
    return S


def radiation_and_incident_flow(bodies: Sequence, env, omega: float, wave_direction: Sequence[float]):
    """Return what Haskind's relation needs at one frequency ``omega`` [rad/s].

    With Capytaine's default solver: the radiation potentials on the panels of the system of
    ``bodies`` (lids included), and the normal velocity of the incident wave at each panel
    centre for each heading [rad].

    Returns ``(mesh, on_hull, potentials, incident_normal_velocity, dofs)``: the system's panel mesh
    (lid panels after the hull's when there is a lid), the mask of the hull panels (lid panels are
    inside the hull, not on the fluid boundary), potentials (n_dofs, n_panels) [m^2/s per unit
    motion amplitude], incident normal velocities (n_headings, n_panels) [m/s per m of wave] and the
    dof names.
    """
    system = capytaine_system(list(bodies))
    solver = cpt.BEMSolver()
    common = dict(body=system, omega=float(omega), water_depth=env.capytaine_depth, rho=env.rho, g=env.g)
    radiation = [solver.solve(cpt.RadiationProblem(radiating_dof=d, **common), keep_details=True)
                 for d in system.dofs]
    mesh = system.mesh_including_lid if system.lid_mesh is not None else system.mesh
    on_hull = np.ones(mesh.nb_faces, dtype=bool)
    if system.lid_mesh is not None:
        lid = {tuple(c) for c in np.round(system.lid_mesh.faces_centers, 6)}
        on_hull = np.array([tuple(c) not in lid for c in np.round(mesh.faces_centers, 6)])
    heads = np.atleast_1d(np.asarray(wave_direction, dtype=float))
    dphi0 = np.array([np.einsum("ij,ij->i", airy_waves_velocity(
        mesh.faces_centers, cpt.DiffractionProblem(wave_direction=float(beta), **common)), mesh.faces_normals)
        for beta in heads]).reshape(heads.size, mesh.nb_faces)
    potentials = np.array([r.potential for r in radiation])
    return mesh, on_hull, potentials, dphi0, [str(d) for d in system.dofs]
