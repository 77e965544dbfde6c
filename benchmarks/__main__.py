"""``python -m benchmarks [--quick] [--only NAME ...]``: run the benchmark suite (benchmarks/README.md).

Default: the full suite (about 70 minutes on a 2-core machine: ``pipeline`` about 23, ``study`` about 30). ``--quick``: coarse meshes and few
frequencies (1-3 minutes); the tank benchmark (benchmarks/bench_tanks.py, no quick mode of its own) is
skipped by ``--quick`` unless named with ``--only tanks``. ``--only`` takes one or more of the names
below (repeat the option or separate by commas).
"""

from __future__ import annotations

import argparse
import sys
import time


def _tanks(quick: bool) -> None:
    from benchmarks import bench_tanks, header

    header("T. prismatic-tank coefficients, FE vs per-frequency BEM (issue 3, benchmarks/bench_tanks.py)")
    bench_tanks.main()


def suite() -> dict:
    """Benchmark name -> callable(quick), in the order the suite runs them."""
    from benchmarks.bench_bem import bench_fidelity, bench_memory, bench_profile, bench_scaling
    from benchmarks.bench_convergence import bench_convergence
    from benchmarks.bench_drift import bench_drift
    from benchmarks.bench_drift_database import bench_drift_database
    from benchmarks.bench_iterative import bench_iterative
    from benchmarks.bench_levers import bench_deep_water, bench_interpolation
    from benchmarks.bench_mooring import bench_mooring
    from benchmarks.bench_modes import bench_modes
    from benchmarks.bench_pipeline import bench_pipeline
    from benchmarks.bench_study import bench_study
    from benchmarks.bench_transfer import bench_transfer
    from benchmarks.bench_workers import bench_workers

    return {"fidelity": bench_fidelity, "study": bench_study, "transfer": bench_transfer, "scaling": bench_scaling,
            "profile": bench_profile, "memory": bench_memory, "deep_water": bench_deep_water,
            "interpolation": bench_interpolation, "iterative": bench_iterative, "drift": bench_drift,
            "drift_database": bench_drift_database, "pipeline": bench_pipeline, "tanks": _tanks,
            "convergence": bench_convergence, "mooring": bench_mooring, "modes": bench_modes, "workers": bench_workers}


def main(argv: list[str] | None = None) -> int:
    benches = suite()
    parser = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="the 1-3 minute version")
    parser.add_argument("--only", action="append", default=[], metavar="NAME",
                        help=f"run only these benchmarks: {', '.join(benches)}")
    args = parser.parse_args(argv)
    names = [n.strip() for item in args.only for n in item.split(",") if n.strip()]
    unknown = [n for n in names if n not in benches]
    if unknown:
        parser.error(f"unknown benchmark(s) {unknown}; choose from {', '.join(benches)}")
    if not names:
        names = [n for n in benches if not (args.quick and n == "tanks")]
        if args.quick:
            print("--quick: skipping 'tanks' (benchmarks/bench_tanks.py has no quick mode; "
                  "run it with --only tanks)")
    import warnings

    from benchmarks import machine_line

    warnings.filterwarnings("ignore", module="offload")  # balance warnings of the bundled case
    t0 = time.perf_counter()
    print(f"offload benchmarks ({'quick' if args.quick else 'full'}): {', '.join(names)}")
    print(machine_line())
    for n in names:
        benches[n](args.quick)
    print(f"\nsuite finished in {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
