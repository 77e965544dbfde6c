"""The frequency sweep (offload.bem.sweep): serial or on an executor, in order, cached as it arrives.

The reference of a distributed sweep is the serial one: every frequency is an independent
problem, and Capytaine (with the Fortran Prony decomposition and the same thread settings on both
sides, which the ``dask_scheduler`` fixture gives) is deterministic, so the two must be equal bit
for bit (``assert_array_equal``, no tolerance). A local cluster of two worker processes stands in
for remote machines: the tasks are pickled, sent and solved in other processes.
"""

from __future__ import annotations

import pickle
from concurrent.futures import ThreadPoolExecutor
from contextlib import nullcontext

import capytaine as cpt
import numpy as np
import pytest
import xarray as xr

from offload.bem.bodies import BEMBody
from offload.bem.damping_lid import solve_exterior_with_damping_lid
from offload.bem.gap import gap_lid_mesh
from offload.bem.solve import ExteriorTask, solve_exterior
from offload.bem.sweep import solve_frequencies
from offload.cluster import cluster_executor
from offload.environment import Environment

ENV = Environment(depth=40.0, rho=1025.0, g=9.81)  # finite depth: the Prony decomposition is exercised
OMEGA = [1.1, 0.5, 0.8]  # deliberately unsorted: results come back sorted
HEADINGS = [np.pi / 2, np.pi]


def box(length=20.0, beam=8.0, draft=4.0, res=(6, 3, 2)):
    return cpt.mesh_parallelepiped(size=(length, beam, draft), center=(0, 0, -draft / 2), resolution=res,
                                   missing_sides={"top"}).immersed_part()


BODY = BEMBody("b", box(), lid=True)  # Capytaine's generated lid: built on each worker
POINTS = np.array([[0.0, 8.0], [5.0, 10.0]])


def assert_same(a: xr.Dataset, b: xr.Dataset) -> None:
    """Bit-identical variables and coordinates (attributes aside: they hold no numbers of the BEM)."""
    assert sorted(a.data_vars) == sorted(b.data_vars)
    for v in a.data_vars:
        np.testing.assert_array_equal(a[v].values, b[v].values, err_msg=v)
    for c in a.coords:
        np.testing.assert_array_equal(a[c].values, b[c].values, err_msg=c)


def _files(root):
    return {f: f.stat().st_mtime_ns for f in sorted((root / "exterior").rglob("omega_*.nc"))}


# ----------------------------------------------------------------------------- the sweep helper

def _square(omega: float, shift: float = 0.0) -> float:
    return omega ** 2 + shift


@pytest.mark.parametrize("threads", [0, 3])
def test_results_in_the_order_asked_and_each_handed_over(threads):
    arrived = {}
    w = [3.0, 1.0, 2.0]
    with ThreadPoolExecutor(threads) if threads else nullcontext() as ex:
        out = solve_frequencies(_square, w, [(0.5,), (0.0,), (1.0,)], executor=ex, progress=False,
                                on_result=arrived.__setitem__)
    assert out == [9.5, 1.0, 5.0]
    assert arrived == {3.0: 9.5, 1.0: 1.0, 2.0: 5.0}


def _fail_at_two(omega: float) -> float:
    if omega == 2.0:
        raise RuntimeError("solver failed at 2 rad/s")
    return omega


def test_a_failed_frequency_raises_and_keeps_what_was_done():
    arrived = {}
    with pytest.raises(RuntimeError, match="2 rad/s"):
        solve_frequencies(_fail_at_two, [1.0, 2.0, 3.0], progress=False, on_result=arrived.__setitem__)
    assert arrived == {1.0: 1.0}  # stored before the failure: a rerun resumes from there
    with ThreadPoolExecutor(1) as ex, pytest.raises(RuntimeError, match="2 rad/s"):
        solve_frequencies(_fail_at_two, [1.0, 2.0, 3.0], executor=ex, progress=False)


def test_a_task_pickles_without_its_capytaine_objects():
    task = ExteriorTask([BODY], ENV, np.asarray(HEADINGS), None, "indirect")
    first = task(0.8)  # builds the system and the solver
    assert "system" in vars(task) and "solver" in vars(task)
    copy = pickle.loads(pickle.dumps(task))
    assert "system" not in vars(copy) and "solver" not in vars(copy)  # rebuilt where it runs
    assert_same(copy(0.8), first)


