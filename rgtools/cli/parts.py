"""``rgtools parts``: batch commands on part annotations (import ground truth, export PLY, stats, status)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from rgtools.cli.options import add_commands, command, config_command
from rgtools.parts.commands import ExportConfig, ImportConfig, StatusConfig

RootOpt = Annotated[Path, typer.Option("--root", help="Dataset root (holds models/, parts_gt/, catalog.json).")]
WorkspaceOpt = Annotated[Path | None, typer.Option(
    "--workspace", help="Workspace folder; default `<root parent>/<root name>.rgtools`.")]


def register(app: typer.Typer) -> None:
    group = typer.Typer(
        name="parts", no_args_is_help=True,
        help="Part annotations in `<workspace>/parts/%03d/`: import ground truth, export PLY, statistics, review "
        "status.")
    add_commands(group, __name__)
    app.add_typer(group, name="parts")


@command("import-gt", examples=(
    "rgtools parts import-gt --root data/synth",
    "rgtools parts import-gt --root data/synth --objects 0-3 --num-points 50000 --overwrite",
))
@config_command(ImportConfig, required=("root",))
def import_gt(cfg: ImportConfig) -> None:
    """Import `<root>/parts_gt/%03d.npz` face labels as annotations with status "auto"."""
    from rgtools.parts import run_import

    done = run_import(cfg)
    typer.echo(f"imported part ground truth for {len(done)} object(s): {', '.join(f'{i:03d}' for i in done)}")


@command("export-ply", examples=(
    "rgtools parts export-ply --root data/synth --out labels_ply",
    "rgtools parts export-ply --root data/synth --out labels_ply --objects 2 --usable-only",
))
@config_command(ExportConfig, required=("root", "out"))
def export_ply(cfg: ExportConfig) -> None:
    """Write annotation points as binary PLY with x y z (nx ny nz) and a `label` field (0 = unlabelled)."""
    from rgtools.parts import run_export

    written = run_export(cfg)
    typer.echo(f"wrote {len(written)} PLY file(s) to {cfg.out}")


@command("stats", examples=(
    "rgtools parts stats --root data/synth",
    "rgtools parts stats --root data/synth --json > parts_stats.json",
))
def stats(
    root: RootOpt,
    workspace: WorkspaceOpt = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON rows instead of a table.")] = False,
) -> None:
    """Status, labelled fraction and points per part of every object."""
    from rgtools.parts import workspace_stats
    from rgtools.workspace import Workspace

    rows = workspace_stats(root, Workspace.for_root(root, workspace))
    if as_json:
        typer.echo(json.dumps(rows, indent=2, ensure_ascii=False))
        return
    typer.echo(f"{'id':>3}  {'name':<18} {'status':<12} {'points':>8} {'labelled':>8}  parts")
    for r in rows:
        per_part = ", ".join(f"{k} {v}" for k, v in r["parts"].items())
        typer.echo(f"{r['obj_id']:03d}  {str(r['name'] or '')[:18]:<18} {r['status']:<12} {r['points']:>8} "
                   f"{100 * r['labelled']:>7.1f}%  {per_part}")
    counts: dict[str, int] = {}
    for r in rows:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    typer.echo(f"{len(rows)} object(s): " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))


@command("set-status", examples=(
    "rgtools parts set-status --root data/synth --objects 0-23 --status approved --user lead",
    'rgtools parts set-status --root data/synth --objects 4 --status rejected --comment "blade too short"',
))
@config_command(StatusConfig, required=("root", "status", "objects"))
def set_status(cfg: StatusConfig) -> None:
    """Change the review status of several objects (the allowed transitions are checked first)."""
    from rgtools.parts import run_set_status

    done = run_set_status(cfg)
    typer.echo(f"{len(done)} object(s) now {cfg.status}")
