"""``rgtools assign / project / stats``: the part-level annotation pipeline (docs/parts-pipeline.md)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from rgtools.assign import AssignConfig
from rgtools.cli.options import config_command, examples
from rgtools.errors import ConfigError
from rgtools.project import ProjectConfig
from rgtools.stats import StatsConfig

RootOpt = Annotated[Path, typer.Option("--root", help="Dataset root (GraspNet-1Billion layout).")]
WorkspaceOpt = Annotated[Path | None, typer.Option(
    "--workspace", help="Workspace folder; default <root parent>/<root name>.rgtools.")]
ForceOpt = Annotated[bool, typer.Option("--force", help="Recompute outputs that are up to date.")]


def _ids(text: str | None, option: str) -> list[int] | None:
    from rgtools.parts import parse_obj_ids

    try:
        return parse_obj_ids(text)
    except ConfigError:
        raise ConfigError(f"{option}: expected object ids like '0,3,5-7', found {text!r}") from None


def _named(root: Path, obj_ids: list[int]) -> str:
    """``"16 soup can, 17 ball"``: ids with their catalog names."""
    from rgtools.catalog import catalog_for_root

    catalog = catalog_for_root(root)
    return ", ".join(f"{i} {catalog[i].name}" if i in catalog else str(i) for i in obj_ids)


def register(app: typer.Typer) -> None:
    app.command(
        "assign",
        help="Assign every grasp of each part-labelled object to its nearest part (grasp point and grasp "
        "centre); write `<ws>/assign/%03d.npz` and a report of ambiguous grasps and parts without grasps.",
        epilog=examples(
            "rgtools assign --root data/synthetic",
            "rgtools assign --root data/graspnet --workspace ws --margin 0.003 --objects 0-20",
        ),
    )(assign)
    app.command(
        "project",
        help="Per scene / camera / frame: part masks, part rect grasps and part 6D grasps with quality "
        "filters; write `<ws>/frames/scene_%04d/<cam>/%04d.npz` (resumable, parallel).",
        epilog=examples(
            "rgtools project --root data/synthetic --workers 2",
            "rgtools project --root data/graspnet --fric-thresh 0.2 --min-mask-area 300 --drop-objects 12,19",
            "rgtools project --root data/graspnet --scenes 0-9 --cameras kinect",
            "rgtools project --root data/graspnet --rect-rule graspnet",
        ),
    )(project)
    app.command(
        "stats",
        help="The paper's object and part statistics table and dataset row as Markdown + CSV, with PNG "
        "plots, in `<ws>/stats/`.",
        epilog=examples(
            "rgtools stats --root data/synthetic",
            "rgtools stats --root data/synthetic --instructions manifests/synthetic/instructions.jsonl",
        ),
    )(stats)


@config_command(AssignConfig, required=("root",))
def assign(cfg: AssignConfig) -> None:
    from rgtools.assign import run_assign

    root = cfg.root
    report = run_assign(cfg)
    for o in report.objects:
        counts = ", ".join(f"{k} {v:,}" for k, v in o.grasp_counts.items() if k != "none")
        note = " (up to date)" if o.skipped else ""
        typer.echo(f"{o.obj_id:3d} {o.name}: {o.num_valid_grasps:,} grasps: {counts}; ambiguous "
                   f"{o.ambiguous_grasps:,}, centre moved part {o.moved_grasps:,}{note}")
        if o.parts_without_grasps:
            typer.echo(f"    parts without grasps: {', '.join(o.parts_without_grasps)}")
    if report.objects_without_parts:
        typer.echo("objects without usable part labels (object level only): "
                   + _named(root, report.objects_without_parts))


@config_command(ProjectConfig, required=("root",))
def project(cfg: ProjectConfig) -> None:
    from rgtools.project import run_project

    root = cfg.root
    report = run_project(cfg)
    typer.echo(f"project: {report.frames_written} frame(s) written, {report.frames_skipped} up to date; "
               f"objects with parts: {len(report.objects_with_parts)}")
    if report.objects_without_parts:
        typer.echo("objects without usable part labels (object level only): "
                   + _named(root, report.objects_without_parts))


@config_command(StatsConfig, required=("root",))
def stats(cfg: StatsConfig) -> None:
    from rgtools.stats import run_stats, stats_tables
    from rgtools.workspace import Workspace

    root, workspace = cfg.root, cfg.workspace
    result = run_stats(cfg)
    header, rows = stats_tables(result)["dataset"]
    typer.echo("  ".join(f"{h}: {v}" for h, v in zip(header, rows[0], strict=True)))
    typer.echo(f"tables and plots in {Workspace.for_root(root, workspace).stats_dir}")
