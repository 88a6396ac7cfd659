"""``rgtools check``: what is present, missing or malformed in a GraspNet-1Billion root."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from rgtools.cli import examples

RootOpt = Annotated[Path, typer.Option("--root", help="Dataset root (holds scenes/, models/, grasp_label/, ...).")]


def register(app: typer.Typer) -> None:
    app.command(
        "check",
        help="Report what is present, missing or malformed in a GraspNet-1Billion dataset root: one line per "
        "problem naming the file, summary counts, exit code 1 if any error. Fast by default (headers only).",
        epilog=examples(
            "rgtools check --root data/graspnet",
            "rgtools check --root data/synth --deep --poses",
            "rgtools check --root data/graspnet --scenes 0-9,100 --json > report.json",
            "rgtools check --root data/graspnet --scenes test_seen",
        ),
    )(check)


def check(
    root: RootOpt,
    scenes: Annotated[str | None, typer.Option(
        "--scenes", help="Scene ids and ranges (0-3,7) or a split name (train, test_seen, ...); default: all.")] = None,
    deep: Annotated[bool, typer.Option("--deep", help="Decode every file completely, not just headers.")] = False,
    poses: Annotated[bool, typer.Option(
        "--poses", help="Check pose invariants: C_0 = I, meta = XML poses, cls_indexes = ids + 1, static scene.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print the report as JSON on stdout.")] = False,
    workers: Annotated[int, typer.Option("--workers", help="Threads checking frames in parallel; 0 = one per CPU with --deep, else 1.")] = 0,
) -> None:
    from rgtools.graspnet import CheckConfig, check_root, parse_scene_ids

    cfg = CheckConfig(root=root, scenes=parse_scene_ids(scenes) if scenes is not None else None,
                      deep=deep, poses=poses, workers=workers)
    report = check_root(cfg)
    if as_json:
        typer.echo(json.dumps(report.to_json(), indent=2))
    else:
        typer.echo(f"rgtools check {report.root}")
        for problem in report.problems:
            typer.echo(str(problem))
        typer.echo(report.summary())
        typer.echo(f"{len(report.errors)} error(s), {len(report.warnings)} warning(s)")
    if not report.ok:
        raise SystemExit(1)
