"""The exterior radiation/diffraction database of one body or a system of bodies (SPEC S2, S3, S7).

For every frequency the 6N radiation problems and the diffraction problems of all headings are
solved together, as one multi-right-hand-side system (:mod:`offload.bem.batched`): one influence
matrix, one factorisation, one back-substitution for all of them. The centreline symmetry of the
meshes is used whenever the bodies keep it (Capytaine's ``ReflectionSymmetricMesh``). Results are
cached per frequency (:mod:`offload.bem.cache`).

Output: an ``xarray.Dataset`` with coordinates ``omega`` [rad/s], ``wave_direction`` [rad],
``radiating_dof``, ``influenced_dof`` (Capytaine names; ``"{body}__Surge"`` for several bodies) and
variables ``added_mass`` [kg, kg m, kg m^2], ``radiation_damping`` [kg/s ...],
``Froude_Krylov_force``, ``diffraction_force``, ``excitation_force`` [N/m, N m/m, complex,
e^{-i omega t}, per metre of wave amplitude]; with field points, ``incident_elevation``,
``diffraction_elevation`` and ``radiation_elevation`` (per unit motion amplitude) [m/m].
"""

from __future__ import annotations

import logging
import os
from collections.abc import Callable, Sequence
from concurrent.futures import Executor
from dataclasses import dataclass
from functools import cached_property

import capytaine as cpt
import numpy as np
import xarray as xr
from tqdm.auto import tqdm

from offload.bem.batched import solve_batch
from offload.bem.bodies import BEMBody, capytaine_system, mesh_fingerprint
from offload.bem.cache import FrequencyCache, content_hash, default_cache_dir
from offload.bem.hull_blocks import HullBlockEngine, HullBlocks
from offload.bem.sweep import FrequencyTask, Sweep, solve_frequencies
from offload.case.model import MAX_DEEP_WATER_KH, MIN_DEEP_WATER_KH
from offload.environment import Environment
from offload.errors import InputError, require_range
from offload.geometry.mesh_quality import check_panel_size

LOG = logging.getLogger(__name__)

#: Upper bound of a frequency grid [rad/s], as in case files (0.3 s period: no ship responds there).
MAX_OMEGA = 20.0
#: The default finite-depth Green function raises for k h <= 0.1 (DESIGN.md).
MIN_KH_FINITE_DEPTH = 0.1


def green_function() -> cpt.Delhommeau:
    """Return the project's Green function: Delhommeau's with the Fortran Prony decomposition at finite depth.

    Capytaine 3.0's default ("python") returns 8 or 10 exponentials from call to call at the
    same k h, so two identical solves differed by up to 2e-5, and fits less well (3.8 % at k h =
    2, docs/mooring.md); the Fortran method is deterministic (bit-identical reruns).

    Returns
    -------
    cpt.Delhommeau
        The Green function.
    """
    return cpt.Delhommeau(finite_depth_prony_decomposition_method="fortran")


def bem_solver(method: str = "indirect") -> cpt.BEMSolver:
    """Return the project's Capytaine solver: :func:`green_function` with the formulation ``method``.

    Parameters
    ----------
    method : str, optional
        The boundary integral formulation, "indirect" or "direct".

    Returns
    -------
    cpt.BEMSolver
        The solver.
    """
    return cpt.BEMSolver(green_function=green_function(), method=method)


def system_solver(bodies: list[BEMBody], system, method: str = "indirect",
                  blocks: HullBlocks | None = None) -> cpt.BEMSolver:
    """Return the solver of the Capytaine ``system`` of ``bodies``.

    :func:`bem_solver`'s, with the influence matrices assembled per hull
    (:class:`~offload.bem.hull_blocks.HullBlockEngine`).

    Parameters
    ----------
    bodies : list[BEMBody]
        The bodies of the system.
    system
        Their Capytaine system (:func:`~offload.bem.bodies.capytaine_system`).
    method : str, optional
        "indirect" or "direct".
    blocks : HullBlocks | None, optional
        Each hull's self blocks are taken from it when another system of the same frequency
        computed them.

    Returns
    -------
    cpt.BEMSolver
        The solver.
    """
    return cpt.BEMSolver(engine=HullBlockEngine(bodies, system, blocks, green_function=green_function()),
                         method=method)


