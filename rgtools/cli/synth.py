"""``rgtools synth``: build a part-aware synthetic dataset in the GraspNet-1Billion layout."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from rgtools.cli import examples


def register(app: typer.Typer) -> None:
    app.command(
        "synth",
        help="Build a complete GraspNet-1Billion-layout dataset (models, 6D grasp labels, cluttered scenes "
        "rendered for the kinect and realsense cameras, collision and rect labels, part ground truth) from "
        "the built-in part-aware object library or from your own meshes. The same seed gives "
        "byte-identical files for any number of workers.",
        epilog=examples(
            "rgtools synth --out data/synth",
            "rgtools synth --out data/small --scenes 2 --frames 4 --grasp-points 16 --workers 2",
            "rgtools synth --out data/mine --objects 'meshes/*.obj' --cameras realsense",
            "rgtools check --root data/synth --poses",
        ),
    )(synth)


def _cameras(value: str) -> tuple[str, ...]:
    return tuple(c.strip() for c in value.split(",") if c.strip())


def synth(
    out: Annotated[Path, typer.Option("--out", help="Dataset root to create.")],
    scenes: Annotated[int, typer.Option("--scenes", help="Number of scenes.")] = 15,
    frames: Annotated[int, typer.Option("--frames", help="Frames per camera and scene.")] = 16,
    seed: Annotated[int, typer.Option("--seed", help="Seed of every random choice.")] = 0,
    objects: Annotated[str | None, typer.Option(
        "--objects", help="Glob of your meshes (metres, watertight; object-level, no parts). "
        "Default: the built-in 24-category library.")] = None,
    cameras: Annotated[str, typer.Option(
        "--cameras", help="Comma-separated cameras: kinect, realsense.")] = "kinect,realsense",
    grasp_points: Annotated[int, typer.Option(
        "--grasp-points", help="Grasp points per object (each labelled over 300×12×4 grasps).")] = 96,
    min_objects: Annotated[int, typer.Option("--min-objects", help="Fewest objects per scene.")] = 4,
    max_objects: Annotated[int, typer.Option("--max-objects", help="Most objects per scene.")] = 10,
    depth_noise: Annotated[bool, typer.Option(
        "--depth-noise", help="Add sensor-like depth noise and holes.")] = False,
    workers: Annotated[int, typer.Option("--workers", help="Processes; 1 = in this process.")] = 1,
    overwrite: Annotated[bool, typer.Option(
        "--overwrite", help="Replace --out if it is a dataset written by rgtools synth.")] = False,
) -> None:
    from rgtools.synth import SynthConfig, synthesize

    cfg = SynthConfig(out=out, scenes=scenes, frames=frames, seed=seed, objects=objects,
                      cameras=_cameras(cameras), grasp_points=grasp_points, min_objects=min_objects,
                      max_objects=max_objects, depth_noise=depth_noise, workers=workers, overwrite=overwrite)
    result = synthesize(cfg)
    typer.echo(f"wrote {result.root}: {result.num_objects} objects, {result.num_scenes} scenes, "
               f"{result.num_frames} frames in {result.total_seconds:.1f} s")
