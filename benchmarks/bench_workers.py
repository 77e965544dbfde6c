"""Benchmark ``workers``: the MPLS20 transfer arrangements solved in this process and on local worker processes
(issue 24, offload.bem.local_workers).

The four arrangements' exteriors at ``count`` frequencies of the case's grid, frequency by frequency
with shared hull blocks (``prefetch_transfer_exteriors``), into two fresh caches in one run: first
here (this process's threads), then on two :class:`~offload.bem.local_workers.LocalWorkers` (one
thread each). Printed: both wall times, their ratio, the load average before, between and after,
and the largest difference of the added mass, damping and diffraction force per arrangement
(relative to each variable's largest value).

Default: coarse, 4 frequencies; ``--quick``: coarse, 2; the script's ``--standard``: standard meshes,
4 frequencies (about 7 minutes).

Run: ``python -m benchmarks --only workers`` or ``python benchmarks/bench_workers.py [--quick | --standard]``.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
import tempfile
import time

try:
    from benchmarks import header, quiet_capytaine
except ImportError:  # run as a script: python benchmarks/bench_workers.py
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[1]))
    from benchmarks import header, quiet_capytaine

VARIABLES = ("added_mass", "radiation_damping", "diffraction_force")


def bench_workers(quick: bool = False, *, standard: bool = False, count: int | None = None) -> dict:
    """The transfer arrangements at a few frequencies here and on two local workers; their times and differences."""
    import numpy as np

    from offload.bem.hull_blocks import HullBlocks
    from offload.bem.local_workers import LocalWorkers
    from offload.case import load_case
    from offload.studies.seakeeping import vessel_model
    from offload.studies.transfer import _exterior_setup, _exterior_sweep, prefetch_transfer_exteriors

    quiet_capytaine()
    fidelity = "standard" if standard else "coarse"
    count = count or (2 if quick else 4)
    case = load_case("mpls20")
    start = case.omega.size // 2 - count // 2
    case = dataclasses.replace(case, fidelity=fidelity, omega=case.omega[start:start + count])
    header(f"W. the transfer arrangements at {count} frequencies ({case.omega.min():.2f}-{case.omega.max():.2f} rad/s), "
           f"{fidelity}: this process vs 2 local worker processes (issue 24, benchmarks/bench_workers.py)")
    names = list(case.transfer)
    seconds, loads, caches = {}, [os.getloadavg()[0]], {}
    with tempfile.TemporaryDirectory() as tmp:
        for label in ("here", "workers"):
            caches[label] = os.path.join(tmp, label)
            t0 = time.perf_counter()
            if label == "here":
                prefetch_transfer_exteriors(case, names, cache_dir=caches[label], progress=False)
            else:
                with LocalWorkers(2) as pool:
                    prefetch_transfer_exteriors(case, names, cache_dir=caches[label], progress=False, executor=pool)
            seconds[label] = time.perf_counter() - t0
            loads.append(os.getloadavg()[0])
        vessels = sorted({v for n in names for v in case.arrangements[case.transfer[n].arrangement].positions})
        models = {v: vessel_model(case, v) for v in vessels}
        arrangements = {case.transfer[n].arrangement: n for n in names}
        worst = {}
        for arrangement, n in arrangements.items():
            a, b = (_exterior_sweep(case, n, _exterior_setup(case, n, models), HullBlocks(), caches[k]).cache
                    for k in ("here", "workers"))
            worst[arrangement] = max(float(np.abs(a.load(om)[v].values - b.load(om)[v].values).max()
                                           / np.abs(a.load(om)[v].values).max())
                                     for om in map(float, case.omega) for v in VARIABLES)
    ratio = seconds["here"] / seconds["workers"]
    print(f"here {seconds['here']:.1f} s, 2 workers {seconds['workers']:.1f} s: ratio {ratio:.2f}; "
          f"load average {' / '.join(f'{x:.1f}' for x in loads)} (start, between, end)")
    print("largest difference (relative to each variable's largest): "
          + ", ".join(f"{a} {e:.1e}" for a, e in worst.items()))
    return {"seconds": seconds, "ratio": ratio, "differences": worst}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--standard", action="store_true", help="standard meshes")
    parser.add_argument("--count", type=int, default=None, help="frequencies (default 4, 2 with --quick)")
    args = parser.parse_args(argv)
    bench_workers(args.quick, standard=args.standard, count=args.count)


if __name__ == "__main__":
    main()
