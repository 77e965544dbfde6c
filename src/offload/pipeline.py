"""The main job: run every stage of a case in order and write its results (DESIGN.md "flow").

Stages: hydrostatics of every loading condition; sloshing modes of every tank shape against filling;
stability of the tanked conditions; single-body seakeeping of every vessel in all its conditions
(one BEM solution per hull), with the peak-shift decomposition and internal elevations; the
multi-body transfer studies (approach phases, tandem transfer over the fillings, side by side with
the gap); operability at the case's site, with the weather windows of the ``[site]`` time series
when the case names one; the report.

Resumable and repeatable: every stage writes its files atomically and records a key of its inputs
(case file content, software version, fidelity); a stage whose outputs exist with the same key is
skipped. The BEM cache (``OUT/cache``) keeps every solved frequency, so an interrupted stage
restarts at the first missing frequency. A finished run repeated costs seconds and rewrites nothing.
"""

from __future__ import annotations

import hashlib
import json
import logging
import time
import warnings
from concurrent.futures import Executor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import xarray as xr

from offload import __version__
from offload.case.model import BEMLevers, Case, ReportSpec
from offload.errors import PhysicsWarning
from offload.atomic_files import atomic_write_text
from offload.csv_files import write_csv
from offload.json_files import plain, write_json
from offload.netcdf import read_dataset, write_dataset

LOG = logging.getLogger(__name__)


def case_key(case: Case) -> str:
    """Return the key of everything a run depends on: the case's content, fidelity and the software version."""
    text = repr((case.name, case.fidelity, case.environment, case.omega.tolist(), case.wave_direction.tolist(),
                 case.vessels, case.arrangements, case.transfer, case.sections, case.output_grid, __version__)
                + ((case.levers,) if case.levers != BEMLevers() else ())  # levers off: the keys of earlier runs
                + ((case.report,) if case.report != ReportSpec() else ()))
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def dependency_versions() -> str:
    """Return the versions of the libraries a result depends on, as one string (stored in every result file)."""
    from importlib import metadata

    names = ("capytaine", "numpy", "scipy", "xarray", "netCDF4", "scikit-fem")
    out = []
    for n in names:
        try:
            out.append(f"{n}={metadata.version(n)}")
        except metadata.PackageNotFoundError:
            continue
    return " ".join(out)


@dataclass
class RunContext:
    """Where a run writes, its key, its BEM executor and the figures collected for the report.

    The executor runs the BEM frequency sweeps (None: this process).
    """

    case: Case
    out: Path
    progress: bool = True
    log: object = LOG.info  # one line per stage event
    executor: Executor | None = None
    figures: list = field(default_factory=list)  # (section, png name, caption)
    tables: list = field(default_factory=list)  # (section, caption, header, rows[, CSV file name])
    seakeeping: dict = field(default_factory=dict)  # vessel -> its seakeeping dataset (later stages read it)
    transfer: dict = field(default_factory=dict)  # study -> its coupled-motions dataset (the slow drift reads it)
    pending: dict = field(default_factory=dict)  # stage name -> Future of its dataset, computed on the executor

    @property
    def key(self) -> str:
        """The case's content key (:func:`case_key`)."""
        return case_key(self.case)

    @property
    def cache(self) -> Path:
        """Folder of the per-frequency BEM cache."""
        return self.out / "cache"

    @property
    def figure_dir(self) -> Path:
        """Folder of the report and its figures (created)."""
        d = self.out / "report"
        d.mkdir(parents=True, exist_ok=True)
        return d

    def json_stage(self, name: str, compute):
        """Load ``name.json`` if it holds this run's key, else compute, write and return it."""
        path = self.out / f"{name}.json"
        if path.exists():
            try:
                stored = json.loads(path.read_text())
                if stored.get("key") == self.key:
                    return stored["data"]
            except (json.JSONDecodeError, KeyError):
                pass
        data = plain(compute())
        write_json({"key": self.key, "data": data}, path)
        return data

    def stored(self, name: str) -> xr.Dataset | None:
        """Return ``name.nc`` if it holds this run's key, else None."""
        path = self.out / f"{name}.nc"
        if path.exists():
            try:
                ds = read_dataset(path)
                if ds.attrs.get("run_key") == self.key:
                    return ds
            except Exception:  # unreadable: recompute
                pass
        return None

    def nc_stage(self, name: str, compute) -> xr.Dataset:
        """Load ``name.nc`` if it holds this run's key, else compute, write and return it."""
        ds = self.stored(name)
        if ds is not None:
            return ds
        ds = compute().assign_attrs(run_key=self.key, software_version=__version__,
                                    dependency_versions=dependency_versions(), case_name=self.case.name)
        path = self.out / f"{name}.nc"
        write_dataset(ds, path)
        return read_dataset(path)

    def figure(self, section: str, name: str, draw, *args) -> None:
        """Draw figure ``name`` with ``draw(*args, path)`` and list it under ``section`` with its caption."""
        caption = draw(*args, self.figure_dir / name)
        self.figures.append((section, name, caption))

    def table(self, section: str, name: str, caption: str, rows: list[dict], shown: list[dict] | None = None) -> None:
        """Write a table as CSV and show it in the report.

        Write ``rows`` to ``name`` (a CSV in the run folder) and show ``shown`` (default the rows)
        in the report's ``section``.
        """
        from offload.report.html import column_label

        write_csv(rows, self.out / name)
        shown = rows if shown is None else shown
        self.tables.append((section, caption, [column_label(k) for k in shown[0]], [list(r.values()) for r in shown],
                            name))


