"""``rgtools assign / project / stats``: the part-level annotation pipeline (docs/parts-pipeline.md)."""

from __future__ import annotations

from pathlib import Path

import typer

from rgtools.assign import AssignConfig
from rgtools.cli.options import command, config_command
from rgtools.project import ProjectConfig
from rgtools.stats import StatsConfig


def _report_without_parts(root: Path, obj_ids: list[int]) -> None:
    """One line naming the objects that stay object-level only: ``"... : 16 soup can, 17 ball"``."""
    from rgtools.catalog import catalog_for_root

    if obj_ids:
        catalog = catalog_for_root(root)
        typer.echo("objects without usable part labels (object level only): "
                   + ", ".join(f"{i} {catalog[i].name}" if i in catalog else str(i) for i in obj_ids))


@command("assign", examples=(
    "rgtools assign --root data/synthetic",
    "rgtools assign --root data/graspnet --workspace ws --margin 0.003 --objects 0-20",
))
@config_command(AssignConfig, required=("root",))
def assign(cfg: AssignConfig) -> None:
    """Assign every grasp of each part-labelled object to its nearest part (grasp point and grasp centre);
    write `<ws>/assign/%03d.npz` and a report of ambiguous grasps and parts without grasps."""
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
    _report_without_parts(root, report.objects_without_parts)


@command("project", examples=(
    "rgtools project --root data/synthetic --workers 2",
    "rgtools project --root data/graspnet --fric-thresh 0.2 --min-mask-area 300 --drop-objects 12,19",
    "rgtools project --root data/graspnet --scenes 0-9 --cameras kinect",
    "rgtools project --root data/graspnet --rect-rule graspnet",
    "rgtools project --root data/graspnet --workers 16 --executor ray --address HEAD_IP:6379",
))
@config_command(ProjectConfig, required=("root",))
def project(cfg: ProjectConfig) -> None:
    """Per scene / camera / frame: part masks, part rect grasps and part 6D grasps with quality filters; write
    `<ws>/frames/scene_%04d/<cam>/%04d.npz` (resumable, parallel). Each object's grasp candidates (the label
    entries that pass --fric-thresh) are gathered once into `<ws>/candidates/%03d.npz` first."""
    from rgtools.project import run_project

    root = cfg.root
    report = run_project(cfg)
    typer.echo(f"project: {report.frames_written} frame(s) written, {report.frames_skipped} up to date; "
               f"objects with parts: {len(report.objects_with_parts)}")
    _report_without_parts(root, report.objects_without_parts)


@command("stats", examples=(
    "rgtools stats --root data/synthetic",
    "rgtools stats --root data/synthetic --instructions manifests/synthetic/instructions.jsonl",
))
@config_command(StatsConfig, required=("root",))
def stats(cfg: StatsConfig) -> None:
    """The paper's object and part statistics table and dataset row as Markdown + CSV, with PNG plots, in
    `<ws>/stats/`."""
    from rgtools.stats import run_stats, stats_tables
    from rgtools.workspace import Workspace

    root, workspace = cfg.root, cfg.workspace
    result = run_stats(cfg)
    header, rows = stats_tables(result)["dataset"]
    typer.echo("  ".join(f"{h}: {v}" for h, v in zip(header, rows[0], strict=True)))
    typer.echo(f"tables and plots in {Workspace.for_root(root, workspace).stats_dir}")
