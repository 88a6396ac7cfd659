"""Deterministic merge of reviewed instruction files.

Reviews arrive as instruction files (one per reviewer, or per review round) whose records carry the reviewer's
``status``. :func:`merge_records` combines them; the result does not depend on the order of the files or of
their lines.

Rules (in this order):

1. **Same id, same record.** Every line with one ``id`` must describe the same target, kind and style and the
   same normalised text; otherwise the id is not stable and the merge stops with a ``file:line`` error.
2. **Decision per id.** Drafts are not reviews. Any ``rejected`` review rejects the record ("one veto");
   otherwise one ``approved`` review approves it; a record with drafts only stays a draft. When both
   ``approved`` and ``rejected`` occur, the id is listed as a *status conflict*.
3. **Split.** If reviews disagree on ``split``, ``test`` wins (a held-out instruction must never leak into
   training) and the id is listed as a *split conflict*.
4. **Merged fields.** ``reviewer``: the reviewers of the deciding reviews, sorted, comma-separated; ``time``: the
   latest of their times; ``note``: their distinct notes, sorted, joined with ``"; "``; ``text``: the spelling of
   the latest deciding review (ties: by reviewer, then text).
5. **Exact duplicates**: approved records of the same target whose normalised texts are equal but whose ids
   differ; the smallest id is kept, the others are dropped and listed.
6. **Near duplicates**: approved records of the same target with a token Jaccard similarity ≥ ``near_jaccard``
   or a :class:`difflib.SequenceMatcher` ratio ≥ ``near_ratio`` of their normalised texts; listed (both kept,
   unless ``drop_near_duplicates``, which drops the larger id).
7. **Ambiguous texts**: the same normalised text approved for different targets; listed, both kept.

Only approved records are written.
"""

from __future__ import annotations

import difflib
import logging
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from rgtools.catalog import MANIFESTS_DIR
from rgtools.errors import DataError
from rgtools.instructions.records import (
    InstructionRecord,
    bundled_instruction_files,
    normalise_text,
    read_records_with_lines,
    time_key,
)

log = logging.getLogger(__name__)

Source = tuple[Path, list[tuple[int, InstructionRecord]]]


@dataclass
class MergeResult:
    """Merged records plus everything a reviewer should look at."""

    records: list[InstructionRecord]
    """Approved records, sorted by id."""
    rejected: list[str] = field(default_factory=list)
    drafts: list[str] = field(default_factory=list)
    status_conflicts: list[dict] = field(default_factory=list)
    split_conflicts: list[dict] = field(default_factory=list)
    exact_duplicates: list[dict] = field(default_factory=list)
    near_duplicates: list[dict] = field(default_factory=list)
    ambiguous: list[dict] = field(default_factory=list)

    def report(self) -> dict:
        """The JSON report (``rgtools instructions merge`` writes it beside the output)."""
        return {
            "approved": len(self.records),
            "rejected": self.rejected,
            "drafts": self.drafts,
            "status_conflicts": self.status_conflicts,
            "split_conflicts": self.split_conflicts,
            "exact_duplicates": self.exact_duplicates,
            "near_duplicates": self.near_duplicates,
            "ambiguous": self.ambiguous,
            "rule": "any rejection rejects; otherwise one approval approves; split conflicts resolve to test",
        }


def _content(rec: InstructionRecord) -> tuple:
    return (rec.dataset, rec.object_id, rec.part, rec.kind, rec.style, normalise_text(rec.text))


def token_jaccard(a: str, b: str) -> float:
    """Jaccard similarity of the word sets of two normalised texts."""
    sa, sb = set(a.split()), set(b.split())
    return len(sa & sb) / len(sa | sb) if sa | sb else 1.0


def _resolve(rec_id: str, reviews: list[InstructionRecord], attr: str, wins: str, otherwise: str,
             conflicts: list[dict]) -> str:
    """``wins`` if any review has it for ``attr``, else ``otherwise`` (rules 2 and 3); a disagreement is listed."""
    values = {getattr(r, attr) for r in reviews}
    resolved = wins if wins in values else otherwise
    if len(values) > 1:
        conflicts.append({"id": rec_id, "resolved": resolved,
                          "reviews": sorted(f"{r.reviewer or '?'}:{getattr(r, attr)}" for r in reviews)})
    return resolved