def _quiet(func, *args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PhysicsWarning)  # collected in hydrostatics.json instead
        return func(*args, **kwargs)


def stage_hydrostatics(ctx: RunContext) -> dict:
    """Run the hydrostatics of every condition of every vessel (``hydrostatics.json``)."""
    from offload.studies.seakeeping import hydrostatics_report, vessel_model

    def compute():
        out = {}
        for v, vessel in ctx.case.vessels.items():
            model = vessel_model(ctx.case, v)
            out[v] = {c: _quiet(hydrostatics_report, ctx.case, model, c) for c in vessel.conditions}
        return out

    data = ctx.json_stage("hydrostatics", compute)
    ctx.log(f"[hydrostatics] {sum(len(h) for h in data.values())} conditions -> hydrostatics.json")
    return data


def stage_geometry(ctx: RunContext) -> dict:
    """Draw the geometry figures: meshes and arrangements.

    Figures of the geometry: every vessel's meshes (wetted hull, tanks, waterline) and every
    transfer study's arrangement from above with its coupling points and connections (no files
    beside them: the case holds the numbers).
    """
    from offload.geometry.plots import layout_figure, mesh_figure
    from offload.studies.layout import study_layout, vessel_meshes

    meshes = [_quiet(vessel_meshes, ctx.case, v) for v in ctx.case.vessels]
    ctx.figure("Geometry and arrangements", "meshes.png", mesh_figure, meshes)
    for name, study in ctx.case.transfer.items():
        description = (study.description or ctx.case.arrangements[study.arrangement].description
                       or f"arrangement {study.arrangement}")
        ctx.figure("Geometry and arrangements", f"arrangement_{name}.png", layout_figure,
                   _quiet(study_layout, ctx.case, name), description)
    ctx.log(f"[geometry] {len(meshes)} vessels, {len(ctx.case.transfer)} arrangements drawn")
    return {}


def stage_sloshing_modes(ctx: RunContext) -> dict:
    """Run the sloshing modes of every tank shape over its fillings, with their charts."""
    from offload.report.figures import mode_chart
    from offload.run_files import sloshing_mode_files
    from offload.studies.sloshing_modes import first_modes_at, tank_modes

    shapes = sloshing_mode_files(ctx.case)
    summary = {}
    for name, (vname, spec) in shapes.items():
        ds = ctx.nc_stage(name, lambda spec=spec: tank_modes(spec))
        ctx.figure("Sloshing modes", f"{name}.png", mode_chart, ds, f"{spec.shape} tank {spec.name} of {vname}")
        summary[name] = first_modes_at(ds, 0.3)
    ctx.log(f"[sloshing] modes of {len(shapes)} tank shapes")
    return summary


def _tanked(case: Case) -> list[tuple[str, str]]:
    """(vessel, condition) of every condition with liquid in its tanks, in case order."""
    return [(v, c) for v, vessel in case.vessels.items() for c, cond in vessel.conditions.items() if cond.fillings]


def _label(vessel: str, condition: str) -> str:
    return f"{vessel}/{condition}"


def stage_stability(ctx: RunContext) -> dict:
    """Run the large-angle stability of the ``[report] stability`` conditions.

    Default: every condition with liquid of every vessel with a parametric, closed hull.
    """
    from offload.report.figures import gz_figure
    from offload.studies.stability import case_stability

    wanted = ctx.case.report.stability
    if wanted is None:  # user meshes may be wetted surfaces only (no deck for large angles)
        wanted = [(v, c) for v, c in _tanked(ctx.case) if ctx.case.vessels[v].hull.kind != "mesh"]

    def compute():
        return {_label(v, c): _quiet(case_stability, ctx.case, v, c).to_dict() for v, c in wanted}

    data = ctx.json_stage("stability", compute)
    for key, rep in data.items():
        ctx.figure("Stability", f"gz_{key.replace('/', '_')}.png", gz_figure, rep, key)
    ctx.log(f"[stability] {len(data)} conditions -> stability.json")
    return {k: {kk: rep[kk] for kk in ("gm0_m", "free_surface_correction_m", "gm0_corrected_m",
                                       "angle_max_gz_deg", "angle_vanishing_deg")} for k, rep in data.items()}


def _rao_conditions(case: Case, vessel: str) -> list[str]:
    """Return the conditions of ``vessel`` its RAO figure shows and the summary lists.

    Those of ``[report] rao_conditions``, all when the table names none of the vessel's.
    """
    chosen = [c for v, c in (case.report.rao_conditions or ()) if v == vessel]
    return chosen or list(case.vessels[vessel].conditions)


