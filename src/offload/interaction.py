"""Multi-body studies of a case: coupled RAOs, coupling-point relative motions, gap elevation
(SPEC S7, S8, S11).

One exterior BEM solution per arrangement serves the whole sweep of loading conditions (the
carrier's fillings): the wetted hulls do not change with filling (constant draft, SPEC S1), only the
mass, restoring and tank terms of each condition, which enter a batched 12 x 12 solve.
"""

from __future__ import annotations

import logging
from concurrent.futures import Executor
from dataclasses import dataclass

import numpy as np
import xarray as xr

from offload.bem.bodies import BEMBody
from offload.bem.damping_lid import damping_lid_sweep, solve_exterior_with_damping_lid
from offload.bem.frequency_grid import solve_exterior_choosing_grid
from offload.bem.gap import gap_lid_mesh
from offload.bem.hull_blocks import HullBlocks
from offload.bem.solve import exterior_sweep
from offload.bem.sweep import Sweep, fill_caches_by_frequency
from offload.case.model import BEMLevers, Case
from offload.errors import InputError
from offload.motions.multi_body import coupled_raos
from offload.seakeeping import condition_matrices, loaded_condition, vessel_model
from offload.transfer.relative_motion import relative_motion, relative_motion_dataset

LOG = logging.getLogger(__name__)


def gap_elevation(exterior: xr.Dataset, rao: xr.DataArray) -> xr.DataArray:
    """Total free-surface elevation at the exterior's field points [m/m]: incident + diffracted +
    radiated by the coupled motions, eta = eta_I + eta_D + sum_j s_j eta_R,j (e^{-i omega t})."""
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
    """What the exterior solve of one transfer study needs: its bodies and, for a study with a gap
    line, the gap's damping-lid mesh."""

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
    if case.levers != BEMLevers():  # its own per-frequency solver: every frequency at the true depth
        LOG.warning("transfer.%s: the BEM levers ([frequencies] deep_water_kh, interpolation_tolerance) do "
                    "not apply to a study with a gap line; every frequency is solved at %g m", name,
                    case.environment.depth)
    return solve_exterior_with_damping_lid(setup.bodies, case.environment, w, b, setup.lid, study.gap_lid_epsilon,
                                           relative=True, field_points=study.gap_points, cache_dir=cache_dir,
                                           use_cache=True, progress=progress, executor=executor)


def _exterior_sweep(case: Case, name: str, setup: _Exterior, blocks: HullBlocks, cache_dir) -> Sweep:
    """The sweep :func:`_solve_transfer_exterior` runs at every frequency (same cache key)."""
    study = case.transfer[name]
    if setup.lid is None:
        return exterior_sweep(setup.bodies, case.environment, case.wave_direction, cache_dir=cache_dir,
                              method="direct", deep_water_kh=case.levers.deep_water_kh, blocks=blocks)
    return damping_lid_sweep(setup.bodies, case.environment, case.wave_direction, setup.lid, study.gap_lid_epsilon,
                             relative=True, field_points=study.gap_points, cache_dir=cache_dir, blocks=blocks)


def prefetch_transfer_exteriors(case: Case, names, *, cache_dir=None, progress: bool = True) -> HullBlocks | None:
    """Solve the exterior problems of the transfer studies ``names`` frequency by frequency into the
    per-frequency cache, sharing each hull's Green-function blocks with itself between the studies'
    arrangements (:mod:`offload.bem.hull_blocks`): :func:`transfer_study` then reads them from the
    cache. The results are those of solving each study alone. Nothing is done with fewer than two
    arrangements, or for a case that interpolates over frequency (``[frequencies]
    interpolation_tolerance`` chooses its own frequencies). Returns the block store (its counts of
    blocks computed and reused), or None when nothing was done."""
    if case.levers.interpolation_tolerance is not None:
        return None
    arrangements = {case.transfer[n].arrangement: n for n in dict.fromkeys(names)}  # one solve each
    if len(arrangements) < 2:
        return None
    vessels = sorted({v for a in arrangements for v in case.arrangements[a].positions})
    models = {v: vessel_model(case, v) for v in vessels}
    blocks = HullBlocks()
    sweeps = [_exterior_sweep(case, n, _exterior_setup(case, n, models), blocks, cache_dir)
              for n in arrangements.values()]
    fill_caches_by_frequency(sweeps, case.omega, progress=progress, description="BEM arrangements")
    return blocks


