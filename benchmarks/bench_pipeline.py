"""The main job's wall clock per stage: the coarse default measured, the standard fidelity extrapolated
(issue 10: "the standard-fidelity MPLS20 study (all stages of the main job) in under one hour on this
2-core machine; the coarse default in under 20 minutes").

Each run is :func:`offload.pipeline.run_case` on the bundled ``mpls20`` case into a fresh folder (its
own BEM cache, nothing reused), with the threads the environment gives; the stage times are the
run's ``timings.json``, and the time of every per-frequency BEM solve is recorded as it runs (by
wrapping the solve tasks, :func:`bem_solve_windows`). The standard fidelity is run on every
``STRIDE``-th frequency of the case's grid (spanning it: the per-frequency cost varies with k h)
and extrapolated per stage,

    t(n) = t_sub + t_bem (n / n_sub - 1),

with t_sub the stage's time on the n_sub frequencies and t_bem the time of its BEM solves (the
rest of the stage is taken as it is). The extrapolation is checked on the coarse fidelity, where
the full run is affordable: the extrapolated total against the measured one is printed.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import json
import os
import sys
import tempfile
import time
import warnings
from pathlib import Path

try:
    from benchmarks import header, quiet_capytaine
except ImportError:  # run as a script: python benchmarks/bench_pipeline.py
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from benchmarks import header, quiet_capytaine

from offload.case import load_case
from offload.pipeline import run_case

#: Every STRIDE-th frequency of the case's grid (46 -> 4: 0.1, 0.6, 1.1, 1.6 rad/s for mpls20).
STRIDE = 15
#: Issue 10's targets [s].
TARGETS = {"coarse": 20 * 60.0, "standard": 60 * 60.0}


@contextlib.contextmanager
def bem_solve_windows():
    """Record the (start, end) perf_counter times of every per-frequency BEM computation of the main
    job (:class:`~offload.bem.solve.ExteriorTask`, :class:`~offload.bem.damping_lid.LidTask`, and the
    drift's :class:`~offload.bem.solve.DetailedTask`: its solve with the near-field post-processing)
    while the block runs; yields the list."""
    from offload.bem import damping_lid, solve

    windows: list[tuple[float, float]] = []

    def timing(fn):
        @functools.wraps(fn)
        def wrapped(*args, **kwargs):
            t0 = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                windows.append((t0, time.perf_counter()))
        return wrapped

    saved = (solve.ExteriorTask.__call__, damping_lid.LidTask.__call__, solve.DetailedTask.__call__)
    solve.ExteriorTask.__call__ = timing(saved[0])
    damping_lid.LidTask.__call__ = timing(saved[1])
    solve.DetailedTask.__call__ = timing(saved[2])
    try:
        yield windows
    finally:
        solve.ExteriorTask.__call__, damping_lid.LidTask.__call__, solve.DetailedTask.__call__ = saved


def run_stages(fidelity: str, stride: int = 1) -> tuple[dict, dict, int]:
    """The main job on the bundled case at ``fidelity`` on every ``stride``-th frequency, in a fresh
    folder: (stage seconds, seconds of BEM solves within each stage, number of frequencies)."""
    case = load_case("mpls20")
    case = dataclasses.replace(case, fidelity=fidelity, omega=case.omega[::stride])
    keep = os.environ.get("OFFLOAD_BENCH_KEEP")  # a folder to keep the full runs' results in
    folder = (contextlib.nullcontext(str(Path(keep) / fidelity)) if keep and stride == 1
              else tempfile.TemporaryDirectory(prefix=f"bench-pipeline-{fidelity}-"))
    with folder as out:
        with warnings.catch_warnings(), bem_solve_windows() as windows:
            warnings.simplefilter("ignore")
            t0 = time.perf_counter()
            run_case(case, out, progress=False, log=lambda *_: None)
        stages = json.loads((Path(out) / "timings.json").read_text())["stage_seconds"]
    return stages, stage_bem_seconds(stages, windows, t0), len(case.omega)


def stage_bem_seconds(stages: dict, windows: list[tuple[float, float]], t0: float) -> dict:
    """Seconds of the (start, end) solve ``windows`` inside each stage, the stages having run one
    after the other from time ``t0`` in the order of ``stages`` (name -> seconds)."""
    bem, edge = {}, t0
    for name, seconds in stages.items():
        lo, edge = edge, edge + seconds
        bem[name] = sum(min(b, edge) - max(a, lo) for a, b in windows if b > lo and a < edge)
    return bem


def extrapolate(stages: dict, bem: dict, n_sub: int, n: int) -> dict:
    """Stage seconds on the full grid of ``n`` frequencies from a run on ``n_sub`` of them: each
    stage's BEM solves scale with the number of frequencies, the rest is taken as it is."""
    return {k: stages[k] + bem[k] * (n / n_sub - 1.0) for k in stages}


def _table(columns: dict[str, dict]) -> None:
    names = list(next(iter(columns.values())))
    print(f"{'stage':<20}" + "".join(f"{c:>24}" for c in columns))
    for k in names:
        print(f"{k:<20}" + "".join(f"{col[k]:>24.1f}" for col in columns.values()))
    print(f"{'total':<20}" + "".join(f"{sum(col.values()):>24.1f}" for col in columns.values()), flush=True)


def bench_pipeline(quick: bool = False) -> dict:
    header("P. the main job per stage: coarse default measured, standard fidelity extrapolated "
           "(issue 10; benchmarks/bench_pipeline.py)")
    quiet_capytaine()
    n = len(load_case("mpls20").omega)
    cols, out = {}, {}
    sub, sub_bem, n_sub = run_stages("coarse", STRIDE)
    cols[f"coarse {n_sub} freq"] = sub
    cols["  of it BEM solves"] = sub_bem
    cols[f"coarse -> {n} (extrap.)"] = extrapolate(sub, sub_bem, n_sub, n)
    if not quick:
        full, _, _ = run_stages("coarse")
        cols[f"coarse {n} (measured)"] = full
        out["coarse_measured_s"] = sum(full.values())
        out["coarse_extrapolation_ratio"] = sum(cols[f"coarse -> {n} (extrap.)"].values()) / out["coarse_measured_s"]
        std, std_bem, n_std = run_stages("standard", STRIDE)
        cols[f"standard {n_std} freq"] = std
        cols["  of it BEM solves "] = std_bem
        cols[f"standard -> {n} (extrap.)"] = extrapolate(std, std_bem, n_std, n)
        out["standard_extrapolated_s"] = sum(cols[f"standard -> {n} (extrap.)"].values())
        out["standard_bem_per_frequency_s"] = sum(std_bem.values()) / n_std
    print("wall-clock seconds per stage (timings.json of each run)")
    _table(cols)
    if not quick:
        print(f"coarse default, all {n} frequencies: {out['coarse_measured_s'] / 60:.1f} min measured "
              f"(target < {TARGETS['coarse'] / 60:.0f} min); the extrapolation from {n_sub} frequencies gives "
              f"{out['coarse_extrapolation_ratio']:.2f} x that")
        print(f"standard fidelity: {out['standard_extrapolated_s'] / 60:.1f} min extrapolated to {n} frequencies "
              f"(target < {TARGETS['standard'] / 60:.0f} min): {out['standard_bem_per_frequency_s']:.0f} s of BEM "
              f"solves per frequency (every arrangement and single hull)")
    return out


if __name__ == "__main__":
    bench_pipeline("--quick" in sys.argv)