def stage_seakeeping(ctx: RunContext) -> dict:
    """Run every vessel's seakeeping (RAOs, natural modes, checks), with the RAO figures."""
    from offload.report.figures import rao_comparison
    from offload.report.variants import variant_note
    from offload.studies.checks import condition_damping_checks, mesh_resolved_frequency, vessel_checks
    from offload.studies.seakeeping import modes_from_dataset, roll_frequency, vessel_raos

    summary: dict = {}
    for v, vessel in ctx.case.vessels.items():
        conditions = list(vessel.conditions)
        ctx.log(f"[seakeeping] {v}: {len(conditions)} conditions")
        ds = ctx.nc_stage(f"seakeeping_{v}", lambda v=v, c=conditions: _quiet(
            vessel_raos, ctx.case, v, c, progress=ctx.progress, cache_dir=ctx.cache, executor=ctx.executor,
            modes=True))
        ctx.seakeeping[v] = ds
        summary.setdefault("physics_checks", []).extend(_quiet(vessel_checks, ctx.case, v, ds))
        summary["physics_checks"].extend(condition_damping_checks(ctx.case, v, ds))
        shown = _rao_conditions(ctx.case, v)
        modes = {c: modes_from_dataset(ds, c) for c in conditions}
        roll = {c: roll_frequency(modes[c]) for c in shown}
        summary[v] = {"roll_resonance_rad_s": roll, "natural_modes": {c: modes[c] for c in shown}}
        summary.setdefault("resolved", {})[v] = mesh_resolved_frequency(ctx.case, v)
        summary.setdefault("all_modes", {})[v] = modes
    shown = {v: _rao_conditions(ctx.case, v) for v in ctx.case.vessels}
    for v, ds in ctx.seakeeping.items():  # after every vessel's dataset: a variant's caption compares them
        ctx.figure(f"Seakeeping: {v}", f"rao_{v}.png", _with_note(rao_comparison, variant_note(
            ctx.case, v, shown, ctx.seakeeping)), ds, v, shown[v])
    return summary


def _with_note(draw, note: str):
    """``draw`` whose caption ends with ``note``."""
    def drawn(*args):
        caption = draw(*args)
        return f"{caption} {note}" if note else caption
    return drawn


def _split_checks(seakeeping: dict) -> tuple[dict, list, dict, dict]:
    checks = seakeeping.pop("physics_checks", [])
    modes = seakeeping.pop("all_modes", {})
    resolved = seakeeping.pop("resolved", {})
    return seakeeping, checks, modes, resolved


def stage_sloshing_coupling(ctx: RunContext) -> dict:
    """Run the peak-shift decomposition and the internal elevations of the ``[report] sloshing_coupling`` conditions.

    Peak-shift decomposition at beam and head seas and the first tank's internal elevations of the
    ``[report] sloshing_coupling`` conditions (default every condition with liquid; thesis 3.3,
    :mod:`offload.studies.sloshing_coupling`).
    """
    from offload.report.figures import decomposition_figure, gauge_figure, snapshot_figure
    from offload.studies.sloshing_coupling import coupling

    wanted = ctx.case.report.sloshing_coupling
    out = {}
    for v, c in (_tanked(ctx.case) if wanted is None else wanted):
        study = _quiet(coupling, ctx.case, v, c, ctx.seakeeping[v])
        tag_vc = f"{v}_{c}"
        peaks = {}
        for sea in study.seas():
            dec = ctx.nc_stage(f"decomposition_{tag_vc}_{sea.tag}", lambda sea=sea, study=study: study.decomposition(sea))
            ctx.figure("Sloshing and ship motions", f"decomposition_{tag_vc}_{sea.tag}.png", decomposition_figure,
                       dec, sea.motion)
            peaks[f"{sea.motion.lower()}_sloshing_peak_rad_s"] = study.sloshing_peak(sea)
        beam = [sea for sea in study.seas() if sea.tag == "beam"]
        if beam:
            sea = beam[0]
            tank = study.loaded.liquids[0].name
            gauges, snap, w_snap = study.internal_surface(sea, peaks.get("roll_sloshing_peak_rad_s"))
            gauges = ctx.nc_stage(f"gauges_{tag_vc}_{sea.tag}", lambda g=gauges: g)
            ctx.figure("Sloshing and ship motions", f"gauges_{tag_vc}_{sea.tag}.png", gauge_figure, gauges,
                       f"{v} {c}, {tank}, beam seas")
            ctx.figure("Sloshing and ship motions", f"snapshots_{tag_vc}_{sea.tag}.png", snapshot_figure, snap,
                       f"{v} {c}, {tank}, beam seas at ω = {w_snap:.2f} rad/s")
        out[_label(v, c)] = peaks
    ctx.log(f"[sloshing coupling] {len(out)} conditions")
    return out


def worst_case_stage(ctx: RunContext, name: str, case: Case | None = None, tag: str = "") -> xr.Dataset:
    """Run the operability's worst case of study ``name`` on its converged output grid.

    (``worst_case_NAME.nc``; :func:`offload.studies.operability.study_worst_case`).
    """
    from offload.run_files import worst_case_stem
    from offload.studies.operability import study_worst_case

    case = case or ctx.case
    stem = f"{worst_case_stem(name)}{tag}"
    future = ctx.pending.pop(stem, None)
    if future is not None:  # on a worker (:func:`_submit_worst_cases`): its levels logged from its attributes
        ds = ctx.nc_stage(stem, future.result)
        a = ds.attrs
        grid = (f"level {a['output_grid_level']}, change {a['output_grid_max_relative_change']:.2e}"
                if "output_grid_level" in a else "the BEM grid")
        ctx.log(f"[operability] {name}{tag}: {ds.sizes['omega']} output frequencies ({grid}; on a worker)")
        return ds
    return ctx.nc_stage(stem, lambda: _quiet(
        study_worst_case, case, name, cache_dir=ctx.cache, log=lambda m: ctx.log(f"[operability] {name}{tag}: {m}")))


