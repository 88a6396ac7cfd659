"""``rgtools demo``: the whole pipeline in one command, ending in an HTML report."""

from __future__ import annotations

from pathlib import Path

import typer

from rgtools.cli.options import command, config_command
from rgtools.demo import DemoConfig


@command("demo", examples=(
    "rgtools demo",
    "rgtools demo --out data/demo --epochs 2 --model grconvnet --model reasoning-grconvnet",
    "rgtools demo --root /data/graspnet --out runs/graspnet-demo --depth",
))
@config_command(DemoConfig, flags={"models": "--model", "max_steps_per_epoch": "--steps-per-epoch"})
def demo(cfg: DemoConfig) -> None:
    """Run every stage on the embedded synthetic dataset (or on a GraspNet-1Billion-layout root): synth →
    import ground-truth parts → assign → project → instructions → stats → export → train → eval → HTML report.
    Resumable: a second run reuses what is done."""
    from rgtools.demo import run_demo

    result = run_demo(cfg)
    typer.echo("\nStage times:")
    for stage, seconds in result.stage_seconds.items():
        typer.echo(f"  {stage:<28} {seconds:7.1f} s")
    typer.echo(f"  {'total':<28} {sum(result.stage_seconds.values()):7.1f} s")
    table = Path(result.report).parent.parent / "eval" / "table3.md"
    if table.is_file():
        typer.echo("\n" + table.read_text())
    typer.echo(f"Report: {result.report}")