#: Peak memory of one frequency is about this many bytes per panel^2 (complex influence matrices:
#: S, K and the LU; measured 0.72-1.06 x 3 N^2 16 B at N = 4,046 on this machine, benchmarks/README.md),
#: plus as much per hull panel^2 of a multi-body system (its hulls' self blocks, kept for the other
#: arrangements and expanded without symmetry, offload.bem.hull_blocks: coarse tandem pair without
#: symmetry 1.57 x 3 N^2 16 B measured, 1.05 x this estimate).
BYTES_PER_PANEL_SQUARED = 3 * 16
#: Share of the machine's memory a run may plan to use.
MEMORY_SHARE = 0.8


def physical_memory() -> int:
    """Return the machine's physical memory [bytes]."""
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def check_memory(bodies: list[BEMBody], available: int | None = None) -> int:
    """Raise :class:`InputError` if one frequency of ``bodies`` would need more than ``MEMORY_SHARE`` of the memory.

    The estimate counts every hull and lid panel, the y = 0 symmetry halving nothing (it is an
    upper bound), and a multi-body system's hull blocks (:data:`BYTES_PER_PANEL_SQUARED`).

    Parameters
    ----------
    bodies : list[BEMBody]
        The bodies of one solve.
    available : int | None, optional
        The memory [bytes]; default the machine's physical memory.

    Returns
    -------
    int
        The estimated peak memory of one frequency [bytes].

    Raises
    ------
    InputError
        On field ``fidelity``, with a suggestion, if the estimate exceeds ``MEMORY_SHARE``
        of the memory.
    """
    per_hull = []
    for b in bodies:
        n = int(b.mesh.nb_faces)
        if b.lid and b.lid_mesh is not None:
            n += int(b.lid_mesh.nb_faces)
        elif b.lid:
            n += int(0.6 * b.mesh.nb_faces)  # a generated lid: about 60 % of the hull's panels (coarse hulls)
        per_hull.append(n)
    n = sum(per_hull)
    blocks = sum(m * m for m in per_hull) if len(per_hull) > 1 else 0
    need = BYTES_PER_PANEL_SQUARED * (n * n + blocks)
    limit = MEMORY_SHARE * (physical_memory() if available is None else available)
    if need > limit:
        raise InputError("fidelity", f"{n} panels (lids included) need about {need / 2**30:.1f} GiB per frequency, "
                                     f"more than {limit / 2**30:.1f} GiB of this machine; use a coarser "
                                     f"fidelity or panel size (memory grows as panels^2)")
    return need


def check_frequencies(omega: Sequence[float], env: Environment, field: str = "omega") -> np.ndarray:
    """Validate a frequency grid [rad/s]: finite, positive, solvable at the environment's depth.

    Parameters
    ----------
    omega : Sequence[float]
        Frequencies [rad/s].
    env : Environment
        The environment (its depth sets the lowest solvable frequency).
    field : str, optional
        Name of the grid in errors.

    Returns
    -------
    np.ndarray
        The frequencies as an array [rad/s].

    Raises
    ------
    InputError
        If the list is empty, a frequency is outside (0, :data:`MAX_OMEGA`], repeated, or
        too low for a finite-depth Green function (k h <= :data:`MIN_KH_FINITE_DEPTH`).
    """
    from offload.conventions import wavenumber

    w = np.atleast_1d(np.asarray(omega, dtype=float))
    if w.size == 0:
        raise InputError(field, "the frequency list is empty")
    if not np.all(np.isfinite(w)) or np.any(w <= 0) or np.any(w > MAX_OMEGA):
        raise InputError(field, f"frequencies must be in (0, {MAX_OMEGA:g}] rad/s, got {np.nanmin(w):g} to "
                                f"{np.nanmax(w):g}")
    if len(np.unique(w)) != len(w):
        raise InputError(field, "frequencies must be distinct")
    if np.isfinite(env.depth):
        kh = wavenumber(w, env.depth, env.g) * env.depth
        if np.any(kh <= MIN_KH_FINITE_DEPTH):
            k_min = MIN_KH_FINITE_DEPTH / env.depth
            w_min = np.sqrt(env.g * k_min * np.tanh(k_min * env.depth))
            raise InputError(field, f"frequencies must exceed {w_min:.4f} rad/s at {env.depth:g} m depth "
                                    f"(k h > {MIN_KH_FINITE_DEPTH}), got {w.min():g}")
    return w


