"""Transfer-phase study: our way against the naive per-filling way at equal accuracy (issue 10, benchmark 1).

Our way (:func:`offload.interaction.transfer_study`): ONE exterior solution of the FLNG + LNGC tandem
pair (324.62 m apart) serves every filling, and each filling's tanks come from one FE sloshing
solution (:func:`offload.sloshing.solve_tank`, frequency-independent, shared by identical tanks).

The naive way, as the thesis did with one WAMIT run per filling and as a Capytaine user would do
today: per filling, a complete multi-body exterior solve (same meshes, lids, symmetry, water depth
and Capytaine formulation as our study used, read from its result's attributes), plus a
per-frequency BEM solve of each tank (:mod:`offload.sloshing.bem_tank`: flipped normals, direct
method, the tank's own free surface; on the quarter mesh mirrored by Capytaine, as a careful user
would do for these doubly symmetric tanks -- the full mesh's cost is printed too), assembled here
into the same coupled equation of motion (:func:`offload.motions.multi_body.coupled_raos`) with the
BEM tank added mass and the mesh tank restoring.

Equal accuracy. The tank BEM converges slowly with its panel size h (observed orders 1-2: the
RAO difference to ours goes as h^1.2, benchmarks/README.md). ``TANK_PANEL`` is the coarsest size of the measured sequence at
which the naive relative-motion RAOs agree with ours within 1 % (the issue's metric, ``_rel_diff``);
the measurement and its numbers are in benchmarks/README.md, and this run prints the difference it
reaches. The benchmark also prints a short convergence sweep of one tank at two frequencies, with the
Richardson extrapolation of the BEM sequence: it lands on the FE tank, so the FE is the converged
answer both approaches tend to, and the remaining difference is the naive BEM's.

Reduced problem: coarse meshes, 3 fillings, 10 frequencies (4 with ``--quick``), 13 headings. Both
ways run in full in this process, one after the other. Printed:

- the settings our run used (its result attributes: formulation, depth, and any lever recorded);
- the tank convergence sweep and its Richardson extrapolation;
- measured ratio naive / ours on the reduced problem (CPU seconds, see :func:`cpu_timed`, and wall
  clock), where our time goes (the exterior BEM is our run minus the same run with its exterior read
  from the cache it wrote), and the reduced ratio's ceiling F (1 + n_t W tau / E) (naive: F exteriors
  and F n_t W tank solves; ours: at least one exterior E);
- the extrapolation to 19 fillings x 200 frequencies, from the measured unit costs (per-frequency
  exterior solve e, per-filling FE tank solve f, per-tank BEM body set-up o and per-tank
  per-frequency BEM tank solve tau): ours = 200 e + 19 f, naive = 19 (200 e + n_tanks (o + 200 tau)),
  with the quarter mesh and the full mesh;
- max relative difference of the relative-motion RAOs (per filling and dof: max |ours - naive|
  over headings and frequencies / max |naive|), naive against ours; and the same with the naive
  exterior but our FE tank terms, which isolates the tank model.

With ``--quick`` the identical tanks at one filling are BEM-solved once and that time is counted for
each of them (a per-tank BEM run solves every tank), as printed.
"""

from __future__ import annotations

import dataclasses
import sys
import tempfile
import time

import numpy as np
import xarray as xr
from scipy.optimize import brentq

try:
    from benchmarks import header, quiet_capytaine
except ImportError:  # run as a script: python benchmarks/bench_study.py
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[1]))
    from benchmarks import header, quiet_capytaine

from offload.bem.bodies import BEMBody
from offload.bem.solve import solve_exterior
from offload.case import load_case
from offload.interaction import transfer_study
from offload.motions.multi_body import coupled_raos
from offload.seakeeping import condition_matrices, loaded_condition, vessel_model
from offload.sloshing.bem_tank import bem_added_mass, mesh_restoring, wetted_tank_body
from offload.sloshing.hydrodynamics import _solve_cached, solve_tank
from offload.transfer.relative_motion import relative_motion

