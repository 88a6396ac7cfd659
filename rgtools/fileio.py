"""Atomic file writes: write to a temporary file in the same folder, then ``os.replace``.

A crash mid-write never leaves a truncated file under the final name and never destroys the previous
version. Every writer in rgtools goes through these helpers.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import os
import re
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import IO, Any

log = logging.getLogger(__name__)


def _default_mode() -> int:
    """The mode ``open()`` would give a new file (0o666 less the umask); mkstemp's own is 0o600."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


_FILE_MODE = _default_mode()


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it replaces ``path`` atomically.

    The temporary name keeps the final suffix so libraries that dispatch on it (``np.save``,
    ``cv2.imwrite``, ``scipy.io.savemat``) behave as for the final name.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}")
    os.close(fd)
    tmp_path = Path(tmp)
    os.chmod(tmp_path, _FILE_MODE)
    try:
        yield tmp_path
        os.replace(tmp_path, path)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (fsynced before the rename)."""
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())


def write_text(path: str | Path, text: str) -> None:
    write_bytes(path, text.encode("utf-8"))


def canonical_json(obj: Any) -> str:
    """JSON with sorted keys and no insignificant whitespace variation: same data, same bytes."""
    return json.dumps(obj, sort_keys=True, indent=2, ensure_ascii=False) + "\n"


def write_json(path: str | Path, obj: Any) -> None:
    write_text(path, canonical_json(obj))


def write_with(path: str | Path, writer: Callable[[IO[bytes]], None]) -> None:
    """Atomically write ``path`` by calling ``writer(binary_file)``."""
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as f:
            writer(f)
            f.flush()
            os.fsync(f.fileno())


def file_stamp(path: str | Path) -> str:
    """``name:size:mtime_ns`` of a file: what derived files record of a large input they do not hash
    (a replaced or rewritten file gets another stamp; reading it whole would cost more than the stage)."""
    path = Path(path)
    stat = path.stat()
    return f"{path.name}:{stat.st_size}:{stat.st_mtime_ns}"


def sha256_file(path: str | Path, chunk: int = 1 << 20) -> str:
    """Hex sha256 of a file, read in ``chunk``-byte blocks (bounded memory for multi-GB shards)."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while block := f.read(chunk):
            h.update(block)
    return h.hexdigest()


# ---------------------------------------------------------------------------------------------------
# Orphan temporary files and a cross-process lock on an output folder
# ---------------------------------------------------------------------------------------------------

#: Names of the temporary files :func:`atomic_path` creates (``.<stem>.<8 random>.tmp<suffix>``) and of the
#: export writer's ``<shard>.tar.tmp``; a process killed mid-write leaves one behind.
_TEMP_RE = re.compile(r"^(\..+\.[A-Za-z0-9_]{8}\.tmp(\.[^/]*)?|.+\.tar\.tmp)$")

LOCK_NAME = ".rgtools.lock"


def clean_orphan_temps(folder: str | Path, *, recursive: bool = True) -> int:
    """Delete temporary files left by killed writers under ``folder``; returns how many were removed.

    Call it only while holding :func:`output_lock` on ``folder``: another live writer's temp files would go too.
    """
    folder = Path(folder)
    if not folder.is_dir():
        return 0
    removed = 0
    for dirpath, _, files in os.walk(folder) if recursive else [(str(folder), None, os.listdir(folder))]:
        for name in files:
            if _TEMP_RE.match(name) and os.path.isfile(p := os.path.join(dirpath, name)):
                with contextlib.suppress(FileNotFoundError):
                    os.unlink(p)
                    removed += 1
    if removed:
        log.warning("%s: removed %d temporary file(s) left by an interrupted run", folder, removed)
    return removed


#: Lock file descriptors this process holds. A forked child (a process-pool worker) closes its copies at
#: once: an ``flock`` lives as long as any descriptor of it, so a worker orphaned by a killed run would
#: otherwise keep the folder locked.
_HELD_LOCKS: set[int] = set()


def _close_inherited_locks() -> None:
    for fd in list(_HELD_LOCKS):
        with contextlib.suppress(OSError):
            os.close(fd)
    _HELD_LOCKS.clear()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_close_inherited_locks)


def die_with_parent() -> None:
    """Linux: have the kernel SIGKILL this (worker) process when its parent dies, so a killed run leaves no
    orphan workers writing into its output folder. A no-op elsewhere."""
    import ctypes
    import signal

    with contextlib.suppress(OSError, AttributeError):
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)  # PR_SET_PDEATHSIG
        if os.getppid() == 1:  # the parent died before prctl: do not linger
            os._exit(1)


@contextlib.contextmanager
def output_lock(folder: str | Path, stage: str, *, wait: float = 0.0) -> Iterator[Path]:
    """Hold an exclusive lock on the output ``folder`` of ``stage`` (``<folder>/.rgtools.lock``).

    ``flock`` locks belong to the open file, so they work across processes and vanish with a killed process
    (no stale lock to clear by hand). A second run on the same folder waits up to ``wait`` seconds, then
    raises :class:`~rgtools.errors.ConfigError` naming the folder and the other run's pid and stage.
    """
    import fcntl
    import time

    from rgtools.errors import ConfigError

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / LOCK_NAME
    fd = os.open(path, os.O_RDWR | os.O_CREAT, _FILE_MODE)
    try:
        deadline = time.monotonic() + wait
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if time.monotonic() >= deadline:
                    holder = os.pread(fd, 200, 0).decode("utf-8", "replace").strip() or "another process"
                    raise ConfigError(f"{folder}: another rgtools run is writing here ({holder}); wait for it "
                                      "to finish or choose another output folder") from None
                time.sleep(0.1)
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"rgtools {stage}, pid {os.getpid()}\n".encode(), 0)
        _HELD_LOCKS.add(fd)
        try:
            yield path
        finally:
            os.ftruncate(fd, 0)  # the file stays (unlinking a lock file races with a waiter) but empty
    finally:
        _HELD_LOCKS.discard(fd)
        os.close(fd)  # releases the lock


@contextlib.contextmanager
def exclusive_output(folder: str | Path, stage: str) -> Iterator[Path]:
    """:func:`output_lock` on ``folder``, then remove the temp files a killed run of ``stage`` left there."""
    with output_lock(folder, stage) as lock:
        clean_orphan_temps(folder)
        yield lock