def check_headings(wave_direction: Sequence[float], field: str = "wave_direction") -> np.ndarray:
    """Validate headings [rad]: finite, distinct, non-empty.

    Parameters
    ----------
    wave_direction : Sequence[float]
        Headings [rad].
    field : str, optional
        Name of the headings in errors.

    Returns
    -------
    np.ndarray
        The headings as an array [rad].

    Raises
    ------
    InputError
        If the list is empty, a heading is not finite, or two coincide modulo 360 deg.
    """
    b = np.atleast_1d(np.asarray(wave_direction, dtype=float))
    if b.size == 0:
        raise InputError(field, "the heading list is empty")
    if not np.all(np.isfinite(b)):
        raise InputError(field, "headings must be finite")
    if len(np.unique(np.round(np.mod(b, 2 * np.pi), 12))) != len(b):
        raise InputError(field, "headings must be distinct (modulo 360 deg)")
    return b


def uses_deep_water(omega: np.ndarray | float, env: Environment, deep_water_kh: float | None) -> np.ndarray:
    """Return True where a finite-depth problem at ``omega`` [rad/s] is solved as a deep-water one.

    Where the switch applies, Capytaine's infinite-depth Green function and the deep-water
    incident wave (k = omega^2/g) are used together. The wave terms they neglect are of order
    exp(-2 k h), the wave number is off by the factor tanh(k h); measured against Capytaine's
    finite-depth Green function the differences are larger and stop falling beyond k h ~ 5
    (docs/bem-levers.md), which is why it is off by default.

    Parameters
    ----------
    omega : np.ndarray | float
        Frequencies [rad/s].
    env : Environment
        The environment.
    deep_water_kh : float | None
        The switch: None (off) or the threshold k h (k from the finite-depth dispersion
        relation).

    Returns
    -------
    Boolean per frequency
        the switch is on, the depth finite and k h >= ``deep_water_kh``.
    """
    from offload.conventions import wavenumber

    w = np.atleast_1d(np.asarray(omega, dtype=float))
    if deep_water_kh is None or np.isinf(env.depth):
        return np.zeros(w.shape, dtype=bool)
    return wavenumber(w, env.depth, env.g) * env.depth >= deep_water_kh


def check_deep_water_kh(deep_water_kh: float | None, field: str = "deep_water_kh") -> float | None:
    """Validate the deep-water switch: None (off) or a threshold k h in [MIN_DEEP_WATER_KH, MAX_DEEP_WATER_KH].

    Parameters
    ----------
    deep_water_kh : float | None
        The switch.
    field : str, optional
        Name of the switch in errors.

    Returns
    -------
    float | None
        ``deep_water_kh``.

    Raises
    ------
    InputError
        If the threshold is out of range.
    """
    if deep_water_kh is None:
        return None
    return require_range(field, deep_water_kh, MIN_DEEP_WATER_KH, MAX_DEEP_WATER_KH)


def frequency_problems(system, env: Environment, omega: float, headings, water_depth: float | None = None) -> list:
    """Return the Capytaine problems of one frequency ``omega`` [rad/s].

    Parameters
    ----------
    system
        The Capytaine system.
    env : Environment
        Density and gravity.
    omega : float
        Frequency [rad/s].
    headings
        Headings [rad].
    water_depth : float | None, optional
        Depth [m]; default the environment's (Capytaine's ``inf`` for deep water).

    Returns
    -------
    list
        Radiation of every dof of ``system``, then diffraction for every heading.
    """
    depth = env.capytaine_depth if water_depth is None else water_depth
    common = dict(body=system, omega=float(omega), water_depth=depth, rho=env.rho, g=env.g)
    return ([cpt.RadiationProblem(radiating_dof=dof, **common) for dof in system.dofs]
            + [cpt.DiffractionProblem(wave_direction=float(b), **common) for b in headings])