STUDY = "tandem"
FILLINGS = ["lng10", "lng50", "lng90"]
HEADINGS = np.radians(np.arange(0.0, 181.0, 15.0))  # 13
#: Issue 10's accuracy target: relative-motion RAOs of the naive way within 1 % of ours.
TARGET_DIFF = 0.01
#: Panel size [m] of the naive tank BEM: the coarsest of the measured sequence (3, 2, 1.5, 1.2, 1 m)
#: whose relative-motion RAOs are within TARGET_DIFF of ours (2026-12-18, benchmarks/README.md).
TANK_PANEL = 1.5
#: Convergence sweep: panel sizes [m], filling and frequencies [rad/s] (between the 50 % filling's
#: first (0.80-0.84 rad/s) and second (1.25-1.31 rad/s) sloshing frequencies, and below the first).
SWEEP_PANELS = (3.0, 2.0, 1.5, 1.2)
SWEEP_FILLING = "lng50"
SWEEP_OMEGA = np.array([0.5, 1.1])
#: Added-mass entries scored by the sweep (0-based dof indices: surge .. yaw).
SWEEP_ENTRIES = ((0, 0), (1, 1), (2, 2), (3, 3), (4, 4), (5, 5), (1, 3), (0, 4))
TARGET_FILLINGS, TARGET_FREQUENCIES = 19, 200
#: Result attributes that are bookkeeping, not settings of the run.
_NOT_SETTINGS = {"cache_key", "positions", "coupling_points", "bodies", "case", "study", "arrangement",
                 "capytaine_version", "rho", "g", "sweep_vessel"}


def cpu_timed(fn, *args, **kwargs) -> tuple[object, float]:
    """(fn(*args, **kwargs), CPU seconds of this process). The costs compared here are CPU time:
    with OMP_NUM_THREADS=1 a solve's CPU time barely depends on the other processes of a shared
    machine, its wall time does (by a factor 1-3 at a load of 5 on 2 cores); the wall-time ratio
    is printed too."""
    t0 = time.process_time()
    out = fn(*args, **kwargs)
    return out, time.process_time() - t0


def reduced_case(fillings: list[str]):
    """The bundled mpls20 case (coarse fidelity) with the tandem study cut to ``fillings``."""
    case = load_case("mpls20")
    st = case.transfer[STUDY]
    conds = dict(st.conditions, lngc=list(fillings))
    transfer = dict(case.transfer, **{STUDY: dataclasses.replace(st, conditions=conds)})
    return dataclasses.replace(case, transfer=transfer, fidelity="coarse")


def _moved(a: np.ndarray, p) -> np.ndarray:
    """Added mass (n, 6, 6) about a tank's local origin moved to the vessel origin, the tank origin
    being at p in the vessel axes: A' = T A T^T with T = [[I, 0], [skew(p), I]] (a force f at p
    adds the moment p x f; the same transformation as TankHydrodynamics.added_mass)."""
    x, y, z = np.asarray(p, float)
    t = np.eye(6)
    t[3:, :3] = [[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]]
    return np.einsum("ik,wkl,jl->wij", t, a, t)


def _rel_diff(a, b) -> tuple[float, dict]:
    """max over (filling, dof) of max|a - b| / max|b| over headings and frequencies; per dof."""
    a, b = xr.align(a, b, join="exact")  # same grids, or fail loudly (no silent inner join)
    d = np.abs(a - b).max(("wave_direction", "omega")) / np.abs(b).max(("wave_direction", "omega"))
    per_dof = {str(k): float(d.sel(dof=k).max()) for k in d["dof"].values}
    return float(d.max()), per_dof


def richardson(h, a) -> tuple[float, float]:
    """Richardson extrapolation of a(h) = a* + c h^q from three sizes h0 > h1 > h2 (any ratios):
    the observed order q solves (a0 - a1)/(a1 - a2) = (h0^q - h1^q)/(h1^q - h2^q), then
    a* = a2 - (a1 - a2) h2^q / (h1^q - h2^q) (Roache 1998, Verification and Validation in
    Computational Science and Engineering, ch. 5; Celik et al. 2008, J. Fluids Eng. 130, 078001).
    Returns (a*, q); (NaN, NaN) if the sequence is not monotone or q is outside (0.2, 6): not in
    the asymptotic range."""
    h0, h1, h2 = map(float, h)
    a0, a1, a2 = map(float, a)
    if a1 == a2 or (a0 - a1) / (a1 - a2) <= 0.0:
        return float("nan"), float("nan")
    r = (a0 - a1) / (a1 - a2)

    def mismatch(q):  # the ratio grows monotonically with q for h0 > h1 > h2
        return (h0**q - h1**q) / (h1**q - h2**q) - r

    if mismatch(0.2) * mismatch(6.0) > 0.0:
        return float("nan"), float("nan")
    q = brentq(mismatch, 0.2, 6.0, xtol=1e-10)
    return a2 - (a1 - a2) * h2**q / (h1**q - h2**q), q


