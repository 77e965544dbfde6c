"""Multi-body studies of a case.

Coupled RAOs, coupling-point relative motions, gap elevation (SPEC S7, S8, S11).

One exterior BEM solution per arrangement serves the whole sweep of loading conditions (the
carrier's fillings): the wetted hulls do not change with filling (constant draft, SPEC S1), only the
mass, restoring and tank terms of each condition, which enter a batched 12 x 12 solve.
"""

from __future__ import annotations

import logging
from concurrent.futures import Executor
from dataclasses import dataclass, replace

import numpy as np
import xarray as xr

from offload.bem.block_iterative import FactorisedHullBlocks
from offload.bem.bodies import BEMBody
from offload.bem.damping_lid import damping_lid_sweep, solve_exterior_with_damping_lid
from offload.bem.frequency_grid import solve_exterior_choosing_grid
from offload.bem.gap import gap_lid_mesh
from offload.bem.hull_blocks import HullBlocks
from offload.bem.solve import exterior_sweep
from offload.bem.sweep import Sweep, fill_caches_by_frequency
from offload.case.model import BEMLevers, Case
from offload.errors import InputError
from offload.motions.multi_body import coupled_raos, system_dofs
from offload.motions.output_grid import important_modes, refine_until_converged
from offload.motions.condition_matrices import condition_matrices
from offload.studies.seakeeping import loaded_condition, modes_dataset, output_grid_attrs, refined_exterior, system_modes, vessel_model
from offload.studies.connections import slack_margins, study_connections
from offload.transfer.relative_motion import relative_motion, relative_motion_dataset
from offload.transfer.worst_case import in_heading_sector
from offload.waves.response import convergence_metrics

LOG = logging.getLogger(__name__)


def gap_elevation(exterior: xr.Dataset, rao: xr.DataArray) -> xr.DataArray:
    """Return the total free-surface elevation at the exterior's field points [m/m].

    Incident + diffracted + radiated by the coupled motions, eta = eta_I + eta_D + sum_j s_j
    eta_R,j (e^{-i omega t}).

    Parameters
    ----------
    exterior : xr.Dataset
        The system's database with field-point elevations.
    rao : xr.DataArray
        The coupled RAOs.

    Returns
    -------
    xr.DataArray
        Complex elevation [m/m].
    """
    rad = exterior["radiation_elevation"]  # (omega, radiating_dof, point)
    stacked = rao.stack(pair=("body", "dof"))
    names = [f"{b}__{d}" for b, d in stacked["pair"].values]
    motion = stacked.drop_vars(["pair", "body", "dof"]).rename(pair="radiating_dof").assign_coords(radiating_dof=names)
    radiated = (motion * rad.sel(radiating_dof=motion["radiating_dof"].values)).sum("radiating_dof")
    total = exterior["incident_elevation"] + exterior["diffraction_elevation"] + radiated
    total.name = "gap_elevation"
    total.attrs = {"units": "m/m", "definition": "incident + diffracted + radiated elevation, e^{-i omega t}"}
    return total


@dataclass(frozen=True)
class _Exterior:
    """What the exterior solve of one transfer study needs.

    Its bodies and, for a study with a gap line, the gap's damping-lid mesh.
    """

    bodies: list
    lid: object | None


def _exterior_setup(case: Case, name: str, models: dict) -> _Exterior:
    study = case.transfer[name]
    arr = case.arrangements[study.arrangement]
    bodies = [BEMBody(v, models[v].hull.wetted, arr.positions[v], lid_mesh=models[v].hull.lid) for v in arr.positions]
    lid = None
    if study.gap_points is not None:
        lid = gap_lid_mesh(bodies[0], bodies[1], x_range=study.gap_lid_x_range,
                           panel_length=min(models[v].hull.panel_size for v in arr.positions))
    return _Exterior(bodies, lid)


