"""The mooring part of the main job, the former code against today's on the same inputs (issue 24).

What ``offload run`` computes in its mooring stage after the BEM: the turret's pretension study of
the ``[mooring]`` section under the mean drift (:func:`offload.studies.mooring_drift.mooring_and_drift`:
excursion curves, stiffness, mean offset) and the slow drift of every transfer study with
connections or a turret (:func:`offload.studies.connected_drift.connected_slow_drift`: per condition
of its sweep the static equilibrium under the mean drift, turret catenaries and connections, then
the linear matrices about it). Its inputs are a finished run's files (seakeeping, drift and transfer
datasets; nothing is solved by the BEM here, nothing is written there): ``OFFLOAD_BENCH_RESULTS``,
else ``results/mpls20`` (``make demo``), else ``$OFFLOAD_BENCH_KEEP/coarse`` (``--only pipeline``
keeps it); without one the benchmark says so and skips.

The same workload runs twice, one after the other, each in a fresh interpreter: with the package of
commit :data:`FORMER` (the last one before the speed-up, exported with ``git archive``) and with
this tree's. Printed: the seconds of both parts both ways, their ratios, the static equilibria solved
(Newton steps, or the refusal), and the largest difference between the two results per quantity,
``max |new - former| / max |former|`` over the quantity's array (equilibrium offsets, linear
stiffness and damping, connection forces, every variable of the slow-drift datasets, the pretension
study's k_xx, 6x6 stiffness, excursion curves and mean offsets), plus whether the texts (refusals,
summaries) are equal. ``--quick``: only the first condition of each connected study.

Run: ``python -m benchmarks --only mooring`` or ``python benchmarks/bench_mooring.py [--quick]``.
"""

from __future__ import annotations

import io
import os
import pickle
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

import numpy as np

try:
    from benchmarks import header
except ImportError:  # run as a script: python benchmarks/bench_mooring.py
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from benchmarks import header

REPO = Path(__file__).resolve().parents[1]
#: The commit whose package is "former": main just before issue 24's mooring speed-up.
FORMER = "16be120cee253955b2306ee4ec3f41cee309f182"


def results_folder() -> Path | None:
    """The finished run whose files feed the workload (module docstring), or None."""
    candidates = [os.environ.get("OFFLOAD_BENCH_RESULTS"), str(REPO / "results" / "mpls20")]
    if os.environ.get("OFFLOAD_BENCH_KEEP"):
        candidates.append(str(Path(os.environ["OFFLOAD_BENCH_KEEP"]) / "coarse"))
    for c in filter(None, candidates):
        if (Path(c) / "summary.json").is_file() and (Path(c) / ".offload-case.json").is_file():
            return Path(c)
    return None


