"""The moored vessel's mean and slow drift (SPEC S12, thesis Tables 3.3-3.4, eqs. 3.24-3.26).

Its mean drift in regular head and beam seas (far field and near field), the turret over the
case's pretensions under the irregular sea's mean drift, and the slow-drift surge per
pretension.
"""

from __future__ import annotations

from concurrent.futures import Executor
from dataclasses import dataclass
from functools import partial

import numpy as np
import xarray as xr

from offload.bem.bodies import BEMBody
from offload.bem.cache import content_hash
from offload.bem.solve import solve_reduced
from offload.case.model import Case
from offload.conventions import at_heading
from offload.drift.mean_drift import DRIFT_HEADINGS, irregular_mean_drift, mean_drift_from_results, unresolved_drift_share
from offload.drift.slow_drift import newman_force_spectrum, surge_response_spectrum
from offload.mooring.safety import REQUIRED_SAFETY_FACTOR, REQUIRED_SAFETY_FACTOR_SOURCE, allowable_excursion
from offload.mooring.study import PretensionResult, pretension_study, slow_drift_over_pretensions
from offload.studies.operability import resolved_band
from offload.studies.seakeeping import vessel_model
from offload.waves.spectra import wave_spectrum

#: The version of the drift's reduction in the cache key of :func:`drift_database` (the cached
#: drifts of another version are not served).
DRIFT_REDUCTION = "mean drift 2026-12-22: far field (Maruo, Kochin), near field (Pinkster, half rows)"


def drift_database(case: Case, vessel: str, conditions: list[str], seakeeping: xr.Dataset,
                   headings: tuple[float, ...] = DRIFT_HEADINGS, *, near_field: bool = True,
                   progress: bool = True, cache_dir=None, executor: Executor | None = None) -> xr.Dataset:
    """Return the mean drift of ``vessel`` alone in each of its ``conditions`` in regular waves.

    On the seakeeping dataset's frequencies, from ``headings``: one BEM solve of the hull with
    source strengths per frequency, reduced where it ran to the drift of each condition's RAOs of
    the dataset at exactly those headings (:func:`offload.drift.mean_drift.mean_drift_from_results`;
    :func:`offload.bem.solve.solve_reduced`, cached per frequency under a key of the hull, the
    headings and the RAOs).

    Parameters
    ----------
    case : Case
        The case.
    vessel : str
        The vessel.
    conditions : list[str]
        Its conditions.
    seakeeping : xr.Dataset
        The vessel's seakeeping dataset (its RAOs in those conditions).
    headings : tuple[float, ...], optional
        The regular seas' directions [rad]; default head and beam seas.
    near_field : bool, optional
        Also the near-field (pressure) drift; the far field always.
    progress : bool, optional
        Show a progress bar.
    cache_dir
        Cache folder; None: the default.
    executor : Executor | None, optional
        Solve the frequencies on it (e.g. the run's local workers).

    Returns
    -------
    xr.Dataset
        Mean drift [N/m^2, N m/m^2] over condition, omega and wave_direction.
    """
    model = vessel_model(case, vessel)
    raos = xr.concat([seakeeping["rao"].sel(condition=c).rename(dof="radiating_dof") for c in conditions],
                     dim="condition")
    raos = xr.concat([at_heading(raos, b) for b in headings], dim="wave_direction").assign_coords(
        wave_direction=list(headings), condition=list(conditions)).transpose("condition", "omega", ...)
    w = raos["omega"].values
    at = {float(om): raos.isel(omega=[i]) for i, om in enumerate(w)}
    # DRIFT_REDUCTION names the reduction's version: change it when the drift's formulas change
    key = content_hash(DRIFT_REDUCTION, near_field, list(conditions),
                       raos["radiating_dof"].values.astype(str).tolist(), raos.values)
    return solve_reduced([BEMBody(vessel, model.hull.wetted, lid_mesh=model.hull.lid)], case.environment, w,
                         list(headings), partial(_drift_at_frequency, near_field=near_field),
                         lambda om: (at[float(om)],), key, cache_dir=cache_dir, executor=executor,
                         progress=progress, description=f"BEM drift {vessel}")


def _drift_at_frequency(solver, results, raos: xr.DataArray, *, near_field: bool) -> xr.Dataset:
    """Return the mean drift of one frequency's detailed results in each condition of ``raos``.

    (:func:`offload.drift.mean_drift.mean_drift_from_results`; ``raos`` over condition, omega,
    wave_direction, radiating_dof.)
    """
    out = [mean_drift_from_results(solver, results, raos.sel(condition=c), near_field=near_field)
           for c in raos["condition"].values]
    return xr.concat(out, dim="condition").assign_coords(condition=raos["condition"].values)