def tank_convergence(case, cond: str, omega, panel_sizes) -> dict:
    """Naive tank BEM (quarter mesh) of one LNGC tank at filling ``cond`` for each panel size,
    scored against the FE tank: per size the panel count, the grid size h = sqrt(wetted area /
    panels), seconds per frequency and the max over SWEEP_ENTRIES and ``omega`` of
    |A_bem - A_fe| / scale, scale = max(|A_fe|, the frozen liquid's mass-matrix entry (its
    diagonal's geometric mean off the diagonal)); then the Richardson estimate of the three finest
    sizes scored the same way, with the (min, median, max) of its observed orders."""
    lq = loaded_condition(case, vessel_model(case, "lngc"), cond).liquids[0]
    hyd = solve_tank(lq.tank, lq.fill_height)
    fe = hyd.added_mass(omega, lq.density)
    rigid = np.abs(np.diag(hyd.liquid_mass_matrix(lq.density)))
    scale = np.maximum(np.abs(fe), np.sqrt(np.outer(rigid, rigid))[None])
    rows, seq = [], []
    for ps in panel_sizes:
        mesh = lq.tank.closed_mesh(ps)
        full = wetted_tank_body(mesh, lq.fill_height).mesh
        a, t = cpu_timed(bem_added_mass, mesh, lq.fill_height, omega, density=lq.density, g=case.environment.g,
                     symmetric=True)
        err = max(float(np.max(np.abs(a[:, i, j] - fe[:, i, j]) / scale[:, i, j])) for i, j in SWEEP_ENTRIES)
        h = float(np.sqrt(full.faces_areas.sum() / full.nb_faces))
        rows.append(dict(panel=ps, panels=full.nb_faces, h=h, seconds=t / len(omega), error=err))
        seq.append(a)
    hs = [r["h"] for r in rows[-3:]]
    est, orders = [], []
    for k in range(len(omega)):
        for i, j in SWEEP_ENTRIES:
            a_star, q = richardson(hs, [s[k, i, j] for s in seq[-3:]])
            est.append(abs(a_star - fe[k, i, j]) / scale[k, i, j])
            orders.append(q)
    return dict(rows=rows, fill_height=lq.fill_height, richardson_error=float(np.nanmax(est)),
                orders=tuple(float(x) for x in np.nanpercentile(orders, [0, 50, 100])),
                not_asymptotic=int(np.isnan(orders).sum()), n_scored=len(orders))


def naive_tank_terms(case, lc, omega, panel: float, share_identical_tanks: bool, symmetric: bool = True):
    """Per-frequency BEM added mass (n_omega, 6, 6) and mesh restoring (6, 6) of every tank of the
    loaded condition ``lc``, about the vessel origin; the BEM seconds spent (every tank counted,
    shared or not: a per-tank BEM run solves each); the seconds of one call's frequency-independent
    part (building the wetted, quarter-mirrored body: clipping the mesh, several seconds at 1.5 m);
    and the first tank's wetted panel count."""
    a_tank, c_tank, memo, spent = np.zeros((len(omega), 6, 6)), np.zeros((6, 6)), {}, 0.0
    for lq in lc.liquids:
        mesh = lq.tank.closed_mesh(panel)
        key = (lq.tank, lq.fill_height)
        if not (share_identical_tanks and key in memo):
            memo[key] = cpu_timed(bem_added_mass, mesh, lq.fill_height, omega, density=lq.density,
                              g=case.environment.g, symmetric=symmetric)
        a_local, dt = memo[key]
        spent += dt
        a_tank += _moved(a_local, lq.position)
        c_tank += mesh_restoring(mesh, lq.fill_height, lq.density, lq.position, g=case.environment.g)
    first = lc.liquids[0]
    body, one_off = cpu_timed(wetted_tank_body, first.tank.closed_mesh(panel), first.fill_height, symmetric)
    return a_tank, c_tank, spent, one_off, body.mesh.nb_faces


