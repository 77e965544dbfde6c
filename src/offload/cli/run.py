"""``offload run``: the main job on a case."""

from __future__ import annotations

import click

from offload.cli.common import load_checked_case, scheduler_option


@click.command()
@click.argument("case", metavar="CASE")
@click.option("--out", "out", required=True, type=click.Path(file_okay=False), help="Output folder.")
@click.option("--fidelity", default=None, help="Override the case's mesh fidelity: coarse | standard | thesis.")
@click.option("--quiet", is_flag=True, help="No progress bars.")
@click.option("--overwrite", is_flag=True,
              help="OUT holds another case's results: remove them (the BEM cache stays) instead of refusing.")
@click.option("--workers", type=click.IntRange(min=1), default=None,
              help="Processes on this machine sharing the BEM frequencies (seakeeping, transfer, drift) and the "
                   "operability's worst cases (same results to round-off). "
                   "Default: one per core, as many as the memory holds one frequency each; 1: this process "
                   "alone. Ignored with --scheduler.")
@scheduler_option
def run(case: str, out: str, fidelity: str | None, quiet: bool, overwrite: bool, workers: int | None,
        scheduler: str | None) -> None:
    """Run the whole study of CASE (a bundled name such as mpls20, or a case file) into OUT.

    It writes netCDF results per stage, summary.json and report/index.html. Interrupted runs resume; a second
    run into the same OUT while one is running is refused.
    """
    from offload.cluster import check_address, cluster_executor
    from offload.out_folder import check_writable_folder, claim_folder, locked_folder
    from offload.pipeline import run_case
    from offload.run_files import check_inside, run_file_stems

    c = load_checked_case(case, run=True, fidelity=fidelity)
    check_inside(out, run_file_stems(c))
    if scheduler is not None:
        check_address(scheduler)  # before the folder is created
    with locked_folder(out) as folder:
        claim_folder(folder, c.name, overwrite=overwrite)
        check_writable_folder(folder / "cache", "--out")
        with cluster_executor(scheduler) as executor:
            if executor is not None:
                click.echo(f"[cluster] BEM frequencies on the workers of {scheduler}")
            run_case(c, out, progress=not quiet, executor=executor, workers=workers)
    click.echo(f"done: {out}/summary.json, {out}/report/index.html")
