"""A Dask cluster by address (offload.cluster) and the commands' `--scheduler` (run, rao, transfer).

Bad addresses, unreachable schedulers, schedulers without workers and workers of other versions
are refused with an InputError naming --scheduler, within seconds and before any computation. The
reference of a run on the cluster is the same run in one process (the session's ``small_run``):
equal bit for bit, the two sides having the same thread settings (``dask_scheduler`` fixture).
"""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

from offload.bem.sweep import solve_frequencies
from offload.cluster import check_address, cluster_executor, compare_workers, process_report, thread_counts
from offload.errors import InputError
from offload.netcdf import read_dataset

SMALL_CASE = Path(__file__).parent / "data" / "cases" / "small.toml"


@pytest.mark.parametrize("address", ["foo", "127.0.0.1:8786", "tcp://127.0.0.1", "tcp://:8786",
                                     "http://127.0.0.1:8786", "tcp://127.0.0.1:0", "tcp://127.0.0.1:99999",
                                     "tcp://127.0.0.1:87a6", "tcp://127.0.0.1:8786/path"])
def test_malformed_addresses_are_refused(address):
    with pytest.raises(InputError, match="--scheduler") as err:
        check_address(address)
    assert err.value.field == "--scheduler"


@pytest.mark.parametrize("address", ["tcp://127.0.0.1:8786", " tls://head-node.example:9000 ", "ws://[::1]:8786"])
def test_wellformed_addresses_pass(address):
    assert check_address(address) == address.strip()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_unreachable_scheduler_is_an_input_error_within_the_timeout():
    address = f"tcp://127.0.0.1:{_free_port()}"  # nothing listens there
    start = time.monotonic()
    with pytest.raises(InputError, match="no Dask scheduler answers") as err, cluster_executor(address, timeout=1.0):
        pass
    assert err.value.field == "--scheduler"
    assert time.monotonic() - start < 10.0  # 1 s timeout, plus Dask's connection retries


def test_scheduler_without_workers_is_an_input_error():
    from distributed import LocalCluster

    with LocalCluster(n_workers=0, processes=True, dashboard_address=":0", host="127.0.0.1") as cluster:
        with pytest.raises(InputError, match="no worker"), cluster_executor(cluster.scheduler_address, timeout=1.0):
            pass


def test_no_address_is_no_cluster():
    with cluster_executor(None) as ex:
        assert ex is None


def test_workers_of_another_version_are_refused_and_other_threads_warned():
    here = process_report()
    compare_workers(here, {"tcp://w1": dict(here), "tcp://w2": dict(here)})  # same: silent
    with pytest.raises(InputError, match="offload 9.9.9"):
        compare_workers({**here, "offload": "9.9.9"}, {"tcp://w1": here})
    with pytest.raises(InputError, match=r"capytaine .*tcp://w2"):
        compare_workers(here, {"tcp://w1": here, "tcp://w2": {**here, "capytaine": "2.0"}})
    with pytest.raises(InputError, match=r"offload .*scheduler"):  # it unpickles the tasks too
        compare_workers(here, {"tcp://w1": here}, scheduler={**here, "offload": "0.0.1"})
    with pytest.warns(UserWarning, match="not bit for bit"):
        compare_workers(here, {"tcp://w1": {**here, "threads": "OpenMP 7, BLAS 7"}})


def test_thread_counts_follow_the_variables_openmp_and_openblas_read(monkeypatch):
    for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS"):
        monkeypatch.delenv(name, raising=False)
    cores = len(os.sched_getaffinity(0))
    assert thread_counts() == f"OpenMP {cores}, BLAS {cores}"  # unset: every core
    monkeypatch.setenv("OMP_NUM_THREADS", "3")
    assert thread_counts() == "OpenMP 3, BLAS 3"  # OpenBLAS falls back to OMP_NUM_THREADS
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "1")
    assert thread_counts() == "OpenMP 3, BLAS 1"


def _process_id(_omega: float) -> int:
    return os.getpid()


