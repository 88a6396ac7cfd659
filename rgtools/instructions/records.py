"""Instruction records: the JSONL schema shared by generation, review, merge, validation and export.

One record per line, UTF-8, keys sorted, no extra whitespace (see :func:`record_line`). Fields:

``id``
    Stable identifier, ``<dataset>-<object_id:03d>-<part slug | "obj">-<style initial><kind initial>-<hash8>``,
    where ``hash8`` is the first 8 hex digits of the SHA-1 of the normalised text (:func:`normalise_text`),
    e.g. ``synthetic-000-handle-iq-3f2a9c1d``. The same target, kind, style and text always give the same id.
``dataset``
    ``"synthetic"`` or ``"graspnet"``.
``object_id``
    0-based object id of the dataset's catalog.
``part``
    A part name from the catalog's ``parts`` list, or ``null`` for an object-level target.
``kind``
    ``"question"`` or ``"instruction"``.
``style``
    ``"implicit"`` (does not name the target) or ``"explicit"`` (names it).
``text``
    The instruction itself.
``status``
    ``"draft"``, ``"approved"`` or ``"rejected"``.
``reviewer``
    Who set the status (empty for drafts).
``time``
    ISO 8601 time of the last status change (or of generation for drafts).
``note``
    Free text: provenance (model, prompt version), review remarks.
``split``
    ``"train"`` or ``"test"``; test instructions are held out from training.

The JSON Schema is ``rgtools/instructions/record.schema.json`` (:func:`record_schema`).
"""

from __future__ import annotations

import hashlib
import json
import re
import unicodedata
from collections.abc import Iterable
from dataclasses import asdict, dataclass, replace
from datetime import UTC, datetime
from functools import lru_cache
from pathlib import Path

from rgtools.catalog import MANIFESTS_DIR
from rgtools.errors import DataError
from rgtools.fileio import write_text

DATASETS = ("synthetic", "graspnet")
KINDS = ("question", "instruction")
STYLES = ("implicit", "explicit")
STATUSES = ("draft", "approved", "rejected")
SPLITS = ("train", "test")

SCHEMA_PATH = Path(__file__).with_name("record.schema.json")
FIELDS = ("id", "dataset", "object_id", "part", "kind", "style", "text", "status", "reviewer", "time", "note",
          "split")


@dataclass(frozen=True)
class InstructionRecord:
    """One instruction for one grasp target (an object, or a part of it)."""

    id: str
    dataset: str
    object_id: int
    part: str | None
    kind: str
    style: str
    text: str
    status: str = "draft"
    reviewer: str = ""
    time: str = ""
    note: str = ""
    split: str = "train"

    @classmethod
    def create(cls, dataset: str, object_id: int, part: str | None, kind: str, style: str, text: str,
               **fields) -> InstructionRecord:
        """A record whose ``id`` is derived from its target, kind, style and text."""
        text = " ".join(text.split())
        return cls(record_id(dataset, object_id, part, kind, style, text), dataset, int(object_id), part, kind,
                   style, text, **fields)

    @property
    def target(self) -> tuple[str, int, str | None]:
        """``(dataset, object_id, part)``: the key the export stage attaches instructions by."""
        return (self.dataset, self.object_id, self.part)

    def to_json(self) -> dict:
        return asdict(self)

    def with_(self, **changes) -> InstructionRecord:
        return replace(self, **changes)


def normalise_text(text: str) -> str:
    """Text as compared for ids and duplicates: NFKC, case-folded, punctuation dropped, spaces collapsed."""
    text = unicodedata.normalize("NFKC", text).casefold()
    text = re.sub(r"[^\w\s]", " ", text)
    return " ".join(text.split())


def record_id(dataset: str, object_id: int, part: str | None, kind: str, style: str, text: str) -> str:
    """The stable id of a record (see the module docstring)."""
    digest = hashlib.sha1(normalise_text(text).encode("utf-8")).hexdigest()[:8]
    part_slug = "obj" if part is None else re.sub(r"[^a-z0-9]+", "_", part.lower()).strip("_")
    return f"{dataset}-{int(object_id):03d}-{part_slug}-{style[0]}{kind[0]}-{digest}"


@lru_cache(maxsize=1)
def record_schema() -> dict:
    """The JSON Schema (draft 2020-12) of one record."""
    return json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))


@lru_cache(maxsize=1)
def _validator():
    import jsonschema

    return jsonschema.Draft202012Validator(record_schema())


