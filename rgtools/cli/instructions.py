"""``rgtools instructions``: generate, describe, assemble, merge and validate reasoning instructions."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Annotated

import typer

from rgtools.cli.options import add_commands, command, config_command
from rgtools.instructions.assemble import AssembleConfig
from rgtools.instructions.client import DescribeConfig, GenerateConfig
from rgtools.instructions.merge import MergeConfig
from rgtools.instructions.validate import ReviewConfig

CatalogOpt = Annotated[Path | None, typer.Option(
    "--catalog", help="Catalog JSON (default: manifests/<dataset>/catalog.json).")]


def register(app: typer.Typer) -> None:
    group = typer.Typer(
        name="instructions", no_args_is_help=True,
        help="Reasoning instructions: generate drafts with an LLM, assemble reviewed files, merge reviews, validate.",
        context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 120},
        rich_markup_mode="markdown")
    add_commands(group, __name__)
    app.add_typer(group)


def _report_generation(result, out: Path) -> None:
    typer.echo(f"wrote {len(result.records)} draft records to {out} "
               f"({result.requests} requests, {result.cached} cached)")
    if result.failures:
        for failure in result.failures:
            typer.echo(f"failed: {failure}", err=True)
        raise SystemExit(1)


# generate and describe share GenerateConfig's options; describe's prompt is fixed, with its own parameters
_ENDPOINT_FLAGS = {"out": "--out -o", "timeout_s": "--timeout"}


@command("generate", examples=(
    "rgtools instructions generate --base-url http://127.0.0.1:8000/v1 --model Qwen/Qwen2.5-7B-Instruct",
    "rgtools instructions generate --base-url http://127.0.0.1:11434/v1 --model llama3.1 --targets mug "
    "--targets mug/handle --out drafts/mug.jsonl",
    "rgtools instructions generate --base-url https://api.openai.com/v1 --model gpt-4o --dataset graspnet",
))
@config_command(GenerateConfig, flags=_ENDPOINT_FLAGS)
def generate(cfg: GenerateConfig) -> None:
    """Generate draft implicit instructions (5 questions + 5 instructions per target) with any
    OpenAI-compatible endpoint; responses are cached, answers checked against the prompt's schema."""
    from rgtools.instructions.client import generate_instructions

    _report_generation(generate_instructions(cfg), cfg.out)


@command("describe", examples=(
    "rgtools instructions describe --base-url http://127.0.0.1:8000/v1 --model M --out descriptions.json",
))
@config_command(DescribeConfig, flags=_ENDPOINT_FLAGS, exclude=("prompt", "temperature", "seed"))
def describe(cfg: DescribeConfig) -> None:
    """Ask an OpenAI-compatible endpoint for object and part descriptions (function, attributes, uses),
    written as JSON for review before they go into a catalog."""
    from rgtools.instructions.client import generate_descriptions

    result = generate_descriptions(cfg)
    typer.echo(f"wrote descriptions of {len(result)} objects to {cfg.out}")


@command("assemble", examples=(
    "rgtools instructions assemble manifests/synthetic/texts.yaml -o manifests/synthetic/instructions.jsonl",
))
@config_command(AssembleConfig, arguments=("texts",), required=("out",), flags={"out": "--out -o"})
def assemble(
    cfg: AssembleConfig,
    no_explicit: Annotated[bool, typer.Option("--no-explicit", help="Write implicit records only.")] = False,
) -> None:
    """Turn a hand-written texts YAML into a reviewed instruction file: approved implicit records, explicit
    ones from the templates, and a deterministic held-out test split."""
    from rgtools.instructions.assemble import assemble as run

    out = cfg.out
    if no_explicit:
        cfg = dataclasses.replace(cfg, explicit_templates=Path(""))
    records = run(cfg)
    num_test = sum(r.split == "test" for r in records)
    typer.echo(f"wrote {len(records)} records ({num_test} held out for test) to {out}")