def workload(results: Path, quick: bool) -> dict:
    """The mooring stage's computations on the run's files, timed; results as plain arrays and texts.

    Uses only functions both the former and today's package have. Every static equilibrium the
    studies solve is recorded by wrapping the name :mod:`offload.studies.connections` calls.
    """
    import json
    import warnings

    import xarray as xr

    import offload.studies.connections as study_connections_module
    from offload.case import load_case
    from offload.errors import InputError
    from offload.studies.connected_drift import connected_slow_drift, connected_studies, drift_conditions
    from offload.studies.mooring_drift import mooring_and_drift

    warnings.simplefilter("ignore")
    case = load_case(json.loads((results / ".offload-case.json").read_text())["case"])  # the run's marker
    cfg = case.sections["mooring"]
    vessel = cfg["vessel"]
    sea = xr.load_dataset(results / f"seakeeping_{vessel}.nc")
    drift = xr.load_dataset(results / f"drift_{vessel}.nc")
    drifts = {(vessel, cfg["condition"]): drift}
    for v, conds in drift_conditions(case).items():
        ds = xr.load_dataset(results / f"drift_{v}_connected.nc")
        drifts.update({(v, c): ds.sel(condition=c) for c in conds})
    transfers = {n: xr.load_dataset(results / f"transfer_{n}.nc") for n in connected_studies(case)
                 if (results / f"transfer_{n}.nc").is_file()}
    if quick:
        transfers = {n: t.isel(filling=slice(0, 1)) for n, t in transfers.items()}

    equilibria = []
    solve = study_connections_module.static_equilibrium

    def recorded(*args, **kwargs):
        try:
            eq = solve(*args, **kwargs)
        except InputError as err:
            equilibria.append(str(err))
            raise
        equilibria.append({"offsets": eq.offsets, "stiffness": eq.stiffness, "damping": eq.damping,
                           "forces": np.array(list(eq.forces.values())), "iterations": eq.iterations})
        return eq

    study_connections_module.static_equilibrium = recorded
    out: dict = {"seconds": {}}
    t0 = time.perf_counter()
    moored = mooring_and_drift(case, sea, drift)
    out["seconds"]["pretension study"] = time.perf_counter() - t0
    out["pretensions"] = [{"kxx": r.kxx, "fairlead_tension": r.fairlead_tension, "mean_offset": r.mean_offset,
                           "stiffness_6x6": r.stiffness_6x6, "restoring_force": r.curve.restoring_force,
                           "curve_stiffness": r.curve.stiffness, "max_fairlead_tension": r.curve.max_fairlead_tension,
                           "max_anchor_uplift": r.curve.max_anchor_uplift} for r in moored.pretensions]
    t0 = time.perf_counter()
    out["slow_drift"] = {}
    for name, tr in transfers.items():
        try:
            ds = connected_slow_drift(case, name, tr, drifts)
        except InputError as err:
            out["slow_drift"][name] = str(err)
            continue
        out["slow_drift"][name] = {**{v: ds[v].values.astype(float) for v in ds.data_vars},
                                   "summary": ds.attrs["connections"]}
    out["seconds"]["connected slow drift"] = time.perf_counter() - t0
    out["equilibria"] = equilibria
    return out


def _child(src: str, results: str, quick: bool, dump: str) -> None:
    """Run :func:`workload` in this interpreter (whose ``offload`` comes from ``src``) into ``dump``."""
    import offload

    assert Path(offload.__file__).resolve().is_relative_to(Path(src).resolve()), offload.__file__
    with open(dump, "wb") as fh:
        pickle.dump(workload(Path(results), quick), fh)


def run_with(src: Path, results: Path, quick: bool) -> dict:
    """:func:`workload` in a fresh interpreter importing ``offload`` from ``src``."""
    with tempfile.NamedTemporaryFile(suffix=".pkl") as dump:
        env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(src), str(REPO)])}
        code = ("from benchmarks.bench_mooring import _child; "
                f"_child({str(src)!r}, {str(results)!r}, {quick!r}, {dump.name!r})")
        subprocess.run([sys.executable, "-c", code], env=env, check=True)
        with open(dump.name, "rb") as fh:
            return pickle.load(fh)


def former_source(folder: Path) -> Path | None:
    """Export :data:`FORMER`'s ``src/offload`` into ``folder``; its ``src``, or None without the commit."""
    r = subprocess.run(["git", "-C", str(REPO), "archive", FORMER, "src/offload"], capture_output=True)
    if r.returncode != 0:
        return None
    with tarfile.open(fileobj=io.BytesIO(r.stdout)) as tar:
        tar.extractall(folder, filter="data")
    return folder / "src"


def _relative(a, b) -> float:
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.shape != b.shape:
        return np.inf
    scale = np.abs(a).max() if a.size else 0.0
    return float(np.abs(a - b).max() / scale) if scale > 0 else float(np.abs(a - b).max(initial=0.0))


