"""The frequency sweep of a BEM computation.

One independent task per frequency, run one after another here or on an executor (e.g. a Dask
cluster, :mod:`offload.cluster`).

Each frequency's problems (6N radiation, all diffractions) are independent of every other
frequency's, so a sweep distributes without changing any result: a task carries its plain inputs
(meshes, environment, headings) and builds its Capytaine objects where it runs. The caller receives
every result as it arrives (to store it in the cache at once, so that a killed run resumes at the
missing frequencies and a remote worker needs no shared disk) and the list in the order asked.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from concurrent.futures import Executor, as_completed
from dataclasses import dataclass
from functools import cached_property

from tqdm.auto import tqdm

from offload.bem.bodies import capytaine_system


class FrequencyTask:
    """Base of a per-frequency solve whose heavy objects are built on first use where the task runs.

    The solve is over ``self.bodies`` (:class:`~offload.bem.bodies.BEMBody`); its heavy objects
    (Capytaine system, solver, Green function) are ``functools.cached_property`` attributes: built
    on first use where the task runs, reused by the next frequency in the same process, and left out
    when the task is pickled for a worker.
    """

    @cached_property
    def system(self):
        """The bodies as one Capytaine body (:func:`offload.bem.bodies.capytaine_system`)."""
        return capytaine_system(self.bodies)

    def __getstate__(self) -> dict:
        """Return the task's state for pickling, without its built (cached-property) objects."""
        built = {name for cls in type(self).__mro__ for name, attr in vars(cls).items()
                 if isinstance(attr, cached_property)}
        return {k: v for k, v in self.__dict__.items() if k not in built}


def solve_frequencies(
    task: Callable[..., object],
    omega: Sequence[float],
    extra: Sequence[tuple] | None = None,
    *,
    executor: Executor | None = None,
    on_result: Callable[[float, object], None] | None = None,
    progress: bool = True,
    description: str = "BEM",
    total: int | None = None,
) -> list:
    """Return ``[task(omega[i], *extra[i]) for i]``, serially or on ``executor``, in the order of ``omega``.

    Parameters
    ----------
    task : Callable[..., object]
        A picklable callable (a :class:`FrequencyTask`) of one frequency [rad/s] and its extra
        arguments, returning that frequency's result.
    omega : Sequence[float]
        The frequencies to solve [rad/s].
    extra : Sequence[tuple] | None, optional
        Optional per-frequency extra arguments (e.g. the damping lid's coefficient).
    executor : Executor | None, optional
        None: solve here one after another (the default: no cluster). Otherwise a
        ``concurrent.futures.Executor`` (``distributed.Client.get_executor()``): one task per
        frequency, submitted at once.
    on_result : Callable[[float, object], None] | None, optional
        Called as ``on_result(omega, result)`` in this process as each result arrives (completion
        order with an executor); the cache's ``store``.
    progress : bool, optional
        Show a progress bar of completed frequencies.
    description : str, optional
        The bar's label.
    total : int | None, optional
        The bar's total when some frequencies were done before (e.g. cached): it starts at ``total -
        len(omega)``.

    Returns
    -------
    list
        The results in the order of ``omega``. If a task fails, the others still pending are
        cancelled and the error is raised; results already handed to ``on_result`` stay there.
    """
    w = [float(x) for x in omega]
    args = [(om, *(extra[i] if extra is not None else ())) for i, om in enumerate(w)]
    total = len(w) if total is None else total
    results: list = [None] * len(w)
    with tqdm(total=total, initial=total - len(w), desc=description, unit="freq", disable=not progress,
              leave=False) as bar:

        def done(i: int, result) -> None:
            results[i] = result
            if on_result is not None:
                on_result(w[i], result)
            bar.update()

        if executor is None:
            for i, a in enumerate(args):
                done(i, task(*a))
            return results
        futures = {executor.submit(task, *a): i for i, a in enumerate(args)}
        try:
            for future in as_completed(futures):
                done(futures[future], future.result())
        finally:  # after a failure (or Ctrl-C) nothing keeps computing on the cluster
            for future in futures:
                future.cancel()
    return results


def _no_extra(omega: float) -> tuple:
    return ()


def _unchanged(ds):
    return ds


@dataclass
class Sweep:
    """A frequency sweep ready to run.

    Its ``task`` (a :class:`FrequencyTask`), the extra arguments of each frequency ``extra(omega)``,
    the step ``finish(result)`` applied before a result is cached, and its per-frequency ``cache``
    (:class:`offload.bem.cache.FrequencyCache`).
    """

    task: Callable
    cache: object
    extra: Callable[[float], tuple] = _no_extra
    finish: Callable = _unchanged


@dataclass
class SweepsAtFrequency:
    """Several sweeps' tasks solved at one frequency in one call (a picklable task for an executor).

    ``batch(omega, calls)`` with ``calls`` [(index, extra), ...] returns [(index, result), ...]:
    the tasks share what they hold in common (e.g. one :class:`~offload.bem.hull_blocks.HullBlocks`
    store) where the call runs.
    """

    tasks: list

    def __call__(self, omega: float, calls: list[tuple[int, tuple]]) -> list[tuple[int, object]]:
        """Solve ``self.tasks[index](omega, *extra)`` for each call; return [(index, result), ...]."""
        return [(i, self.tasks[i](omega, *extra)) for i, extra in calls]


def fill_caches_by_frequency(sweeps: Sequence[Sweep], omega: Sequence[float], *, progress: bool = True,
                             description: str = "BEM", executor: Executor | None = None) -> None:
    """Solve every frequency of ``omega`` missing from each sweep's cache, frequency by frequency.

    All sweeps at one frequency, then the next: solves that share work at one frequency (hull
    blocks, :mod:`offload.bem.hull_blocks`) find it done. Each result is cached as it is solved
    (in this process), so an interrupted run resumes. With an ``executor`` each frequency of all
    sweeps is one task (:class:`SweepsAtFrequency`), e.g. on local worker processes
    (:class:`offload.bem.local_workers.LocalWorkers`), each sharing the blocks of its frequency:
    the same results to round-off.

    Parameters
    ----------
    sweeps : Sequence[Sweep]
        The sweeps (:func:`offload.bem.solve.exterior_sweep`).
    omega : Sequence[float]
        Frequencies [rad/s].
    progress : bool, optional
        Show a progress bar.
    description : str, optional
        The progress bar's label.
    executor : Executor | None, optional
        Where the frequencies are solved; None: here, one after another.
    """
    pending = [(om, [i for i, sw in enumerate(sweeps) if sw.cache.load(om) is None]) for om in map(float, omega)]
    pending = [(om, missing) for om, missing in pending if missing]
    with tqdm(total=len(pending), desc=description, unit="freq", disable=not progress, leave=False) as bar:
        if executor is None:
            for om, missing in pending:
                for i in missing:
                    sweeps[i].cache.store(om, sweeps[i].finish(sweeps[i].task(om, *sweeps[i].extra(om))))
                bar.update()
            return
        batch = SweepsAtFrequency([sw.task for sw in sweeps])
        futures = {executor.submit(batch, om, [(i, sweeps[i].extra(om)) for i in missing]): om for om, missing in pending}
        try:
            for future in as_completed(futures):
                for i, result in future.result():
                    sweeps[i].cache.store(futures[future], sweeps[i].finish(result))
                bar.update()
        finally:  # after a failure (or Ctrl-C) nothing keeps computing
            for future in futures:
                future.cancel()
