"""Assemble a reviewed instruction file from hand-written texts plus the explicit templates.

The authoring file (``manifests/<dataset>/texts.yaml``) lists, per target, the implicit questions and
instructions that a person wrote or reviewed::

    dataset: synthetic
    reviewer: rgtools-team
    time: "2026-12-13T00:00:00+00:00"
    note: hand-written from the catalog descriptions; reviewed
    test_fraction: 0.2
    targets:
      "0":        {questions: [...], instructions: [...]}     # object 0
      "0/handle": {questions: [...], instructions: [...]}     # its part "handle"

:func:`assemble` turns it into approved records (status ``approved``, the file's reviewer and time), adds the
explicit records of every target from ``prompts/explicit/explicit.v<N>.yaml``, and assigns the held-out split
with :func:`assign_splits`. The output depends only on the inputs.
"""

from __future__ import annotations

import hashlib
from collections import defaultdict
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import yaml

from rgtools.errors import ConfigError, DataError
from rgtools.instructions.prompts import DEFAULT_EXPLICIT_TEMPLATES, load_explicit_templates, render_template
from rgtools.instructions.records import InstructionRecord, write_records
from rgtools.instructions.targets import DatasetTargets, load_targets


def assign_splits(records: Iterable[InstructionRecord], test_fraction: float = 0.2) -> list[InstructionRecord]:
    """Hold out ``test_fraction`` of the implicit records of each (target, kind), deterministically.

    Within each group the records are ordered by the SHA-1 of their id and the first
    ``round(test_fraction * n)`` (at least 1 when the group has 2 or more records) become ``test``; the others
    ``train``. Explicit records keep their split.
    """
    records = list(records)
    groups: dict[tuple, list[int]] = defaultdict(list)
    for i, rec in enumerate(records):
        if rec.style == "implicit":
            groups[(rec.target, rec.kind)].append(i)
    out = list(records)
    for members in groups.values():
        members.sort(key=lambda i: hashlib.sha1(records[i].id.encode()).hexdigest())
        n = len(members)
        num_test = min(n - 1, max(1, round(test_fraction * n))) if n >= 2 and test_fraction > 0 else 0
        for rank, i in enumerate(members):
            out[i] = records[i].with_(split="test" if rank < num_test else "train")
    return out


def explicit_records(targets: DatasetTargets, template_path: str | Path = DEFAULT_EXPLICIT_TEMPLATES,
                     covered_only: bool = True, **fields) -> list[InstructionRecord]:
    """Explicit records of every target from the templates (``fields``: status, reviewer, time, note)."""
    templates = load_explicit_templates(template_path)
    out = []
    for object_id, part in targets.targets(covered_only=covered_only):
        name = targets.catalog[object_id].name
        for t in templates["object" if part is None else "part"]:
            text = render_template(t.template, {"name": name, "part": part}, str(template_path))
            out.append(InstructionRecord.create(targets.dataset, object_id, part, t.kind, "explicit", text,
                                                split=t.split, **fields))
    return out


@dataclass(frozen=True)
class AssembleConfig:
    texts: Path
    """The authoring YAML (``manifests/<dataset>/texts.yaml``)."""
    out: Path
    """The instruction JSONL to write."""
    explicit_templates: Path = DEFAULT_EXPLICIT_TEMPLATES
    """Explicit templates; an empty path skips explicit records."""
    catalog: Path | None = None
    """Catalog to check targets against (default: the bundled one of the file's dataset)."""

    def validate(self) -> None:
        if not self.texts.is_file():
            raise ConfigError(f"--texts: {self.texts} does not exist")


def _key_lines(text: str) -> dict[str, int]:
    """1-based line of each key under ``targets:`` in an authoring file (for ``file:line`` messages)."""
    lines: dict[str, int] = {}
    root = yaml.compose(text)
    if isinstance(root, yaml.MappingNode):
        for key, value in root.value:
            if key.value == "targets" and isinstance(value, yaml.MappingNode):
                lines.update({k.value: k.start_mark.line + 1 for k, _ in value.value})
    return lines


def read_texts(path: Path, catalog: Path | None = None) -> list[InstructionRecord]:
    """Implicit records of an authoring file (see module docstring), with split ``train``.

    A bad target key, an unknown object or part, or a text that is not a string raises ``file:line`` errors.
    """
    from rgtools.validate import read_text

    text = read_text(path, "an instruction authoring YAML file")  # strict UTF-8, file:line errors
    try:
        doc = yaml.safe_load(text)
        dataset = str(doc["dataset"])
        fields = {"status": "approved", "reviewer": str(doc["reviewer"]), "time": str(doc["time"]),
                  "note": str(doc.get("note", ""))}
        entries = doc["targets"]
        if not isinstance(entries, dict):
            raise TypeError(f"'targets' must be a mapping, found {type(entries).__name__}")
        key_lines = _key_lines(text)
    except (yaml.YAMLError, KeyError, TypeError) as exc:
        raise DataError(path, f"malformed authoring file ({' '.join(str(exc).split())})") from exc
    targets = load_targets(dataset, catalog)
    out = []
    for key, body in entries.items():
        where = f"{path}:{key_lines.get(str(key), 0)}"
        obj_text, _, part = str(key).partition("/")
        if not obj_text.isdigit():
            raise DataError(where, f"target {key!r}: expected '<object id>' or '<object id>/<part>'")
        object_id, part_or_none = int(obj_text), part or None
        if not targets.has_target(object_id, part_or_none):
            raise DataError(where, f"target {key!r}: unknown {targets.describe(object_id, part_or_none)}")
        if body is not None and not isinstance(body, dict):
            raise DataError(where, f"target {key!r}: expected questions: [...] and instructions: [...]")
        for kind, plural in (("question", "questions"), ("instruction", "instructions")):
            texts = (body or {}).get(plural) or []
            if not isinstance(texts, list) or not all(isinstance(t, str) for t in texts):
                raise DataError(where, f"target {key!r}: {plural} must be a list of strings")
            out.extend(InstructionRecord.create(dataset, object_id, part_or_none, kind, "implicit", t, **fields)
                       for t in texts)
    return out


def assemble(cfg: AssembleConfig) -> list[InstructionRecord]:
    """Build and write the reviewed instruction file of ``cfg.texts``; returns the records written."""
    cfg.validate()
    implicit = read_texts(cfg.texts, catalog=cfg.catalog)
    doc = yaml.safe_load(cfg.texts.read_text(encoding="utf-8"))  # read_texts above checked it
    test_fraction = float(doc.get("test_fraction", 0.2))
    if not 0 <= test_fraction < 1:
        raise DataError(cfg.texts, f"test_fraction must be in [0, 1), found {test_fraction}")
    records = assign_splits(implicit, test_fraction)
    if implicit and str(cfg.explicit_templates) not in ("", "."):
        first = implicit[0]
        targets = load_targets(first.dataset, cfg.catalog)
        records += explicit_records(targets, cfg.explicit_templates, status="approved", reviewer=first.reviewer,
                                    time=first.time, note="explicit template")
    ids = [r.id for r in records]
    if len(set(ids)) != len(ids):
        dup = sorted({i for i in ids if ids.count(i) > 1})
        raise DataError(cfg.texts, f"duplicate texts for one target: {', '.join(dup[:5])}")
    write_records(cfg.out, records)
    return sorted(records, key=lambda r: r.id)