def _tank_damping_variant(ctx: RunContext, zeta: float) -> tuple[str, Case]:
    """Return the file tag and the case of the worst case at tank damping ratio ``zeta``.

    ("" and the run's case for 0: the operability's own worst case.)
    """
    return ("", ctx.case) if zeta == 0 else (f"_tank_damping_{zeta:g}", ctx.case.with_tank_damping(zeta))


def _submit_worst_cases(ctx: RunContext) -> None:
    """Start every operability's worst case not yet written, at each tank damping ratio, on the run's workers.

    Each is an independent computation from the cached exteriors (:func:`worst_case_stage`,
    :func:`stage_tank_damping`): on local workers, which read this machine's cache, they run side by
    side while this process goes on; :func:`worst_case_stage` takes their results.
    """
    from functools import partial

    from offload.run_files import worst_case_stem
    from offload.studies.operability import study_worst_case

    if not getattr(ctx.executor, "shares_files", False):
        return
    ratios = dict.fromkeys([0.0, *ctx.case.output_grid.tank_damping_ratios])
    for name, study in ctx.case.transfer.items():
        if not study.operability:
            continue
        for zeta in ratios:
            tag, case = _tank_damping_variant(ctx, zeta)
            stem = f"{worst_case_stem(name)}{tag}"
            if stem not in ctx.pending and ctx.stored(stem) is None:
                ctx.pending[stem] = ctx.executor.submit(partial(_quiet, study_worst_case, case, name,
                                                                cache_dir=ctx.cache))


def _featured_condition(case: Case, vessel: str, sweep: list[str]) -> str:
    """Return the condition of a sweep its single-condition figures show.

    The first of the sweep among the vessel's ``[report] rao_conditions``, else the sweep's
    first.
    """
    chosen = [c for v, c in (case.report.rao_conditions or ()) if v == vessel and c in sweep]
    return chosen[0] if chosen else sweep[0]


def _relative_motion_figures(ctx: RunContext, name: str, motions: xr.Dataset, rel: xr.Dataset) -> None:
    """Polar plot at the featured condition.

    Over a sweep of fillings the filling surfaces at head and beam seas (those the study holds) and
    the worst case over the fillings (thesis Figs. 3.30-3.34).
    """
    from offload.conventions import holds_heading
    from offload.report.figures import filling_surface, polar_figure, worst_case_polar

    section = f"Transfer: relative motions of {name}"
    sweep = [str(c) for c in rel["filling"].values]
    cond = _featured_condition(ctx.case, motions.attrs["sweep_vessel"], sweep)
    ctx.figure(section, f"polar_{name}.png", polar_figure, rel, cond)
    if len(sweep) > 1:
        for beta, sea in ((np.pi, "head"), (np.pi / 2, "beam")):
            if holds_heading(rel, beta):
                ctx.figure(section, f"filling_{name}_{sea}.png", filling_surface, rel, beta)
        ctx.figure(section, f"worst_case_polar_{name}.png", worst_case_polar, rel)


def stage_transfer(ctx: RunContext) -> dict:
    """Run every transfer study (coupled RAOs, relative motions, gap), with its figures."""
    from offload.report.figures import approach_figure, gap_figure
    from offload.studies.checks import study_checks
    from offload.studies.seakeeping import modes_from_dataset
    from offload.studies.transfer import prefetch_transfer_exteriors, transfer_study

    summary = {}
    done = {}
    local = getattr(ctx.executor, "keeps_tasks", False)  # local workers: a frequency's arrangements together
    if ctx.executor is None or local:  # every arrangement's exterior, frequency by frequency: shared hull blocks
        blocks = _quiet(prefetch_transfer_exteriors, ctx.case, list(ctx.case.transfer), cache_dir=ctx.cache,
                        progress=ctx.progress, executor=ctx.executor)
        if blocks is not None and blocks.computed:
            ctx.log(f"[transfer] exteriors of all arrangements frequency by frequency: {blocks.computed} hull "
                    f"self blocks computed, {blocks.reused} reused")
    drawn = ctx.case.report.relative_motion_studies
    for name in ctx.case.transfer:
        ctx.log(f"[transfer] {name}")
        both = {}

        def compute(part, name=name, both=both):
            if name not in both:
                both[name] = _quiet(transfer_study, ctx.case, name, progress=ctx.progress, cache_dir=ctx.cache,
                                    executor=ctx.executor)
            return both[name][part]

        motions = ctx.nc_stage(f"transfer_{name}", lambda: compute(0))
        relative = ctx.nc_stage(f"relative_{name}", lambda: compute(1))
        done[name] = motions
        ctx.transfer[name] = motions
        rel = relative["relative_motion"]
        summary[name] = {"max_relative_m_per_m": {d: float(np.abs(rel.sel(dof=d)).max()) for d in ("x", "y", "z")}}
        summary.setdefault("physics_checks", []).extend(study_checks(name, motions))
        summary.setdefault("modes", {})[name] = {c: modes_from_dataset(motions, c, dim="filling") for c in
                                                 map(str, motions["filling"].values)}
        if "gap_elevation" in motions:
            ctx.figure(f"Transfer: gap of {name}", f"gap_{name}.png", gap_figure, motions)
            summary[name]["max_gap_elevation"] = float(np.abs(motions["gap_elevation"]).max())
        if drawn is None or name in drawn:
            _relative_motion_figures(ctx, name, motions, relative)
    approach = {n: done[n] for n in ctx.case.report.approach_studies}
    if approach:  # the approaching (swept) vessel alone in its condition of the first approach study
        first = ctx.case.transfer[next(iter(approach))]
        vessel = next(iter(approach.values())).attrs["sweep_vessel"]
        single = ctx.seakeeping[vessel]["rao"].sel(condition=first.conditions[vessel][0])
        ctx.figure("Approach phases", "approach.png", approach_figure, single, vessel, approach)
    return summary


