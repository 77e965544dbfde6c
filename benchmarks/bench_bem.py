"""Exterior-BEM benchmarks: cost per frequency, scaling, where the time goes, memory (issues 2, 10).

Four benchmarks, each printing figures measured in one run (ratios are the meaningful part):

``fidelity`` (issue 2)
    seconds per frequency for the LNGC wetted hull with its waterplane lid, 100 m depth, at each
    fidelity level, with the xOz symmetry (``ReflectionSymmetricMesh``) and without (the merged
    mesh): ratio without / with. Then the cost of 72 headings relative to 1 heading at one frequency.
``scaling`` (issue 10.2)
    seconds per frequency against the matrix size N (hull + lid panels) for the LNGC alone and the
    FLNG + LNGC tandem pair (324.62 m apart on y = 0, which keeps the symmetry), 100 m and infinite
    depth, with and without symmetry; the exponent p of t = c N^p fitted by least squares in
    log-log, and the finite / infinite depth cost ratio (the lever "infinite-depth Green function").
``profile`` (issue 10.3)
    shares of one frequency in Green-function evaluation, LU factorisation and back-substitution,
    from Capytaine's own ``BEMSolver.timer``; the factorisation's achieved GFLOP/s against
    ``scipy.linalg.lu_factor`` of a random complex matrix of the same size; and what batching all
    right-hand sides in one back-substitution (a lever of issue 10, not in src/) would save.
``memory`` (issue 10.4)
    peak resident memory of one frequency, each configuration in a fresh subprocess
    (``resource.getrusage``), against the estimate 3 N^2 16 bytes (N counting lid panels; DESIGN.md)
    and against Capytaine's own ``compute_ram_estimation`` (which counts hull panels only).

Run: ``python -m benchmarks --only fidelity`` (etc.), or ``python benchmarks/bench_bem.py [--quick]``.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time

import capytaine as cpt
import numpy as np

try:
    from benchmarks import header, loglog_slope, quiet_capytaine, timed
except ImportError:  # run as a script: python benchmarks/bench_bem.py
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[1]))
    from benchmarks import header, loglog_slope, quiet_capytaine, timed

from offload.bem.batched import solve_batch
from offload.bem.bodies import BEMBody, capytaine_system
from offload.bem.solve import _solve_one_frequency, bem_solver, frequency_problems, solve_exterior
from offload.environment import Environment
from offload.geometry.hulls import flng_hull, lngc_hull

#: Tandem transfer position of the bundled case (arrangement tandem10): LNGC reference point [m].
TANDEM_X = -324.62
DEPTH = 100.0
HEAD_SEAS = np.pi
#: Frequency of the one-frequency benchmarks [rad/s]: mid-range of the case grid (0.1-1.6 rad/s);
#: the cost of a solve hardly depends on it (same matrix size, same Green-function work).
OMEGA = 0.6


def _bodies(kind: str, fidelity, symmetric: bool) -> list[BEMBody]:
    """The wetted hull(s) with their lids: "lngc" alone or the "tandem" FLNG + LNGC pair."""
    hulls = [("lngc", lngc_hull(fidelity), (0.0, 0.0, 0.0))]
    if kind == "tandem":
        hulls = [("flng", flng_hull(fidelity), (0.0, 0.0, 0.0)), ("lngc", hulls[0][1], (TANDEM_X, 0.0, 0.0))]
    out = []
    for name, h, pos in hulls:
        mesh, lid = (h.wetted, h.lid) if symmetric else (h.wetted.merged(), h.lid.merged())
        out.append(BEMBody(name, mesh, pos, lid_mesh=lid))
    return out


def matrix_size(bodies: list[BEMBody]) -> int:
    """N: hull plus lid panels of all bodies (the BEM matrices are N x N)."""
    return int(sum(b.mesh.nb_faces + (0 if b.lid_mesh is None else b.lid_mesh.nb_faces) for b in bodies))


def frequency_times(bodies, env: Environment, omegas, headings=(HEAD_SEAS,)) -> list[float]:
    """Wall seconds of each frequency of ``omegas`` solved in turn on one Capytaine system.

    Each frequency gets a fresh ``BEMSolver`` (nothing reused from the previous frequency, as in a
    sweep) and goes through offload's per-frequency path (``offload.bem.solve._solve_one_frequency``:
    6N radiation + the diffraction problems in one batched solve, then the dataset assembly),
    without the cache. The first frequency also pays one-off costs: Capytaine computes
    the mesh geometry (panel centres, areas, normals) lazily, in Python loops.
    """
    system = capytaine_system(bodies)
    b = np.asarray(headings, float)
    out = []
    for om in omegas:
        _, t = timed(_solve_one_frequency, cpt.BEMSolver(), system, env, float(om), b, None)
        out.append(t)
    return out


def seconds_per_frequency(bodies, env: Environment, n: int = 3, headings=(HEAD_SEAS,)) -> tuple[float, float]:
    """(seconds per frequency, first-frequency seconds) from ``n`` frequencies near ``OMEGA``.

    Seconds per frequency is the fastest of the frequencies after the first (the marginal cost in a
    sweep); with n = 1 it is the first, one-off costs included.
    """
    times = frequency_times(bodies, env, OMEGA * (1.0 + 0.05 * np.arange(n)), headings)
    return (min(times[1:]) if n > 1 else times[0]), times[0]


def warm_up() -> None:
    """One small solve at each depth, so that one-off set-up costs (Green-function tables, imports)
    do not land in the first measurement."""
    quiet_capytaine()
    small = [BEMBody("box", lngc_hull(40.0).wetted, lid=False)]
    for depth in (DEPTH, np.inf):
        solve_exterior(small, Environment(depth=depth), [OMEGA], [HEAD_SEAS], use_cache=False, progress=False)


# ---------------------------------------------------------------------------------------- issue 2
def bench_fidelity(quick: bool = False) -> dict:
    """Issue 2: s/frequency per fidelity level with/without symmetry, and 72 vs 1 heading."""
    header("A. LNGC seconds per frequency by fidelity, 100 m depth, lid included (issue 2)")
    warm_up()
    env = Environment(depth=DEPTH)
    # frequencies solved per configuration: the first pays one-off costs, the rest give s/frequency
    levels = {"coarse": 3} if quick else {"coarse": 3, "standard": 2, "thesis": 1}
    print(f"{'fidelity':>9} {'hull':>6} {'lid':>5} {'N':>6} {'n_freq':>6} {'s/freq sym':>11} "
          f"{'s/freq full':>12} {'full/sym':>9} {'1st sym':>8} {'1st full':>9}")
    out = {}
    for level, n in levels.items():
        sym, full = _bodies("lngc", level, True), _bodies("lngc", level, False)
        t_sym, f_sym = seconds_per_frequency(sym, env, n)
        t_full, f_full = seconds_per_frequency(full, env, n)
        b = sym[0]
        print(f"{level:>9} {b.mesh.nb_faces:>6} {b.lid_mesh.nb_faces:>5} {matrix_size(sym):>6} "
              f"{n:>6} {t_sym:>11.2f} {t_full:>12.2f} {t_full / t_sym:>9.2f} {f_sym:>8.2f} {f_full:>9.2f}",
              flush=True)
        out[level] = dict(N=matrix_size(sym), s_sym=t_sym, s_full=t_full)
    print("(each frequency: 6 radiation + 1 diffraction problem sharing one LU, plus offload's dataset "
          "assembly; s/freq = fastest frequency after the first; '1st' = the first frequency, which also "
          "pays Capytaine's lazy mesh geometry; n_freq = 1: s/freq is the first; sym = the port half "
          "and Capytaine's 2-block circulant matrices)")

    print("\n72 headings vs 1 heading at one frequency (symmetric mesh, one factorisation, "
          "one back-substitution per heading; after one warm-up frequency, alternated, fastest of 2):")
    many = np.linspace(0.0, 2 * np.pi, 72, endpoint=False)
    for level in (["coarse"] if quick else ["coarse", "standard"]):
        bodies = _bodies("lngc", level, True)
        system = capytaine_system(bodies)
        _solve_one_frequency(cpt.BEMSolver(), system, env, OMEGA, np.array([HEAD_SEAS]), None)  # warm-up
        t1, t72 = np.inf, np.inf
        for _ in range(2):
            t1 = min(t1, timed(_solve_one_frequency, cpt.BEMSolver(), system, env, OMEGA,
                               np.array([HEAD_SEAS]), None)[1])
            t72 = min(t72, timed(_solve_one_frequency, cpt.BEMSolver(), system, env, OMEGA, many, None)[1])
        per = (t72 - t1) / 71 / t1
        print(f"  {level:>9} (N={matrix_size(bodies)}): 1 heading {t1:.2f} s, 72 headings {t72:.2f} s, "
              f"ratio 72/1 = {t72 / t1:.2f} (each extra heading {100 * per:.2f} % of a 1-heading solve)",
              flush=True)
        out[f"headings_{level}"] = t72 / t1
    return out


# ------------------------------------------------------------------------------------- issue 10.2
def bench_scaling(quick: bool = False) -> dict:
    """Issue 10.2: s/frequency vs N, single and multi-body, finite/infinite depth, sym or not."""
    header("C. seconds per frequency vs matrix size N (hull + lid panels), fitted exponent (issue 10.2)")
    warm_up()
    ps = lngc_hull("coarse").panel_size
    # panel sizes as fractions of the coarse LNGC's; N grows about as 1/size^2
    factors = {"lngc": [1.4, 0.9] if quick else [1.4, 1.0, 0.75, 0.55],
               "tandem": [1.6, 1.2] if quick else [1.6, 1.2, 0.9, 0.7]}
    print(f"(panel sizes: factors x the coarse LNGC's {ps:.2f} m; per point 2 frequencies near {OMEGA} rad/s "
          f"on one system, the second timed; head seas)")
    results = {}
    for kind, fs in factors.items():
        for depth in (DEPTH, np.inf):
            env = Environment(depth=depth)
            for symmetric in (True, False):
                ns, ts = [], []
                for f in fs:
                    bodies = _bodies(kind, ps * f, symmetric)
                    ns.append(matrix_size(bodies))
                    ts.append(seconds_per_frequency(bodies, env, 2)[0])
                label = f"{kind:>6} depth={'inf' if np.isinf(depth) else f'{depth:g} m':>6} " \
                        f"{'sym' if symmetric else 'full':>4}"
                p = loglog_slope(ns, ts)
                results[(kind, depth, symmetric)] = (ns, ts, p)
                pts = "  ".join(f"N={n}: {t:.2f}s" for n, t in zip(ns, ts))
                print(f"{label} | {pts} | exponent {p:.2f}", flush=True)
    print("\nratios at equal N (same meshes):")
    for kind in factors:
        for symmetric in (True, False):
            tf, ti = results[(kind, DEPTH, symmetric)][1], results[(kind, np.inf, symmetric)][1]
            print(f"  {kind:>6} {'sym' if symmetric else 'full':>4}: finite/infinite depth "
                  f"{', '.join(f'{a / b:.2f}' for a, b in zip(tf, ti))}")
        for depth in (DEPTH, np.inf):
            ts, tf = results[(kind, depth, True)][1], results[(kind, depth, False)][1]
            print(f"  {kind:>6} depth={'inf' if np.isinf(depth) else f'{depth:g} m'}: full/sym "
                  f"{', '.join(f'{b / a:.2f}' for a, b in zip(ts, tf))}")
    return {f"{k[0]}_{k[1]}_{'sym' if k[2] else 'full'}": v[2] for k, v in results.items()}


# ------------------------------------------------------------------------------------- issue 10.3
def _timer_breakdown(timings: list[dict]) -> dict:
    """Split Capytaine's per-problem timer records into Green function, factorisation, back-substitution.

    Capytaine keeps the last influence matrices and their LU: the first problem of a frequency pays
    the Green-function evaluation and the factorisation, later ones read the cache and pay one
    back-substitution each. So factorisation = first "Linear solver" record minus a typical later
    one; back-substitution = all the others plus that typical one.
    """
    def steps(name):
        return [t["timing"] for t in timings if t.get("step") == name]

    lin = steps("Linear solver")
    typical = float(np.median(lin[1:])) if len(lin) > 1 else 0.0
    total = sum(steps("Total solve function"))
    green = sum(steps("Green function"))
    fact = lin[0] - typical
    back = sum(lin) - fact
    matvec = sum(steps("Matrix-vector product"))
    return dict(total=total, green=green, factorisation=fact, back_substitution=back, matvec=matvec,
                other=total - green - fact - back - matvec, n_rhs=len(lin))


def _scipy_lu_seconds(n: int, repeat: int = 2) -> float:
    """Best wall time of scipy.linalg.lu_factor on a random complex128 n x n matrix."""
    import scipy.linalg

    rng = np.random.default_rng(0)
    a = rng.standard_normal((n, n)) + 1j * rng.standard_normal((n, n))
    best = np.inf
    for _ in range(repeat):
        b = a.copy()
        t0 = time.perf_counter()
        scipy.linalg.lu_factor(b, overwrite_a=True, check_finite=False)
        best = min(best, time.perf_counter() - t0)
    return best


def capytaine_solve_all(solver, system, env: Environment, omega: float, headings) -> list:
    """Capytaine's own path: ``solve_all`` of 6N radiation + the diffraction problems, one
    back-substitution per problem (its timer records the shares)."""
    return solver.solve_all(frequency_problems(system, env, omega, headings), progress_bar=False,
                            _check_wavelength=False)


def _forces_by_problem(results) -> dict:
    """Force vector of each result, keyed by its problem (radiating dof or heading)."""
    return {(type(r.problem).__name__, getattr(r.problem, "radiating_dof", None),
             round(float(getattr(r.problem, "wave_direction", 0.0)), 12)):
            np.array([r.forces[d] for d in sorted(r.forces)]) for r in results}


def _batch_gain(bodies, env: Environment, method: str, tag: str) -> float:
    """Print and return wall(solve_all) / wall(solve_batch) at OMEGA with 72 headings, and the max
    relative difference of their forces."""
    system = capytaine_system(bodies)
    headings = np.radians(np.arange(0.0, 360.0, 5.0))
    solve_batch(bem_solver(method), frequency_problems(system, env, 1.05 * OMEGA, headings[:1]))  # lazy geometry
    ref, t_all = timed(capytaine_solve_all, bem_solver(method), system, env, OMEGA, headings)
    ours, t_batch = timed(solve_batch, bem_solver(method), frequency_problems(system, env, OMEGA, headings))
    f, g = _forces_by_problem(ours), _forces_by_problem(ref)
    diff = max(np.abs(f[k] - g[k]).max() for k in g) / max(np.abs(v).max() for v in g.values())
    print(f"  {tag}, N={matrix_size(bodies)}: solve_all {t_all:.2f} s, batched {t_batch:.2f} s: "
          f"{t_all / t_batch:.2f}x; max |dF| / max |F| = {diff:.1e}", flush=True)
    return t_all / t_batch


def _batched_rhs_gain(n: int, n_rhs: int) -> float:
    """Time of n_rhs separate lu_solve calls / one lu_solve with n_rhs columns, size n (scipy)."""
    import scipy.linalg

    rng = np.random.default_rng(1)
    a = rng.standard_normal((n, n)) + 1j * rng.standard_normal((n, n))
    lu = scipy.linalg.lu_factor(a, check_finite=False)
    rhs = rng.standard_normal((n, n_rhs)) + 0j
    t0 = time.perf_counter()
    for j in range(n_rhs):
        scipy.linalg.lu_solve(lu, rhs[:, j], check_finite=False)
    t_sep = time.perf_counter() - t0
    t0 = time.perf_counter()
    scipy.linalg.lu_solve(lu, rhs, check_finite=False)
    return t_sep / (time.perf_counter() - t0)


def bench_profile(quick: bool = False) -> dict:
    """Issue 10.3: time shares of one frequency and the LU's GFLOP/s vs scipy on this machine."""
    header("D. where one frequency's time goes; LU GFLOP/s vs scipy (issue 10.3)")
    warm_up()
    env = Environment(depth=DEPTH)
    headings = np.radians(np.arange(0.0, 181.0, 15.0))  # 13 headings, as the reduced study
    out = {}
    for level in (["coarse"] if quick else ["coarse", "standard"]):
        for symmetric in (False, True):
            bodies = _bodies("lngc", level, symmetric)
            n = matrix_size(bodies)
            system = capytaine_system(bodies)
            # warm-up frequency on the same system: Capytaine's lazy mesh geometry would otherwise be
            # counted in the first Green-function evaluation
            _solve_one_frequency(cpt.BEMSolver(), system, env, 1.05 * OMEGA, headings[:1], None)
            solver = cpt.BEMSolver()
            _, wall = timed(capytaine_solve_all, solver, system, env, OMEGA, headings)
            n_problems = len(system.dofs) + headings.size
            br = _timer_breakdown(solver.timer.timings)
            # symmetric: Capytaine factorises the 2 diagonal blocks of a 2-block circulant matrix
            blocks, m = (2, n // 2) if symmetric else (1, n)
            flops = blocks * 8.0 / 3.0 * m**3  # complex LU: 2/3 m^3 complex multiply-adds = 8/3 m^3 real flops
            t_ref = blocks * _scipy_lu_seconds(m)
            tag = f"{level} {'sym' if symmetric else 'full'} N={n}"
            sh = {k: br[k] / wall for k in ("green", "factorisation", "back_substitution", "matvec", "other")}
            sh["outside"] = (wall - br["total"]) / wall
            print(f"{tag}: {n_problems} problems in {wall:.2f} s: Green function {100 * sh['green']:.0f} %, "
                  f"factorisation {100 * sh['factorisation']:.1f} %, back-substitution ({br['n_rhs']} rhs) "
                  f"{100 * sh['back_substitution']:.1f} %, S*sigma {100 * sh['matvec']:.1f} %, rest of the "
                  f"solver {100 * sh['other']:.1f} %, outside the solver (problem set-up, dataset "
                  f"assembly) {100 * sh['outside']:.1f} %")
            gf_cap, gf_ref = flops / br["factorisation"] / 1e9, flops / t_ref / 1e9
            print(f"    LU ({blocks} x {m}^2 complex): Capytaine {br['factorisation']:.3f} s = {gf_cap:.1f} GFLOP/s, "
                  f"scipy.linalg.lu_factor of a random matrix {t_ref:.3f} s = {gf_ref:.1f} GFLOP/s; "
                  f"ratio {gf_cap / gf_ref:.2f}", flush=True)
            out[tag] = dict(shares=sh, gflops=gf_cap, gflops_scipy=gf_ref)
    print("\nlever 'all right-hand sides in one solve' (offload.bem.batched, used by offload's sweeps) against "
          "Capytaine's solve_all, one frequency, 6N radiation + 72 headings, after a warm-up frequency:")
    for kind, method in (("lngc", "indirect"), ("tandem", "direct")):
        for level in (["coarse"] if quick else ["coarse", "standard"]):
            out[f"batch {kind} {level}"] = _batch_gain(_bodies(kind, level, True), env, method,
                                                       f"{kind} {level} ({method})")
    n = matrix_size(_bodies("lngc", "coarse" if quick else "standard", False))
    n_rhs = 6 + headings.size
    gain = _batched_rhs_gain(n, n_rhs)
    print(f"scipy alone, lu_solve of {n_rhs} rhs one by one / in one call, N={n}: {gain:.1f}x")
    out["batched_rhs_gain"] = gain
    return out


# ------------------------------------------------------------------------------------- issue 10.4
_CHILD = r"""
import json, sys, time, tracemalloc
import numpy as np
from benchmarks import quiet_capytaine
from benchmarks.bench_bem import _bodies, matrix_size, OMEGA, HEAD_SEAS
from offload.bem.bodies import capytaine_system
from offload.bem.solve import solve_exterior
from offload.environment import Environment
import capytaine as cpt

def status(key):  # kB -> bytes, from /proc/self/status (Linux)
    return next(int(l.split()[1]) * 1024 for l in open("/proc/self/status") if l.startswith(key))

quiet_capytaine()
kind, level, sym, depth = sys.argv[1], sys.argv[2], sys.argv[3] == "1", float(sys.argv[4])
bodies = _bodies(kind, level, sym)
env = Environment(depth=depth)
system = capytaine_system(bodies)
pb = cpt.RadiationProblem(body=system, omega=OMEGA, radiating_dof=list(system.dofs)[0],
                          water_depth=env.capytaine_depth, rho=env.rho, g=env.g)
cap_est = cpt.BEMSolver().engine.compute_ram_estimation(pb)
# reset the kernel's peak-RSS counter (VmHWM), so that import-time peaks do not mask the solve's
with open("/proc/self/clear_refs", "w") as f:
    f.write("5")
base = status("VmRSS")
tracemalloc.start()
t0 = time.perf_counter()
solve_exterior(bodies, env, [OMEGA], [HEAD_SEAS], use_cache=False, progress=False)
seconds = time.perf_counter() - t0
traced = tracemalloc.get_traced_memory()[1]
print(json.dumps(dict(N=matrix_size(bodies), base=base, hwm=status("VmHWM"), traced=traced,
                      capytaine=cap_est, seconds=seconds)))
"""


def bench_memory(quick: bool = False) -> dict:
    """Issue 10.4: peak memory of one frequency per configuration vs 3 N^2 16 bytes."""
    header("E. peak memory of one frequency vs the estimate 3 N^2 16 bytes (issue 10.4)")
    import os
    from pathlib import Path

    configs = [("lngc", "coarse")] if quick else [("lngc", "coarse"), ("lngc", "standard"), ("tandem", "coarse")]
    root = str(Path(__file__).resolve().parents[1])
    env_vars = dict(os.environ, PYTHONPATH=os.pathsep.join([root, os.environ.get("PYTHONPATH", "")]))
    print(f"{'config':>22} {'N':>6} {'RSS MB':>7} {'peak RSS-RSS MB':>15} {'traced MB':>9} "
          f"{'3N^2*16 MB':>10} {'rss/est':>7} {'traced/est':>10} {'cpt est MB':>10} {'rss/cpt':>7}")
    out = {}
    for kind, level in configs:
        for sym in (False, True):
            r = subprocess.run([sys.executable, "-c", _CHILD, kind, level, "1" if sym else "0", str(DEPTH)],
                               capture_output=True, text=True, env=env_vars, cwd=root)
            if r.returncode != 0:
                print(f"{kind} {level}: subprocess failed:\n{r.stderr[-2000:]}")
                continue
            d = json.loads(r.stdout.strip().splitlines()[-1])
            est = 3 * d["N"] ** 2 * 16
            delta = d["hwm"] - d["base"]
            cap = d["capytaine"] * 1e9  # Capytaine's compute_ram_estimation returns GB (1e9 bytes)
            label = f"{kind} {level} {'sym' if sym else 'full'}"
            print(f"{label:>22} {d['N']:>6} {d['base'] / 1e6:>7.0f} {delta / 1e6:>15.0f} {d['traced'] / 1e6:>9.0f} "
                  f"{est / 1e6:>10.0f} {delta / est:>7.2f} {d['traced'] / est:>10.2f} {cap / 1e6:>10.0f} "
                  f"{delta / cap:>7.2f}", flush=True)
            out[label] = dict(rss=delta / est, traced=d["traced"] / est)
    print("(fresh process per row; 'peak RSS-RSS' = the kernel's peak resident set during the solve "
          "(VmHWM, reset before it) minus the resident set before it; 'traced' = tracemalloc's peak of "
          "Python/numpy allocations; the estimate counts lid panels, Capytaine's own counts hull panels "
          "only; with symmetry DESIGN.md expects about 2/3 of 3 N^2 16)")
    return out


BENCHMARKS = {"fidelity": bench_fidelity, "scaling": bench_scaling, "profile": bench_profile,
              "memory": bench_memory}


def main(argv: list[str] | None = None) -> None:
    args = sys.argv[1:] if argv is None else argv
    quick = "--quick" in args
    for fn in BENCHMARKS.values():
        fn(quick)


if __name__ == "__main__":
    main()
