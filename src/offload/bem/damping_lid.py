"""Exterior radiation/diffraction with a damping lid on a patch of the free surface (SPEC S11).

Linear potential flow over-predicts the resonance of the free surface trapped between two hulls side
by side (or in a moonpool). The established remedy (Chen X.-B. 2005, "Hydrodynamic analysis for
offshore LNG terminals", Proc. 2nd Int. Workshop on Applied Offshore Hydrodynamics, Rio de Janeiro;
used by Pauw, Huijsmans & Voogt 2007, OMAE2007-29374) adds a dissipative term to the free-surface
condition on the gap only:

    -omega^2 phi + g phi_z - i omega eps phi = 0      on the lid (e^{-i omega t}),

i.e. ``phi_z = (omega^2/g + kappa) phi`` with the lid coefficient ``kappa = i omega eps / g``.
``eps`` [1/s] >= 0 dissipates energy (docs/gap.md proves it: mean dissipated power
``rho g eps / 2 * integral |eta|^2 dS``). Chen's nondimensional form ``phi_z = nu (1 + i eps_c) phi``
(``nu = omega^2/g``) is ``eps = eps_c * omega``; pass ``relative=True`` to give ``eps_c``.

Capytaine 3.0 has no damping lid, so the boundary integral equation is assembled here from Capytaine's
free-surface Green function matrices (``S`` single layer, ``D`` double layer, direct method): with
``B`` the body panels (hull, plus Capytaine's interior lid if any) and ``L`` the damping-lid panels,

    [ D_BB      kappa S_BL     ] [phi_B]   [ S_BB v_n ]
    [ D_LB   I + kappa S_LL    ] [phi_L] = [ S_LB v_n ]

(derivation in docs/gap.md: the free-term coefficient of a point on z = 0 is 1, not 1/2, because the
Green function's image doubles the singularity). With ``kappa = 0`` the first row is exactly
Capytaine's direct method and the second row its representation formula on the free surface.

Output: the same ``xarray.Dataset`` layout as :func:`offload.bem.solve.solve_exterior` (added mass,
radiation damping, Froude-Krylov, diffraction and excitation forces; ``incident_elevation``,
``diffraction_elevation``, ``radiation_elevation`` at ``field_points`` [m/m]), plus ``lid_elevation``
variables on the lid panels and the mean power the lid dissipates per problem.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from concurrent.futures import Executor
from dataclasses import dataclass
from functools import cached_property

import capytaine as cpt
import numpy as np
import xarray as xr
from capytaine.bem.airy_waves import airy_waves_free_surface_elevation

from offload.bem.bodies import BEMBody, mesh_fingerprint
from offload.bem.cache import FrequencyCache, content_hash, default_cache_dir
from offload.bem.hull_blocks import HullBlocks, HullSystem, assembles, hull_system, system_matrices
from offload.bem.batched import refined_solve
from offload.bem.near_far import Panels, influence_block
from offload.bem.solve import check_frequencies, check_headings, exterior_key, frequency_problems
from offload.bem.solve import green_function as project_green_function
from offload.bem.sweep import FrequencyTask, Sweep, solve_frequencies
from offload.environment import Environment
from offload.errors import InputError, require_range

#: Lid vertices must lie this close to z = 0 [m].
LID_Z_TOL = 1e-6

_KEEP = ["added_mass", "radiation_damping", "Froude_Krylov_force", "diffraction_force"]


def lid_coefficient(omega: float, epsilon: float, g: float, *, relative: bool = False) -> complex:
    """Return the lid coefficient ``kappa`` [1/m] of ``phi_z = (omega^2/g + kappa) phi`` (Chen 2005).

    Parameters
    ----------
    omega : float
        Frequency [rad/s].
    epsilon : float
        Damping coefficient, [1/s] (``relative=False``) or Chen's nondimensional eps_c.
    g : float
        Gravity [m/s^2].
    relative : bool, optional
        ``epsilon`` is Chen's eps_c, so that ``eps = eps_c * omega``.

    Returns
    -------
    complex
        ``kappa = i omega eps / g`` (purely imaginary, positive imaginary part for eps > 0).
    """
    eps = epsilon * omega if relative else epsilon
    return 1j * omega * eps / g


def _check_lid(lid_mesh) -> cpt.Mesh:
    mesh = lid_mesh.merged() if hasattr(lid_mesh, "merged") else lid_mesh
    if getattr(mesh, "nb_faces", 0) == 0:
        raise InputError("lid_mesh", "the damping lid has no panels")
    if np.max(np.abs(mesh.vertices[:, 2])) > LID_Z_TOL:
        raise InputError("lid_mesh", f"lid panels must lie on z = 0, max |z| = "
                                     f"{np.max(np.abs(mesh.vertices[:, 2])):g} m")
    return mesh


def _check_points(field_points) -> np.ndarray | None:
    if field_points is None:
        return None
    p = np.atleast_2d(np.asarray(field_points, dtype=float))
    if p.shape[1] not in (2, 3) or not np.all(np.isfinite(p)):
        raise InputError("field_points", "must be finite (n, 2) horizontal points (x, y) [m]")
    return np.column_stack([p[:, 0], p[:, 1], np.zeros(len(p))])


def _solve_frequency(gf, system, hulls: HullSystem | None, blocks: HullBlocks | None, env: Environment, omega: float,
                     headings: np.ndarray, lid, kappa: complex, points: np.ndarray | None,
                     keep_potentials: bool, body_mesh) -> xr.Dataset:
    """Assemble and solve the lid-augmented direct boundary integral equation at one frequency.

    ``body_mesh``: the system's hull and interior-lid panels merged (or their :class:`Panels`),
    ``lid`` the damping lid's (built once per sweep: Capytaine computes a new mesh's geometry in
    Python, 2.6 s per frequency for the standard side by side).
    """
    problems = frequency_problems(system, env, omega, headings)
    gfp = dict(free_surface=0.0, water_depth=env.capytaine_depth, wavenumber=problems[0].wavenumber)
    nb, nl = body_mesh.nb_faces, lid.nb_faces

    # D_BB carries Capytaine's free term (1/2 on the hull, 1 on z = 0 panels), as in its direct solver;
    # assembled per hull, so the hulls' self blocks are shared with the other arrangements' solves
    if hulls is not None:
        s_bb, d_bb = (np.asarray(m) for m in system_matrices(gf, hulls, blocks, **gfp, adjoint_double_layer=False))
    else:
        s_bb, d_bb = influence_block(gf, body_mesh, body_mesh, dict(gfp, adjoint_double_layer=False), diagonal=True)
    # the lid's blocks with the far pairs by the series, as the hulls' (offload.bem.near_far)
    s_lb, d_lb = influence_block(gf, lid, body_mesh, dict(gfp, adjoint_double_layer=False))
    s_bl, _ = influence_block(gf, body_mesh, lid, dict(gfp, adjoint_double_layer=False))
    s_ll, _ = influence_block(gf, lid, lid, dict(gfp, adjoint_double_layer=False))

    # free term on the lid: 1 (the Rankine singularity and its image coincide on z = 0)
    lhs = np.block([[d_bb, kappa * s_bl], [d_lb, np.eye(nl) + kappa * s_ll]])
    vn = np.column_stack([p.boundary_condition for p in problems]).astype(complex)
    rhs = np.vstack([s_bb @ vn, s_lb @ vn])
    del s_bb, d_bb  # the solve keeps lhs and its single-precision factors: free these first
    solve_with_lid = getattr(blocks, "solve_with_lid", None)  # offload.bem.block_iterative (a lever)
    phi = refined_solve(lhs, rhs) if solve_with_lid is None or hulls is None else solve_with_lid(hulls, lhs, rhs, nb)
    phi_b, phi_l = phi[:nb], phi[nb:]

    results = []
    for k, pb in enumerate(problems):
        pressure = 1j * omega * env.rho * phi_b[:, k]
        forces = system.integrate_pressure(pressure[system.hull_mask])
        results.append(pb.make_results_container(forces))
    ds = cpt.assemble_dataset(results, hydrostatics=False)[_KEEP]
    ds = ds.drop_vars([c for c in ds.coords
                       if c not in ("omega", "wave_direction", "radiating_dof", "influenced_dof")])
    ds = ds.expand_dims("omega") if "omega" not in ds.dims else ds
    ds = ds.assign_coords(radiating_dof=ds["radiating_dof"].values.astype(str),
                          influenced_dof=ds["influenced_dof"].values.astype(str))

    n_rad = len(system.dofs)
    rad_dofs = [str(p.radiating_dof) for p in problems[:n_rad]]
    dirs = [float(p.wave_direction) for p in problems[n_rad:]]
    eta_l = 1j * omega / env.g * phi_l  # eta = -(1/g) d(phi)/dt = i omega phi / g
    # mean power the lid takes out, rho g eps / 2 * int |eta|^2 dS (docs/gap.md), eps = g Im(kappa) / omega;
    # the real part of kappa (e.g. a rigid lid) does no mean work
    eps = np.imag(kappa) * env.g / omega
    power = 0.5 * env.rho * env.g * eps * (lid.faces_areas @ np.abs(eta_l) ** 2)
    lid_vars = {
        "lid_radiation_elevation": (("omega", "radiating_dof", "lid_panel"), eta_l[:, :n_rad].T[None]),
        "lid_diffraction_elevation": (("omega", "wave_direction", "lid_panel"), eta_l[:, n_rad:].T[None]),
        "lid_radiation_dissipation": (("omega", "radiating_dof"), power[:n_rad][None]),
        "lid_diffraction_dissipation": (("omega", "wave_direction"), power[n_rad:][None]),
    }
    if keep_potentials:
        rad, dif = ("omega", "radiating_dof"), ("omega", "wave_direction")
        lid_vars.update({
            "body_radiation_potential": ((*rad, "body_panel"), phi_b[:, :n_rad].T[None]),
            "body_diffraction_potential": ((*dif, "body_panel"), phi_b[:, n_rad:].T[None]),
            "body_radiation_normal_velocity": ((*rad, "body_panel"), vn[:, :n_rad].T[None]),
            "body_diffraction_normal_velocity": ((*dif, "body_panel"), vn[:, n_rad:].T[None]),
            "lid_radiation_potential": ((*rad, "lid_panel"), phi_l[:, :n_rad].T[None]),
            "lid_diffraction_potential": ((*dif, "lid_panel"), phi_l[:, n_rad:].T[None]),
        })
    if points is not None:
        # representation formula at free-surface points (free term 1 on z = 0)
        s_pb, d_pb = gf.evaluate(points, body_mesh, **gfp, adjoint_double_layer=False,
                                 diagonal_term_in_double_layer=False)
        s_pl, _ = gf.evaluate(points, lid, **gfp, adjoint_double_layer=False,
                              diagonal_term_in_double_layer=False)
        phi_p = s_pb @ vn - d_pb @ phi_b - kappa * (s_pl @ phi_l)
        eta_p = 1j * omega / env.g * phi_p
        inc = np.array([airy_waves_free_surface_elevation(points[:, :2], p) for p in problems[n_rad:]])
        lid_vars.update({
            "radiation_elevation": (("omega", "radiating_dof", "point"), eta_p[:, :n_rad].T[None]),
            "diffraction_elevation": (("omega", "wave_direction", "point"), eta_p[:, n_rad:].T[None]),
            "incident_elevation": (("omega", "wave_direction", "point"), inc[None]),
        })
    extra = xr.Dataset(lid_vars, coords={"omega": [omega], "radiating_dof": rad_dofs,
                                         "wave_direction": dirs})
    return ds.merge(extra, join="exact")


@dataclass
class LidTask(FrequencyTask):
    """One frequency of :func:`solve_with_lid_coefficient` (a picklable task).

    ``task(omega, kappa)`` -> its dataset. The Capytaine system and the Green function are built on
    first use, once per process.
    """

    bodies: list[BEMBody]
    env: Environment
    headings: np.ndarray
    lid: cpt.Mesh
    points: np.ndarray | None
    keep_potentials: bool
    green_function: object | None = None
    blocks: HullBlocks | None = None
    epsilon: float = 0.0
    relative: bool = False

    def coefficient(self, omega: float) -> tuple[complex]:
        """Return the lid coefficient of ``omega`` from ``epsilon`` and ``relative``.

        (:func:`lid_coefficient`), as the extra argument of ``self(omega, kappa)``.
        """
        return (lid_coefficient(omega, self.epsilon, self.env.g, relative=self.relative),)

    @cached_property
    def gf(self):
        """The Green function: the task's own, else :func:`offload.bem.solve.green_function`."""
        if self.green_function is not None:
            return self.green_function
        return project_green_function()

    def __call__(self, omega: float, kappa: complex) -> xr.Dataset:
        """Solve frequency ``omega`` [rad/s] with lid coefficient ``kappa`` [1/m]; return its dataset."""
        return _solve_frequency(self.gf, self.system, self.hulls, self.blocks, self.env, omega, self.headings,
                                self.lid_panels, kappa, self.points, self.keep_potentials, self.body_panels)

    @cached_property
    def body_mesh(self) -> cpt.Mesh:
        """The system's hull and interior-lid panels as one mesh (Capytaine's merged order)."""
        return self.system.mesh_including_lid.merged()

    @cached_property
    def body_panels(self) -> Panels:
        """:attr:`body_mesh`'s panels, their geometry computed once."""
        return Panels.of(self.body_mesh)

    @cached_property
    def lid_panels(self) -> Panels:
        """The damping lid's panels, their geometry computed once."""
        return Panels.of(self.lid)

    @cached_property
    def hulls(self) -> HullSystem | None:
        """The system's hulls for assembling its matrices (None: lids Capytaine generates)."""
        return hull_system(self.bodies, self.system) if assembles(self.bodies) else None

    def finish(self, ds: xr.Dataset) -> xr.Dataset:
        """Add the excitation force and the lid's (and body panels') geometry to solved frequencies."""
        ds = ds.copy()
        ds["excitation_force"] = ds["Froude_Krylov_force"] + ds["diffraction_force"]
        lid = self.lid
        ds = ds.assign_coords(lid_panel_x=("lid_panel", lid.faces_centers[:, 0]),
                              lid_panel_y=("lid_panel", lid.faces_centers[:, 1]),
                              lid_panel_area=("lid_panel", lid.faces_areas))
        if self.keep_potentials:
            body_mesh = self.body_mesh
            ds = ds.assign_coords(
                body_panel_center=(("body_panel", "xyz"), body_mesh.faces_centers),
                body_panel_normal=(("body_panel", "xyz"), body_mesh.faces_normals),
                body_panel_area=("body_panel", body_mesh.faces_areas))
        return ds.assign_attrs(_attrs(self.bodies, self.env, lid))