def _weather_windows(ctx: RunContext, name: str, amplitude: xr.DataArray, series) -> dict:
    """Return the weather windows of study ``name`` in the ``[site]`` series.

    ``windows_NAME.json``, ``.csv``, ``_persistence.csv``, two figures and a table of the
    report; returns the summary's share of start times with a window, mean wait and number of
    windows per duration.
    """
    from offload.report.windows import windows_table, write_windows_files
    from offload.run_files import windows_stem
    from offload.studies.operability import study_windows

    result = study_windows(ctx.case, name, amplitude, series, ctx.case.sections["site"]["window_hours"])
    for png, caption in write_windows_files(result, ctx.out, ctx.figure_dir, windows_stem(name), extra={"key": ctx.key}):
        ctx.figures.append(("Weather windows", png, f"{name}: {caption}"))
    header, rows = windows_table(result)
    ctx.tables.append(("Weather windows", f"{name}: weather windows per month of the start in {series.name} "
                                          f"(limit: {result.source}).", header, rows))
    ctx.log(f"[operability] {name}: weather windows in {series.name}: " + ", ".join(
        f"{w.duration_hours:g} h {100 * w.fraction:.1f} % of start times" for w in result.statistics))
    return [{"duration_hours": w.duration_hours, "fraction_of_start_times": w.fraction,
             "mean_wait_hours": w.mean_wait_hours, "windows": w.windows} for w in result.statistics]


def stage_operability(ctx: RunContext) -> dict:
    """Run the operability of every study that has one (limiting H_s, downtime), with its figures."""
    from offload.operability.figures import feasibility_figure, limiting_curve_figure, save_png
    from offload.report.figures import worst_case_figure
    from offload.studies.operability import convergence_summary, site_series, study_operability

    summary = {}
    _submit_worst_cases(ctx)
    series = site_series(ctx.case)  # the [site] series, None without one
    for name, study in ctx.case.transfer.items():
        if not study.operability:
            continue
        worst = worst_case_stage(ctx, name)
        amp = worst["amplitude"]
        result = study_operability(ctx.case, name, amp)
        data = result.to_json()
        data["convergence"] = convergence_summary(worst)
        write_json({"key": ctx.key, "data": data}, ctx.out / f"operability_{name}.json")
        ctx.figure("Operability", f"worst_case_{name}.png", worst_case_figure, amp)
        save_png(limiting_curve_figure(result.curve), ctx.figure_dir / f"limiting_hs_{name}.png")
        ctx.figures.append(("Operability", f"limiting_hs_{name}.png",
                            f"{name}: limiting significant wave height against zero-up-crossing period per limited "
                            "relative motion and combined (JONSWAP γ = 3.3, SPEC S10 eq. 2.33)."))
        save_png(feasibility_figure(result.scatter, result.feasible, curve=result.curve,
                                    assessed=~np.isnan(result.hs_tol_cells)),
                 ctx.figure_dir / f"feasibility_{name}.png")
        ctx.figures.append(("Operability", f"feasibility_{name}.png",
                            f"{name}: scatter diagram of the site ({study.operability['site']}) with each cell's share "
                            "of the sea states [%], coloured feasible (green), infeasible (red) or not assessed "
                            "(blue: no limiting Hs can be stated at its period; counted as downtime); cells below "
                            f"0.001 % grey and outside the drawn range; every cell in operability_cells_{name}.csv."))
        extra = _operability_tables(ctx, name, worst, result)
        curve = result.curve
        summary[name] = {**data, **{f"hs_tol_at_t0_{t:g}s": _finite(curve["hs_tol_combined"].sel(period=float(t)))
                                    for t in (6, 10)}, **extra}
        ctx.log(f"[operability] {name}: {data['operability_percent']:.1f} % operable, "
                f"{data['downtime_days']:.0f} days downtime")
        if series is not None:
            summary[name]["weather_windows"] = _weather_windows(ctx, name, amp, series)
    return summary


def _operability_tables(ctx: RunContext, name: str, worst: xr.Dataset, result) -> dict:
    """Write the operability tables of a study and return the summary's additions.

    The operability of study ``name`` as consultants present it: its per-sector worst case
    (``sectors_NAME.nc``, on the worst case's output grid), then the CSV files and report tables of
    :func:`offload.studies.operability.operability_tables`. Returns the summary's additions.
    """
    from offload.studies.operability import heading_sectors, operability_tables
    from offload.studies.transfer import sector_worst_cases

    dofs = [str(d) for d in worst["dof"].values]
    sectors = ctx.nc_stage(f"sectors_{name}", lambda: _quiet(
        sector_worst_cases, ctx.case, name, heading_sectors(ctx.case, name), worst["omega"].values, dofs=dofs,
        cache_dir=ctx.cache).to_dataset())
    tables, extra = operability_tables(ctx.case, name, worst, result, sectors["amplitude"])
    for t in tables:
        ctx.table("Operability", *t)
    return extra


