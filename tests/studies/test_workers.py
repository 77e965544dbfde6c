"""The worker processes a run takes (offload.studies.workers)."""

from __future__ import annotations

from offload.studies.workers import run_workers

GIB = 2**30


def test_one_process_when_asked_for_or_when_there_is_nothing_to_share():
    assert run_workers(1, GIB, 46) is None  # --workers 1
    assert run_workers(None, 10**6 * GIB, 46) is None  # one frequency would not fit twice
    assert run_workers(4, GIB, 1) is None  # a single frequency


def test_a_pool_of_the_asked_size():
    pool = run_workers(3, GIB, 46)
    try:
        assert pool is not None and pool.count == 3
        assert pool.submit(sum, [1, 2]).result() == 3
    finally:
        pool.shutdown()
