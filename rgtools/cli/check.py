"""``rgtools check``: what is present, missing or malformed in a GraspNet-1Billion root."""

from __future__ import annotations

import json
from typing import Annotated

import typer

from rgtools.cli.options import command, config_command
from rgtools.graspnet.check import CheckConfig


@command("check", examples=(
    "rgtools check --root data/graspnet",
    "rgtools check --root data/synth --deep --poses",
    "rgtools check --root data/graspnet --scenes 0-9,100 --json > report.json",
    "rgtools check --root data/graspnet --scenes test_seen",
))
@config_command(CheckConfig, required=("root",))
def check(
    cfg: CheckConfig,
    as_json: Annotated[bool, typer.Option("--json", help="Print the report as JSON on stdout.")] = False,
) -> None:
    """Report what is present, missing or malformed in a GraspNet-1Billion dataset root: one line per problem
    naming the file, summary counts, exit code 1 if any error. Fast by default (headers, and the small
    meta/XML/camera files decoded: NaN, non-rigid poses, zero focal lengths); --deep decodes everything."""
    from rgtools.graspnet import check_root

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