def _solve_one_frequency(solver, system, env: Environment, omega: float, headings: np.ndarray,
                         field_points: np.ndarray | None, deep_water_kh: float | None = None) -> xr.Dataset:
    depth = np.inf if uses_deep_water(omega, env, deep_water_kh)[0] else env.capytaine_depth
    problems = frequency_problems(system, env, omega, headings, depth)
    results = solve_batch(solver, problems, keep_details=field_points is not None)
    ds = cpt.assemble_dataset(results, hydrostatics=False)
    keep = ["added_mass", "radiation_damping", "Froude_Krylov_force", "diffraction_force"]
    ds = ds[keep]
    drop = [c for c in ds.coords if c not in ("omega", "wave_direction", "radiating_dof", "influenced_dof")]
    ds = ds.drop_vars(drop)
    ds = ds.expand_dims("omega") if "omega" not in ds.dims else ds
    # Capytaine labels dofs with a pandas categorical, which netCDF cannot store
    ds = ds.assign_coords(radiating_dof=ds["radiating_dof"].values.astype(str),
                          influenced_dof=ds["influenced_dof"].values.astype(str))
    if field_points is not None:
        ds = ds.merge(_elevations(solver, results, system, env, omega, headings, field_points))
    return ds


def _elevations(solver, results, system, env, omega, headings, points) -> xr.Dataset:
    """Free-surface elevation [m per m of wave or per unit motion] at horizontal points (x, y)."""
    from capytaine.bem.airy_waves import airy_waves_free_surface_elevation

    pts = np.column_stack([points[:, 0], points[:, 1]])
    rad = [r for r in results if isinstance(r, cpt.bem.problems_and_results.RadiationResult)]
    dif = [r for r in results if isinstance(r, cpt.bem.problems_and_results.DiffractionResult)]
    rad_el = np.array([solver.compute_free_surface_elevation(pts, r) for r in rad])
    dif_el = np.array([solver.compute_free_surface_elevation(pts, r) for r in dif])
    inc_el = np.array([airy_waves_free_surface_elevation(pts, r.problem) for r in dif])
    coords = {"omega": [omega], "point": np.arange(len(pts))}
    return xr.Dataset(
        {
            "radiation_elevation": (("omega", "radiating_dof", "point"), rad_el[None]),
            "diffraction_elevation": (("omega", "wave_direction", "point"), dif_el[None]),
            "incident_elevation": (("omega", "wave_direction", "point"), inc_el[None]),
        },
        coords={**coords, "radiating_dof": [r.radiating_dof for r in rad],
                "wave_direction": [r.problem.wave_direction for r in dif]},
    )


@dataclass
class ExteriorTask(FrequencyTask):
    """One frequency of :func:`solve_exterior` (a picklable task): ``task(omega)`` -> its dataset.

    The Capytaine system and solver are built on first use, once per process.
    """

    bodies: list[BEMBody]
    env: Environment
    headings: np.ndarray
    field_points: np.ndarray | None
    method: str
    deep_water_kh: float | None = None
    blocks: HullBlocks | None = None
    key: str = ""

    @cached_property
    def solver(self) -> cpt.BEMSolver:
        """The system's solver (:func:`system_solver`), built once per process."""
        return system_solver(self.bodies, self.system, self.method, self.blocks)

    def __call__(self, omega: float) -> xr.Dataset:
        """Solve frequency ``omega`` [rad/s]; return its dataset."""
        return _solve_one_frequency(self.solver, self.system, self.env, omega, self.headings, self.field_points,
                                    self.deep_water_kh)


