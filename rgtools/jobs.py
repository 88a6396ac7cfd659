"""One job runner for every parallel stage (synth, project, export): serial, a process pool, or Ray.

:func:`run_jobs` maps a picklable top-level function over jobs and yields ``(index, result)`` in completion
order; :func:`map_jobs` returns the results in job order. Every job writes its own named output, so the
bytes written never depend on the executor or on the number of workers.

- ``serial``: in this process; the reference for determinism and for debugging.
- ``process``: ``concurrent.futures.ProcessPoolExecutor`` with the **forkserver** start method, chosen here
  once for all stages. Fork is unsafe when the parent has threads (Open3D's and BLAS's pools, a progress
  bar's refresh thread), and spawn re-imports everything in every worker; the fork server is a clean
  process that imports ``preload`` once, and workers fork from it in milliseconds. Each worker runs one
  BLAS/OpenCV thread (the pool provides the parallelism) and then the caller's ``initializer``.
- ``ray`` (``pip install 'rgtools[ray]'``): one task per job (``num_cpus=1``); a task that fails with an
  ``OSError`` or a lost worker (a node that died) is retried up to 3 times, a user error is not; at most
  ``2 × cluster CPUs`` in flight. ``address=None`` starts a private local instance with ``workers`` CPUs and
  stops it afterwards; ``"auto"`` joins the cluster on this machine; ``"ray://host:10001"`` connects through
  Ray Client. If Ray is already initialised in this process, that instance is used and left running.

User errors travel back as what they are: :class:`rgtools.errors.RgtoolsError` subclasses pickle (their
one-line message included), and one that would not is re-raised as a plain ``RgtoolsError``.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import pickle
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any, Literal, TypeVar

from rgtools._optional import require
from rgtools.errors import ConfigError, RgtoolsError

log = logging.getLogger(__name__)

J = TypeVar("J")
Executor = Literal["serial", "process", "ray"]
EXECUTORS: tuple[str, ...] = ("serial", "process", "ray")
#: Modules the fork server imports once for every stage (its workers inherit them).
PRELOAD: tuple[str, ...] = ("rgtools._die_with_parent", "numpy", "scipy.io", "cv2", "rgtools.graspnet")

_initialized: set[int] = set()  # Ray: initializers already run in this worker process


def _worker_start(initializer: Callable[..., None] | None, initargs: tuple) -> None:
    from rgtools.fileio import die_with_parent

    die_with_parent()  # a killed run leaves no orphan worker writing into its output folder
    os.environ["OMP_NUM_THREADS"] = "1"
    import cv2

    cv2.setNumThreads(1)
    if initializer is not None:
        initializer(*initargs)


def call_portably(fn: Callable[[J], Any], job: J) -> Any:
    """``fn(job)`` in a worker, with user errors made safe to send back to the driver."""
    try:
        return fn(job)
    except RgtoolsError as exc:
        try:
            pickle.loads(pickle.dumps(exc))
        except Exception:
            raise RgtoolsError(str(exc)) from None
        raise


def _call_initialized(initializer: Callable[..., None] | None, initargs: tuple, key: int,
                      fn: Callable[[J], Any], job: J) -> Any:
    if initializer is not None and key not in _initialized:  # once per Ray worker process
        initializer(*initargs)
        _initialized.add(key)
    return call_portably(fn, job)


def _serial(fn, jobs, initializer, initargs) -> Iterator[tuple[int, Any]]:
    if initializer is not None:
        initializer(*initargs)
    for i, job in enumerate(jobs):
        yield i, fn(job)


def _process(fn, jobs, workers, initializer, initargs, preload) -> Iterator[tuple[int, Any]]:
    workers = min(workers or os.cpu_count() or 1, max(1, len(jobs)))
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(list(dict.fromkeys((*PRELOAD, *preload))))
    with ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=_worker_start,
                             initargs=(initializer, initargs)) as pool:
        # at most 2 × workers in flight: a million-frame stage does not queue a million futures
        queue, pending = list(enumerate(jobs))[::-1], {}
        try:
            while queue or pending:
                while queue and len(pending) < 2 * workers:
                    i, job = queue.pop()
                    pending[pool.submit(call_portably, fn, job)] = i
                done, _ = wait(pending, return_when=FIRST_COMPLETED)
                for future in done:
                    yield pending.pop(future), future.result()
        except BaseException:
            for future in pending:
                future.cancel()
            raise


def _ray(fn, jobs, workers, address, initializer, initargs) -> Iterator[tuple[int, Any]]:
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
        task = ray.remote(num_cpus=1, max_retries=3, retry_exceptions=[OSError, ConnectionError])(
            _call_initialized)
        key = id(initargs)
        shared = ray.put(initargs) if initializer is not None else ()  # large inputs sent once
        max_in_flight = max(2, 2 * int(ray.cluster_resources().get("CPU", 1)))
        refs: dict[Any, int] = {}
        queue = list(enumerate(jobs))[::-1]
        while queue or refs:
            while queue and len(refs) < max_in_flight:
                i, job = queue.pop()
                refs[task.remote(initializer, shared, key, fn, job)] = i
            done, _ = ray.wait(list(refs), num_returns=1)
            i = refs.pop(done[0])
            try:
                yield i, ray.get(done[0])
            except ray.exceptions.RayTaskError as exc:
                if isinstance(exc.cause, RgtoolsError):
                    raise RgtoolsError(str(exc.cause)) from None
                raise
    finally:
        if started:
            ray.shutdown()


def run_jobs(fn: Callable[[J], Any], jobs: Sequence[J], executor: Executor = "process", workers: int | None = None,
             address: str | None = None, *, initializer: Callable[..., None] | None = None, initargs: tuple = (),
             preload: Sequence[str] = ()) -> Iterator[tuple[int, Any]]:
    """Run ``fn`` over ``jobs``; yields ``(job index, result)`` in completion order.

    ``initializer(*initargs)`` runs once per worker before its first job (in this process for
    ``serial``): the way to hand every worker large read-only inputs once. ``preload`` adds modules for
    the fork server to import.
    """
    if executor == "serial":
        return _serial(fn, jobs, initializer, initargs)
    if executor == "process":
        return _process(fn, jobs, workers, initializer, initargs, tuple(preload))
    if executor == "ray":
        return _ray(fn, jobs, workers, address, initializer, initargs)
    raise ConfigError(f"--executor: expected one of {', '.join(EXECUTORS)}, found {executor!r}")


def map_jobs(fn: Callable[[J], Any], jobs: Sequence[J], executor: Executor = "process", workers: int | None = None,
             address: str | None = None, *, on_result: Callable[[], None] | None = None, **kwargs: Any) -> list[Any]:
    """:func:`run_jobs`, results in job order; ``on_result()`` is called after each (a progress bar)."""
    results: list[Any] = [None] * len(jobs)
    for i, result in run_jobs(fn, jobs, executor, workers, address, **kwargs):
        results[i] = result
        if on_result is not None:
            on_result()
    return results
