"""``rgtools assign / project / stats``: the part-level annotation pipeline (docs/parts-pipeline.md)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from rgtools.cli import examples
from rgtools.errors import ConfigError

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


def assign(
    root: RootOpt,
    workspace: WorkspaceOpt = None,
    margin: Annotated[float, typer.Option(
        "--margin", help="Metres: report a grasp as ambiguous when its two nearest parts are this close.")] = 0.005,
    objects: Annotated[str | None, typer.Option("--objects", help="Object ids, e.g. 0,3,5-7; default all.")] = None,
    workers: Annotated[int, typer.Option("--workers", help="Threads for the KD-tree queries (-1 = all).")] = 1,
    force: ForceOpt = False,
) -> None:
    from rgtools.assign import AssignConfig, run_assign

    cfg = AssignConfig(root=root, workspace=workspace, margin=margin, objects=_ids(objects, "--objects"),
                       workers=workers, force=force)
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


def project(
    root: RootOpt,
    workspace: WorkspaceOpt = None,
    fric_thresh: Annotated[float, typer.Option(
        "--fric-thresh", help="Keep 6D grasps with friction coefficient 0 < mu <= this.")] = 0.4,
    min_mask_area: Annotated[int, typer.Option(
        "--min-mask-area", help="Pixels: drop objects whose visible mask is smaller.")] = 100,
    min_part_area: Annotated[int, typer.Option(
        "--min-part-area", help="Pixels: parts with a smaller visible mask get no pixels and no rects.")] = 20,
    drop_objects: Annotated[str | None, typer.Option(
        "--drop-objects", help="Object ids to drop everywhere (no semantic information), e.g. 12,19.")] = None,
    max_grasps_per_part: Annotated[int, typer.Option(
        "--max-grasps-per-part", help="6D grasps stored per object part and frame (<= 0: all).")] = 256,
    scenes: Annotated[str | None, typer.Option(
        "--scenes", help="Scene ids and ranges (0-3,7) or a split name; default all.")] = None,
    cameras: Annotated[str | None, typer.Option("--cameras", help="kinect, realsense or both (comma list).")] = None,
    workers: Annotated[int, typer.Option("--workers", help="Processes.")] = 1,
    force: ForceOpt = False,
) -> None:
    from rgtools.graspnet import parse_scene_ids
    from rgtools.project import ProjectConfig, run_project

    cfg = ProjectConfig(
        root=root, workspace=workspace, fric_thresh=fric_thresh, min_mask_area=min_mask_area,
        min_part_area=min_part_area, drop_objects=_ids(drop_objects, "--drop-objects") or [],
        max_grasps_per_part=max_grasps_per_part,
        scenes=list(parse_scene_ids(scenes)) if scenes is not None else None,
        cameras=[c.strip() for c in cameras.split(",") if c.strip()] if cameras else None,
        workers=workers, force=force)
    report = run_project(cfg)
    typer.echo(f"project: {report.frames_written} frame(s) written, {report.frames_skipped} up to date; "
               f"objects with parts: {len(report.objects_with_parts)}")
    if report.objects_without_parts:
        typer.echo("objects without usable part labels (object level only): "
                   + _named(root, report.objects_without_parts))


def stats(
    root: RootOpt,
    workspace: WorkspaceOpt = None,
    instructions: Annotated[Path | None, typer.Option(
        "--instructions", help="Instruction JSONL (records with id, object_id, part, ...).")] = None,
    plots: Annotated[bool, typer.Option("--plots/--no-plots", help="Write PNG plots.")] = True,
) -> None:
    from rgtools.stats import StatsConfig, run_stats, stats_tables
    from rgtools.workspace import Workspace

    result = run_stats(StatsConfig(root=root, workspace=workspace, instructions=instructions, plots=plots))
    header, rows = stats_tables(result)["dataset"]
    typer.echo("  ".join(f"{h}: {v}" for h, v in zip(header, rows[0], strict=True)))
    typer.echo(f"tables and plots in {Workspace.for_root(root, workspace).stats_dir}")