def stage_tank_damping(ctx: RunContext) -> dict:
    """Run the operability of each study for the case's sloshing damping ratios of the tanks.

    For each study with an operability, at the ratios ``[output_grid] tank_damping_ratios`` (no new
    BEM): ``tank_damping_NAME.json`` and a figure.
    """
    from offload.operability.figures import damping_sensitivity_figure, save_png
    from offload.studies.operability import study_operability

    summary = {}
    for name, study in ctx.case.transfer.items():
        if not study.operability:
            continue

        def compute(name=name):
            rows = []
            for zeta in ctx.case.output_grid.tank_damping_ratios:
                case = ctx.case.with_tank_damping(zeta)
                tag, worst_case = _tank_damping_variant(ctx, zeta)
                worst = worst_case_stage(ctx, name, worst_case, tag=tag)
                result = study_operability(case, name, worst["amplitude"])
                c = result.curve
                rows.append({"tank_damping_ratio": zeta, "operability_percent": result.operability_percent,
                             "downtime_days": result.downtime_days, "output_frequencies": int(worst.sizes["omega"]),
                             "period_s": c["period"].values.tolist(),
                             "hs_m": [_finite(v) for v in c["hs_tol_combined"].values]})
            return rows

        rows = ctx.json_stage(f"tank_damping_{name}", compute)
        curves = {r["tank_damping_ratio"]: xr.Dataset({"hs_tol_combined": ("period", np.array(
            [np.nan if v is None else v for v in r["hs_m"]], float))}, coords={"period": r["period_s"]})
            for r in rows}
        save_png(damping_sensitivity_figure(curves, {r["tank_damping_ratio"]: r["operability_percent"] for r in rows}),
                 ctx.figure_dir / f"tank_damping_{name}.png")
        ctx.figures.append(("Operability", f"tank_damping_{name}.png",
                            "Limiting significant wave height (combined) and operability for linear sloshing damping "
                            "ratios of the tanks (0: linear potential flow, the thesis's model; docs/sloshing.md "
                            "'Tank damping' for published values); same exterior BEM, each on its own converged "
                            "output grid."))
        summary[name] = [{k: r[k] for k in ("tank_damping_ratio", "operability_percent", "downtime_days",
                                            "output_frequencies")} for r in rows]
    return summary


def _finite(value) -> float | None:
    """Return a float for JSON, None where it is not finite (JSON has no NaN)."""
    v = float(value)
    return v if np.isfinite(v) else None


def stage_mooring_and_drift(ctx: RunContext) -> dict:
    """Run the ``[mooring]`` vessel's mean drift, turret pretensions and slow drift with their figures.

    The study is :mod:`offload.studies.mooring_drift`.
    """
    from offload.drift.plots import plot_mean_drift, plot_slow_drift_spectra
    from offload.mooring.plots import plot_excursion_curves
    from offload.studies.mooring_drift import mean_drift_database, mooring_and_drift

    cfg = ctx.case.sections.get("mooring")
    if not cfg:
        return {}
    vessel = cfg["vessel"]
    sea = ctx.seakeeping[vessel]
    drift = ctx.nc_stage(f"drift_{vessel}", lambda: mean_drift_database(ctx.case, sea, progress=ctx.progress,
                                                                               cache_dir=ctx.cache, executor=ctx.executor))
    result = mooring_and_drift(ctx.case, sea, drift)
    hs, t0, zeta = cfg["hs_m"], cfg["t0_s"], cfg["damping_ratio"]
    plot_slow_drift_spectra(result.mu, result.force_spectrum, result.response_spectra,
                            [f"k_xx {r.kxx:.3g} N/m" for r in result.pretensions], ctx.figure_dir / "slow_drift.png")
    ctx.figures.append(("Mooring and drift", "slow_drift.png",
                        f"Slow drift of the {vessel} in head seas (JONSWAP Hs {hs:g} m, T0 {t0:g} s): Newman's "
                        f"difference-frequency force spectrum (eq. 3.25, left) and the surge response per mooring "
                        f"stiffness (eq. 3.24, damping ratio {zeta:g}, right)."))
    strength = result.summary["line_strength"]
    mbl = strength["weakest_segment_mbl_N"]
    plot_excursion_curves([r.curve for r in result.pretensions], ctx.figure_dir / "mooring_excursion.png",
                          [f"{p / 1e6:.2f} MN" for p in cfg["pretensions_N"]], mbl=mbl)
    allowed = ", ".join(f"{r['pretension_N'] / 1e6:.2f} MN: " + (f"{r['allowable_excursion_m']:.1f} m"
                                                                 if r["allowable_excursion_m"] is not None else "beyond the range")
                        for r in result.summary["pretensions"])
    ctx.figures.append(("Mooring and drift", "mooring_excursion.png",
                        f"Turret mooring ({result.pretensions[0].turret.n_lines} lines): surge restoring force against "
                        f"excursion and tangent stiffness against force for the pretensions (thesis Fig. 3.44)"
                        + ("." if mbl is None else
                           f"; the most loaded line's fairlead tension against the weakest segment's minimum "
                           f"breaking load ({mbl / 1e6:.2f} MN) and the smallest safety factor MBL / T over the lines and "
                           f"their segments against the required {strength['required_safety_factor']:.2f} "
                           f"({strength['required_safety_factor_source']}; docs/mooring.md 'Line strength'). "
                           f"Excursion at which the factor reaches the required one: {allowed}.")))
    env = ctx.case.environment
    plot_mean_drift(drift, ctx.figure_dir / "mean_drift.png", length=result.length, breadth=result.breadth,
                    rho=env.rho, g=env.g)
    ctx.figures.append(("Mooring and drift", "mean_drift.png",
                        f"Mean drift force of the {vessel} in regular waves along the waves' direction of travel (surge "
                        f"in head seas, sway in beam seas), far field (momentum conservation, the reference) and near "
                        f"field (pressure integration: it differentiates the potential on the panels and integrates "
                        f"along the waterline, so its isolated spikes are numerical, the far field is the reference), "
                        f"normalised by ρ g ζ² W with W the width the hull shows the waves, the breadth "
                        f"{result.breadth:.3g} m in head seas and the waterline length {result.length:.3g} m in "
                        f"beam seas, as thesis Fig. 3.45."))
    data = result.summary
    connected = stage_connected_slow_drift(ctx, drift)
    if connected:
        data["connected_slow_drift"] = connected
    write_json({"key": ctx.key, "data": data}, ctx.out / "mooring.json")
    ctx.log(f"[mooring] mean drift {data['mean_drift_head_N']:.3g} N head, {data['mean_drift_beam_N']:.3g} N beam; "
            f"k_xx {[round(r.kxx) for r in result.pretensions]} N/m")
    return data