def _solve_transfer_exterior(case: Case, name: str, setup: _Exterior, w, b, *, progress: bool, cache_dir,
                             executor: Executor | None) -> xr.Dataset:
    study = case.transfer[name]
    # the direct (potential) formulation: the indirect one is inaccurate on the flank of a gap
    # resonance (WAMIT test 19: A33 at 7 s off by 73 % indirect, 0.8 % direct; docs/validation-test19.md)
    if setup.lid is None:
        return solve_exterior_choosing_grid(setup.bodies, case.environment, w, b, progress=progress,
                                            cache_dir=cache_dir, method="direct",
                                            description=f"BEM {study.arrangement}",
                                            deep_water_kh=case.levers.deep_water_kh,
                                            interpolation_tolerance=case.levers.interpolation_tolerance,
                                            executor=executor)
    # the gap's free surface panelled: elevations by the direct method, optional damping lid
    if replace(case.levers, iterative_arrangements=False) != BEMLevers():  # the gap's own solver: true depth
        LOG.warning("transfer.%s: the BEM levers ([frequencies] deep_water_kh, interpolation_tolerance) do "
                    "not apply to a study with a gap line; every frequency is solved at %g m", name,
                    case.environment.depth)
    return solve_exterior_with_damping_lid(setup.bodies, case.environment, w, b, setup.lid, study.gap_lid_epsilon,
                                           relative=True, field_points=study.gap_points, cache_dir=cache_dir,
                                           use_cache=True, progress=progress, executor=executor)


def _exterior_sweep(case: Case, name: str, setup: _Exterior, blocks: HullBlocks, cache_dir) -> Sweep:
    """Return the sweep :func:`_solve_transfer_exterior` runs at every frequency (same cache key)."""
    study = case.transfer[name]
    if setup.lid is None:
        return exterior_sweep(setup.bodies, case.environment, case.wave_direction, cache_dir=cache_dir,
                              method="direct", deep_water_kh=case.levers.deep_water_kh, blocks=blocks)
    return damping_lid_sweep(setup.bodies, case.environment, case.wave_direction, setup.lid, study.gap_lid_epsilon,
                             relative=True, field_points=study.gap_points, cache_dir=cache_dir, blocks=blocks)


def prefetch_transfer_exteriors(case: Case, names, *, cache_dir=None, progress: bool = True,
                                executor: Executor | None = None) -> HullBlocks | None:
    """Solve the exterior problems of the transfer studies ``names`` frequency by frequency into the cache.

    Each hull's Green-function blocks with itself are shared between the studies' arrangements
    (:mod:`offload.bem.hull_blocks`): :func:`transfer_study` then reads them from the cache. The
    results are those of solving each study alone. Nothing is done with fewer than two
    arrangements, or for a case that interpolates over frequency (``[frequencies]
    interpolation_tolerance`` chooses its own frequencies).

    Parameters
    ----------
    case : Case
        The case.
    names
        Names of transfer studies.
    cache_dir
        Cache folder; None: the default.
    progress : bool, optional
        Show a progress bar.
    executor : Executor | None, optional
        Solves each frequency of all arrangements as one task
        (:func:`offload.bem.sweep.fill_caches_by_frequency`), e.g. local worker processes
        (:class:`offload.bem.local_workers.LocalWorkers`); None: here.

    Returns
    -------
    HullBlocks | None
        The block store (its counts of blocks computed and reused; zero when an executor
        solved them), or None when nothing was done.
    """
    if case.levers.interpolation_tolerance is not None:
        return None
    arrangements = {case.transfer[n].arrangement: n for n in dict.fromkeys(names)}  # one solve each
    if len(arrangements) < 2:
        return None
    vessels = sorted({v for a in arrangements for v in case.arrangements[a].positions})
    models = {v: vessel_model(case, v) for v in vessels}
    # each hull's self-block LU shared by its arrangements at a frequency (docs/bem-levers.md (g)): the
    # case's lever, and always on single-threaded local workers, where it pays (1.33x with them, measured)
    iterative = case.levers.iterative_arrangements or getattr(executor, "single_threaded", False)
    blocks = FactorisedHullBlocks() if iterative else HullBlocks()
    sweeps = [_exterior_sweep(case, n, _exterior_setup(case, n, models), blocks, cache_dir)
              for n in arrangements.values()]
    fill_caches_by_frequency(sweeps, case.omega, progress=progress, description="BEM arrangements",
                             executor=executor)
    return blocks