def differences(former, new, path: str = "") -> tuple[dict, list[str]]:
    """Per quantity (a path into the results) the largest relative difference; the texts that differ."""
    rel, texts = {}, []
    if isinstance(former, dict):
        for k in former:
            r, t = differences(former[k], new.get(k) if isinstance(new, dict) else None, f"{path}/{k}")
            rel.update(r)
            texts += t
    elif isinstance(former, list):
        if not isinstance(new, list) or len(new) != len(former):
            return {path: np.inf}, texts
        for i, (a, b) in enumerate(zip(former, new)):
            r, t = differences(a, b, f"{path}[{i}]")
            rel.update(r)
            texts += t
    elif isinstance(former, str) or isinstance(new, str):
        if former != new:  # the differing words only (a summary prints round-off offsets like 1e-11 m)
            words = [(a, b) for a, b in zip(str(former).split(), str(new).split()) if a != b]
            texts.append(f"{path}: former -> now " + ", ".join(f"{a} -> {b}" for a, b in words[:8]))
    elif former is None or new is None:
        if (former is None) != (new is None):
            rel[path] = np.inf
    else:
        rel[path] = _relative(former, new)
    return rel, texts


def bench_mooring(quick: bool = False) -> dict:
    header("M. the main job's mooring part (pretension study, connected slow drift with its static equilibria), "
           f"former code ({FORMER[:7]}) against today's, same inputs (issue 24; benchmarks/bench_mooring.py)")
    results = results_folder()
    if results is None:
        print("skipped: needs a finished run's files (make demo writes results/mpls20; or set "
              "OFFLOAD_BENCH_RESULTS=DIR)")
        return {}
    with tempfile.TemporaryDirectory(prefix="bench-mooring-former-") as tmp:
        src = former_source(Path(tmp))
        if src is None:
            print(f"skipped: commit {FORMER} is not in this clone's history (a shallow clone?)")
            return {}
        print(f"inputs: {results}{' (first condition of each connected study)' if quick else ''}")
        load = [os.getloadavg()[0]]
        former = run_with(src, results, quick)
        load.append(os.getloadavg()[0])
    new = run_with(REPO / "src", results, quick)
    load.append(os.getloadavg()[0])
    print(f"load average before, between, after: {', '.join(f'{x:.1f}' for x in load)}")
    total = {k: sum(d["seconds"].values()) for k, d in (("former", former), ("new", new))}
    for part in former["seconds"]:
        a, b = former["seconds"][part], new["seconds"][part]
        print(f"{part:<22} former {a:7.2f} s   now {b:7.2f} s   ratio {a / b:5.2f}")
    print(f"{'total':<22} former {total['former']:7.2f} s   now {total['new']:7.2f} s   "
          f"ratio {total['former'] / total['new']:5.2f}")
    for label, d in (("former", former), ("now", new)):
        steps = [e["iterations"] if isinstance(e, dict) else "refused" for e in d["equilibria"]]
        print(f"static equilibria, {label}: Newton steps {steps}")
    rel, texts = differences({k: v for k, v in former.items() if k != "seconds"},
                             {k: v for k, v in new.items() if k != "seconds"})
    worst = max(rel, key=rel.get)
    print(f"largest difference max|now - former| / max|former| per quantity: {rel[worst]:.2e} ({worst}); "
          f"equilibria {max(v for k, v in rel.items() if k.startswith('/equilibria')):.2e}, "
          f"slow drift {max((v for k, v in rel.items() if k.startswith('/slow_drift')), default=0.0):.2e}, "
          f"pretension study {max(v for k, v in rel.items() if k.startswith('/pretensions')):.2e}")
    print("texts (refusals, summaries): " + ("all equal" if not texts else "differ:\n  " + "\n  ".join(texts)),
          flush=True)
    return {"former_s": total["former"], "now_s": total["new"], "ratio": total["former"] / total["new"],
            "max_rel_diff": rel[worst]}


if __name__ == "__main__":
    bench_mooring(quick="--quick" in sys.argv[1:])