def exterior_key(bodies: list[BEMBody], env: Environment, headings: np.ndarray,
                 field_points: np.ndarray | None, method: str, deep_water_kh: float | None = None) -> str:
    """Return the cache key of an exterior computation (everything but the frequency).

    Parameters
    ----------
    bodies : list[BEMBody]
        The bodies.
    env : Environment
        The environment.
    headings : np.ndarray
        Headings [rad].
    field_points : np.ndarray | None
        Free-surface points [m], if any.
    method : str
        "indirect" or "direct".
    deep_water_kh : float | None, optional
        The deep-water switch; it enters only when it is on: with it off the key is that of
        a run without the switch.

    Returns
    -------
    str
        The key (hex digest).
    """
    # "batched": the multi-right-hand-side solve (offload.bem.batched) rounds differently from
    # Capytaine's solve_all, whose results caches of earlier versions hold
    # "hull-blocks": matrices assembled per hull (offload.bem.hull_blocks), a moved hull's self block
    # computed in its own axes, which rounds differently from the joined system's
    parts: list = [cpt.__version__, method, "prony-fortran", "batched", "hull-blocks", env.depth, env.rho, env.g,
                   np.asarray(headings, float)]
    if deep_water_kh is not None and np.isfinite(env.depth):
        parts += ["deep_water_kh", float(deep_water_kh)]
    # far panel pairs by the eigenfunction series (offload.bem.near_far)
    parts.append("far-series")
    for b in bodies:
        # a lone body's results do not depend on its name (its dofs are unprefixed): share them
        parts += [b.name if len(bodies) > 1 else "", mesh_fingerprint(b.mesh), tuple(map(float, b.position)), b.lid, b.lid_panel_size,
                  b"" if b.lid_mesh is None else mesh_fingerprint(b.lid_mesh)]
    if field_points is not None:
        parts.append(np.asarray(field_points, float))
    return content_hash(*parts)


def exterior_sweep(bodies: list[BEMBody], env: Environment, wave_direction: Sequence[float], *,
                   field_points: np.ndarray | None = None, cache_dir=None, use_cache: bool = True,
                   method: str = "indirect", deep_water_kh: float | None = None,
                   blocks: HullBlocks | None = None) -> Sweep:
    """Return the sweep :func:`solve_exterior` runs, checked and ready.

    For solving several arrangements frequency by frequency
    (:func:`offload.bem.sweep.fill_caches_by_frequency`) into the caches ``solve_exterior``
    reads.

    Parameters
    ----------
    bodies, env, wave_direction, field_points, cache_dir, use_cache, method, deep_water_kh
        As :func:`solve_exterior`.
    blocks : HullBlocks | None, optional
        A store of hulls' self blocks shared between arrangements
        (:class:`~offload.bem.hull_blocks.HullBlocks`); the results do not depend on it.

    Returns
    -------
    Sweep
        Its task and its cache (None without ``use_cache``).
    """
    b = check_headings(wave_direction)
    fp = None if field_points is None else np.atleast_2d(np.asarray(field_points, dtype=float))[:, :2]
    deep_water_kh = check_deep_water_kh(deep_water_kh)
    key = exterior_key(bodies, env, b, fp, method, deep_water_kh)
    check_memory(bodies)
    task = ExteriorTask(bodies, env, b, fp, method, deep_water_kh, blocks, key)
    return Sweep(task, FrequencyCache(cache_dir or default_cache_dir(), key) if use_cache else None)