@dataclass(frozen=True)
class _Study:
    """One transfer study set up.

    Its bodies, loaded conditions, exterior database (BEM grid), the swept vessel and its
    conditions, and the coupling points.
    """

    name: str
    vessels: list
    models: dict
    loaded: dict
    exterior: xr.Dataset
    sweep_vessel: str
    sweep: list
    points: tuple
    links: object = None  # the connections' ConnectionMatrices, None: the bodies float free

    def matrices(self, grid: np.ndarray, labels=None) -> dict:
        """Return per body its BodyMatrices on ``grid``.

        The swept vessel has one per condition of ``labels`` (default all).
        """
        idx = range(len(self.sweep)) if labels is None else [self.sweep.index(c) for c in labels]
        return {v: [condition_matrices(self.loaded[v][i], grid, self.exterior, body=v) for i in idx]
                if v == self.sweep_vessel else condition_matrices(self.loaded[v][0], grid, self.exterior, body=v)
                for v in self.vessels}

    def solve(self, exterior: xr.Dataset, labels=None) -> tuple[xr.DataArray, xr.DataArray]:
        """Return the coupled RAOs and relative motions on the grid of ``exterior`` for conditions ``labels``."""
        labels = list(self.sweep) if labels is None else list(labels)
        grid = exterior["omega"].values
        rao = coupled_raos(exterior, self.vessels, self.matrices(grid, labels), labels, connections=self.links)
        (va, pa), (vb, pb) = self.points
        return rao, relative_motion(rao, pa, rao, pb, body_a=va, body_b=vb)


def _study(case: Case, name: str, *, progress: bool, cache_dir, omega=None, headings=None,
           executor: Executor | None = None) -> _Study:
    if name not in case.transfer:
        raise InputError("transfer", f"unknown study {name!r}; the case has {sorted(case.transfer)}")
    study = case.transfer[name]
    vessels = list(case.arrangements[study.arrangement].positions)
    models = {v: vessel_model(case, v) for v in vessels}
    loaded = {v: [loaded_condition(case, models[v], c) for c in study.conditions[v]] for v in vessels}
    links = study_connections(case, name, loaded)  # before the BEM: an equilibrium not found stops here
    w = case.omega if omega is None else np.asarray(omega, float)
    b = case.wave_direction if headings is None else np.asarray(headings, float)
    ext = _solve_transfer_exterior(case, name, _exterior_setup(case, name, models), w, b, progress=progress,
                                   cache_dir=cache_dir, executor=executor)
    sweep_vessel, sweep = study.sweep
    if len(sweep) == 1:  # no sweep: label by the vessel that carries liquid, else the last (the carrier)
        wet = [v for v in vessels if loaded[v][0].liquids]
        sweep_vessel = wet[0] if wet else vessels[-1]
        sweep = study.conditions[sweep_vessel]
    return _Study(name, vessels, models, loaded, ext, sweep_vessel, list(sweep),
                  tuple(study.coupling_points.items()), links)


def transfer_study(case: Case, name: str, *, progress: bool = True, cache_dir=None,
                   omega=None, headings=None, executor: Executor | None = None) -> tuple[xr.Dataset, xr.Dataset]:
    """Return the coupled RAOs and relative motions of one transfer study of the case (``[transfer.NAME]``).

    Every condition is balance-checked before the BEM runs. The operability's worst case on a
    resonance-resolving grid: :func:`refined_worst_case`.

    Parameters
    ----------
    case : Case
        The case.
    name : str
        The transfer study's name.
    progress : bool, optional
        Show a progress bar.
    cache_dir
        Cache folder; None: the default.
    omega
        Frequencies [rad/s]; None: the case's.
    headings
        Headings [rad]; None: the case's.
    executor : Executor | None, optional
        Solve the arrangement's frequencies on it
        (:func:`offload.bem.solve.solve_exterior`).

    Returns
    -------
    motions : xr.Dataset
        ``rao`` (filling, body, omega, wave_direction, dof), the exterior coefficients of
        the system, the natural modes of the coupled system at every filling (``mode_*``
        over filling, mode) and ``gap_elevation`` when the study has a gap line.
    relative : xr.Dataset
        ``relative_motion`` (filling, omega, wave_direction, dof: x, y, z, roll, pitch,
        yaw), on the BEM grid. Both over the ``filling`` dimension (the swept vessel's
        conditions by name, with ``fill_fraction`` (filling) the liquid's height over the
        tank height, over (filling, tank) where the tanks differ, NaN without liquid); kept
        apart as their ``dof`` coordinates differ.

    Raises
    ------
    InputError
        If the study is unknown or a condition does not balance.
    """
    st = _study(case, name, progress=progress, cache_dir=cache_dir, omega=omega, headings=headings,
                executor=executor)
    study = case.transfer[name]
    ext = st.exterior
    rao, rel = st.solve(ext)
    fill = fill_fractions(st.loaded[st.sweep_vessel], st.sweep)
    modes = _sweep_modes(st)
    out = xr.merge([ext, modes_dataset(modes)], combine_attrs="override")
    out["rao"] = rao
    out = out.assign_coords(fill_fraction=fill)
    relative = relative_motion_dataset(rel).assign_coords(fill_fraction=fill)
    links = st.links.summary if st.links else "none (the bodies float free)"
    relative.attrs.update(study=name, arrangement=study.arrangement, case=case.name, connections=links)
    if study.gap_points is not None:
        out["gap_elevation"] = gap_elevation(ext, rao)
        out["gap_x"] = ("point", study.gap_points[:, 0])
        out["gap_y"] = ("point", study.gap_points[:, 1])
    out.attrs.update(study=name, arrangement=study.arrangement, sweep_vessel=st.sweep_vessel,
                     coupling_points=str(study.coupling_points), case=case.name, tank_split="wamit",
                     connections=links, connections_slack=slack_margins(case, name, st.links, rao))
    return out.rename(condition="filling"), relative.rename(condition="filling")


