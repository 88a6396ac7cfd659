"""``rgtools export``: WebDataset training shards (or Cornell grasp files) from a root, its labels and instructions."""

from __future__ import annotations

import json
from typing import Annotated

import typer

from rgtools.cli.options import command, config_command
from rgtools.export.pipeline import ExportConfig


@command("export", examples=(
    "rgtools export --root data/synth --out shards/synth",
    "rgtools export --root data/graspnet --out shards/rg --executor process --workers 16",
    "rgtools export --root data/graspnet --out shards/rg --executor ray --address auto",
    "rgtools export --root data/synth --out shards/synth --instructions reviewed.jsonl --split test",
    "rgtools export --root data/synth --out shards/synth --scenes 0-19 --test-scenes 18,19 --rgb-format png",
    "rgtools export --root data/synth --out cornell/synth --format cornell --cornell-level part",
    "rgtools export --root data/synth --out cornell/synth --format cornell --cornell-size 640,480 "
    "--cornell-raw-depth",
))
@config_command(ExportConfig, required=("root", "out"), flags={"splits": "--split"}, helps={
    "overwrite": "Rewrite complete shards instead of verifying and keeping them."})
def export_command(
    config: ExportConfig,
    as_json: Annotated[bool, typer.Option("--json", help="Print the manifest's counts as JSON.")] = False,
) -> None:
    """Write training shards: one WebDataset sample per frame (RGB, uint16 depth, instance and part masks,
    rect and 6D grasps with part ids, camera, targets and instruction ids), a JSONL side index and a manifest
    with the sha256 of every shard. Byte-identical for any executor and worker count; reruns resume (complete
    shards are verified and kept)."""
    from rgtools.export import export

    manifest = export(config)
    if as_json:
        typer.echo(json.dumps(manifest["counts"], indent=2, sort_keys=True))
        return
    typer.echo(f"rgtools export {config.format} → {config.out}")
    for name, counts in manifest["counts"].items():
        line = ", ".join(f"{counts[k]} {k}" for k in ("frames", "shards", "targets", "samples", "images", "rects")
                         if k in counts)
        typer.echo(f"  {name}: {line}")
