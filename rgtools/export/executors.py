"""Executors: run the same shard jobs serially, in a local process pool, or as Ray tasks.

Each executor maps a picklable top-level function over jobs and yields the results in completion
order; the driver sorts them. Since every job writes its own named shard, the output bytes do not
depend on which executor ran the jobs or on how many workers it had.

- ``serial``: in this process; the reference for determinism and for debugging.
- ``process`` (default): ``concurrent.futures.ProcessPoolExecutor`` with the ``forkserver`` start
  method (safe when the caller has threads; the server preloads the export modules so workers start
  in milliseconds), ``workers`` processes (default: the CPU count), one BLAS/OpenCV thread each.
- ``ray`` (``pip install 'rgtools[ray]'``): one Ray task per shard (``num_cpus=1``; a task that fails
  with an ``OSError`` or a lost worker is retried up to 3 times, a user error is not), at most
  ``2 × cluster CPUs`` in flight. ``address=None`` starts a private local instance with
  ``workers`` CPUs and stops it afterwards; ``address="auto"`` joins the cluster on this machine (it
  raises when none runs); ``"ray://host:10001"`` connects through Ray Client. If Ray is already
  initialised in this process (a notebook, a test fixture), that instance is used and left running.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import pickle
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any, TypeVar

from rgtools._optional import require
from rgtools.errors import ConfigError, RgtoolsError

log = logging.getLogger(__name__)

J = TypeVar("J")
EXECUTORS: tuple[str, ...] = ("serial", "process", "ray")
#: Modules the process pool's fork server imports once (its workers inherit them).
PRELOAD: tuple[str, ...] = ("numpy", "cv2", "scipy.io", "rgtools.export.writer", "rgtools.export.source",
                            "rgtools.export.cornell", "rgtools.project")


def _single_thread_worker() -> None:
    """Pool initializer: one thread per worker (the pool provides the parallelism)."""
    os.environ["OMP_NUM_THREADS"] = "1"
    import cv2

    cv2.setNumThreads(1)


def call_portably(fn: Callable[[J], Any], job: J) -> Any:
    """``fn(job)`` in a worker, with user errors made safe to send back to the driver.

    An :class:`RgtoolsError` whose subclass cannot be rebuilt from its pickle (a custom ``__init__``)
    is re-raised as a plain :class:`RgtoolsError` with the same one-line message.
    """
    try:
        return fn(job)
    except RgtoolsError as exc:
        try:
            pickle.loads(pickle.dumps(exc))
        except Exception:
            raise RgtoolsError(str(exc)) from None
        raise


def run_serial(fn: Callable[[J], Any], jobs: Sequence[J]) -> Iterator[Any]:
    for job in jobs:
        yield fn(job)


def run_process(fn: Callable[[J], Any], jobs: Sequence[J], workers: int | None = None) -> Iterator[Any]:
    workers = min(workers or os.cpu_count() or 1, max(1, len(jobs)))
    context = multiprocessing.get_context("forkserver")
    # Workers fork from a server that imported these once, instead of importing them each.
    context.set_forkserver_preload(list(PRELOAD))
    with ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=_single_thread_worker) as pool:
        futures = [pool.submit(call_portably, fn, job) for job in jobs]
        try:
            for future in as_completed(futures):
                yield future.result()
        except BaseException:
            for future in futures:
                future.cancel()
            raise


def run_ray(fn: Callable[[J], Any], jobs: Sequence[J], workers: int | None = None,
            address: str | None = None) -> Iterator[Any]:
    ray = require("ray")
    started = False
    if not ray.is_initialized():
        if address is None:
            ray.init(address="local", num_cpus=workers or os.cpu_count() or 1, include_dashboard=False,
                     log_to_driver=False, _node_ip_address="127.0.0.1")
        else:
            try:
                ray.init(address=address, log_to_driver=False)
            except (ConnectionError, ValueError, RuntimeError) as exc:
                raise ConfigError(f"--address {address}: could not connect to a Ray cluster ({exc})") from exc
        started = True
    try:
        # User errors (bad input) are not retried; anything else (a lost worker) is, up to 3 times.
        task = ray.remote(num_cpus=1, max_retries=3, retry_exceptions=[OSError, ConnectionError])(call_portably)
        max_in_flight = max(2, 2 * int(ray.cluster_resources().get("CPU", 1)))
        pending: list[Any] = []
        queue = list(jobs)
        while queue or pending:
            while queue and len(pending) < max_in_flight:
                pending.append(task.remote(fn, queue.pop(0)))
            done, pending = ray.wait(pending, num_returns=1)
            try:
                yield ray.get(done[0])
            except ray.exceptions.RayTaskError as exc:
                if isinstance(exc.cause, RgtoolsError):
                    raise RgtoolsError(str(exc.cause)) from None
                raise
    finally:
        if started:
            ray.shutdown()


def run_jobs(fn: Callable[[J], Any], jobs: Sequence[J], executor: str = "process", workers: int | None = None,
             address: str | None = None) -> Iterator[Any]:
    """Run ``fn`` over ``jobs`` with the named executor; results come in completion order."""
    if executor == "serial":
        return run_serial(fn, jobs)
    if executor == "process":
        return run_process(fn, jobs, workers)
    if executor == "ray":
        return run_ray(fn, jobs, workers, address)
    raise ConfigError(f"--executor: expected one of {', '.join(EXECUTORS)}, found {executor!r}")
