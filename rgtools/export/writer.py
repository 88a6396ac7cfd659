"""The shard writer: one :class:`ShardJob` → one named, complete, verified tar.

A job is a pure function of its inputs: it encodes its frames in order, writes
``<stem>.<attempt>.tar.tmp`` beside the final path (a name unique to this attempt, so a retried task and a
worker of a lost node that is still writing never share a file), fsyncs it, hashes it and renames it
into place, then writes its completion record ``_parts/<name>.json`` (sha256, size, keys and the index
rows of its samples). A killed run therefore leaves at most ``*.tar.tmp`` files (the driver deletes them
when the next run starts and when it ends), never a truncated shard under its final name. On resume a
shard is skipped when its record exists, the record's fingerprint (settings, frames, instructions,
catalog, format version) matches the job's, and the file's size and sha256 match the record; anything
else is rewritten.

A full disk (``ENOSPC``, a quota, a file-size limit) stops the job with one line naming the shard
(:func:`no_space_error`); the partial temporary file is deleted first.
"""

from __future__ import annotations

import errno
import hashlib
import json
import logging
import os
import secrets
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol, TypeVar

from rgtools import fileio
from rgtools.errors import RgtoolsError
from rgtools.export.encode import encode_json, write_tar
from rgtools.export.sample import FORMAT_VERSION, LabelledFrame, SampleSettings, encode_frame
from rgtools.export.units import FrameId, ShardPlan
from rgtools.fileio import sha256_file

log = logging.getLogger(__name__)

#: Folder (inside the output folder) holding one completion record per shard.
PARTS_DIR = "_parts"
#: errno values meaning "the disk cannot take more": retrying the task would not help.
NO_SPACE_ERRNOS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG})


def no_space_error(path: str | Path, exc: OSError) -> RgtoolsError | None:
    """The one-line error for a write that failed because the disk is full (None for other errors)."""
    if exc.errno not in NO_SPACE_ERRNOS:
        return None
    return RgtoolsError(f"{path}: {os.strerror(exc.errno)} while writing; nothing partial was kept. Free some "
                        "space and rerun the same command: complete files are verified and kept")


class FrameLoader(Protocol):
    """Anything that loads a :class:`LabelledFrame` by id and pickles (sent to worker processes / Ray tasks)."""

    def load(self, frame: FrameId) -> LabelledFrame: ...

    # Optional: ``stamp(frame) -> JSON-able`` identifies the frame's current inputs (file sizes, times,
    # hashes); when present it enters the shard fingerprint so that changed inputs rewrite the shard.


@dataclass(frozen=True)
class ShardJob:
    """Everything one task needs to write one shard."""

    plan: ShardPlan
    out_dir: Path
    source: FrameLoader
    settings: SampleSettings
    #: ``{obj_id: (name, parts)}``
    catalog: dict[int, tuple[str, list[str]]]
    #: ``{"<obj_id>/<part or ''>": sorted instruction ids}`` for this shard's split
    instructions: dict[str, list[str]]
    #: rewrite the shard even when a matching complete one exists
    overwrite: bool = False
    fingerprint: str = field(default="")

    def with_fingerprint(self) -> ShardJob:
        """A copy whose ``fingerprint`` hashes every input that changes the shard's bytes."""
        doc = {
            "format_version": FORMAT_VERSION,
            "name": self.plan.name,
            "frames": [f.key for f in self.plan.frames],
            "settings": self.settings.__dict__,
            "catalog": {str(k): [v[0], list(v[1])] for k, v in sorted(self.catalog.items())},
            "instructions": self.instructions,
        }
        if (stamps := input_stamps(self.source, self.plan.frames)) is not None:
            doc["inputs"] = stamps
        digest = hashlib.sha256(encode_json(doc)).hexdigest()
        return ShardJob(self.plan, self.out_dir, self.source, self.settings, self.catalog, self.instructions,
                        self.overwrite, digest)


def input_stamps(source: Any, frames: list[FrameId]) -> list | None:
    """``source.stamp(frame)`` of every frame (None when the source has no ``stamp``): in a fingerprint,
    it makes changed inputs (re-projected frames, a re-synthesised root) rewrite the shard."""
    stamp = getattr(source, "stamp", None)
    return None if stamp is None else [stamp(f) for f in frames]


def record_path(out_dir: Path, name: str) -> Path:
    return Path(out_dir) / PARTS_DIR / f"{name}.json"


