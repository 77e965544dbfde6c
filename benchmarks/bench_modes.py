"""The natural-mode eigen-analysis of the single-vessel stage (issue 24): the former dense way against
the structured inverse iteration, on the same inputs in one run.

The LNGC of the bundled case (coarse mesh, the case's 46 frequencies; ``--quick``: every third
frequency and every fourth condition), its BEM exterior from the cache (solved first if absent), and
every loading condition's natural modes by :func:`offload.studies.seakeeping.system_modes` twice,
one after the other:

- **dense** (the former way, ``natural_modes(..., dense=True)``): at every trial frequency of every
  mode's fixed point all eigenvalues of the companion matrix (``numpy.linalg.eigvals``), and its
  full eigendecomposition where a mode converges and at each anchor;
- **now** (the default): the anchors' eigenvalues only, and each mode followed by structured inverse
  iteration (:func:`offload.motions.modes._nearest`: no companion matrix, the tank oscillators
  eliminated onto the ship's dofs).

The tanks' finite-element solutions are made before both (cached), so neither time includes them.
Prints the modes found, the CPU and wall seconds of both, their ratios, the numbers of dense
eigen-solves, and the largest differences of the modes: frequency, damped frequency, damping ratio
(relative and absolute), shape (relative to its largest amplitude), tank share, and names. The
damping ratios of the lightly damped sloshing modes (down to 1e-8) are set by round-off in the dense
eigensolver itself, eps ||A|| ~ 1e-15 in -Re(lambda)/|lambda|: the run also prints how much the dense
values move when the companion matrix is permuted (an exact similarity), on the three conditions
holding the most lightly damped modes.

Run: ``python -m benchmarks --only modes`` or ``python benchmarks/bench_modes.py [--quick]``.
"""

from __future__ import annotations

import functools
import sys
import time
from unittest import mock

import numpy as np

try:
    from benchmarks import header, quiet_capytaine
except ImportError:  # run as a script: python benchmarks/bench_modes.py
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[1]))
    from benchmarks import header, quiet_capytaine

from offload.case import load_case
from offload.motions.condition_matrices import condition_matrices
from offload.motions.modes import DEFAULT_CAP, liquid_modal_models, natural_modes
from offload.studies.seakeeping import DOFS, exterior_database, loaded_condition, system_modes, vessel_model

#: Conditions whose dense modes are recomputed with a permuted companion matrix (the round-off floor):
#: those holding the most lightly damped modes.
FLOOR_CONDITIONS = 3


class _Counted:
    """A numpy.linalg eigen-solver wrapped to count its calls (optionally on a permuted matrix)."""

    def __init__(self, fn, rng=None):
        self.fn, self.rng, self.calls = fn, rng, 0

    def __call__(self, a):
        self.calls += 1
        if self.rng is None:
            return self.fn(a)
        p = self.rng.permutation(a.shape[0])
        out = self.fn(a[np.ix_(p, p)])
        if isinstance(out, np.ndarray):
            return out
        lam, vec = out
        back = np.empty_like(vec)
        back[p] = vec
        return lam, back


def _all_modes(inputs, dense: bool, rng=None):
    """Every condition's modes by ``system_modes``; (modes, CPU s, wall s, dense eigen-solves)."""
    eig, eigvals = _Counted(np.linalg.eig, rng), _Counted(np.linalg.eigvals, rng)
    patches = [mock.patch("numpy.linalg.eig", eig), mock.patch("numpy.linalg.eigvals", eigvals)]
    if dense:
        patches.append(mock.patch("offload.studies.seakeeping.natural_modes", functools.partial(natural_modes, dense=True)))
    for p in patches:
        p.start()
    try:
        c0, t0 = time.process_time(), time.perf_counter()
        out = {c: system_modes(DOFS, [m], [lq], ext) for c, m, lq, ext in inputs}
        cpu, wall = time.process_time() - c0, time.perf_counter() - t0
    finally:
        for p in patches:
            p.stop()
    return out, cpu, wall, (eig.calls, eigvals.calls)