@command("merge", examples=(
    "rgtools instructions merge reviews/ann.jsonl reviews/bob.jsonl -o merged.jsonl",
    "rgtools instructions merge reviews/*.jsonl -o merged.jsonl --drop-near-duplicates",
))
@config_command(MergeConfig, arguments=("inputs",), required=("out",), flags={"out": "--out -o"})
def merge(cfg: MergeConfig) -> None:
    """Merge reviewed files deterministically: any rejection wins, conflicts and duplicates are reported, only
    approved records are written."""
    from rgtools.instructions.merge import merge_files

    out = cfg.out
    result = merge_files(cfg)
    typer.echo(f"wrote {len(result.records)} approved records to {out}; report: {cfg.report_path}")
    typer.echo(f"rejected {len(result.rejected)}, drafts {len(result.drafts)}, "
               f"status conflicts {len(result.status_conflicts)}, split conflicts {len(result.split_conflicts)}, "
               f"exact duplicates {len(result.exact_duplicates)}, near duplicates {len(result.near_duplicates)}, "
               f"ambiguous texts {len(result.ambiguous)}")
    for conflict in result.status_conflicts:
        typer.echo(f"conflict: {conflict['id']} -> {conflict['resolved']} ({', '.join(conflict['reviews'])})")


@command("review", examples=(
    "rgtools instructions review drafts/batch1.jsonl --reviewer ann -o reviews/ann.jsonl",
    "rgtools instructions review drafts/batch1.jsonl --reviewer auto --approve-valid -o reviews/auto.jsonl",
))
@config_command(ReviewConfig, arguments=("drafts",), required=("out", "reviewer"), flags={"out": "--out -o"})
def review(cfg: ReviewConfig) -> None:
    """First review pass over drafts: reject every record that fails a check (reason in its note) and, with
    --approve-valid, approve the rest; write the result as one reviewer's file for merge."""
    from collections import Counter

    from rgtools.instructions.validate import auto_review

    out = cfg.out
    counts = Counter(r.status for r in auto_review(cfg))
    typer.echo(f"wrote {out}: {counts['approved']} approved, {counts['rejected']} rejected, "
               f"{counts['draft']} left as drafts")


@command("validate", examples=(
    "rgtools instructions validate manifests/synthetic/instructions.jsonl",
    "rgtools instructions validate merged.jsonl --no-coverage --strict",
    "rgtools instructions validate --bundled graspnet",
))
def validate(
    files: Annotated[list[Path] | None, typer.Argument(help="Instruction files, checked together.")] = None,
    bundled: Annotated[str | None, typer.Option(
        "--bundled", help="Check the instruction files shipped for this dataset (synthetic or graspnet).")] = None,
    catalog: CatalogOpt = None,
    lexicon: Annotated[Path | None, typer.Option(
        "--lexicon", help="Lexicon JSON (default: manifests/<dataset>/lexicon.json).")] = None,
    min_per_kind: Annotated[int, typer.Option(
        "--min-per-kind", help="Approved implicit questions (and instructions) required per target.")] = 5,
    no_coverage: Annotated[bool, typer.Option("--no-coverage", help="Skip the coverage check.")] = False,
    strict: Annotated[bool, typer.Option("--strict", help="Fail on warnings too.")] = False,
    quiet_warnings: Annotated[bool, typer.Option("--no-warnings", help="Do not print warnings.")] = False,
) -> None:
    """Check instruction files: known targets, no name leaks in implicit texts, names in explicit ones,
    coverage (>= 5 approved implicit questions and instructions per object and part). Exit 1 on errors."""
    from rgtools.errors import ConfigError
    from rgtools.instructions.records import bundled_instruction_files
    from rgtools.instructions.validate import ValidateConfig, run_validation

    if bool(files) == bool(bundled):
        raise ConfigError("give instruction FILES or --bundled DATASET (one of the two)")
    files = files or bundled_instruction_files(bundled)
    cfg = ValidateConfig(files=tuple(files), catalog=catalog, lexicon=lexicon, min_per_kind=min_per_kind,
                         coverage=not no_coverage, strict=strict)
    report = run_validation(cfg)
    for issue in report.errors:
        typer.echo(f"{issue}", err=True)
    if not quiet_warnings and not strict:
        for issue in report.warnings:
            typer.echo(f"{issue} (warning)", err=True)
    typer.echo(f"{report.num_records} records: {len(report.errors)} error(s), {len(report.warnings)} warning(s)")
    if not report.ok:
        raise SystemExit(1)
