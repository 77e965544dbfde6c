"""The main job end to end on a small case: outputs, summary, resumption after SIGKILL, repetition.

The small case (tests/data/cases/small.toml) runs every stage in well under a minute. Resumption is
checked by killing a real ``offload run`` process with SIGKILL once it has cached a BEM frequency,
then finishing the run: the frequencies cached before the kill are reused (their files untouched),
and the results equal an uninterrupted run's exactly (the BEM is deterministic:
``offload.bem.solve.bem_solver`` pins Capytaine's finite-depth Prony decomposition; the thread count
is the same for both runs, since OpenMP sums differ in their last bits between counts). A repeated
finished run rewrites nothing and so gives identical files.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from offload.case import load_case
from offload.netcdf import read_dataset
from offload.pipeline import run_case

pytestmark = pytest.mark.slow

CASE = Path(__file__).parent / "data" / "cases" / "small.toml"
# the killed run inherits this process's thread settings: the BEM is bit-reproducible for a given
# number of OpenMP threads (a different count changes the last bits of its parallel sums)
ENV = dict(os.environ)


@pytest.fixture(scope="module")
def finished(small_run) -> Path:
    return small_run


def test_outputs_and_summary(finished):
    summary = json.loads((finished / "summary.json").read_text())
    for key in ("operability_percent", "downtime_days", "limiting_hs", "roll_resonance_rad_s", "gm_m"):
        assert key in summary
    assert 0.0 <= summary["operability_percent"] <= 100.0
    assert summary["downtime_days"] == pytest.approx((100 - summary["operability_percent"]) / 100 * 365.25, rel=1e-9)
    html = (finished / "report" / "index.html").read_text()
    images = [part.split('"')[0] for part in html.split('<img src="')[1:]]
    assert images, "the report shows figures"
    for name in images:
        assert (finished / "report" / name).stat().st_size > 1000
    rel = read_dataset(finished / "relative_tandem.nc")
    assert rel["relative_motion"].dims == ("filling", "omega", "wave_direction", "dof")
    assert list(rel["dof"].values) == ["x", "y", "z", "roll", "pitch", "yaw"]


def test_timings_cover_every_stage(finished):
    timings = json.loads((finished / "timings.json").read_text())
    stages = timings["stage_seconds"]
    assert list(stages) == ["hydrostatics", "geometry", "sloshing_modes", "stability", "seakeeping", "sloshing_coupling",
                            "transfer", "operability", "tank_damping", "mooring_and_drift", "report"]
    assert timings["total_seconds"] == pytest.approx(sum(stages.values()), abs=0.05)  # rounded to 0.01 s each


def test_repeated_run_rewrites_nothing(finished):
    files = sorted(p for p in finished.rglob("*") if p.is_file() and p.suffix in (".nc",) and "cache" not in p.parts)
    before = {p: (p.stat().st_mtime_ns, p.read_bytes()) for p in files}
    run_case(load_case(CASE), finished, progress=False, log=lambda *_: None)
    for p in files:
        assert p.stat().st_mtime_ns == before[p][0], p.name
        assert p.read_bytes() == before[p][1], p.name


def test_sigkill_then_resume_equals_uninterrupted(finished, tmp_path):
    out = tmp_path / "killed"
    # one process, as the resumed run and the reference (local workers run one BLAS thread each)
    cmd = [sys.executable, "-m", "offload.cli.main", "run", str(CASE), "--out", str(out), "--quiet", "--workers", "1"]
    proc = subprocess.Popen(cmd, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    cached: list[Path] = []
    deadline = time.time() + 300
    while time.time() < deadline and proc.poll() is None:
        cached = list((out / "cache").rglob("omega_*.nc")) if (out / "cache").exists() else []
        if len(cached) >= 2:
            break
        time.sleep(0.05)
    assert proc.poll() is None, "the run finished before it could be killed"
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    # a write cut by the kill leaves only a temporary file, which is never read as a result
    survivors = {p: p.stat().st_mtime_ns for p in (out / "cache").rglob("omega_*.nc")}
    run_case(load_case(CASE), out, progress=False, log=lambda *_: None)
    for p, mtime in survivors.items():  # computed before the kill: reused, not recomputed
        assert p.stat().st_mtime_ns == mtime
    a = read_dataset(finished / "relative_tandem.nc")["relative_motion"].values
    b = read_dataset(out / "relative_tandem.nc")["relative_motion"].values
    assert np.array_equal(a, b)
    sa = json.loads((finished / "summary.json").read_text())
    sb = json.loads((out / "summary.json").read_text())
    assert sb["operability_percent"] == sa["operability_percent"]
    # reproducibility (issue 11): the interrupted-and-resumed run's files are bit-identical
    for f in sorted(finished.glob("*.nc")) + [finished / "summary.json"]:
        assert (out / f.name).read_bytes() == f.read_bytes(), f.name


def test_operability_on_a_converged_resonance_resolving_grid(finished):
    """Issue 12: the worst case the operability uses is on a refined grid that converged, its
    peaks are resolved, no limiting Hs is absurd, and the summary says how far one more
    refinement moves the result."""
    from scipy.signal import find_peaks

    worst = read_dataset(finished / "worst_case_tandem.nc")
    w = worst["omega"].values
    assert np.all(np.diff(w) > 0) and w.size > 3
    assert np.all(np.isin(load_case(CASE).omega, w[worst["solved"].values.astype(bool)]))
    assert list(worst["dof"].values) == ["x", "z"]  # the limited dofs, whose peaks decide
    for dof in ("x", "z"):
        power = worst["amplitude"].sel(dof=dof).values ** 2
        # every peak above 1e-4 of the largest power (a smaller one cannot move the spectral moments)
        for i in find_peaks(power, height=1e-4 * power.max())[0]:
            lo = i
            while lo > 0 and power[lo - 1] >= 0.5 * power[i]:
                lo -= 1
            hi = i
            while hi < power.size - 1 and power[hi + 1] >= 0.5 * power[i]:
                hi += 1
            assert hi - lo + 1 >= 3, f"peak of {dof} at {w[i]:.5f} rad/s has {hi - lo + 1} samples above half power"
    summary = json.loads((finished / "summary.json").read_text())
    conv = summary["convergence"]
    assert conv["refined"] and conv["converged"] and conv["output_frequencies"] == w.size
    assert abs(conv["operability_percent_refined_once"] - summary["operability_percent"]) <= 0.5e-2 * 100
    assert conv["max_limiting_hs_change"] <= 0.005
    hs = [v for v in summary["limiting_hs"]["hs_m"] if v is not None]
    assert hs and max(hs) <= 30.0
    modes = json.loads((finished / "modes.json").read_text())
    assert set(modes["vessels"]) == {"terminal", "carrier"} and set(modes["studies"]) == {"tandem"}
    first = modes["studies"]["tandem"]["half"][0]
    assert set(first) >= {"omega_rad_s", "damping_ratio", "period_s", "dominant_dof", "tank_mode"}


def test_operability_tables_match_the_headline(finished):
    """Issue 22: the per-sector worst case's study sector is the operability's worst case itself
    (same grid, same evaluation), so its row reproduces the headline; the combined operability is at
    most each limit's alone; every table is a CSV in the run folder and a numbered table of the report."""
    import csv

    worst = read_dataset(finished / "worst_case_tandem.nc")
    sectors = read_dataset(finished / "sectors_tandem.nc")
    np.testing.assert_array_equal(sectors["amplitude"].isel(sector=0).values, worst["amplitude"].values)
    summary = json.loads((finished / "summary.json").read_text())
    rows = list(csv.DictReader((finished / "operability_sectors_tandem.csv").read_text().splitlines()))
    assert rows[0]["sector"].startswith("study sector 150-210")
    for r in rows:
        both = float(r["operability_all_limits_percent"])
        assert both <= min(float(r["operability_x_percent"]), float(r["operability_z_percent"])) + 1e-9
    assert float(rows[0]["operability_all_limits_percent"]) == pytest.approx(summary["operability_percent"], rel=1e-5)
    op = summary["operability"]["tandem"]
    assert sum(op["cell_states_percent"].values()) == pytest.approx(100.0, abs=1e-9)
    assert op["cell_states_percent"]["feasible"] == pytest.approx(summary["operability_percent"], abs=1e-9)
    cells = list(csv.DictReader((finished / "operability_cells_tandem.csv").read_text().splitlines()))
    assert sum(float(c["probability_percent"]) for c in cells) == pytest.approx(100.0, abs=1e-3)  # 6 digits each
    html = (finished / "report" / "index.html").read_text()
    for name in ("operability_sectors_tandem.csv", "operability_periods_tandem.csv", "operability_cells_tandem.csv"):
        assert f'href="../{name}"' in html and (finished / name).stat().st_size > 100
    assert 'id="table-4"' in html and 'src="meshes.png"' in html and 'src="arrangement_tandem.png"' in html
    moor = json.loads((finished / "mooring.json").read_text())["data"]
    assert moor["line_strength"]["required_safety_factor"] == pytest.approx(1.50 / 0.95)
    for p in moor["pretensions"]:  # no segment carries more than the fairlead (tests/mooring: the exact factor)
        bound = moor["line_strength"]["weakest_segment_mbl_N"] / p["fairlead_tension_N"]
        assert bound <= p["safety_factor_at_zero_offset"] <= 1.2 * bound