def stage_connected_slow_drift(ctx: RunContext, mooring_drift: xr.Dataset) -> dict:
    """Run the slow drift of every transfer study with connections or a turret.

    :mod:`offload.studies.connected_drift`: the other vessels' single-body far-field drift
    (``drift_VESSEL_connected.nc``, one BEM solve per vessel), then per study
    ``slow_drift_STUDY.nc``, its tension table ``slow_drift_STUDY.csv`` and a figure; a study with
    no mean position or a free horizontal mode is reported (``not_computed`` and why), not computed.

    Parameters
    ----------
    ctx : RunContext
        The run (its transfer and seakeeping datasets).
    mooring_drift : xr.Dataset
        The ``[mooring]`` vessel's drift database in its condition.

    Returns
    -------
    dict
        Per study its tension rows and largest most probable force, or ``not_computed``.
    """
    from offload.drift.plots import plot_connection_tensions
    from offload.errors import InputError
    from offload.studies.connected_drift import (HEADING, connected_studies, connected_slow_drift, drift_conditions,
                                                 tension_table, tension_table_csv)
    from offload.studies.mooring_drift import drift_database

    names = [n for n in connected_studies(ctx.case) if n in ctx.transfer]
    if not names:
        return {}
    cfg = ctx.case.sections["mooring"]
    drifts = {(cfg["vessel"], cfg["condition"]): mooring_drift}
    for v, conds in drift_conditions(ctx.case).items():
        ds = ctx.nc_stage(f"drift_{v}_connected", lambda v=v, conds=conds: drift_database(
            ctx.case, v, conds, ctx.seakeeping[v], (HEADING,), near_field=False, progress=ctx.progress,
            cache_dir=ctx.cache, executor=ctx.executor))
        drifts.update({(v, c): ds.sel(condition=c) for c in conds})
    out = {}
    for name in names:
        try:
            ds = ctx.nc_stage(f"slow_drift_{name}", lambda name=name: _quiet(
                connected_slow_drift, ctx.case, name, ctx.transfer[name], drifts))
        except InputError as err:
            out[name] = {"not_computed": str(err)}
            ctx.log(f"[mooring] slow drift of {name}: not computed: {err}")
            continue
        rows = tension_table(ds)
        atomic_write_text(ctx.out / f"slow_drift_{name}.csv", tension_table_csv(rows))
        featured = _featured_condition(ctx.case, ctx.transfer[name].attrs["sweep_vessel"],
                                       [str(f) for f in ds["filling"].values])
        plot_connection_tensions(ds, featured, ctx.figure_dir / f"slow_drift_{name}.png")
        ctx.figures.append(("Mooring and drift", f"slow_drift_{name}.png",
                            f"{name}: slow drift of the connected system in head seas (JONSWAP Hs {cfg['hs_m']:g} m, "
                            f"T0 {cfg['t0_s']:g} s, low-frequency damping ratio {cfg['damping_ratio']:g}): each "
                            f"connection's axial-force spectrum ({featured}, left) and its mean (pretension + mean "
                            f"drift) with the most probable maximum and minimum over {cfg['exposure_h']:g} h "
                            "(Rayleigh, N = exposure / T_z; right). Newman's approximation with each vessel's "
                            "single-body far-field drift (docs/connections.md)."))
        top = max(rows, key=lambda r: abs(r["tension_max"]))
        out[name] = {"rows": rows, "largest": {k: top[k] for k in ("connection", "filling", "tension_max")}}
        ctx.log(f"[mooring] slow drift of {name}: largest axial force {top['tension_max']:.3g} N "
                f"({top['connection']}, {top['filling']})")
    return out


