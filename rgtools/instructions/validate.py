"""Validation of instruction files: known targets, name leaks, explicit names, coverage.

Checks (errors unless marked):

- every line is a valid record (:func:`rgtools.instructions.records.read_records`); ids are unique in a file;
- the object id is in the dataset's catalog and the part is one of its parts;
- a reviewed record (approved or rejected) names its reviewer;
- an **implicit** record contains none of its object's names, category, brands or synonyms, nor (for a part
  target) the part's name or synonyms, in any plural, hyphenated or joined spelling (:mod:`.lexicon`);
- an **explicit** record names its object (a name, synonym or the category) and, for a part target, the part;
- the same normalised text is not approved for two different targets;
- **coverage**: every object of the instruction set and each of its parts has at least ``min_per_kind`` approved
  implicit questions and as many approved implicit instructions (over all files given, per dataset);
- warnings: an implicit record names another object of the catalog; a question without ``?`` or an instruction
  with one; fewer than 3 or more than 40 words; an id that differs from :func:`.records.record_id`; a target
  without a held-out test instruction.
"""

from __future__ import annotations

import logging
from collections import Counter, defaultdict
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from rgtools.errors import DataError
from rgtools.instructions.lexicon import TermMatcher
from rgtools.instructions.records import InstructionRecord, normalise_text, read_records_with_lines, record_id
from rgtools.instructions.targets import DatasetTargets, load_targets

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Issue:
    path: str
    line: int | None
    message: str

    def __str__(self) -> str:
        return f"{self.path}:{self.line}: {self.message}" if self.line else f"{self.path}: {self.message}"


@dataclass
class ValidationReport:
    errors: list[Issue] = field(default_factory=list)
    warnings: list[Issue] = field(default_factory=list)
    num_records: int = 0

    @property
    def ok(self) -> bool:
        return not self.errors


class TargetChecker:
    """Per-dataset matchers, built once."""

    def __init__(self, targets: DatasetTargets):
        self.targets = targets
        self._cache: dict[tuple, TermMatcher] = {}

    def _matcher(self, key: tuple, terms) -> TermMatcher:
        if key not in self._cache:
            self._cache[key] = TermMatcher(terms)
        return self._cache[key]

    def banned(self, object_id: int, part: str | None) -> TermMatcher:
        terms = self.targets.lexicon[object_id]
        words = terms.object_terms() | (terms.part_terms(part) if part else set())
        return self._matcher(("banned", object_id, part), words)

    def naming(self, object_id: int) -> TermMatcher:
        return self._matcher(("naming", object_id), self.targets.lexicon[object_id].naming_terms())

    def part_naming(self, object_id: int, part: str) -> TermMatcher:
        return self._matcher(("part", object_id, part), self.targets.lexicon[object_id].part_terms(part))

    def others(self, object_id: int) -> TermMatcher:
        names = {n for oid, t in self.targets.lexicon.objects.items() if oid != object_id for n in t.names}
        names -= self.targets.lexicon[object_id].object_terms()
        return self._matcher(("others", object_id), names)


def check_record(rec: InstructionRecord, checker: TargetChecker) -> tuple[list[str], list[str]]:
    """Errors and warnings of one record (messages without the ``file:line`` prefix)."""
    errors: list[str] = []
    warnings: list[str] = []
    targets = checker.targets
    if rec.object_id not in targets.catalog:
        return [f"unknown object id {rec.object_id} in the {rec.dataset} catalog"], []
    obj = targets.catalog[rec.object_id]
    if rec.part is not None and rec.part not in obj.parts:
        return [f"unknown part {rec.part!r} of {targets.describe(rec.object_id, None)}; "
                f"its parts are {obj.parts}"], []
    what = targets.describe(rec.object_id, rec.part)
    if rec.status != "draft" and not rec.reviewer:
        errors.append(f"{rec.status} record {rec.id} has no reviewer")
    if rec.style == "implicit":
        leaks = checker.banned(rec.object_id, rec.part).find(rec.text)
        if leaks:
            errors.append(f"implicit {rec.kind} names its target {what}: {', '.join(repr(w) for w in leaks)}")
        others = checker.others(rec.object_id).find(rec.text)
        if others:
            warnings.append(f"implicit {rec.kind} for {what} names other objects: {', '.join(others)}")
    else:
        if not checker.naming(rec.object_id).find(rec.text):
            errors.append(f"explicit {rec.kind} does not name its object {what}")
        if rec.part is not None and not checker.part_naming(rec.object_id, rec.part).find(rec.text):
            errors.append(f"explicit {rec.kind} does not name its part {what}")
    ends_q = rec.text.rstrip().endswith("?")
    if rec.kind == "question" and not ends_q:
        warnings.append("question does not end with '?'")
    if rec.kind == "instruction" and ends_q:
        warnings.append("instruction ends with '?'")
    num_words = len(rec.text.split())
    if not 3 <= num_words <= 40:
        warnings.append(f"text has {num_words} words (expected 3–40)")
    if rec.id != record_id(rec.dataset, rec.object_id, rec.part, rec.kind, rec.style, rec.text):
        warnings.append(f"id {rec.id} is not the content id "
                        f"{record_id(rec.dataset, rec.object_id, rec.part, rec.kind, rec.style, rec.text)}")
    return errors, warnings