@pytest.mark.slow
def test_tasks_run_in_the_worker_processes(dask_scheduler):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the fixture's workers run this process's thread settings
        with cluster_executor(dask_scheduler) as ex:
            pids = solve_frequencies(_process_id, [1.0, 2.0, 3.0, 4.0], executor=ex, progress=False)
    assert os.getpid() not in pids


# generous: a whole small-case run, which a loaded CI machine may take minutes for; a hang still fails
def _offload(*args: str, cache=None, timeout: float = 1200) -> subprocess.CompletedProcess:
    env = {**os.environ, **({"OFFLOAD_CACHE": str(cache)} if cache is not None else {})}
    return subprocess.run([sys.executable, "-m", "offload.cli.main", *args], capture_output=True, text=True,
                          timeout=timeout, env=env)


@pytest.mark.parametrize("command", [["run", str(SMALL_CASE), "--out", "OUT"],
                                     ["rao", str(SMALL_CASE), "--vessel", "terminal", "--condition", "operating",
                                      "--out", "OUT"],
                                     ["transfer", str(SMALL_CASE), "--study", "tandem", "--out-prefix", "OUT"]])
def test_a_bad_scheduler_stops_a_command_before_any_computation(command, tmp_path):
    out = tmp_path / "out"
    proc = _offload(*[str(out) if a == "OUT" else a for a in command], "--scheduler", "localhost:8786",
                    cache=tmp_path / "cache", timeout=120)
    assert proc.returncode == 2
    assert "--scheduler" in proc.stderr and "SCHEME://HOST:PORT" in proc.stderr
    assert not list(tmp_path.iterdir())  # no output, no cache: nothing was computed


@pytest.mark.slow
def test_rao_on_a_cluster_equals_the_local_rao(dask_scheduler, tmp_path):
    from offload.case import load_case
    from offload.studies.seakeeping import vessel_raos

    out = tmp_path / "rao.nc"
    proc = _offload("rao", str(SMALL_CASE), "--vessel", "terminal", "--condition", "operating", "--out", str(out),
                    "--scheduler", dask_scheduler, "--quiet", cache=tmp_path / "cache")
    assert proc.returncode == 0, proc.stderr
    n = load_case(SMALL_CASE).omega.size
    assert len(list((tmp_path / "cache").rglob("omega_*.nc"))) == n  # solved on the cluster, cached here
    local = vessel_raos(load_case(SMALL_CASE), "terminal", ["operating"], use_cache=False, progress=False)
    dask = read_dataset(out)
    for v in ("rao", "added_mass", "radiation_damping", "excitation_force"):
        np.testing.assert_array_equal(dask[v].values, local[v].values, err_msg=v)


@pytest.mark.slow
def test_run_on_a_cluster_equals_the_local_run(dask_scheduler, small_run, tmp_path):
    from offload.case import load_case

    out = tmp_path / "out"
    proc = _offload("run", str(SMALL_CASE), "--out", str(out), "--scheduler", dask_scheduler, "--quiet")
    assert proc.returncode == 0, proc.stderr
    assert "[cluster]" in proc.stdout
    bem = sorted(p.name for p in small_run.glob("*.nc") if p.name.startswith(("seakeeping_", "transfer_",
                                                                                 "relative_")))
    assert len(bem) == 4  # two vessels, one transfer study: motions and relative motions
    for name in bem:
        local, dask = read_dataset(small_run / name), read_dataset(out / name)
        assert sorted(dask.data_vars) == sorted(local.data_vars), name
        for v in local.data_vars:
            np.testing.assert_array_equal(dask[v].values, local[v].values, err_msg=f"{name}: {v}")
    # the mooring stage's drift database went to the cluster too (each frequency reduced there)
    a, b = read_dataset(small_run / "drift_terminal.nc"), read_dataset(out / "drift_terminal.nc")
    for v in a.data_vars:
        np.testing.assert_allclose(b[v].values, a[v].values, rtol=1e-10, atol=1e-10 * float(np.abs(a[v]).max()),
                                   err_msg=f"drift: {v}")
    cached = sorted((out / "cache" / "exterior").rglob("omega_*.nc"))
    n = load_case(SMALL_CASE).omega.size
    assert len(cached) == 4 * n  # the frequencies of both vessels, of the tandem pair and of the drift