def solve_exterior(
    bodies: list[BEMBody],
    env: Environment,
    omega: Sequence[float],
    wave_direction: Sequence[float],
    *,
    field_points: np.ndarray | None = None,
    cache_dir=None,
    use_cache: bool = True,
    progress: bool = True,
    method: str = "indirect",
    description: str = "BEM",
    executor: Executor | None = None,
    deep_water_kh: float | None = None,
) -> xr.Dataset:
    """Solve the exterior radiation/diffraction problem of ``bodies`` at each frequency (SPEC S2-S3, S7).

    Parameters
    ----------
    bodies : list[BEMBody]
        One or several wetted hulls in the global frame.
    env : Environment
        Depth, density, gravity.
    omega : Sequence[float]
        Frequencies [rad/s].
    wave_direction : Sequence[float]
        Headings [rad] (direction the waves travel, from +x).
    field_points : np.ndarray | None, optional
        Optional (n, 2) horizontal points on the free surface where the incident, diffracted and
        radiated elevations are evaluated (e.g. the gap of a side-by-side pair).
    cache_dir
        Cache root (default ``$OFFLOAD_CACHE`` or ``.offload-cache``).
    use_cache : bool, optional
        Read and write the per-frequency cache.
    progress : bool, optional
        Show a progress bar over frequencies.
    method : str, optional
        Capytaine's boundary integral formulation ("indirect" or "direct").
    description : str, optional
        The progress bar's label.
    executor : Executor | None, optional
        None (default): the frequencies are solved here, one after another. A
        ``concurrent.futures.Executor`` (e.g. :func:`offload.cluster.cluster_executor`): the
        frequencies missing from the cache are solved as independent tasks on it, each stored in the
        cache (here) as it arrives; the result is the same (docs/cluster.md).
    deep_water_kh : float | None, optional
        The deep-water switch: at finite depth, frequencies with k h >= this value are solved with
        the infinite-depth Green function and incident wave (:func:`uses_deep_water`); None
        (default) = off, every frequency at the true depth.

    Returns
    -------
    xr.Dataset
        The hydrodynamic database (see the module docstring), sorted by frequency; attrs
        ``deep_water_kh`` (the threshold, -1 when off) and ``deep_water_omegas`` (the frequencies
        solved as deep water [rad/s]).
    """
    w = check_frequencies(omega, env)
    sweep = exterior_sweep(bodies, env, wave_direction, field_points=field_points, cache_dir=cache_dir,
                           use_cache=use_cache, method=method, deep_water_kh=deep_water_kh)
    cache, key, deep_water_kh = sweep.cache, sweep.task.key, sweep.task.deep_water_kh
    for body in bodies:  # a warning that names the panel size needed, before any solve
        check_panel_size(body.mesh, w, env.depth, g=env.g, field=f"mesh of {body.name}")

    by_omega = {}
    for om in w:
        ds = cache.load(float(om)) if cache else None
        if ds is not None:
            by_omega[float(om)] = ds
    missing = [float(om) for om in sorted(w) if float(om) not in by_omega]
    if missing:  # a fully cached run never touches the BEM
        solved = solve_frequencies(sweep.task, missing, executor=executor, on_result=cache.store if cache else None,
                                   progress=progress, description=description, total=len(w))
        by_omega.update(zip(missing, solved))
    parts = [by_omega[k] for k in sorted(by_omega)]
    parts = [_without_attrs(p) for p in parts]
    out = xr.concat(parts, dim="omega")
    out["excitation_force"] = out["Froude_Krylov_force"] + out["diffraction_force"]
    out.attrs.update(
        rho=env.rho, g=env.g, water_depth=float(env.depth), capytaine_version=cpt.__version__,
        bem_method=method, bodies=",".join(x.name for x in bodies),
        positions=str([tuple(map(float, x.position)) for x in bodies]),
        panels=str([int(x.mesh.nb_faces) for x in bodies]), lid=str([x.lid for x in bodies]),
        cache_key=key, deep_water_kh=-1.0 if deep_water_kh is None else float(deep_water_kh),
        deep_water_omegas=out["omega"].values[uses_deep_water(out["omega"].values, env, deep_water_kh)],
    )
    return out


def _without_attrs(ds: xr.Dataset, deep: bool = True) -> xr.Dataset:
    """Return ``ds`` without its attributes (the cache's key and frequency), ``deep``: its variables' too.

    With ``deep`` a fresh solve's dataset and the same read from the cache (which adds units and
    names) join alike. Not xarray's ``drop_attrs``, which rebuilds the dataset variable by variable
    (28 ms a cached frequency).
    """
    out = ds.copy(deep=False)
    out.attrs = {}
    if deep:
        for v in out.variables.values():
            v.attrs = {}
    return out


@dataclass
class DetailedTask(FrequencyTask):
    """One frequency solved with its source strengths and reduced where it was solved (a picklable task).

    ``task(omega, *extra)`` -> ``reduce(solver, results, *extra)``: Capytaine's radiation and
    diffraction results with their source strengths (indirect method), which second-order
    quantities such as the mean drift need (:mod:`offload.drift`) and which are too heavy to send
    back from a worker, are turned into what the caller keeps (a dataset over a one-frequency
    ``omega``, e.g. :func:`offload.studies.mooring_drift.drift_database`'s). ``reduce`` must be
    picklable (a module-level function or a ``functools.partial`` of one).
    """

    bodies: list[BEMBody]
    env: Environment
    headings: np.ndarray
    reduce: Callable

    @cached_property
    def solver(self) -> cpt.BEMSolver:
        """The system's solver (:func:`system_solver`, indirect method), built once per process."""
        return system_solver(self.bodies, self.system, "indirect")

    def __call__(self, omega: float, *extra) -> xr.Dataset:
        """Solve frequency ``omega`` [rad/s] at the true depth; return ``reduce`` of its results."""
        results = solve_batch(self.solver, frequency_problems(self.system, self.env, omega, self.headings),
                              keep_details=True)
        return self.reduce(self.solver, results, *extra)