def validate_files(paths: Sequence[str | Path], catalog_path: str | Path | None = None,
                   lexicon_path: str | Path | None = None, min_per_kind: int = 5,
                   coverage: bool = True) -> ValidationReport:
    """Validate instruction files (see the module docstring); returns every issue found, in file order."""
    report = ValidationReport()
    checkers: dict[str, TargetChecker] = {}
    approved_texts: dict[tuple[str, str], tuple[tuple, str]] = {}
    counts: dict[str, Counter] = defaultdict(Counter)
    has_test: dict[str, set] = defaultdict(set)
    first_file: dict[str, str] = {}
    for path in paths:
        path = str(path)
        try:
            rows = read_records_with_lines(path)
        except DataError as exc:
            report.errors.append(Issue(str(exc.path), None, exc.problem))
            continue
        if not rows:  # an empty file would otherwise pass (no dataset, so no coverage check either)
            report.errors.append(Issue(path, None, "no instruction records (the file is empty)"))
            continue
        seen_ids: dict[str, int] = {}
        for lineno, rec in rows:
            report.num_records += 1
            if rec.dataset not in checkers:
                checkers[rec.dataset] = TargetChecker(load_targets(rec.dataset, catalog_path, lexicon_path))
            first_file.setdefault(rec.dataset, path)
            if rec.id in seen_ids:
                report.errors.append(Issue(path, lineno, f"duplicate id {rec.id} (also on line {seen_ids[rec.id]})"))
            seen_ids.setdefault(rec.id, lineno)
            errors, warnings = check_record(rec, checkers[rec.dataset])
            report.errors.extend(Issue(path, lineno, m) for m in errors)
            report.warnings.extend(Issue(path, lineno, m) for m in warnings)
            if errors or rec.status != "approved":
                continue
            key = (rec.dataset, normalise_text(rec.text))
            if key in approved_texts and approved_texts[key][0] != rec.target:
                report.errors.append(Issue(path, lineno, f"the same text is approved for another target "
                                                         f"({approved_texts[key][1]})"))
            approved_texts.setdefault(key, (rec.target, f"{path}:{lineno}"))
            if rec.style == "implicit":
                counts[rec.dataset][(rec.object_id, rec.part, rec.kind)] += 1
                if rec.split == "test":
                    has_test[rec.dataset].add((rec.object_id, rec.part))
    if coverage:
        for dataset, checker in sorted(checkers.items()):
            for object_id, part in checker.targets.targets(covered_only=True):
                what = checker.targets.describe(object_id, part)
                for kind in ("question", "instruction"):
                    n = counts[dataset][(object_id, part, kind)]
                    if n < min_per_kind:
                        report.errors.append(Issue(first_file[dataset], None, f"coverage: {what} has {n} approved "
                                                   f"implicit {kind}s, expected at least {min_per_kind}"))
                if (object_id, part) not in has_test[dataset]:
                    report.warnings.append(Issue(first_file[dataset], None,
                                                 f"coverage: {what} has no held-out test instruction"))
    log.info("validated %d records: %d errors, %d warnings", report.num_records, len(report.errors),
             len(report.warnings))
    return report


def check_known_targets(sources: Sequence[tuple[Path, list[tuple[int, InstructionRecord]]]],
                        catalog_path: str | Path | None = None) -> None:
    """Raise a ``file:line`` :class:`DataError` for the first record of an unknown object or part."""
    loaded: dict[str, DatasetTargets] = {}
    for path, rows in sources:
        for lineno, rec in rows:
            if rec.dataset not in loaded:
                loaded[rec.dataset] = load_targets(rec.dataset, catalog_path)
            targets = loaded[rec.dataset]
            if not targets.has_target(rec.object_id, rec.part):
                raise DataError(f"{path}:{lineno}", f"unknown target {targets.describe(rec.object_id, rec.part)}")