def _attrs(bodies: list[BEMBody], env: Environment, lid: cpt.Mesh) -> dict:
    return dict(
        rho=env.rho, g=env.g, water_depth=float(env.depth), capytaine_version=cpt.__version__,
        bem_method="direct+damping_lid", bodies=",".join(x.name for x in bodies),
        positions=str([tuple(map(float, x.position)) for x in bodies]),
        panels=str([int(x.mesh.nb_faces) for x in bodies]), lid=str([x.lid for x in bodies]),
        damping_lid_panels=int(lid.nb_faces),
    )


def solve_with_lid_coefficient(
    bodies: list[BEMBody],
    env: Environment,
    omega: Sequence[float],
    wave_direction: Sequence[float],
    lid_mesh,
    kappa: complex | Sequence[complex],
    *,
    field_points: np.ndarray | None = None,
    green_function=None,
    keep_potentials: bool = False,
    progress: bool = False,
    executor: Executor | None = None,
    on_result: Callable[[float, xr.Dataset], None] | None = None,
) -> xr.Dataset:
    """Solve the exterior problem with the lid condition ``phi_z = (omega^2/g + kappa) phi`` on ``lid_mesh``.

    The general form behind :func:`solve_exterior_with_damping_lid`: ``kappa = 0`` is the ordinary
    free surface, ``kappa = i omega eps / g`` Chen's damping lid, ``kappa = -omega^2/g`` a rigid lid
    (``phi_z = 0``), which is how the lid terms are checked against Capytaine.

    Parameters
    ----------
    bodies, env, omega, wave_direction
        As :func:`offload.bem.solve.solve_exterior` [rad/s, rad].
    lid_mesh
        Free-surface panels at z = 0, outside every hull (e.g.
        :func:`offload.bem.gap.gap_lid_mesh`).
    kappa : complex | Sequence[complex]
        Lid coefficient [1/m], one value or one per frequency (in the order of ``omega``).
    field_points : np.ndarray | None, optional
        Optional (n, 2) free-surface points (x, y) [m] for the elevations.
    green_function
        A Capytaine Green function (default ``Delhommeau`` with the Fortran Prony decomposition).
    keep_potentials : bool, optional
        Also return the potentials [m^2/s] and normal velocities [m/s] on the body panels
        (Capytaine's hull + interior lid, merged order) and the potentials on the lid panels, with
        the panels' centres, normals and areas (for far-field and energy checks).
    progress : bool, optional
        Show a progress bar over frequencies.
    executor : Executor | None, optional
        None (default): solve here, one frequency after another; an executor (a Dask cluster,
        :mod:`offload.cluster`): one task per frequency on it, the same results.
    on_result : Callable[[float, xr.Dataset], None] | None, optional
        Called as ``on_result(omega, ds)`` with each frequency's finished dataset (the layout of the
        return value, one frequency) as it arrives: the cache's ``store``.

    Returns
    -------
    xr.Dataset
        The dataset described in the module docstring, sorted by frequency.
    """
    w = check_frequencies(omega, env)
    b = np.sort(check_headings(wave_direction))  # Capytaine's dataset sorts headings
    kap = np.broadcast_to(np.asarray(kappa, dtype=complex), w.shape)
    if not np.all(np.isfinite(kap)):
        raise InputError("kappa", "lid coefficients must be finite")
    lid = _check_lid(lid_mesh)
    points = _check_points(field_points)
    task = LidTask(bodies, env, b, lid, points, keep_potentials, green_function)
    task.system  # noqa: B018  built here first: bad bodies raise before any solve
    order = np.argsort(w)
    store = None if on_result is None else (lambda om, ds: on_result(om, task.finish(ds)))
    parts = solve_frequencies(task, w[order], [(complex(kap[i]),) for i in order], executor=executor,
                              on_result=store, progress=progress, description="BEM + damping lid")
    return task.finish(xr.concat(parts, dim="omega"))


