"""Edit locks: one editor per object, within a server (browser tabs) and across server processes.

Two levels:

- inside one ``rgtools annotate`` process, :class:`EditLocks` maps an object to the browser (client id)
  editing it;
- across processes (two servers on one workspace, or a crashed one), a lock file
  ``<workspace>/parts/%03d/edit.lock`` holds ``{"owner", "pid", "host", "server", "acquired",
  "heartbeat"}``. It is created with ``O_EXCL``; the holding server rewrites ``heartbeat`` every
  :data:`HEARTBEAT_S` seconds. A lock is *stale* when its heartbeat is older than :data:`STALE_S` or its
  process is gone (same host, PID not alive); a stale lock is taken over, and the takeover is reported.
  The holder re-reads its lock before every save (:meth:`EditLocks.still_held`), so a server that lost its
  lock (e.g. taken over after a long pause) stops writing instead of overwriting the new editor's work.
"""

from __future__ import annotations

import json
import logging
import os
import socket
import threading
import time
import uuid
from dataclasses import asdict, dataclass
from pathlib import Path

from rgtools import fileio
from rgtools.workspace import Workspace

log = logging.getLogger(__name__)

LOCK_FILE = "edit.lock"
#: Seconds between heartbeats of a held lock file.
HEARTBEAT_S = 5.0
#: A lock file whose heartbeat is older than this (seconds) may be taken over.
STALE_S = 30.0


@dataclass(frozen=True)
class LockInfo:
    """The contents of a lock file (``heartbeat``/``acquired`` are Unix times, seconds)."""

    owner: str
    pid: int
    host: str
    server: str
    acquired: float
    heartbeat: float

    def describe(self, now: float | None = None) -> str:
        age = (time.time() if now is None else now) - self.heartbeat
        return f"{self.owner} (pid {self.pid} on {self.host}, heartbeat {age:.0f} s ago)"


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # exists, owned by someone else
        return True
    return True


def read_lock(path: Path) -> LockInfo | None:
    """The lock file's contents, or None when it is missing or unreadable (a torn write counts as stale)."""
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
        return LockInfo(str(doc["owner"]), int(doc["pid"]), str(doc["host"]), str(doc["server"]),
                        float(doc["acquired"]), float(doc["heartbeat"]))
    except FileNotFoundError:
        return None
    except (OSError, ValueError, KeyError, TypeError, UnicodeDecodeError):
        return LockInfo("?", -1, "?", "?", 0.0, 0.0)  # garbage: stale


def is_stale(info: LockInfo, stale_s: float = STALE_S, now: float | None = None) -> bool:
    now = time.time() if now is None else now
    if now - info.heartbeat > stale_s:
        return True
    return info.host == socket.gethostname() and info.pid > 0 and not _pid_alive(info.pid)


