"""Monte Carlo on a cluster: the run indices split into chunks, each chunk a task, the
results merged in index order, so the summary is bit for bit the local batch's whatever the
chunking and the number of workers.

Ray is optional (``pip install skyward[ray]``). The chunk functions are engine-neutral: with
Dask, ``client.gather([client.submit(skyward.nav.batch_chunk, path, a, b, seed) for a, b in
skyward.distributed.chunks(runs, 100)])`` and :func:`skyward.nav.batch_merge` do the same
(``skyward.combat.batch_chunk``/``batch_merge`` for engagements).
"""

import os
import pathlib

from . import combat, nav

__all__ = ["chunks", "combat_batch", "nav_batch"]


def chunks(runs, chunk):
    """The index ranges ``[(0, chunk), (chunk, 2·chunk), …]`` covering ``0..runs``."""
    if chunk < 1:
        raise ValueError(f"chunk: expected at least 1 run per chunk, got {chunk}")
    return [(a, min(a + chunk, runs)) for a in range(0, runs, chunk)]


def nav_batch(scenario, runs=None, seed=None, address=None, chunk=None, base_dir=None,
              num_cpus=None):
    """``skyward nav batch`` on Ray: the summary dict, equal to :func:`skyward.nav.batch`
    (and to ``skyward nav batch … --json``) for the same scenario, runs and seed.

    ``address=None`` starts a local Ray with the machine's cores (``num_cpus`` to limit it);
    an address (``"auto"``, ``"ray://host:10001"``) joins an existing cluster. ``chunk`` runs
    per task (default: about four tasks per CPU). Each task runs its chunk on one core.
    """
    return _on_ray(nav, scenario, runs, seed, address, chunk, base_dir, num_cpus)


def combat_batch(engagement, runs=None, seed=None, address=None, chunk=None, base_dir=None,
                 num_cpus=None):
    """``skyward combat batch`` on Ray: the statistics dict, equal to
    :func:`skyward.combat.batch` (and to ``skyward combat batch … --json``) for the same
    engagement, runs (default 1000) and seed (default the file's). Arguments as
    :func:`nav_batch`."""
    return _on_ray(combat, engagement, runs, seed, address, chunk, base_dir, num_cpus)


def _on_ray(system, scenario, runs, seed, address, chunk, base_dir, num_cpus):
    """``system.batch_plan`` → ``system.batch_chunk`` per chunk as Ray tasks →
    ``system.batch_merge``."""
    try:
        import ray
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("skyward.distributed needs Ray: pip install 'skyward[ray]'") from e

    if isinstance(scenario, (str, pathlib.PurePath)) and os.path.exists(scenario):
        scenario = os.path.abspath(scenario)  # workers may start elsewhere
    runs, seed = system.batch_plan(scenario, runs, seed, base_dir)
    started = False
    if not ray.is_initialized():
        kwargs = {"include_dashboard": False, "log_to_driver": False}
        if address is not None:
            kwargs["address"] = address
        elif num_cpus is not None:
            kwargs["num_cpus"] = num_cpus
        ray.init(**kwargs)
        started = True
    try:
        cpus = max(1, int(ray.cluster_resources().get("CPU", 1)))
        size = chunk or max(1, -(-runs // (4 * cpus)))

        @ray.remote(num_cpus=1)
        def one_chunk(start, stop):
            import os
            os.environ.setdefault("RAYON_NUM_THREADS", "1")
            return system.batch_chunk(scenario, start, stop, seed, base_dir)

        refs = [one_chunk.remote(a, b) for a, b in chunks(runs, size)]
        return system.batch_merge(runs, seed, ray.get(refs))
    finally:
        if started:
            ray.shutdown()
