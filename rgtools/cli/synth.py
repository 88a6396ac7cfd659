"""``rgtools synth``: build a part-aware synthetic dataset in the GraspNet-1Billion layout."""

from __future__ import annotations

import typer

from rgtools.cli.options import command, config_command
from rgtools.synth.dataset import SynthConfig


@command("synth", examples=(
    "rgtools synth --out data/synth",
    "rgtools synth --out data/small --scenes 2 --frames 4 --grasp-points 16 --workers 2",
    "rgtools synth --out data/mine --objects 'meshes/*.obj' --cameras realsense",
    "rgtools synth --out data/gn-size --preset graspnet-size --scenes 2 --workers 2",
    "rgtools check --root data/synth --poses",
))
@config_command(SynthConfig, required=("out",), flags={"object_ids": "--object-ids"})
def synth(cfg: SynthConfig, ctx: typer.Context) -> None:
    """Build a complete GraspNet-1Billion-layout dataset (models, 6D grasp labels, cluttered scenes rendered
    for the kinect and realsense cameras, collision and rect labels, part ground truth) from the built-in
    part-aware object library or from your own meshes. The same seed gives byte-identical files for any number
    of workers."""
    from rgtools.synth import synthesize

    # the options given on the command line win over --preset, even where they repeat a default
    given = {name for name in ctx.params
             if getattr(ctx.get_parameter_source(name), "name", "") in ("COMMANDLINE", "ENVIRONMENT")}
    result = synthesize(cfg.resolved(given))
    typer.echo(f"wrote {result.root}: {result.num_objects} objects, {result.num_scenes} scenes, "
               f"{result.num_frames} frames in {result.total_seconds:.1f} s")