class FileLocks:
    """Lock files of one server process (identified by a random ``server`` id)."""

    def __init__(self, ws: Workspace, owner: str, stale_s: float = STALE_S):
        self.ws = ws
        self.owner = owner
        self.stale_s = stale_s
        self.server = uuid.uuid4().hex
        self.held: set[int] = set()
        self._lock = threading.Lock()

    def path(self, obj_id: int) -> Path:
        return self.ws.parts(obj_id) / LOCK_FILE

    def _info(self, acquired: float | None = None) -> LockInfo:
        now = time.time()
        return LockInfo(self.owner, os.getpid(), socket.gethostname(), self.server, acquired or now, now)

    def acquire(self, obj_id: int) -> tuple[bool, LockInfo | None, str | None]:
        """Try to take the lock file of ``obj_id``.

        Returns ``(acquired, holder, message)``: ``holder`` is the other live holder when not acquired;
        ``message`` reports a stale lock that was taken over.
        """
        path = self.path(obj_id)
        path.parent.mkdir(parents=True, exist_ok=True)
        with self._lock:
            for _ in range(3):
                info = self._info()
                try:
                    fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
                except FileExistsError:
                    holder = read_lock(path)
                    if holder is None:
                        continue  # released meanwhile: try again
                    if holder.server == self.server:
                        self.held.add(obj_id)
                        return True, None, None
                    if not is_stale(holder, self.stale_s):
                        return False, holder, None
                    fileio.write_json(path, asdict(info))  # take over (atomic replace)
                    time.sleep(0.05)  # let a racing takeover land, then see who won
                    now_holder = read_lock(path)
                    if now_holder is not None and now_holder.server == self.server:
                        self.held.add(obj_id)
                        msg = f"took over the stale edit lock of object {obj_id:03d} held by {holder.describe()}"
                        log.warning("%s", msg)
                        return True, None, msg
                    return False, now_holder, None
                with os.fdopen(fd, "w", encoding="utf-8") as f:
                    json.dump(asdict(info), f)
                    f.flush()
                    os.fsync(f.fileno())
                self.held.add(obj_id)
                return True, None, None
        return False, read_lock(path), None

    def still_held(self, obj_id: int) -> bool:
        """Whether the lock file still names this server (checked before every save)."""
        holder = read_lock(self.path(obj_id))
        return holder is not None and holder.server == self.server

    def release(self, obj_id: int) -> None:
        with self._lock:
            self.held.discard(obj_id)
            path = self.path(obj_id)
            holder = read_lock(path)
            if holder is not None and holder.server == self.server:
                path.unlink(missing_ok=True)

    def heartbeat(self) -> list[int]:
        """Refresh every held lock file; returns the objects whose lock was lost (taken over)."""
        lost = []
        with self._lock:
            for obj_id in sorted(self.held):
                path = self.path(obj_id)
                holder = read_lock(path)
                if holder is None or holder.server != self.server:
                    lost.append(obj_id)
                    continue
                fileio.write_json(path, asdict(self._info(acquired=holder.acquired)))
            self.held.difference_update(lost)
        return lost

    def holder(self, obj_id: int) -> LockInfo | None:
        """The live holder of another process, or None (free, stale, or ours)."""
        info = read_lock(self.path(obj_id))
        if info is None or info.server == self.server or is_stale(info, self.stale_s):
            return None
        return info

    def release_all(self) -> None:
        for obj_id in list(self.held):
            self.release(obj_id)


class EditLocks:
    """Which browser (client id) of this server may edit which object; backed by :class:`FileLocks`.

    ``acquire`` returns ``(ok, reason)``: ``reason`` says who else edits the object (another tab of this
    server, or another server process) when ``ok`` is False, or reports a stale lock taken over.
    """

    def __init__(self, files: FileLocks | None = None) -> None:
        self._holders: dict[int, int] = {}
        self._lock = threading.Lock()
        self.files = files

    def acquire(self, obj_id: int, client_id: int) -> tuple[bool, str | None]:
        with self._lock:
            holder = self._holders.get(obj_id)
            if holder is not None:
                return holder == client_id, None if holder == client_id else "another browser tab of this server"
            message = None
            if self.files is not None:
                ok, other, message = self.files.acquire(obj_id)
                if not ok:
                    who = other.describe() if other is not None else "another process"
                    return False, f"another annotator server: {who}"
            self._holders[obj_id] = client_id
            return True, message

    def release(self, obj_id: int, client_id: int) -> None:
        with self._lock:
            if self._holders.get(obj_id) == client_id:
                del self._holders[obj_id]
                if self.files is not None:
                    self.files.release(obj_id)

    def release_all(self, client_id: int) -> None:
        for obj_id in [o for o, c in list(self._holders.items()) if c == client_id]:
            self.release(obj_id, client_id)

    def holder(self, obj_id: int) -> int | None:
        return self._holders.get(obj_id)

    def still_held(self, obj_id: int, client_id: int) -> bool:
        if self._holders.get(obj_id) != client_id:
            return False
        return self.files is None or self.files.still_held(obj_id)

    def lost(self, obj_ids: list[int]) -> list[int]:
        """Forget objects whose lock file was taken over; returns the client ids that held them."""
        with self._lock:
            return [self._holders.pop(o) for o in obj_ids if o in self._holders]