def damping_lid_sweep(bodies: list[BEMBody], env: Environment, wave_direction: Sequence[float], lid_mesh,
                      epsilon: float, *, relative: bool = False, field_points: np.ndarray | None = None,
                      green_function=None, keep_potentials: bool = False, cache_dir=None,
                      blocks: HullBlocks | None = None) -> Sweep:
    """Return the sweep :func:`solve_exterior_with_damping_lid` runs, checked and ready.

    For :func:`offload.bem.sweep.fill_caches_by_frequency`.

    Parameters
    ----------
    bodies, env, wave_direction, lid_mesh, epsilon, relative, field_points, green_function, keep_potentials, cache_dir
        As :func:`solve_exterior_with_damping_lid`.
    blocks : HullBlocks | None, optional
        As in :func:`offload.bem.solve.exterior_sweep`.

    Returns
    -------
    Sweep
        Its task (whose ``epsilon`` and ``relative`` give each frequency's lid coefficient),
        the finishing step and the cache it reads.
    """
    eps = require_range("epsilon", epsilon, 0.0, None)
    b = np.sort(check_headings(wave_direction))
    lid = _check_lid(lid_mesh)
    points = _check_points(field_points)
    key = content_hash(
        exterior_key(bodies, env, b, None if points is None else points[:, :2], "direct+damping_lid"),
        mesh_fingerprint(lid), eps, bool(relative), bool(keep_potentials),
        "default" if green_function is None else str(green_function))
    task = LidTask(bodies, env, b, lid, points, keep_potentials, green_function, blocks, eps, bool(relative))
    return Sweep(task, FrequencyCache(cache_dir or default_cache_dir(), key), task.coefficient, task.finish)


