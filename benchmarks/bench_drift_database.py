"""Benchmark ``drift_database``: the mooring stage's mean drift database of the FLNG, three ways in one run
(issue 24: ``offload.studies.mooring_drift.drift_database``).

The FLNG of the bundled case with its lid at ``count`` frequencies of the case's grid, head and beam
seas, far and near field, motion amplitudes 0.1 m/m or rad/m in every dof (the cost does not depend
on them), each way into a fresh cache:

- **remeshed**: in this process, the panel geometry rebuilt for every result and frequency as
  before (the plain mesh and the flow operators' rows and sources made anew, the waterline
  potential through Capytaine's ``build_S_matrix``, which copies the mesh: Capytaine computes a new
  mesh's centres, areas and radii in Python loops over the faces);
- **here**: in this process, as the stage runs with ``--workers 1`` (each body's plain mesh and
  flow geometry built once, docs/bem-levers.md (i));
- **workers**: the same on two :class:`~offload.bem.local_workers.LocalWorkers` (one thread each),
  as ``offload run`` does by default.

Printed: the three wall times, their ratios, the load average before, between and after, and the
largest difference of each drift variable from the ``here`` way (forces relative to their largest,
the yaw moment relative to the largest force times the hull's length).

Default: standard meshes, 4 frequencies (about 2 minutes); ``--quick``: coarse, 4.

Run: ``python -m benchmarks --only drift_database`` or ``python benchmarks/bench_drift_database.py [--quick]``.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
import tempfile
import time
from contextlib import contextmanager

try:
    from benchmarks import header, quiet_capytaine
except ImportError:  # run as a script: python benchmarks/bench_drift_database.py
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[1]))
    from benchmarks import header, quiet_capytaine


class _Forgetful(dict):
    """A memo that keeps nothing: every lookup misses."""

    def __contains__(self, key) -> bool:
        return False

    def __setitem__(self, key, value) -> None:
        pass

    def __getitem__(self, key):
        raise KeyError(key)


@contextmanager
def remeshed():
    """The panel geometry rebuilt per result and frequency, as before (module docstring)."""
    import numpy as np

    from offload.drift import near_field

    saved = near_field._PLAIN, near_field._GEOMETRY, near_field.source_potential_operator
    near_field._PLAIN, near_field._GEOMETRY = _Forgetful(), _Forgetful()

    def potential_by_build_s_matrix(solver, points, sources, gf):
        return np.array(solver.engine.build_S_matrix(points, sources, **gf))

    near_field.source_potential_operator = potential_by_build_s_matrix
    try:
        yield
    finally:
        near_field._PLAIN, near_field._GEOMETRY, near_field.source_potential_operator = saved


def bench_drift_database(quick: bool = False, *, count: int = 4) -> dict:
    """The FLNG's drift database three ways (module docstring); their times and differences."""
    import numpy as np
    import xarray as xr

    from offload.bem.local_workers import LocalWorkers
    from offload.case import load_case
    from offload.studies.mooring_drift import drift_database
    from offload.studies.seakeeping import vessel_model

    quiet_capytaine()
    fidelity = "coarse" if quick else "standard"
    case = load_case("mpls20")
    start = case.omega.size // 2 - count // 2
    case = dataclasses.replace(case, fidelity=fidelity, omega=case.omega[start:start + count])
    hull = vessel_model(case, "flng").hull
    header(f"D2. the FLNG's drift database at {count} frequencies ({case.omega.min():.2f}-{case.omega.max():.2f} rad/s), "
           f"{fidelity} ({hull.wetted.nb_faces} hull + {hull.lid.nb_faces} lid panels): geometry rebuilt per result / "
           "built once / on 2 local workers (issue 24, benchmarks/bench_drift_database.py)")
    dofs = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
    headings = [np.pi / 2, np.pi]
    sea = xr.Dataset({"rao": (("condition", "omega", "wave_direction", "dof"),
                              np.full((1, count, 2, 6), 0.1 + 0.0j))},
                     coords={"condition": ["operating"], "omega": case.omega, "wave_direction": headings, "dof": dofs})
    seconds, loads, out = {}, [os.getloadavg()[0]], {}
    with tempfile.TemporaryDirectory() as tmp:
        for label in ("remeshed", "here", "workers"):
            t0 = time.perf_counter()
            kwargs = dict(progress=False, cache_dir=os.path.join(tmp, label))
            if label == "remeshed":
                with remeshed():
                    out[label] = drift_database(case, "flng", ["operating"], sea, **kwargs)
            elif label == "here":
                out[label] = drift_database(case, "flng", ["operating"], sea, **kwargs)
            else:
                with LocalWorkers(2) as pool:
                    out[label] = drift_database(case, "flng", ["operating"], sea, executor=pool, **kwargs)
            seconds[label] = time.perf_counter() - t0
            loads.append(os.getloadavg()[0])
    ref = out["here"]
    force = max(float(np.abs(ref[k]).max()) for k in ref.data_vars if not k.endswith("yaw"))
    length = float(np.ptp(hull.wetted.vertices[:, 0]))
    diffs = {label: max(float(np.abs(out[label][k] - ref[k]).max()) / (force * length if k.endswith("yaw")
                                                                       else float(np.abs(ref[k]).max()))
                        for k in ref.data_vars) for label in ("remeshed", "workers")}
    r1, r2 = seconds["remeshed"] / seconds["here"], seconds["here"] / seconds["workers"]
    print(f"remeshed {seconds['remeshed']:.1f} s, here {seconds['here']:.1f} s, 2 workers {seconds['workers']:.1f} s: "
          f"remeshed/here {r1:.2f}, here/workers {r2:.2f}, remeshed/workers {r1 * r2:.2f}; load average "
          f"{' / '.join(f'{x:.1f}' for x in loads)} (start, between, between, end)")
    print("largest difference from 'here': " + ", ".join(f"{k} {v:.1e}" for k, v in diffs.items()))
    return {"seconds": seconds, "ratios": {"remeshed/here": r1, "here/workers": r2}, "differences": diffs}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="coarse meshes")
    parser.add_argument("--count", type=int, default=4, help="frequencies (default 4)")
    args = parser.parse_args(argv)
    bench_drift_database(args.quick, count=args.count)


if __name__ == "__main__":
    main()