def merge_records(sources: Sequence[Source], near_jaccard: float = 0.8, near_ratio: float = 0.9,
                  drop_near_duplicates: bool = False, find_near_duplicates: bool = True) -> MergeResult:
    """Merge review files, each given as ``(path, [(line number, record), ...])`` (see module docstring).

    ``find_near_duplicates=False`` skips the pairwise near-duplicate scan (rule 6), which only reports; the
    records returned are the same unless ``drop_near_duplicates``.
    """
    by_id: dict[str, list[tuple[str, InstructionRecord]]] = defaultdict(list)
    first_seen: dict[str, tuple[str, tuple]] = {}
    # Visit sources in a fixed order so the first error reported is the same for any input order.
    ordered = sorted(((str(p), ln, r) for p, rows in sources for ln, r in rows),
                     key=lambda t: (t[2].id, t[0], t[1]))
    for path, lineno, rec in ordered:
        where = f"{path}:{lineno}"
        content = _content(rec)
        if rec.id in first_seen and first_seen[rec.id][1] != content:
            other = first_seen[rec.id][0]
            raise DataError(where, f"record {rec.id} differs from the one at {other} (same id, other target, "
                                   "kind, style or text)")
        first_seen.setdefault(rec.id, (where, content))
        by_id[rec.id].append((where, rec))

    result = MergeResult(records=[])
    approved: list[InstructionRecord] = []
    for rec_id in sorted(by_id):
        reviews = [r for _, r in by_id[rec_id] if r.status != "draft"]
        if not reviews:
            result.drafts.append(rec_id)
            continue
        status = _resolve(rec_id, reviews, "status", "rejected", "approved", result.status_conflicts)
        split = _resolve(rec_id, reviews, "split", "test", "train", result.split_conflicts)
        deciding = sorted((r for r in reviews if r.status == status),
                          key=lambda r: (time_key(r.time), r.time, r.reviewer, r.text))
        merged = deciding[-1].with_(
            status=status, split=split,
            reviewer=",".join(sorted({r.reviewer for r in deciding if r.reviewer})),
            time=deciding[-1].time,  # the latest as a datetime (sorted above), not as a string
            note="; ".join(sorted({r.note for r in deciding if r.note})))
        if status == "rejected":
            result.rejected.append(rec_id)
        else:
            approved.append(merged)

    approved = _drop_exact_duplicates(approved, result)
    if find_near_duplicates or drop_near_duplicates:
        approved = _flag_near_duplicates(approved, result, near_jaccard, near_ratio, drop_near_duplicates)
    result.records = approved
    _flag_ambiguous(result.records, result)
    log.info("merged %d ids: %d approved, %d rejected, %d drafts, %d conflicts", len(by_id), len(result.records),
             len(result.rejected), len(result.drafts), len(result.status_conflicts) + len(result.split_conflicts))
    return result


def _drop_exact_duplicates(records: list[InstructionRecord], result: MergeResult) -> list[InstructionRecord]:
    keep: dict[tuple, InstructionRecord] = {}
    for rec in sorted(records, key=lambda r: r.id):
        key = (rec.target, normalise_text(rec.text))
        if key in keep:
            result.exact_duplicates.append({"id": rec.id, "dup_of": keep[key].id})
        else:
            keep[key] = rec
    return sorted(keep.values(), key=lambda r: r.id)


def _flag_near_duplicates(records: list[InstructionRecord], result: MergeResult, near_jaccard: float,
                          near_ratio: float, drop: bool) -> list[InstructionRecord]:
    groups: dict[tuple, list[InstructionRecord]] = defaultdict(list)
    for rec in records:
        groups[rec.target].append(rec)
    dropped: set[str] = set()
    for target in sorted(groups, key=lambda t: (t[0], t[1], t[2] or "")):
        group = groups[target]
        norms = [normalise_text(r.text) for r in group]
        for i in range(len(group)):
            for j in range(i + 1, len(group)):
                jac = token_jaccard(norms[i], norms[j])
                matcher = difflib.SequenceMatcher(None, norms[i], norms[j], autojunk=False)
                # quick_ratio() bounds ratio() from above: skip the exact ratio when it cannot reach the bar
                if jac >= near_jaccard or (matcher.quick_ratio() >= near_ratio and matcher.ratio() >= near_ratio):
                    result.near_duplicates.append({"id": group[j].id, "similar_to": group[i].id,
                                                   "jaccard": round(jac, 3), "ratio": round(matcher.ratio(), 3)})
                    if drop and group[i].id not in dropped:
                        dropped.add(group[j].id)
    return [r for r in records if r.id not in dropped]