def test_local_workers_give_the_same_results(finished, tmp_path):
    # two worker processes share the BEM frequencies: the same results to round-off (one BLAS thread
    # each instead of this process's; measured 1e-15 of the coefficients on MPLS20), 1e-9 asserted
    # the drift database and the operability's worst cases (each tank damping ratio) too: on the
    # workers, each reading this run's cache
    out = tmp_path / "workers"
    lines = []
    run_case(load_case(CASE), out, progress=False, log=lines.append, workers=2)
    worst = sorted(p.name for p in finished.glob("worst_case_*.nc"))
    assert len(worst) >= 2  # the operability's and a tank damping ratio's
    assert sum("on a worker" in line for line in lines) == len(worst)
    checked = {"relative_tandem.nc": ["relative_motion"], "seakeeping_carrier.nc": ["rao", "added_mass"],
               "transfer_tandem.nc": ["rao"], "drift_terminal.nc": ["far_field_surge", "near_field_surge"],
               **{name: ["amplitude"] for name in worst}}
    for name, variables in checked.items():
        a, b = read_dataset(finished / name), read_dataset(out / name)
        for v in variables:
            x, y = a[v].values, b[v].values
            assert x.shape == y.shape and np.abs(x - y).max() <= 1e-9 * np.abs(x).max(), (name, v)
    sa = json.loads((finished / "summary.json").read_text())
    sb = json.loads((out / "summary.json").read_text())
    assert sb["operability_percent"] == pytest.approx(sa["operability_percent"], abs=1e-6)
