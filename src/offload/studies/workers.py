"""The local worker processes of a run (issue 24): how many, from the cores and one frequency's memory.

The pipeline's entry to :mod:`offload.bem.local_workers` (docs/cluster.md).
"""

from __future__ import annotations

from offload.bem.local_workers import LocalWorkers, worker_count


def run_workers(requested: int | None, peak_bytes: int, frequencies: int) -> LocalWorkers | None:
    """Return the worker processes for a run's BEM frequencies, or None to solve them in this process.

    Parameters
    ----------
    requested : int | None
        Workers asked for (``--workers``); None: one per core, within memory.
    peak_bytes : int
        Estimated peak memory of the run's largest BEM frequency [bytes]
        (:class:`offload.studies.validation.Validation`).
    frequencies : int
        The case's BEM frequencies (no more workers than them).

    Returns
    -------
    LocalWorkers | None
        The started pool (shut it down), or None when one process is all there is to use.
    """
    if requested == 1:
        return None
    count = min(worker_count(requested, peak_bytes), int(frequencies))
    return LocalWorkers(count) if count > 1 else None