def refined_worst_case(case: Case, name: str, *, sector: tuple[float, float], dofs=None, output_metrics=None,
                       progress: bool = True, cache_dir=None, log=None) -> xr.Dataset:
    """Return the worst case of a transfer study's relative motions on a resonance-resolving output grid.

    The worst case over the fillings and the heading sector (thesis section 3.5.1) on a
    resonance-resolving output grid (issue 12). Per condition of the sweep its natural modes
    (:func:`_sweep_modes`); those whose points change the condition's significant relative
    motions by more than a fifth of the case's tolerance
    (:func:`offload.motions.output_grid.important_modes`) get points of their own; on the union
    of those grids every condition is evaluated (exterior interpolated with the incident-wave
    phase removed, tank terms exact), its |relative motion| maximised over the fillings and the
    sector's headings, and the level raised until the significant worst-case amplitudes and the
    quantities ``output_metrics(amplitude)`` returns change by less than the tolerance on one
    more refinement. The conditions are evaluated one at a time (memory). With ``[output_grid]
    refine = false`` the worst case on the BEM grid, without the convergence attributes.

    Parameters
    ----------
    case : Case
        The case.
    name : str
        The transfer study's name.
    sector : tuple[float, float]
        Heading sector (low, high) [rad].
    dofs
        The relative-motion dofs whose peaks decide (default all six; an operability's
        limited dofs, e.g. ["x", "z"]: a peak of a motion without a limit needs no
        resolving).
    output_metrics
        ``output_metrics(amplitude)``: further quantities to converge (e.g. the limiting H_s
        and the operability).
    progress : bool, optional
        Show a progress bar.
    cache_dir
        Cache folder; None: the default.
    log
        Called with one line per level.

    Returns
    -------
    xr.Dataset
        Over (omega, dof), ``dof`` the decisive ones: ``amplitude`` [m/m, rad/m],
        ``filling_of_max`` (the condition), ``wave_direction_of_max`` [rad], ``solved``
        (omega), the output grid's convergence in attributes (``output_grid_*``, the
        caller's quantities as ``output_grid_extra_metrics`` and ``..._refined``).

    Raises
    ------
    InputError
        If the study is unknown or its sector is invalid.
    """
    st = _study(case, name, progress=progress, cache_dir=cache_dir)
    ext = st.exterior
    beta = ext["wave_direction"].values
    mask = in_heading_sector(beta, *sector)
    if not mask.any():
        raise InputError(f"transfer.{name}.operability.sector_deg",
                         f"no heading of the case lies in {np.degrees(sector).round(3).tolist()} deg")
    ext_sector = ext.isel(wave_direction=np.flatnonzero(mask))
    w = ext["omega"].values
    refine = case.output_grid.refine
    modes = _sweep_modes(st) if refine else {}
    bodies = _exterior_setup(case, name, st.models).bodies

    names = ["x", "y", "z", "roll", "pitch", "yaw"]
    used = [names.index(d) for d in (names if dofs is None else dofs)]

    def condition_response(label):
        def evaluate(grid):
            _, r = st.solve(refined_exterior(ext_sector, grid, bodies, case), [label])
            return np.abs(r.isel(condition=0).transpose("wave_direction", "dof", "omega").values[:, used])
        return evaluate

    threshold = case.output_grid.tolerance / 5
    kept = [m for label in modes for m in important_modes(w, modes[label], condition_response(label),
                                                           convergence_metrics, threshold)]

    def evaluate(grid):
        e = refined_exterior(ext_sector, grid, bodies, case)
        best = best_c = best_h = None
        for k, label in enumerate(st.sweep):
            amp = np.abs(st.solve(e, [label])[1].isel(condition=0).transpose("wave_direction", "omega", "dof").values)
            h = amp.argmax(axis=0)
            a = np.take_along_axis(amp, h[None], axis=0)[0]
            if best is None:
                best, best_c, best_h = a, np.zeros(a.shape, int), h
            else:
                better = a > best
                best = np.where(better, a, best)
                best_c = np.where(better, k, best_c)
                best_h = np.where(better, h, best_h)
        coords = {"omega": grid, "dof": names}
        return xr.Dataset({
            "amplitude": (("omega", "dof"), best, {"units": "m/m (x, y, z); rad/m (roll, pitch, yaw)"}),
            "filling_of_max": (("omega", "dof"), np.asarray(st.sweep, dtype=object)[best_c]),
            "wave_direction_of_max": (("omega", "dof"), e["wave_direction"].values[best_h], {"units": "rad"}),
            "solved": ("omega", e["solved"].values)}, coords=coords)

    extra_size = []

    def metrics(ds):
        extra = np.asarray(output_metrics(ds["amplitude"]) if output_metrics is not None else np.zeros(0), float).ravel()
        extra_size[:] = [extra.size]
        amp = ds["amplitude"].transpose("dof", "omega").values[used]
        return np.concatenate([convergence_metrics(ds["omega"].values, amp), extra])

    info = dict(study=name, case=case.name, sector_deg=[round(float(v), 9) for v in np.degrees(sector)],
                definition="max over the fillings and the sector's headings of |relative motion|")
    if not refine:  # [output_grid] refine = false: the BEM grid, no convergence claimed
        out = evaluate(w).isel(dof=used)
        out.attrs.update(info)
        return out
    conv = refine_until_converged(w, kept, evaluate, metrics, tolerance=case.output_grid.tolerance,
                                  max_level=case.output_grid.max_level, log=log)
    out = conv.value.isel(dof=used)  # the decisive dofs only: the others' peaks were not resolved
    out.attrs.update(output_grid_attrs(conv))
    out.attrs.update(info, output_grid_modes_refined=len(kept), output_grid_modes=sum(len(v) for v in modes.values()))
    k = extra_size[0]
    if k:
        out.attrs["output_grid_extra_metrics"] = conv.metrics[-k:].tolist()
        out.attrs["output_grid_extra_metrics_refined"] = conv.metrics_refined[-k:].tolist()
    return out


