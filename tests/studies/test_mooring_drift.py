"""The mean drift database (offload.studies.mooring_drift.drift_database) solved frequency by frequency.

Each frequency is solved with source strengths and reduced to its drift where it was solved
(offload.bem.solve.solve_reduced), cached per frequency. Against the independent path: one
solve of every frequency with details kept (solve_with_details) and the drift of all results at
once (mean_drift_from_results), as the database was computed before. Then: a second call reads
the cache and solves nothing; a call with one frequency's file gone solves that one alone and returns
the same dataset (a resumed stage); other RAOs are another key (the cache never serves a drift of
other motions); the run's local workers give the same numbers.

Body: the small pipeline case's carrier (40 x 12 x 4 m box) in its two conditions, its six
frequencies, head and beam seas; far and near field.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from offload.bem import solve as bem_solve
from offload.bem.bodies import BEMBody
from offload.bem.local_workers import LocalWorkers
from offload.bem.solve import solve_with_details
from offload.case.load import load_case
from offload.conventions import at_heading
from offload.drift.mean_drift import DRIFT_HEADINGS, mean_drift_from_results
from offload.studies.mooring_drift import drift_database
from offload.studies.seakeeping import vessel_model, vessel_raos

SMALL_CASE = Path(__file__).parents[1] / "data" / "cases" / "small.toml"
CONDITIONS = ["half", "more"]


@pytest.fixture(scope="module")
def carrier(tmp_path_factory):
    case = load_case(SMALL_CASE)
    cache = tmp_path_factory.mktemp("cache")
    sea = vessel_raos(case, "carrier", CONDITIONS, progress=False, cache_dir=cache)
    return case, sea, cache


def _all_at_once(case, sea):
    """The drift as computed before: every frequency solved with details, then reduced together."""
    model = vessel_model(case, "carrier")
    solver, results = solve_with_details([BEMBody("carrier", model.hull.wetted, lid_mesh=model.hull.lid)],
                                         case.environment, sea["omega"].values, list(DRIFT_HEADINGS), progress=False)
    out = []
    for c in CONDITIONS:
        rao = sea["rao"].sel(condition=c).rename(dof="radiating_dof")
        r = xr.concat([at_heading(rao, b) for b in DRIFT_HEADINGS], dim="wave_direction")
        out.append(mean_drift_from_results(solver, results, r.assign_coords(wave_direction=list(DRIFT_HEADINGS))))
    return xr.concat(out, dim="condition").assign_coords(condition=CONDITIONS)


def _assert_same(a, b, rtol):
    # relative to each force's largest value; a yaw moment relative to the largest force times the
    # hull's length (40 m): in head and beam seas the box's yaw drift is zero but for round-off
    assert sorted(a.data_vars) == sorted(b.data_vars)
    force = max(float(np.abs(b[k]).max()) for k in b.data_vars if not k.endswith("yaw"))
    for k in a.data_vars:
        x, y = a[k].transpose(*b[k].dims).values, b[k].values
        assert x.shape == y.shape
        scale = force * 40.0 if k.endswith("yaw") else np.abs(y).max()
        np.testing.assert_allclose(x, y, rtol=rtol, atol=rtol * scale, err_msg=k)


def test_by_frequency_equals_all_at_once_and_is_cached(carrier, tmp_path, monkeypatch):
    # the same Green-function integrals and solves, one frequency per call: equal to round-off
    # (measured bit-identical), 1e-12 asserted
    case, sea, _ = carrier
    by_frequency = drift_database(case, "carrier", CONDITIONS, sea, progress=False, cache_dir=tmp_path)
    assert by_frequency.sizes == {"condition": 2, "omega": sea.sizes["omega"], "wave_direction": 2}
    assert np.abs(by_frequency["far_field_surge"]).max() > 0 and np.abs(by_frequency["near_field_sway"]).max() > 0
    _assert_same(by_frequency, _all_at_once(case, sea), 1e-12)

    def no_solve(*args, **kwargs):
        raise AssertionError("a cached frequency was solved again")

    with monkeypatch.context() as m:
        m.setattr(bem_solve.DetailedTask, "__call__", no_solve)
        again = drift_database(case, "carrier", CONDITIONS, sea, progress=False, cache_dir=tmp_path)
    xr.testing.assert_identical(again, by_frequency)
    (folder,) = (tmp_path / "exterior").iterdir()
    files = sorted(folder.glob("omega_*.nc"))
    assert len(files) == sea.sizes["omega"]
    files[2].unlink()  # as if the stage had been interrupted before that frequency
    solved = []
    original = bem_solve.DetailedTask.__call__
    with monkeypatch.context() as m:
        m.setattr(bem_solve.DetailedTask, "__call__", lambda self, om, *a: solved.append(om) or original(self, om, *a))
        resumed = drift_database(case, "carrier", CONDITIONS, sea, progress=False, cache_dir=tmp_path)
    assert solved == [float(sea["omega"][2])]
    xr.testing.assert_identical(resumed, by_frequency)
    # other motions: another key, solved afresh (the drift is quadratic in the RAOs: 4x where the
    # hull's own diffraction is negligible, not the cached numbers)
    doubled = sea.assign(rao=2 * sea["rao"])
    other = drift_database(case, "carrier", CONDITIONS, doubled, progress=False, cache_dir=tmp_path)
    assert not np.allclose(other["far_field_surge"], by_frequency["far_field_surge"])
    assert len(list((tmp_path / "exterior").iterdir())) == 2


def test_local_workers_give_the_same_drift(carrier, tmp_path):
    # single-threaded workers round differently from this process's BLAS: 1e-10 (as the sweeps')
    case, sea, _ = carrier
    here = drift_database(case, "carrier", CONDITIONS, sea, progress=False, cache_dir=tmp_path / "here")
    with LocalWorkers(2) as pool:
        there = drift_database(case, "carrier", CONDITIONS, sea, progress=False, cache_dir=tmp_path / "there",
                               executor=pool)
    _assert_same(there, here, 1e-10)