# --------------------------------------------------------------------------------- on a cluster

@pytest.mark.slow
def test_dask_sweep_equals_serial_and_fills_the_cache(dask_scheduler, tmp_path):
    kw = dict(field_points=POINTS, progress=False)
    serial = solve_exterior([BODY], ENV, OMEGA, HEADINGS, use_cache=False, **kw)
    with cluster_executor(dask_scheduler) as ex:
        dask = solve_exterior([BODY], ENV, OMEGA, HEADINGS, cache_dir=tmp_path, executor=ex, **kw)
        assert_same(dask, serial)
        files = _files(tmp_path)
        assert len(files) == len(OMEGA)  # every frequency stored by the client as it arrived
        again = solve_exterior([BODY], ENV, OMEGA, HEADINGS, cache_dir=tmp_path, executor=ex, **kw)
        assert _files(tmp_path) == files  # read back, nothing recomputed or rewritten
        assert_same(again, serial)
        # an interrupted sweep: one frequency missing, only it is solved again
        lost = next(iter(files))
        lost.unlink()
        resumed = solve_exterior([BODY], ENV, OMEGA, HEADINGS, cache_dir=tmp_path, executor=ex, **kw)
    now = _files(tmp_path)
    assert set(now) == set(files)
    assert all(now[f] == files[f] for f in files if f != lost)
    assert_same(resumed, serial)


@pytest.mark.slow
def test_dask_damping_lid_sweep_equals_serial(dask_scheduler, tmp_path):
    m = box(20.0, 6.0, 3.0, (6, 2, 2))
    a, b = BEMBody("a", m, (0.0, -5.0, 0.0), lid=False), BEMBody("b", m, (0.0, 5.0, 0.0), lid=False)
    lid = gap_lid_mesh(a, b, n_across=2, panel_length=4.0)
    args = ([a, b], ENV, [0.9, 0.6], [np.pi / 2], lid, 0.05)
    kw = dict(relative=True, field_points=[[0.0, 0.0], [5.0, 0.0]], progress=False)
    serial = solve_exterior_with_damping_lid(*args, **kw)
    with cluster_executor(dask_scheduler) as ex:
        dask = solve_exterior_with_damping_lid(*args, cache_dir=tmp_path, use_cache=True, executor=ex, **kw)
    assert_same(dask, serial)
    assert len(_files(tmp_path)) == 2
    cached = solve_exterior_with_damping_lid(*args, cache_dir=tmp_path, use_cache=True, **kw)  # serial, from cache
    assert_same(cached, serial)


def test_fill_caches_by_frequency_solves_only_what_is_missing(tmp_path):
    """Frequency by frequency over two sweeps: each frequency missing from a sweep's cache is
    solved once, finished and stored; what a cache holds is not solved again (a resumed run)."""
    from offload.bem.cache import FrequencyCache
    from offload.bem.sweep import Sweep, fill_caches_by_frequency

    calls = []

    def task(name):
        def solve(omega, scale):
            calls.append((name, omega))
            return xr.Dataset({"x": ("omega", [scale * omega])}, coords={"omega": [omega]})
        return solve

    sweeps = [Sweep(task(n), FrequencyCache(tmp_path, n), extra=lambda om, s=s: (s,),
                    finish=lambda ds: ds.assign(y=2 * ds["x"])) for n, s in (("a", 1.0), ("b", 3.0))]
    sweeps[1].cache.store(0.8, xr.Dataset({"x": ("omega", [9.0])}, coords={"omega": [0.8]}))
    fill_caches_by_frequency(sweeps, [0.5, 0.8], progress=False)
    assert calls == [("a", 0.5), ("b", 0.5), ("a", 0.8)]  # by frequency, the cached one skipped
    assert float(sweeps[1].cache.load(0.5)["y"].item()) == 3.0
    assert float(sweeps[1].cache.load(0.8)["x"].item()) == 9.0  # untouched
    fill_caches_by_frequency(sweeps, [0.5, 0.8], progress=False)
    assert len(calls) == 3