def transfer_study(case: Case, name: str, *, progress: bool = True, cache_dir=None,
                   omega=None, headings=None, executor: Executor | None = None) -> tuple[xr.Dataset, xr.Dataset]:
    """Coupled RAOs and relative motions of one transfer study of the case (``[transfer.NAME]``).

    Returns two Datasets (their ``dof`` coordinates differ, so they are kept apart):
    the motions, with ``rao`` (condition, body, omega, wave_direction, dof), the exterior
    coefficients of the system and ``gap_elevation`` when the study has a gap line; and the
    relative motions, ``relative_motion`` (condition, wave_direction, omega, dof: x, y, z, roll,
    pitch, yaw). Every condition is balance-checked before the BEM runs. With ``executor`` the
    arrangement's frequencies are solved on it (:func:`offload.bem.solve.solve_exterior`).
    """
    if name not in case.transfer:
        raise InputError("transfer", f"unknown study {name!r}; the case has {sorted(case.transfer)}")
    study = case.transfer[name]
    vessels = list(case.arrangements[study.arrangement].positions)
    models = {v: vessel_model(case, v) for v in vessels}
    loaded = {v: [loaded_condition(case, models[v], c) for c in study.conditions[v]] for v in vessels}
    w = case.omega if omega is None else np.asarray(omega, float)
    b = case.wave_direction if headings is None else np.asarray(headings, float)
    ext = _solve_transfer_exterior(case, name, _exterior_setup(case, name, models), w, b, progress=progress,
                                   cache_dir=cache_dir, executor=executor)
    w = ext["omega"].values
    sweep_vessel, sweep = study.sweep
    if len(sweep) == 1:  # no sweep: label by the vessel that carries liquid, else the last (the carrier)
        wet = [v for v in vessels if loaded[v][0].liquids]
        sweep_vessel = wet[0] if wet else vessels[-1]
        sweep = study.conditions[sweep_vessel]
    matrices = {v: [condition_matrices(lc, w, ext, body=v) for lc in loaded[v]] if v == sweep_vessel
                else condition_matrices(loaded[v][0], w, ext, body=v) for v in vessels}
    rao = coupled_raos(ext, vessels, matrices, sweep)
    (va, pa), (vb, pb) = study.coupling_points.items()
    rel = relative_motion(rao, pa, rao, pb, body_a=va, body_b=vb)
    out = ext.copy()
    out["rao"] = rao
    fill = [_fill_fraction(case, sweep_vessel, c) for c in sweep]
    out = out.assign_coords(fill_fraction=("condition", fill))
    relative = relative_motion_dataset(rel).assign_coords(fill_fraction=("condition", fill))
    relative.attrs.update(study=name, arrangement=study.arrangement, case=case.name)
    if study.gap_points is not None:
        out["gap_elevation"] = gap_elevation(ext, rao)
        out["gap_x"] = ("point", study.gap_points[:, 0])
        out["gap_y"] = ("point", study.gap_points[:, 1])
    out.attrs.update(study=name, arrangement=study.arrangement, sweep_vessel=sweep_vessel,
                     coupling_points=str(study.coupling_points), case=case.name, tank_split="wamit")
    return out, relative


def _fill_fraction(case: Case, vessel: str, condition: str) -> float:
    """Filling height / tank height of a condition's first tank (NaN without liquid)."""
    v = case.vessel(vessel)
    cond = v.conditions[condition]
    if not cond.fillings:
        return float("nan")
    tank_name, fill = next(iter(cond.fillings.items()))
    tank = next(t for t in v.tanks if t.name == tank_name)
    height = tank.dimensions.get("height", tank.dimensions.get("diameter"))
    return float(fill.fill_height / height) if fill.fill_height is not None else float("nan")
