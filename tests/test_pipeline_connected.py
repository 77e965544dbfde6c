"""The pipeline's slow drift of connected studies (stage_connected_slow_drift) on the small case with
a hawser and the turret: synthetic transfer and drift datasets stand in for the BEM stages."""

from __future__ import annotations

import csv

import pytest
from connected_fixtures import hawser_case, synthetic_drift, synthetic_transfer

from offload.netcdf import read_dataset
from offload.pipeline import RunContext, stage_connected_slow_drift


def test_stage_writes_the_slow_drift_files_and_figure(tmp_path, monkeypatch):
    """Per connected study: slow_drift_STUDY.nc (the tension statistics), its CSV table (one row per
    condition and connection, the same numbers), a figure in the mooring section and the largest
    most probable axial force in the summary; the other vessels' drift comes from drift_database
    (here synthetic) for exactly the conditions the study needs."""
    import offload.studies.mooring_drift as md

    case = hawser_case()
    fake = synthetic_drift(case)
    asked = []

    def drift_database(case_, vessel, conditions, seakeeping, headings, *, near_field, progress, cache_dir, executor):
        import xarray as xr

        asked.append((vessel, list(conditions), near_field))
        return xr.concat([fake[(vessel, c)] for c in conditions], dim="condition").assign_coords(condition=conditions)

    monkeypatch.setattr(md, "drift_database", drift_database)
    ctx = RunContext(case=case, out=tmp_path, progress=False, log=lambda m: None)
    ctx.transfer["tandem"] = synthetic_transfer(case)
    ctx.seakeeping["carrier"] = None
    out = stage_connected_slow_drift(ctx, fake[("terminal", "operating")])
    assert asked == [("carrier", ["half", "more"], False)]
    ds = read_dataset(tmp_path / "slow_drift_tandem.nc")
    rows = list(csv.DictReader((tmp_path / "slow_drift_tandem.csv").open()))
    assert [(r["filling"], r["connection"]) for r in rows] == [("half", "hawser"), ("more", "hawser")]
    assert float(rows[1]["tension_max"]) == pytest.approx(float(ds["tension_max"].sel(filling="more", connection="hawser")),
                                                          rel=1e-12)
    assert out["tandem"]["largest"]["tension_max"] == pytest.approx(float(ds["tension_max"].max()), rel=1e-12)
    assert (tmp_path / "report" / "slow_drift_tandem.png").exists()
    assert ctx.figures[-1][:2] == ("Mooring and drift", "slow_drift_tandem.png")
