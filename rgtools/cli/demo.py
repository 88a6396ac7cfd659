"""``rgtools demo``: the whole pipeline in one command, ending in an HTML report."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from rgtools.cli import examples


def register(app: typer.Typer) -> None:
    app.command(
        "demo",
        help="Run every stage on the embedded synthetic dataset (or on a GraspNet-1Billion-layout root): "
        "synth → import ground-truth parts → assign → project → instructions → stats → export → train → "
        "eval → HTML report. Resumable: a second run reuses what is done.",
        epilog=examples(
            "rgtools demo",
            "rgtools demo --out data/demo --epochs 2 --model grconvnet --model reasoning-grconvnet",
            "rgtools demo --root /data/graspnet --out runs/graspnet-demo --depth",
        ),
    )(demo)


def demo(
    out: Annotated[Path, typer.Option("--out", help="Output folder for the dataset, shards, runs and report.")] = Path(
        "data/demo"),
    root: Annotated[Path | None, typer.Option(
        "--root", help="Use this GraspNet-1Billion-layout root instead of synthesising one.")] = None,
    workspace: Annotated[Path | None, typer.Option("--workspace", help="Workspace of --root.")] = None,
    scenes: Annotated[int | None, typer.Option("--scenes", help="Synthetic scenes (default: as rgtools synth).")] = None,
    frames: Annotated[int | None, typer.Option(
        "--frames", help="Synthetic frames per camera and scene (default: as rgtools synth).")] = None,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the data and of training.")] = 0,
    instructions: Annotated[list[Path] | None, typer.Option(
        "--instructions", help="Reviewed instruction files (default: the bundled ones).")] = None,
    model: Annotated[list[str] | None, typer.Option(
        "--model", help="Model to train (repeatable); default grconvnet, text-grconvnet, reasoning-grconvnet.")] = None,
    epochs: Annotated[int, typer.Option("--epochs", help="Training epochs per model.")] = 4,
    steps: Annotated[int, typer.Option(
        "--steps-per-epoch", help="Optimiser steps per epoch (0 = the whole training split).")] = 300,
    image_size: Annotated[int, typer.Option("--image-size", help="Input crop size in pixels.")] = 128,
    channels: Annotated[int, typer.Option("--channels", help="GR-ConvNet channel width.")] = 8,
    depth: Annotated[bool, typer.Option("--depth", help="Feed depth to the grasp module too.")] = False,
    workers: Annotated[int, typer.Option("--workers", help="Processes for parallel stages (0 = all cores).")] = 0,
) -> None:
    from rgtools.demo import DEFAULT_MODELS, DemoConfig, run_demo

    cfg = DemoConfig(out=out, root=root, workspace=workspace, scenes=scenes, frames=frames, seed=seed,
                     instructions=list(instructions or []), models=tuple(model or DEFAULT_MODELS), epochs=epochs,
                     max_steps_per_epoch=steps, image_size=image_size, channels=channels,
                     depth=depth, workers=workers)
    result = run_demo(cfg)
    typer.echo("\nStage times:")
    for stage, seconds in result.stage_seconds.items():
        typer.echo(f"  {stage:<28} {seconds:7.1f} s")
    typer.echo(f"  {'total':<28} {sum(result.stage_seconds.values()):7.1f} s")
    table = Path(result.report).parent.parent / "eval" / "table3.md"
    if table.is_file():
        typer.echo("\n" + table.read_text())
    typer.echo(f"Report: {result.report}")