@dataclass(frozen=True)
class ValidateConfig:
    """Options of ``rgtools instructions validate``."""

    files: tuple[Path, ...]
    """Instruction files to check together (coverage counts over all of them)."""
    catalog: Path | None = None
    """Catalog (default: the bundled one of each record's dataset)."""
    lexicon: Path | None = None
    """Lexicon (default: the bundled one of each record's dataset)."""
    min_per_kind: int = 5
    """Approved implicit questions, and instructions, required per object and per part."""
    coverage: bool = True
    """Check coverage (off for partial files such as one reviewer's batch)."""
    strict: bool = False
    """Fail on warnings too."""

    def validate(self) -> None:
        from rgtools.errors import ConfigError

        if not self.files:
            raise ConfigError("validate: give at least one instruction file")
        if self.min_per_kind < 0:
            raise ConfigError(f"--min-per-kind: expected a count >= 0, found {self.min_per_kind}")


def run_validation(cfg: ValidateConfig) -> ValidationReport:
    """Validate ``cfg.files``; the report's ``ok`` is False on an error (or a warning with ``strict``)."""
    cfg.validate()
    report = validate_files(cfg.files, cfg.catalog, cfg.lexicon, cfg.min_per_kind, cfg.coverage)
    if cfg.strict and report.warnings:
        report.errors.extend(Issue(w.path, w.line, f"(strict) {w.message}") for w in report.warnings)
    return report


@dataclass(frozen=True)
class ReviewConfig:
    """Options of ``rgtools instructions review`` (a first, automatic review pass)."""

    drafts: Path
    """Draft records (e.g. the output of ``generate``)."""
    out: Path
    """The review file to write (one per reviewer; merge combines them)."""
    reviewer: str
    """Name recorded as the reviewer of every decision made."""
    approve_valid: bool = False
    """Approve the records that pass every check (otherwise they stay drafts for a person to decide)."""
    time: str = ""
    """ISO 8601 review time (default: now); fix it for reproducible files."""
    catalog: Path | None = None
    """Catalog (default: the bundled one of each record's dataset)."""
    lexicon: Path | None = None
    """Lexicon (default: the bundled one of each record's dataset)."""

    def validate(self) -> None:
        from datetime import datetime

        from rgtools.errors import ConfigError

        if not self.reviewer.strip():
            raise ConfigError("--reviewer: a reviewer name is required")
        if Path(self.out).resolve() == Path(self.drafts).resolve():
            raise ConfigError(f"-o: {self.out} is the drafts file; write the review to a new file")
        if self.time:
            try:
                datetime.fromisoformat(self.time)
            except ValueError as exc:
                raise ConfigError(f"--time: expected an ISO 8601 time, found {self.time!r}") from exc


def auto_review(cfg: ReviewConfig) -> list[InstructionRecord]:
    """Reject every draft that fails a check (the reason goes into ``note``), optionally approve the rest.

    Records that already carry a decision are copied unchanged. Returns the records written to ``cfg.out``.
    """
    from datetime import UTC, datetime

    from rgtools.instructions.records import write_records

    cfg.validate()
    time = cfg.time or datetime.now(UTC).isoformat(timespec="seconds")
    checkers: dict[str, TargetChecker] = {}
    out = []
    for _, rec in read_records_with_lines(cfg.drafts):
        if rec.status != "draft":
            out.append(rec)
            continue
        if rec.dataset not in checkers:
            checkers[rec.dataset] = TargetChecker(load_targets(rec.dataset, cfg.catalog, cfg.lexicon))
        errors, _ = check_record(rec.with_(reviewer=cfg.reviewer), checkers[rec.dataset])
        if errors:
            note = "; ".join(filter(None, [rec.note, "auto-rejected: " + "; ".join(errors)]))
            out.append(rec.with_(status="rejected", reviewer=cfg.reviewer, time=time, note=note))
        elif cfg.approve_valid:
            out.append(rec.with_(status="approved", reviewer=cfg.reviewer, time=time))
        else:
            out.append(rec)
    write_records(cfg.out, out)
    return sorted(out, key=lambda r: r.id)