def sector_worst_cases(case: Case, name: str, sectors: dict, grid: np.ndarray, *, dofs,
                       progress: bool = False, cache_dir=None) -> xr.DataArray:
    """Compute a study's worst case per heading sector on a given grid.

    Per heading sector the worst case of study ``name``'s relative motions: the largest
    |relative motion| over the fillings and the sector's headings at each frequency of ``grid``
    [rad/s] (e.g. the converged output grid of :func:`refined_worst_case`, evaluated the same way:
    exterior interpolated, tank terms exact). ``sectors``: label -> (start, end) [rad]
    (:func:`offload.transfer.worst_case.in_heading_sector`), each holding a heading of the case;
    ``dofs`` the relative-motion dofs. Returns (sector, omega, dof) [m/m, rad/m].
    """
    st = _study(case, name, progress=progress, cache_dir=cache_dir)
    e = refined_exterior(st.exterior, np.asarray(grid, float), _exterior_setup(case, name, st.models).bodies, case)
    beta = e["wave_direction"].values
    masks = [in_heading_sector(beta, *span) for span in sectors.values()]
    empty = [label for label, m in zip(sectors, masks) if not m.any()]
    if empty:
        raise InputError("sectors", f"sectors {empty} hold no heading of the case")
    names = ["x", "y", "z", "roll", "pitch", "yaw"]
    used = [names.index(d) for d in dofs]
    best = None
    for label in st.sweep:  # one condition at a time (memory), as refined_worst_case
        amp = np.abs(st.solve(e, [label])[1].isel(condition=0).transpose("wave_direction", "omega", "dof").values)
        per = np.stack([amp[m][:, :, used].max(axis=0) for m in masks])
        best = per if best is None else np.maximum(best, per)
    return xr.DataArray(best, dims=("sector", "omega", "dof"),
                        coords={"sector": list(sectors), "omega": e["omega"].values, "dof": list(dofs),
                                "sector_start_deg": ("sector", [float(np.degrees(a)) for a, _ in sectors.values()]),
                                "sector_end_deg": ("sector", [float(np.degrees(b)) for _, b in sectors.values()])},
                        attrs={"units": "m/m (x, y, z); rad/m (roll, pitch, yaw)", "study": name,
                               "definition": "max over the fillings and the sector's headings of |relative motion|"},
                        name="amplitude")