class ResumableJob(Protocol):
    """A job (:class:`ShardJob`, ``CornellJob``) whose output can be verified and kept on a rerun."""

    overwrite: bool
    fingerprint: str

    def with_fingerprint(self) -> Any: ...


JobT = TypeVar("JobT", bound=ResumableJob)


def fingerprint_or_kept(job: JobT, completed: Callable[[JobT], dict[str, Any] | None]
                        ) -> tuple[JobT, dict[str, Any] | None]:
    """``(job with its fingerprint, record)``: the record (marked ``skipped``) when ``completed`` finds the
    job's output complete and matching and ``overwrite`` is off, else None (the job must run)."""
    if not job.fingerprint:
        job = job.with_fingerprint()
    done = None if job.overwrite else completed(job)
    if done is not None:
        done["skipped"] = True
    return job, done


def completed_record(job: ShardJob) -> dict[str, Any] | None:
    """The record of an already complete, matching shard of ``job``, or None."""
    path = record_path(job.out_dir, job.plan.name)
    shard = Path(job.out_dir) / job.plan.name
    if not (path.is_file() and shard.is_file()):
        return None
    try:
        record = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if record.get("fingerprint") != job.fingerprint or record.get("bytes") != shard.stat().st_size:
        return None
    if sha256_file(shard) != record.get("sha256"):
        log.warning("%s: sha256 differs from its completion record; rewriting it", shard)
        return None
    return record


def _target_rows(meta: dict[str, Any]) -> list[dict[str, Any]]:
    return [{"key": meta["key"], "split": meta["split"], "obj_id": t["obj_id"], "part": t["part"] or None,
             "level": t["level"], "target_name": t["target_name"], "num_rects": t["num_rects"],
             "instruction_ids": t["instruction_ids"]} for t in meta["targets"]]


def run_shard_job(job: ShardJob) -> dict[str, Any]:
    """Write (or verify and skip) one shard; return its completion record.

    The record: ``name``, ``split``, ``index``, ``num_frames``, ``bytes``, ``sha256``, ``first_key``,
    ``last_key``, ``fingerprint``, ``skipped`` (True when an existing shard was kept), and the index rows
    ``samples`` and ``targets``.
    """
    job, done = fingerprint_or_kept(job, completed_record)
    if done is not None:
        return done
    out_dir = Path(job.out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    final = out_dir / job.plan.name
    # <stem>.<pid>-<random>.tar.tmp: unique per attempt, and a name fileio.clean_orphan_temps knows
    tmp = out_dir / f"{Path(job.plan.name).stem}.{os.getpid()}-{secrets.token_hex(4)}.tar.tmp"
    samples: list[dict[str, Any]] = []
    targets: list[dict[str, Any]] = []

    def encoded():
        for frame_id in job.plan.frames:
            fields, meta = encode_frame(job.source.load(frame_id), job.plan.split, job.settings, job.catalog,
                                        job.instructions)
            samples.append({"key": meta["key"], "shard": job.plan.name, "split": meta["split"],
                            "scene_id": meta["scene_id"], "camera": meta["camera"], "ann_id": meta["ann_id"],
                            "num_rects": meta["num_rects"], "num_grasps": meta["num_grasps"],
                            "num_targets": len(meta["targets"]),
                            "num_instructions": sum(len(t["instruction_ids"]) for t in meta["targets"])})
            targets.extend(_target_rows(meta))
            yield meta["key"], fields

    try:
        with open(tmp, "wb") as f:
            write_tar(f, encoded())
            f.flush()
            os.fsync(f.fileno())
        digest = sha256_file(tmp)
        size = tmp.stat().st_size
        os.replace(tmp, final)
    except OSError as exc:
        full = no_space_error(final, exc)
        if full is None:
            raise
        raise full from None
    finally:
        if tmp.exists():
            tmp.unlink()
    record = {
        "name": job.plan.name,
        "split": job.plan.split,
        "index": job.plan.index,
        "num_frames": len(samples),
        "bytes": size,
        "sha256": digest,
        "first_key": samples[0]["key"] if samples else None,
        "last_key": samples[-1]["key"] if samples else None,
        "fingerprint": job.fingerprint,
        "samples": samples,
        "targets": targets,
    }
    try:
        fileio.write_json(record_path(out_dir, job.plan.name), record)
    except OSError as exc:  # the shard stays without a record: a resume rewrites it
        full = no_space_error(record_path(out_dir, job.plan.name), exc)
        if full is None:
            raise
        raise full from None
    log.debug("wrote %s (%d frames, %d bytes)", final, len(samples), size)
    record["skipped"] = False
    return record