def solve_reduced(bodies: list[BEMBody], env: Environment, omega: Sequence[float], wave_direction: Sequence[float],
                  reduce: Callable, extra: Callable[[float], tuple], key: str, *, cache_dir=None,
                  executor: Executor | None = None, progress: bool = True, description: str = "BEM") -> xr.Dataset:
    """Return ``reduce`` of each frequency's detailed results (:class:`DetailedTask`), cached per frequency.

    Parameters
    ----------
    bodies : list[BEMBody]
        Wetted hulls in the global frame.
    env : Environment
        Depth, density, gravity.
    omega : Sequence[float]
        Frequencies [rad/s].
    wave_direction : Sequence[float]
        Headings [rad] of the diffraction problems.
    reduce : Callable
        ``reduce(solver, results, *extra(omega))`` -> that frequency's dataset (over ``omega``).
    extra : Callable[[float], tuple]
        The further arguments of ``reduce`` at a frequency (e.g. the RAOs there).
    key : str
        What else ``reduce``'s result depends on (e.g. a hash of the RAOs and a tag of the
        reduction's version); the cache key joins it to the bodies', the environment's and the
        headings'.
    cache_dir
        Cache root (None: the default); its ``exterior`` folder holds one file per frequency.
    executor : Executor | None, optional
        Solve the frequencies missing from the cache on it (as :func:`solve_exterior`).
    progress : bool, optional
        Show a progress bar.
    description : str, optional
        The bar's label.

    Returns
    -------
    xr.Dataset
        The frequencies' datasets as the cache holds them, joined along ``omega``, sorted.
    """
    w = check_frequencies(omega, env)
    b = check_headings(wave_direction)
    check_memory(bodies)
    cache = FrequencyCache(cache_dir or default_cache_dir(),
                           content_hash("detailed", exterior_key(bodies, env, b, None, "indirect"), key))
    held = {float(om): cache.load(float(om)) for om in sorted(w)}
    missing = [om for om, ds in held.items() if ds is None]
    if missing:
        task = DetailedTask(bodies, env, b, reduce)
        solve_frequencies(task, missing, [extra(om) for om in missing], executor=executor, on_result=cache.store,
                          progress=progress, description=description, total=len(w))
        # the solved ones as the cache holds them: a fresh run, a resumed one and a rerun return the
        # same dataset, attributes included (the cache's units and names; a variable's own notes kept)
        held.update({om: cache.load(om) for om in missing})
    return xr.concat([_without_attrs(ds, deep=False) for ds in held.values()], dim="omega")


def solve_with_details(bodies: list[BEMBody], env: Environment, omega: Sequence[float],
                       wave_direction: Sequence[float], *, progress: bool = True, description: str = "BEM"):
    """Solve like :func:`solve_exterior` but return ``(solver, results)``.

    Capytaine's result objects carry their source strengths (indirect method), which
    second-order quantities such as the mean drift force need (:mod:`offload.drift`). Not
    cached: results with details do not fit netCDF.

    Parameters
    ----------
    bodies : list[BEMBody]
        Wetted hulls in the global frame.
    env : Environment
        Depth, density, gravity.
    omega : Sequence[float]
        Frequencies [rad/s].
    wave_direction : Sequence[float]
        Headings [rad].
    progress : bool, optional
        Show a progress bar.
    description : str, optional
        The progress bar's label.

    Returns
    -------
    solver
        The solver used.
    results
        Capytaine's radiation and diffraction results.
    """
    w = check_frequencies(omega, env)
    b = check_headings(wave_direction)
    check_memory(bodies)
    system = capytaine_system(bodies)
    solver = system_solver(bodies, system, "indirect")
    results = []
    for om in tqdm(sorted(w), desc=description, unit="freq", disable=not progress, leave=False):
        results += solve_batch(solver, frequency_problems(system, env, om, b), keep_details=True)
    return solver, results