def naive_study(case, env, omega, headings, share_identical_tanks: bool, method: str, panel: float):
    """Per filling: a complete exterior solve (environment ``env`` and Capytaine formulation
    ``method``, those our study used) and per-frequency BEM tanks at ``panel`` m. Returns the
    relative motions (naive tanks; FE tanks on the same exteriors) and the measured unit times."""
    study = case.transfer[STUDY]
    arr = case.arrangements[study.arrangement]
    vessels = list(arr.positions)
    models = {v: vessel_model(case, v) for v in vessels}
    bodies = [BEMBody(v, models[v].hull.wetted, arr.positions[v], lid_mesh=models[v].hull.lid) for v in vessels]
    lc_flng = loaded_condition(case, models["flng"], study.conditions["flng"][0])
    (va, pa), (vb, pb) = study.coupling_points.items()
    rel_bem, rel_fe, t_ext, t_tank, t_once, panels = [], [], [], [], [], []
    for cond in study.conditions["lngc"]:
        ext, t = cpu_timed(solve_exterior, bodies, env, omega, headings, use_cache=False, progress=False,
                       method=method)
        t_ext.append(t)
        lc = loaded_condition(case, models["lngc"], cond)
        w = ext["omega"].values
        a_tank, c_tank, spent, once, n = naive_tank_terms(case, lc, w, panel, share_identical_tanks)
        t_tank.append(spent)
        t_once.append(once)
        panels.append(n)
        flng = condition_matrices(lc_flng, w, ext, body="flng")
        ours_m = condition_matrices(lc, w, ext, body="lngc")  # mass and damping as in our study
        m = dataclasses.replace(ours_m, restoring=lc.hull_restoring() + c_tank, tank_added_mass=a_tank)
        for mats, out in ((m, rel_bem), (ours_m, rel_fe)):
            rao = coupled_raos(ext, vessels, {"flng": flng, "lngc": [mats]}, [cond])
            out.append(relative_motion(rao, pa, rao, pb, body_a=va, body_b=vb))
    n_tanks = len(lc.liquids)
    return (xr.concat(rel_bem, "condition"), xr.concat(rel_fe, "condition"),
            dict(ext=t_ext, tank=t_tank, tank_once=t_once, n_tanks=n_tanks, tank_panels=panels))


def _settings(attrs: dict) -> str:
    """The run-defining attributes of a result (formulation, depth, panels, levers), one line."""
    return "; ".join(f"{k}={v}" for k, v in attrs.items() if k not in _NOT_SETTINGS)


def _print_convergence(conv: dict) -> None:
    print(f"naive tank BEM convergence, one tank at {SWEEP_FILLING} (h = {conv['fill_height']:.2f} m), "
          f"omega {', '.join(f'{x:g}' for x in SWEEP_OMEGA)} rad/s, quarter mesh; error = max over "
          f"A11..A66, A24, A15 of |A_bem - A_fe| / max(|A_fe|, frozen-liquid entry):")
    for r in conv["rows"]:
        print(f"   {r['panel']:.1f} m: {r['panels']} panels (h = {r['h']:.2f} m), {r['seconds']:.2f} s/frequency, "
              f"error {r['error']:.1e}")
    lo, mid, hi = conv["orders"]
    print(f"   Richardson extrapolation of the three finest (observed order {mid:.2f}, {lo:.2f}..{hi:.2f}; "
          f"{conv['not_asymptotic']} of {conv['n_scored']} entries not monotone): {conv['richardson_error']:.1e} "
          f"from the FE, against {conv['rows'][-1]['error']:.1e} for the finest BEM -> the BEM converges "
          f"to the FE tank")


