"""Local worker processes for the frequency sweeps (offload.bem.local_workers) against this process."""

from __future__ import annotations

import os

import numpy as np
import pytest

from offload.bem.bodies import BEMBody
from offload.bem.hull_blocks import HullBlocks
from offload.bem.local_workers import WORKER_THREADS, LocalWorkers, worker_count
from offload.bem.solve import exterior_sweep, solve_exterior
from offload.bem.sweep import fill_caches_by_frequency
from offload.environment import Environment
from offload.geometry.hulls import BoxHullParameters, build_hull

ENV = Environment(depth=60.0)
HEADINGS = np.radians([0.0, 90.0, 150.0])
OMEGAS = (0.4, 0.7, 1.0)
VARIABLES = ("added_mass", "radiation_damping", "diffraction_force", "Froude_Krylov_force")


@pytest.fixture(scope="module")
def bodies():
    """Two boxes with lids, in tandem and side by side (the side by side without symmetry)."""
    a = build_hull(BoxHullParameters(length=100.0, breadth=24.0, draft=7.0, depth=14.0), 16.0)
    b = build_hull(BoxHullParameters(length=80.0, breadth=20.0, draft=6.0, depth=12.0), 14.0)
    first = BEMBody("a", a.wetted, (0.0, 0.0, 0.0), lid_mesh=a.lid)
    return {"tandem": [first, BEMBody("b", b.wetted, (-100.0, 0.0, 0.0), lid_mesh=b.lid)],
            "side": [first, BEMBody("b", b.wetted, (0.0, -26.0, 0.0), lid_mesh=b.lid)]}


def _sweeps(bodies, cache):
    store = HullBlocks()  # shared by the arrangements of a frequency, here and in each worker
    return [exterior_sweep(b, ENV, HEADINGS, method="direct", cache_dir=cache, blocks=store) for b in bodies.values()]


def _close(a, b):
    # another BLAS thread count rounds differently: round-off (measured 1e-15 on MPLS20), 1e-10 asserted
    for v in VARIABLES:
        assert np.abs(a[v].values - b[v].values).max() <= 1e-10 * np.abs(a[v].values).max(), v


def test_arrangements_by_frequency_on_workers_equal_this_process(bodies, tmp_path):
    here, there = _sweeps(bodies, tmp_path / "here"), _sweeps(bodies, tmp_path / "workers")
    fill_caches_by_frequency(here, OMEGAS, progress=False)
    with LocalWorkers(2) as pool:
        fill_caches_by_frequency(there, OMEGAS, progress=False, executor=pool)
    for a, b in zip(here, there):
        for om in OMEGAS:
            assert b.cache.load(om) is not None  # cached by this process as the results came
            _close(a.cache.load(om), b.cache.load(om))


def test_a_single_sweep_on_workers_and_the_thread_variables_restored(bodies):
    before = {k: os.environ.get(k) for k in WORKER_THREADS}
    serial = solve_exterior(bodies["tandem"], ENV, OMEGAS, HEADINGS, method="direct", use_cache=False, progress=False)
    with LocalWorkers(2) as pool:
        assert all(os.environ[k] == "1" for k in WORKER_THREADS)  # what the workers start with
        pooled = solve_exterior(bodies["tandem"], ENV, OMEGAS, HEADINGS, method="direct", use_cache=False,
                                progress=False, executor=pool)
    assert {k: os.environ.get(k) for k in WORKER_THREADS} == before
    _close(serial, pooled)


def _fails(omega):
    raise ValueError(f"no solution at {omega}")


def test_an_error_in_a_worker_reaches_the_caller():
    with LocalWorkers(2) as pool, pytest.raises(ValueError, match="no solution at 0.5"):
        pool.submit(_fails, 0.5).result()
    with pytest.raises(ValueError):
        LocalWorkers(1)


def test_worker_count_is_bounded_by_cores_and_memory():
    gib = 2**30
    assert worker_count(None, 1 * gib, cores=2, memory=24 * gib) == 2
    assert worker_count(None, 12 * gib, cores=2, memory=24 * gib) == 1  # 0.8 x 24 GiB holds one
    assert worker_count(4, 1 * gib, cores=2, memory=24 * gib) == 4  # asked for
    assert worker_count(4, 7 * gib, cores=2, memory=24 * gib) == 2  # 19.2 GiB hold two
    assert worker_count(None, 100 * gib, cores=8, memory=24 * gib) == 1  # never below one


_PARENT = """
import os, sys, time
from offload.bem.local_workers import LocalWorkers
pool = LocalWorkers(2)
pids = [pool.submit(os.getpid).result() for _ in range(4)]
print(" ".join(map(str, sorted(set(pids)))), flush=True)
time.sleep(60)
"""


def test_workers_end_when_their_parent_is_killed():
    # a parent killed by SIGKILL does not close the task queues: each worker watches it and ends
    import signal
    import subprocess
    import sys
    import time

    proc = subprocess.Popen([sys.executable, "-c", _PARENT], stdout=subprocess.PIPE, text=True)
    try:
        pids = [int(p) for p in proc.stdout.readline().split()]
        assert pids
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        deadline = time.time() + 20
        alive = pids
        while alive and time.time() < deadline:
            time.sleep(0.2)
            alive = [p for p in pids if _running(p)]
        assert not alive, f"workers {alive} outlived their parent"
    finally:
        proc.kill()


def _running(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    with open(f"/proc/{pid}/stat") as f:  # a zombie has ended
        return f.read().split(")")[-1].split()[0] != "Z"