def run_case(case: Case, out: str | Path, *, progress: bool = True, log=LOG.info,
             executor: Executor | None = None, workers: int | None = 1) -> dict:
    """Run every stage of ``case`` into folder ``out``; return the summary (also ``summary.json``).

    The case is validated as a whole first (:func:`offload.studies.validation.validate_case`). A
    repeated or interrupted run resumes from the stages' files and the BEM cache.

    Parameters
    ----------
    case : Case
        The case (:func:`offload.case.load_case`).
    out : str | Path
        The results folder.
    progress : bool, optional
        Show progress bars.
    log
        Called with one line per stage event.
    executor : Executor | None, optional
        Solves the BEM frequencies of the seakeeping, transfer and drift stages on a cluster (e.g.
        :func:`offload.cluster.cluster_executor`), with the same results and cache
        (docs/cluster.md); None (default) solves them on this machine.
    workers : int | None, optional
        Without ``executor``: the worker processes on this machine that share the seakeeping,
        transfer and drift stages' BEM frequencies (:class:`offload.bem.local_workers.LocalWorkers`, the same
        results to round-off); None: one per core, as many as the memory holds one frequency each
        (:func:`offload.studies.workers.run_workers`); 1 (default): this process alone.

    Returns
    -------
    The summary
        per stage its key results, the physics checks and the report's banner
        (``attention``); the timings go to ``timings.json``.

    Raises
    ------
    InputErrors
        If the case fails the validation (every problem listed).
    """
    from offload.studies.validation import validate_case
    from offload.studies.workers import run_workers

    validation = validate_case(case, run=True)  # every cheap check of the whole case, before any stage
    local = None if executor is not None else run_workers(workers, validation.peak_memory_bytes, case.omega.size)
    if local is not None:
        log(f"[workers] the BEM frequencies on {local.count} local worker processes")
    ctx = RunContext(case=case, out=Path(out), progress=progress, log=log, executor=executor or local)
    try:
        return _run_stages(ctx, local)
    finally:
        if local is not None:
            local.shutdown(cancel_futures=True)


def _run_stages(ctx: RunContext, local) -> dict:
    """Run the stages of :func:`run_case` (``local``: its worker processes, stopped after the drift stage)."""
    from offload.report.attention import attention
    from offload.report.html import write_report

    case, log = ctx.case, ctx.log
    seconds: dict[str, float] = {}
    ctx.out.mkdir(parents=True, exist_ok=True)

    def timed(name: str, stage):
        t0 = time.perf_counter()
        out = stage(ctx)
        seconds[name] = round(time.perf_counter() - t0, 2)
        return out

    hydro = timed("hydrostatics", stage_hydrostatics)
    timed("geometry", stage_geometry)
    summary: dict = {"case": case.name, "software_version": __version__, "fidelity": case.fidelity,
                     "run_key": ctx.key, "dependency_versions": dependency_versions()}
    summary["sloshing_modes_at_30_percent_rad_s"] = timed("sloshing_modes", stage_sloshing_modes)
    summary["stability"] = timed("stability", stage_stability)
    summary["seakeeping"], summary["physics_checks"], vessel_modes, resolved = _split_checks(
        timed("seakeeping", stage_seakeeping))
    summary["resolved_frequency_rad_s"] = {**resolved, **{
        name: min(resolved[v] for v in case.arrangements[study.arrangement].positions if v in resolved)
        for name, study in case.transfer.items()}}
    summary["sloshing_coupling"] = timed("sloshing_coupling", stage_sloshing_coupling)
    summary["transfer"] = timed("transfer", stage_transfer)
    summary["physics_checks"] += summary["transfer"].pop("physics_checks", [])
    write_json({"vessels": vessel_modes, "studies": summary["transfer"].pop("modes", {})}, ctx.out / "modes.json")
    summary["operability"] = timed("operability", stage_operability)
    summary["tank_damping"] = timed("tank_damping", stage_tank_damping)
    summary["mooring"] = timed("mooring_and_drift", stage_mooring_and_drift)
    for stem in list(ctx.pending):  # started but not needed after all (e.g. a stage read back from its file)
        state = "cancelled" if ctx.pending.pop(stem).cancel() else "left to finish, its result not used"
        log(f"[operability] {stem}: not needed: {state}")
    if local is not None:  # the last BEM (the drift) done: the workers' memory back
        local.shutdown()
        ctx.executor = None
    summary["gm_m"] = {v: {c: {"gm0": h["gm_solid_m"], "gm0_corrected": h["gm_m"]} for c, h in conds.items()}
                       for v, conds in hydro.items()}
    headline = case.report.headline_study or next(iter(summary["operability"]), None)
    main = summary["operability"].get(headline, {})
    summary["headline_study"] = headline
    summary["operability_percent"] = main.get("operability_percent")
    summary["downtime_days"] = main.get("downtime_days")
    summary["downtime_percent"] = main.get("downtime_percent")
    summary["unassessed_percent"] = main.get("unassessed_percent")
    summary["limiting_hs"] = main.get("limiting_hs")
    summary["convergence"] = main.get("convergence")
    summary["attention"] = attention(summary)
    summary["roll_resonance_rad_s"] = {_label(v, c): w for v, s in summary["seakeeping"].items()
                                       for c, w in s["roll_resonance_rad_s"].items()}
    write_json(summary, ctx.out / "summary.json")
    t0 = time.perf_counter()
    write_report(case, ctx.out, summary, hydro, ctx.figures, ctx.tables)
    seconds["report"] = round(time.perf_counter() - t0, 2)
    # this run's wall clock per stage, kept out of summary.json, whose bytes a rerun reproduces;
    # a stage read back from its files (resumed run) costs about nothing
    write_json({"stage_seconds": seconds, "total_seconds": round(sum(seconds.values()), 2)},
               ctx.out / "timings.json")
    log(f"[report] {ctx.out / 'report' / 'index.html'}")
    return summary