def solve_exterior_with_damping_lid(
    bodies: list[BEMBody],
    env: Environment,
    omega: Sequence[float],
    wave_direction: Sequence[float],
    lid_mesh,
    epsilon: float,
    *,
    relative: bool = False,
    field_points: np.ndarray | None = None,
    green_function=None,
    keep_potentials: bool = False,
    cache_dir=None,
    use_cache: bool = False,
    progress: bool = False,
    executor: Executor | None = None,
) -> xr.Dataset:
    """Solve the exterior radiation/diffraction of ``bodies`` with Chen's (2005) damping lid on ``lid_mesh``.

    Parameters
    ----------
    bodies : list[BEMBody]
        Wetted hulls in the global frame (as for ``solve_exterior``).
    env : Environment
        Depth (deep or finite), density, gravity.
    omega : Sequence[float]
        Frequencies [rad/s].
    wave_direction : Sequence[float]
        Headings [rad].
    lid_mesh
        The damped free-surface patch, panels at z = 0 outside every hull
        (:func:`offload.bem.gap.gap_lid_mesh` for a side-by-side gap).
    epsilon : float
        Damping coefficient eps >= 0 [1/s] of ``-omega^2 phi + g phi_z - i omega eps phi = 0``; with
        ``relative=True`` Chen's nondimensional eps_c (``phi_z = nu (1 + i eps_c) phi``, eps = eps_c
        omega). 0 gives the undamped linear solution.
    field_points : np.ndarray | None, optional
        Optional (n, 2) free-surface points (x, y) [m] (e.g. the gap centreline) where incident,
        diffraction and radiation elevations are returned [m/m].
    green_function
        A Capytaine Green function (default ``Delhommeau`` with the Fortran Prony decomposition).
    keep_potentials : bool, optional
        Also return the panel potentials (see :func:`solve_with_lid_coefficient`).
    cache_dir
        Cache root (default ``$OFFLOAD_CACHE`` or ``.offload-cache``), as ``solve_exterior``.
    use_cache : bool, optional
        Read and write the per-frequency cache (key: everything ``solve_exterior``'s key holds, plus
        the lid mesh, ``epsilon``, ``relative``, ``keep_potentials`` and the Green function).
    progress : bool, optional
        Show a progress bar over frequencies.
    executor : Executor | None, optional
        As :func:`solve_with_lid_coefficient`; each solved frequency is stored in the cache as it
        arrives, so an interrupted sweep resumes.

    Returns
    -------
    xr.Dataset
        ``solve_exterior``'s dataset layout plus ``lid_*_elevation`` on the lid panels and
        ``lid_*_dissipation`` [W per unit amplitude^2], attributes ``damping_lid_epsilon`` and
        ``damping_lid_relative``.
    """
    w = check_frequencies(omega, env)
    sweep = damping_lid_sweep(bodies, env, wave_direction, lid_mesh, epsilon, relative=relative,
                              field_points=field_points, green_function=green_function,
                              keep_potentials=keep_potentials, cache_dir=cache_dir)
    eps, b, lid, points = sweep.task.epsilon, sweep.task.headings, sweep.task.lid, sweep.task.points
    cache = sweep.cache if use_cache else None
    parts = {}
    for om in w:
        ds = cache.load(float(om)) if cache else None
        if ds is not None:
            parts[float(om)] = ds.drop_attrs() if hasattr(ds, "drop_attrs") else ds
    missing = [float(om) for om in w if float(om) not in parts]
    if missing:
        kappa = [sweep.task.coefficient(om)[0] for om in missing]
        new = solve_with_lid_coefficient(bodies, env, missing, b, lid, kappa, field_points=points,
                                         green_function=green_function, keep_potentials=keep_potentials,
                                         progress=progress, executor=executor,
                                         on_result=cache.store if cache else None)
        parts.update({float(om): new.sel(omega=[om]) for om in new["omega"].values})
    out = xr.concat([parts[k] for k in sorted(parts)], dim="omega")
    out.attrs = _attrs(bodies, env, lid)
    out.attrs.update(damping_lid_epsilon=eps, damping_lid_relative=int(bool(relative)))
    if cache:
        out.attrs["cache_key"] = cache.key
    return out