def record_line(record: InstructionRecord) -> str:
    """The canonical JSONL line of a record (sorted keys, compact, UTF-8, no trailing newline)."""
    return json.dumps(record.to_json(), sort_keys=True, separators=(",", ":"), ensure_ascii=False)


_ID_RE = re.compile(r"^[a-z0-9][a-z0-9_.-]*$")
_ENUMS = {"dataset": DATASETS, "kind": KINDS, "style": STYLES, "status": STATUSES, "split": SPLITS}


def _plainly_valid(obj: object) -> bool:
    """The schema's constraints, checked directly (fast path; the schema explains a failure)."""
    if not isinstance(obj, dict) or obj.keys() != set(FIELDS):
        return False
    oid, part, text = obj["object_id"], obj["part"], obj["text"]
    return (isinstance(obj["id"], str) and len(obj["id"]) <= 200 and bool(_ID_RE.match(obj["id"]))
            and all(obj[k] in v for k, v in _ENUMS.items())
            and isinstance(oid, int) and not isinstance(oid, bool) and oid >= 0
            and (part is None or (isinstance(part, str) and len(part) >= 1))
            and isinstance(text, str) and 3 <= len(text) <= 500 and bool(re.search(r"\S", text))
            and all(isinstance(obj[k], str) for k in ("reviewer", "time", "note")))


def parse_record(obj: object) -> InstructionRecord:
    """Check one decoded JSON value against the schema and build the record; ``ValueError`` if it is not one."""
    errors = [] if _plainly_valid(obj) else sorted(_validator().iter_errors(obj),
                                                   key=lambda e: [str(p) for p in e.absolute_path])
    if errors:
        err = errors[0]
        where = ".".join(str(p) for p in err.absolute_path)
        raise ValueError(f"{where + ': ' if where else ''}{err.message}")
    assert isinstance(obj, dict)  # guaranteed by the schema
    if obj["time"]:
        try:
            datetime.fromisoformat(obj["time"])
        except ValueError as exc:
            raise ValueError(f"time: {obj['time']!r} is not an ISO 8601 time") from exc
    return InstructionRecord(**{k: obj[k] for k in FIELDS})


def read_records(path: str | Path) -> list[InstructionRecord]:
    """Read a JSONL instruction file; blank lines are skipped.

    Raises
    ------
    DataError
        ``"<file>:<line>: <problem>"`` for the first line that is not valid JSON or not a valid record.
    """
    return [rec for _, rec in read_records_with_lines(path)]


def read_records_with_lines(path: str | Path) -> list[tuple[int, InstructionRecord]]:
    """Like :func:`read_records`, with the 1-based line number of each record."""
    from rgtools.validate import iter_text_lines

    path = Path(path)
    if not path.is_file():
        raise DataError(path, "instruction file not found")
    out = []
    # strict UTF-8 and no NUL bytes: a bad byte is reported with its line, not as a UnicodeDecodeError
    for lineno, line in iter_text_lines(path, "an instruction JSONL file"):
        if not line.strip():
            continue
        try:
            obj = json.loads(line)
        except json.JSONDecodeError as exc:
            raise DataError(f"{path}:{lineno}", f"not valid JSON ({exc.msg} at column {exc.colno})") from exc
        try:
            out.append((lineno, parse_record(obj)))
        except ValueError as exc:
            raise DataError(f"{path}:{lineno}", f"not an instruction record ({exc})") from exc
    return out


def time_key(time: str) -> datetime:
    """A record's ``time`` as an aware datetime for ordering (naive = UTC; empty = the earliest time).

    ISO strings do not sort as text across offsets: ``10:00+05:00`` is before ``09:00Z``.
    """

    if not time:
        return datetime.min.replace(tzinfo=UTC)
    t = datetime.fromisoformat(time)
    return t if t.tzinfo is not None else t.replace(tzinfo=UTC)


def sort_key(record: InstructionRecord) -> tuple:
    return (record.id, record_line(record))


def write_records(path: str | Path, records: Iterable[InstructionRecord]) -> None:
    """Write records as canonical JSONL sorted by id, atomically (same records, same bytes)."""
    lines = [record_line(r) for r in sorted(records, key=sort_key)]
    write_text(path, "".join(line + "\n" for line in lines))


def bundled_instruction_files(dataset: str) -> list[Path]:
    """The reviewed instruction files shipped for ``dataset`` (``manifests/<dataset>/instructions*.jsonl``)."""
    if dataset not in DATASETS:
        raise DataError(MANIFESTS_DIR / dataset, f"unknown dataset {dataset!r}, expected one of {DATASETS}")
    return sorted((MANIFESTS_DIR / dataset).glob("instructions*.jsonl"))