def _flag_ambiguous(records: list[InstructionRecord], result: MergeResult) -> None:
    by_text: dict[tuple, list[InstructionRecord]] = defaultdict(list)
    for rec in records:
        by_text[(rec.dataset, normalise_text(rec.text))].append(rec)
    for key in sorted(by_text):
        targets = {r.target for r in by_text[key]}
        if len(targets) > 1:
            result.ambiguous.append({"text": key[1], "ids": sorted(r.id for r in by_text[key])})


@dataclass(frozen=True)
class MergeConfig:
    """Options of ``rgtools instructions merge``."""

    inputs: tuple[Path, ...]
    """Reviewed instruction files (any order: the output does not depend on it)."""
    out: Path
    """Merged file: approved records only, sorted by id."""
    report: Path | None = None
    """JSON report of conflicts and duplicates (default: ``<out>.report.json``)."""
    catalog: Path | None = None
    """Catalog to check targets against (default: the bundled one of each record's dataset)."""
    near_jaccard: float = 0.8
    """Token-Jaccard similarity at or above which two texts of one target are near duplicates."""
    near_ratio: float = 0.9
    """difflib ratio at or above which two texts of one target are near duplicates."""
    drop_near_duplicates: bool = False
    """Drop the larger id of each near-duplicate pair instead of only listing it."""

    def validate(self) -> None:
        from rgtools.errors import ConfigError

        if not self.inputs:
            raise ConfigError("merge: give at least one input file")
        for path in self.inputs:
            if not Path(path).is_file():
                raise ConfigError(f"merge: input {path} does not exist")
        if Path(self.out).is_dir() or Path(self.report_path).is_dir():
            raise ConfigError(f"-o: {self.out} is a folder; give the merged file's path (e.g. {self.out}/merged.jsonl)")
        if Path(self.out).resolve() in {Path(p).resolve() for p in self.inputs}:
            raise ConfigError(f"-o: {self.out} is also an input; write the merge to a new file")
        for name in ("near_jaccard", "near_ratio"):
            value = getattr(self, name)
            if not 0 < value <= 1:
                raise ConfigError(f"--{name.replace('_', '-')}: expected a number in (0, 1], found {value}")

    @property
    def report_path(self) -> Path:
        return self.report or self.out.with_name(self.out.name.removesuffix(".jsonl") + ".report.json")


def merge_files(cfg: MergeConfig) -> MergeResult:
    """Read, check and merge ``cfg.inputs``; write the approved records and the report.

    Every input is read and every record's target checked before anything is written, so a malformed line or
    an unknown object or part raises a ``file:line`` :class:`DataError` and leaves no output.
    """
    from rgtools.fileio import write_json
    from rgtools.instructions.records import read_records_with_lines, write_records
    from rgtools.instructions.validate import check_known_targets

    cfg.validate()
    sources = [(Path(p), read_records_with_lines(p)) for p in sorted(cfg.inputs, key=str)]
    check_known_targets(sources, cfg.catalog)
    result = merge_records(sources, cfg.near_jaccard, cfg.near_ratio, cfg.drop_near_duplicates)
    report = result.report()
    report["inputs"] = sorted(Path(p).name for p in cfg.inputs)
    write_records(cfg.out, result.records)
    write_json(cfg.report_path, report)
    return result


def load_approved(paths: str | Path | Sequence[str | Path] | None, dataset: str) -> list[InstructionRecord]:
    """Approved records of ``dataset`` from ``paths`` (default: the bundled files), merged and sorted by id.

    Several files are combined with the merge rule of :func:`merge_records` (one
    rejection of a record wins), so reviews split over files work as they do in ``rgtools instructions merge``.
    The export stage attaches these to frames by :attr:`InstructionRecord.target`.
    """
    if paths is None or (not isinstance(paths, (str, Path)) and len(paths) == 0):
        files = bundled_instruction_files(dataset)
        if not files:
            raise DataError(MANIFESTS_DIR / dataset, "no bundled instruction files (instructions*.jsonl)")
    else:
        files = [Path(paths)] if isinstance(paths, (str, Path)) else [Path(p) for p in paths]
    sources = [(f, read_records_with_lines(f)) for f in files]
    result = merge_records(sources, find_near_duplicates=False)
    return [r for r in result.records if r.dataset == dataset]