def mean_drift_database(case: Case, seakeeping: xr.Dataset, *, progress: bool = True, cache_dir=None,
                        executor: Executor | None = None) -> xr.Dataset:
    """Return the mean drift force [N/m^2] of the ``[mooring]`` vessel in regular head and beam seas.

    In its condition, far and near field (:func:`drift_database`).

    Parameters
    ----------
    case : Case
        The case.
    seakeeping : xr.Dataset
        The vessel's seakeeping dataset.
    progress : bool, optional
        Show a progress bar.
    cache_dir, executor
        As :func:`drift_database`.

    Returns
    -------
    xr.Dataset
        Mean drift [N/m^2] over omega and wave_direction.
    """
    cfg = case.sections["mooring"]
    return drift_database(case, cfg["vessel"], [cfg["condition"]], seakeeping, progress=progress,
                          cache_dir=cache_dir, executor=executor).isel(
        condition=0, drop=True)


@dataclass(frozen=True)
class MooringDrift:
    """The mooring and drift results.

    ``summary`` (JSON-ready: mean drift in the sea state, its share from unresolved frequencies, per
    pretension the turret's k_xx, tension, mean offset and slow drift), the ``pretensions`` solved,
    and for the figures the difference frequencies ``mu`` [rad/s], Newman's force spectrum and the
    surge response spectrum per pretension; the vessel's waterline ``breadth`` and ``length`` [m]
    that normalise the drift (head and beam seas).
    """

    summary: dict
    pretensions: list[PretensionResult]
    mu: np.ndarray
    force_spectrum: np.ndarray
    response_spectra: list[np.ndarray]
    breadth: float
    length: float


def mooring_and_drift(case: Case, seakeeping: xr.Dataset, drift: xr.Dataset) -> MooringDrift:
    """Run the ``[mooring]`` study from the vessel's seakeeping dataset and mean drift database.

    JONSWAP sea (hs_m, t0_s, gamma), mean drift by eq. 3.26, turret pretension study under the
    head-sea drift, slow drift by eqs. 3.24-3.25 with the added mass at the lowest frequency and
    the case's damping ratio.

    Parameters
    ----------
    case : Case
        The case.
    seakeeping : xr.Dataset
        The vessel's seakeeping dataset.
    drift : xr.Dataset
        Its mean drift database (:func:`mean_drift_database`).

    Returns
    -------
    MooringDrift
        The summary and the spectra of the figures.
    """
    cfg = case.sections["mooring"]
    w = drift["omega"].values
    spec = wave_spectrum(w, cfg["hs_m"], t0=cfg["t0_s"], gamma=cfg["gamma"])
    head = at_heading(drift["far_field_surge"], np.pi).values
    beam = at_heading(drift["far_field_sway"], np.pi / 2).values
    fx0 = irregular_mean_drift(w, spec, head)
    fy0 = irregular_mean_drift(w, spec, beam)
    top = resolved_band(case, [cfg["vessel"]])[1]
    unresolved = {"head": unresolved_drift_share(w, spec, head, top), "beam": unresolved_drift_share(w, spec, beam, top)}
    studies = pretension_study(cfg["pretensions_N"], kind=cfg["pretension_kind"], mean_force=abs(fx0),
                               depth=case.environment.depth, fairlead_height=cfg["fairlead_height_m"],
                               turret_x=cfg["turret_x_m"])
    line = studies[0].turret.line
    line_has_mbl = bool(np.isfinite(line.mbls).any())
    m_a11 = float(seakeeping["total_mass"].sel(condition=cfg["condition"])
                  + seakeeping["added_mass"].sel(influenced_dof="Surge", radiating_dof="Surge").isel(omega=0))
    zeta = cfg["damping_ratio"]
    slow = slow_drift_over_pretensions(studies, w, spec, w, np.abs(head), m_a11, zeta)
    mu = np.linspace(0.0, 10 * max(s.natural_frequency for s in slow), 2001)
    force = newman_force_spectrum(mu, w, spec, w, np.abs(head))
    responses = [surge_response_spectrum(mu, force, r.kxx, m_a11, zeta) for r in studies]
    table = [{"pretension_N": r.pretension, "kxx_N_per_m": r.kxx, "fairlead_tension_N": r.fairlead_tension,
              "mean_offset_m": r.mean_offset, "slow_drift_significant_m": s.significant,
              "slow_drift_max_m": s.maximum, "natural_period_s": 2 * np.pi / s.natural_frequency,
              "safety_factor_at_zero_offset": float(r.curve.min_safety_factor[0]),  # NaN: no MBL
              "allowable_excursion_m": allowable_excursion(r.curve.offset, r.curve.min_safety_factor)}
             for r, s in zip(studies, slow)]
    summary = {"mean_drift_head_N": fx0, "mean_drift_beam_N": fy0,
               "sea_state": {"hs_m": cfg["hs_m"], "t0_s": cfg["t0_s"], "gamma": cfg["gamma"]},
               "mean_drift_unresolved_share": unresolved, "resolved_frequency_rad_s": top,
               "pretension_kind": cfg["pretension_kind"], "pretensions": table,
               "line_strength": {"weakest_segment_mbl_N": float(np.nanmin(line.mbls)) if line_has_mbl else None,
                                 "required_safety_factor": REQUIRED_SAFETY_FACTOR,
                                 "required_safety_factor_source": REQUIRED_SAFETY_FACTOR_SOURCE}}
    particulars = vessel_model(case, cfg["vessel"]).hull.particulars
    return MooringDrift(summary, studies, mu, force, responses, float(particulars.breadth),
                        float(particulars.length_waterline))