def study_modes(case: Case, name: str, condition: str | None = None, *, progress: bool = True,
                cache_dir=None) -> dict[str, list]:
    """Return the natural modes of the coupled system of transfer study ``name``.

    The BEM exterior comes from the cache when solved before.

    Parameters
    ----------
    case : Case
        The case.
    name : str
        The transfer study's name.
    condition : str | None, optional
        A condition of the swept vessel; None: every condition of the sweep.
    progress : bool, optional
        Show a progress bar.
    cache_dir
        Cache folder; None: the default.

    Returns
    -------
    dict[str, list]
        Condition -> its natural modes (:class:`~offload.motions.modes.NaturalMode`).

    Raises
    ------
    InputError
        If the study or the condition is unknown.
    """
    if name not in case.transfer:
        raise InputError("--study", f"unknown study {name!r}; the case has {sorted(case.transfer)}")
    st = _study(case, name, progress=progress, cache_dir=cache_dir)
    if condition is not None and condition not in st.sweep:
        raise InputError("--condition", f"study {name!r} sweeps {st.sweep_vessel!r} over {st.sweep}, not {condition!r}")
    return _sweep_modes(st, None if condition is None else [condition])


def _sweep_modes(st: _Study, labels=None) -> dict:
    """Natural modes of the coupled system in each condition of the sweep (carrier's fillings)."""
    dofs = system_dofs(st.vessels)
    w = st.exterior["omega"].values
    out = {}
    for label in (st.sweep if labels is None else labels):
        k = st.sweep.index(label)
        lcs = [st.loaded[v][k] if v == st.sweep_vessel else st.loaded[v][0] for v in st.vessels]
        mats = [condition_matrices(lc, w, st.exterior, body=v) for v, lc in zip(st.vessels, lcs)]
        out[label] = system_modes(dofs, mats, [lc.liquids for lc in lcs], st.exterior, st.links)
    return out


def fill_fractions(loaded: list, labels: list[str]) -> xr.DataArray:
    """Return the fill fraction (liquid height over tank height) of each loaded condition of a sweep.

    Parameters
    ----------
    loaded : list
        The loaded conditions.
    labels : list[str]
        Their labels.

    Returns
    -------
    xr.DataArray
        Over ``condition`` when every tank of a condition has the same fraction, else over
        (condition, tank); NaN where a condition (or tank) holds no liquid.
    """
    tanks = list(dict.fromkeys(lq.name for lc in loaded for lq in lc.liquids))
    table = np.full((len(loaded), len(tanks)), np.nan)
    for i, lc in enumerate(loaded):
        for lq in lc.liquids:
            table[i, tanks.index(lq.name)] = lq.fill_height / float(lq.tank.height)
    coords = {"condition": list(labels)}
    finite = np.isfinite(table)
    # one value per condition when each fills all its tanks (or none) to the same fraction
    single = all(not ok.any() or (ok.all() and np.allclose(row, row[0], rtol=1e-12)) for row, ok in zip(table, finite))
    if single:
        first = np.array([row[0] if ok.any() else np.nan for row, ok in zip(table, finite)]) if tanks else \
            np.full(len(loaded), np.nan)
        return xr.DataArray(first, dims="condition", coords=coords, attrs={"units": "1"})
    return xr.DataArray(table, dims=("condition", "tank"), coords={**coords, "tank": tanks}, attrs={"units": "1"})
