"""Worker processes on this machine as an executor for the BEM frequency sweeps and the run's other independent work (issue 24).

One process with two BLAS and OpenMP threads leaves much of the second core idle during a
frequency (the Python parts of the assembly, the single-threaded steps of the solves); two
single-threaded processes, each solving its own frequencies, keep both busy: the four standard
MPLS20 transfer arrangements at four frequencies took 132.5 s instead of 151.1 s on the idle machine,
113.6 s with the iterative solves the workers take (benchmarks/README.md, `workers`). The results are
the same to round-off (a different BLAS thread count rounds differently, 3e-15 of the coefficients
measured; docs/cluster.md).

A task (a :class:`~offload.bem.sweep.FrequencyTask`, or several sweeps' at one frequency) is
pickled once and kept by each worker the first time it runs there, so its heavy objects
(Capytaine systems, block stores) are built once per worker, not per frequency. The workers are
spawned, not forked (a fork would copy this process's OpenMP and BLAS thread pools), with one
thread each (:data:`WORKER_THREADS`, numba's set in the worker), and end when the process that
started them is gone; their number is bounded by the memory one frequency needs (:func:`worker_count`).
"""

from __future__ import annotations

import multiprocessing
import os
import pickle
import uuid
from concurrent.futures import Executor, Future, ProcessPoolExecutor

#: Thread counts of a worker: the workers share the cores, so each keeps one thread of BLAS/LAPACK
#: and of Capytaine's OpenMP kernels (read when a worker starts) and of numba's parallel loops (set
#: in the worker: numba refuses a changed NUMBA_NUM_THREADS in a process whose threads run, this one).
WORKER_THREADS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")

# in a worker: the tasks it was sent, by token (kept for the frequencies that follow)
_KEPT: dict = {}


#: Seconds between a worker's checks that the process that started it is still there.
PARENT_CHECK_SECONDS = 1.0


def _follow_parent(parent: int) -> None:
    """Start a thread that ends this worker when ``parent`` is gone (e.g. killed: SIGKILL).

    A killed parent does not close the workers' task queues, so they would wait for tasks forever
    with one frequency's memory each.
    """
    import threading
    import time

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(PARENT_CHECK_SECONDS)
        os._exit(1)

    threading.Thread(target=watch, name="follow-parent", daemon=True).start()


def _call(token: str, payload: bytes, *args):
    if token not in _KEPT:
        if not _KEPT:
            import numba

            numba.set_num_threads(1)
        _KEPT[token] = pickle.loads(payload)
    return _KEPT[token](*args)


class LocalWorkers(Executor):
    """``count`` worker processes on this machine, an executor whose workers keep the tasks they are sent.

    ``submit(task, *args)`` runs ``task(*args)`` in a worker; ``task`` is pickled once (per
    object) and sent with every call, and a worker that holds it already ignores the copy (the
    payload is the task's plain inputs, meshes and settings: 0.27 MB for the four standard MPLS20
    arrangements). Use as a context manager.

    Parameters
    ----------
    count : int
        Worker processes, >= 2 (one is this process: no executor).
    """

    keeps_tasks = True  # the stages may send whole batches (offload.pipeline)
    single_threaded = True  # the transfer arrangements take the iterative solves (docs/bem-levers.md (g))
    shares_files = True  # the workers read this machine's files: the run's cache (offload.pipeline)

    def __init__(self, count: int):
        if int(count) < 2:
            raise ValueError("LocalWorkers needs at least 2 workers")
        self.count = int(count)
        self._saved = {k: os.environ.get(k) for k in WORKER_THREADS}
        os.environ.update({k: "1" for k in WORKER_THREADS})  # inherited by the workers when spawned
        self._pool = ProcessPoolExecutor(self.count, mp_context=multiprocessing.get_context("spawn"),
                                         initializer=_follow_parent, initargs=(os.getpid(),))
        self._tokens: dict[int, tuple[str, bytes, object]] = {}

    def submit(self, fn, /, *args, **kwargs) -> Future:
        """Run ``fn(*args)`` in a worker (keyword arguments are not supported)."""
        if kwargs:
            raise TypeError("LocalWorkers.submit takes positional arguments only")
        key = id(fn)
        if key not in self._tokens:  # the object is kept too, so that its id is not reused
            self._tokens[key] = (uuid.uuid4().hex, pickle.dumps(fn), fn)
        token, payload, _ = self._tokens[key]
        return self._pool.submit(_call, token, payload, *args)

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        """Stop the workers and restore this process's thread variables."""
        self._pool.shutdown(wait=wait, cancel_futures=cancel_futures)
        for k, v in self._saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def worker_count(requested: int | None, peak_bytes: int, *, cores: int | None = None,
                 memory: int | None = None) -> int:
    """Return the number of worker processes for a run: ``requested``, else one per core, within memory.

    Parameters
    ----------
    requested : int | None
        Workers asked for (>= 1); None: one per core.
    peak_bytes : int
        Estimated peak memory of the largest BEM frequency (one worker's) [bytes]
        (:func:`offload.bem.solve.check_memory`).
    cores : int | None, optional
        Cores; default this machine's (``os.sched_getaffinity``).
    memory : int | None, optional
        Memory [bytes]; default this machine's physical memory.

    Returns
    -------
    int
        At least 1; at most ``requested`` (or the cores) and as many as ``MEMORY_SHARE`` of the
        memory holds one frequency each.
    """
    from offload.bem.solve import MEMORY_SHARE, physical_memory

    cores = len(os.sched_getaffinity(0)) if cores is None else int(cores)
    memory = physical_memory() if memory is None else int(memory)
    want = cores if requested is None else int(requested)
    fits = int(MEMORY_SHARE * memory // max(int(peak_bytes), 1))
    return max(1, min(want, fits))