def bench_study(quick: bool = False) -> dict:
    """Issue 10.1: reduced transfer-phase study at equal accuracy, ours vs naive; ratio,
    extrapolation, where our time goes, differences."""
    from benchmarks.bench_bem import warm_up

    n_freq = 4 if quick else 10
    omega = np.linspace(0.25, 1.3, n_freq)
    header(f"B. transfer-phase study at equal accuracy, our way vs the naive per-filling way (issue 10.1): "
           f"coarse meshes, {len(FILLINGS)} fillings, {n_freq} frequencies, {HEADINGS.size} headings")
    quiet_capytaine()
    warm_up()
    case = reduced_case(FILLINGS)

    # ours, from scratch: empty exterior cache, empty FE tank cache (solve_tank's lru_cache, cleared
    # through its private handle, the only way to make the FE cost count again in one process)
    _solve_cached.cache_clear()
    wall = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        (motions, relative), t_ours = cpu_timed(transfer_study, case, STUDY, omega=omega, headings=HEADINGS,
                                                cache_dir=tmp, progress=False)
        wall_ours = time.perf_counter() - wall
        # where our time goes: the same study again with its exterior read from the cache just
        # written (FE tanks solved again), so the cold run minus this one is the exterior BEM solve
        _solve_cached.cache_clear()
        t_warm = cpu_timed(transfer_study, case, STUDY, omega=omega, headings=HEADINGS, cache_dir=tmp,
                           progress=False)[1]
    ours = relative["relative_motion"]
    print(f"our run's settings (result attributes): {_settings(motions.attrs)}")
    print("seconds below are CPU seconds of this process (cpu_timed), unless said wall clock")
    # its frequency-independent part, re-measured alone: one FE tank solution per filling
    lngc = vessel_model(case, "lngc")
    _solve_cached.cache_clear()
    t_fe = []
    for cond in FILLINGS:
        lq = loaded_condition(case, lngc, cond).liquids[0]
        t_fe.append(cpu_timed(solve_tank, lq.tank, lq.fill_height)[1])

    conv = tank_convergence(case, SWEEP_FILLING, SWEEP_OMEGA, SWEEP_PANELS)
    _print_convergence(conv)

    method = motions.attrs.get("bem_method", "indirect")
    env = dataclasses.replace(case.environment, depth=float(motions.attrs.get("water_depth", case.environment.depth)))
    wall = time.perf_counter()
    naive_bem, naive_fe, t = naive_study(case, env, omega, HEADINGS, share_identical_tanks=quick, method=method,
                                         panel=TANK_PANEL)
    wall_naive = time.perf_counter() - wall
    t_naive = sum(t["ext"]) + sum(t["tank"])
    n_t = t["n_tanks"]
    d_bem, per_bem = _rel_diff(ours, naive_bem)
    d_fe, _ = _rel_diff(ours, naive_fe)

    print(f"naive tank BEM at {TANK_PANEL} m: max relative difference of the relative-motion RAOs, ours vs "
          f"naive: {100 * d_bem:.2f} % ({'within' if d_bem <= TARGET_DIFF else 'NOT within'} the "
          f"{100 * TARGET_DIFF:.0f} % target) [per dof: {', '.join(f'{k} {100 * v:.2f} %' for k, v in per_bem.items())}]")
    print(f"   ours vs naive exterior with our FE tanks (isolates the tank model): {d_fe:.1e} (the "
          f"reorganisation itself; Capytaine 3.0.0's finite-depth coefficients may differ run to run, up "
          f"to 2.5e-4 here, benchmarks/README.md)")
    print("   (difference per filling and dof: max over headings and frequencies of |ours - naive| / "
          "max |naive|)")
    print(f"Capytaine formulation of both: {method}, water depth {env.depth} m")
    print(f"ours : {t_ours:.1f} s  (one exterior solve of {n_freq} frequencies + FE tanks "
          f"{', '.join(f'{x:.2f}' for x in t_fe)} s per filling, identical tanks shared)")
    print(f"naive: {t_naive:.1f} s  (per filling: exterior {', '.join(f'{x:.1f}' for x in t['ext'])} s; "
          f"BEM tanks {', '.join(f'{x:.1f}' for x in t['tank'])} s = {n_t} tanks x {n_freq} frequencies, "
          f"{', '.join(map(str, t['tank_panels']))} panels per tank at {TANK_PANEL} m, quarter mesh"
          f"{'; --quick: one BEM per filling, counted for each of the identical tanks' if quick else ''})")
    print(f"RATIO naive / ours, measured on the reduced problem at equal accuracy: {t_naive / t_ours:.1f} "
          f"(CPU seconds; wall clock {wall_naive:.0f} s / {wall_ours:.0f} s = {wall_naive / wall_ours:.1f})")

    ext_mean = float(np.mean(t["ext"]))
    t_ext_ours = t_ours - t_warm
    rest = t_warm - sum(t_fe)
    print(f"where our time goes: exterior BEM {t_ext_ours:.1f} s ({100 * t_ext_ours / t_ours:.0f} %; our run "
          f"minus the same run with the exterior read from its cache, {t_warm:.1f} s; the naive per-filling "
          f"exterior: {ext_mean:.1f} s), FE tanks {sum(t_fe):.1f} s ({100 * sum(t_fe) / t_ours:.0f} %), the rest "
          f"(meshes, balance checks, cache reading, assembly, RAOs) {rest:.1f} s ({100 * rest / t_ours:.0f} %)")
    F0 = len(FILLINGS)
    print(f"   ceiling of the reduced ratio: naive = {F0} exteriors + {F0} x {n_t} x {n_freq} tank solves, ours "
          f">= 1 exterior -> at most {F0} x (1 + tank BEM / exterior) = "
          f"{F0 * (1 + float(np.mean(t['tank'])) / ext_mean):.1f} (with the naive exterior's mean; ours and "
          f"the naive exteriors are one solve, their measured times scatter by ~10-20 %)")

    e_ours = (t_ours - sum(t_fe)) / n_freq  # per-frequency cost of ours (exterior + assembly)
    f = float(np.mean(t_fe))
    e_naive = ext_mean / n_freq
    # a tank BEM call = a one-off body set-up o + tau per frequency; with --quick one call per filling
    # serves its identical tanks but is counted for each, so the set-up is counted n_t times either way
    o = float(np.mean(t["tank_once"]))
    tau = (float(np.mean(t["tank"])) - n_t * o) / (n_t * n_freq)
    F, W = TARGET_FILLINGS, TARGET_FREQUENCIES

    def naive_total(tanks: int, o_k: float, tau_k: float) -> float:
        return F * (W * e_naive + tanks * (o_k + W * tau_k))

    ours_x = W * e_ours + F * f
    naive_x = naive_total(n_t, o, tau)
    print(f"unit costs: ours {e_ours:.2f} s/frequency (exterior + assembly, and its one-off meshing, checks "
          f"and cache writes spread over the frequencies: conservative), FE tank {f:.2f} s/filling; "
          f"naive exterior {e_naive:.2f} s/frequency/filling (its one-off set-up spread likewise), BEM tank "
          f"{o:.2f} s/tank/filling (body set-up, measured alone) + {tau:.2f} s/tank/frequency")
    print(f"extrapolated to {F} fillings x {W} frequencies: ours = {W} x {e_ours:.2f} + {F} x {f:.2f} = "
          f"{ours_x:.0f} s; naive = {F} x ({W} x {e_naive:.2f} + {n_t} x ({o:.2f} + {W} x {tau:.2f})) = "
          f"{naive_x:.0f} s; RATIO {naive_x / ours_x:.0f}")
    print(f"   (same extrapolation with identical tanks shared by the naive user: "
          f"{naive_total(1, o, tau) / ours_x:.0f})")

    # the same naive tank BEM without the symmetry (a user who meshes the whole tank): its cost per
    # frequency (a call minus its body set-up) measured on one tank at the sweep's filling and the
    # reduced frequencies, against the quarter's; the naive totals modelled with that factor
    lq = loaded_condition(case, lngc, SWEEP_FILLING).liquids[0]
    mesh = lq.tank.closed_mesh(TANK_PANEL)
    per_frequency, set_up = [], []
    for sym in (True, False):
        call = cpu_timed(bem_added_mass, mesh, lq.fill_height, omega, density=lq.density, symmetric=sym)[1]
        set_up.append(cpu_timed(wetted_tank_body, mesh, lq.fill_height, sym)[1])
        per_frequency.append(call - set_up[-1])
    k = per_frequency[1] / per_frequency[0]
    o_full = o * set_up[1] / set_up[0]
    tank_frequencies = sum(t["tank"]) - n_t * sum(t["tank_once"])  # the quarter's per-frequency part
    red = sum(t["ext"]) + len(t["ext"]) * n_t * o_full + k * tank_frequencies
    print(f"full tank mesh instead of the quarter: {k:.2f} x the tank BEM time per frequency, body set-up "
          f"{set_up[1]:.2f} s instead of {set_up[0]:.2f} s (one tank, {SWEEP_FILLING}, {n_freq} frequencies, "
          f"measured one after the other): modelled reduced ratio {red / t_ours:.1f}, extrapolated "
          f"{naive_total(n_t, o_full, k * tau) / ours_x:.0f} (tanks shared: "
          f"{naive_total(1, o_full, k * tau) / ours_x:.0f})")
    return dict(ratio=t_naive / t_ours, ratio_extrapolated=naive_x / ours_x, diff=d_bem, diff_fe=d_fe,
                convergence=conv)


def main(argv: list[str] | None = None) -> None:
    args = sys.argv[1:] if argv is None else argv
    bench_study("--quick" in args)


if __name__ == "__main__":
    main()