def _differences(ref: dict, new: dict) -> dict:
    """Largest differences of ``new`` to ``ref`` (same conditions), and the mismatched counts and names."""
    d = dict(omega=0.0, damped=0.0, zeta=0.0, zeta_abs=0.0, shape=0.0, share=0.0, names=0, count=0)
    for c in ref:
        if len(ref[c]) != len(new[c]):
            d["count"] += 1
            continue
        for a, b in zip(ref[c], new[c]):
            d["omega"] = max(d["omega"], abs(b.omega - a.omega) / a.omega)
            d["damped"] = max(d["damped"], abs(b.damped_omega - a.damped_omega) / abs(a.damped_omega))
            d["zeta"] = max(d["zeta"], abs(b.damping_ratio - a.damping_ratio) / abs(a.damping_ratio))
            d["zeta_abs"] = max(d["zeta_abs"], abs(b.damping_ratio - a.damping_ratio))
            d["shape"] = max(d["shape"], float(np.abs(b.shape - a.shape).max() / np.abs(a.shape).max()))
            d["share"] = max(d["share"], abs(b.tank_share - a.tank_share))
            d["names"] += (a.dominant_dof, a.tank_mode) != (b.dominant_dof, b.tank_mode)
    return d


def _line(d: dict) -> str:
    return (f"frequency {d['omega']:.1e}, damped frequency {d['damped']:.1e}, damping ratio {d['zeta']:.1e} "
            f"(absolute {d['zeta_abs']:.1e}), shape {d['shape']:.1e}, tank share {d['share']:.1e}; "
            f"conditions with another mode count {d['count']}, modes named otherwise {d['names']}")


def bench_modes(quick: bool = False) -> dict:
    header("M. natural modes of the LNGC's loading conditions, dense eigenproblem per trial frequency vs "
           "structured inverse iteration (issue 24; benchmarks/bench_modes.py)")
    quiet_capytaine()
    case = load_case("mpls20")
    model = vessel_model(case, "lngc", "coarse")
    omega = case.omega[::3] if quick else case.omega
    conditions = list(case.vessels["lngc"].conditions)[:: 4 if quick else 1]
    t0 = time.perf_counter()
    ext = exterior_database(case, model, omega, progress=False)
    print(f"exterior: {omega.size} frequencies, {time.perf_counter() - t0:.0f} s (from the cache if solved before)")
    loaded = [loaded_condition(case, model, c) for c in conditions]
    inputs = [(c, condition_matrices(lc, ext["omega"].values, ext), lc.liquids, ext) for c, lc in zip(conditions, loaded)]
    for lc in loaded:  # the tanks' FE solutions, cached for both runs
        liquid_modal_models(lc.liquids, omega_cap=DEFAULT_CAP * float(omega.max()))

    dense, cpu_d, wall_d, calls_d = _all_modes(inputs, dense=True)
    now, cpu_n, wall_n, calls_n = _all_modes(inputs, dense=False)
    found = sum(len(v) for v in now.values())
    print(f"{len(conditions)} conditions, {found} modes")
    print(f"dense: CPU {cpu_d:.2f} s, wall {wall_d:.2f} s; eig {calls_d[0]}, eigvals {calls_d[1]} calls")
    print(f"now:   CPU {cpu_n:.2f} s, wall {wall_n:.2f} s; eig {calls_n[0]}, eigvals {calls_n[1]} calls")
    print(f"ratio dense / now: CPU {cpu_d / cpu_n:.1f}x, wall {wall_d / wall_n:.1f}x")
    diff = _differences(dense, now)
    print("largest difference now vs dense: " + _line(diff))
    lightest = sorted(inputs, key=lambda i: min((abs(m.damping_ratio) for m in dense[i[0]]), default=1.0))
    floor_inputs = lightest[:FLOOR_CONDITIONS]
    permuted = _all_modes(floor_inputs, dense=True, rng=np.random.default_rng(0))[0]
    floor = _differences({c: dense[c] for c, *_ in floor_inputs}, permuted)
    print(f"round-off floor, dense vs dense on the permuted companion matrix ({', '.join(c for c, *_ in floor_inputs)}): "
          + _line(floor))
    return dict(cpu_ratio=cpu_d / cpu_n, wall_ratio=wall_d / wall_n, differences=diff, floor=floor)


if __name__ == "__main__":
    bench_modes("--quick" in sys.argv[1:])
