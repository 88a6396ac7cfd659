"""``rgtools export``: WebDataset training shards (or Cornell grasp files) from a root, its labels and instructions."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from rgtools.cli import examples


def register(app: typer.Typer) -> None:
    app.command(
        "export",
        help="Write training shards: one WebDataset sample per frame (RGB, uint16 depth, instance and part masks, "
        "rect and 6D grasps with part ids, camera, targets and instruction ids), a JSONL side index and a "
        "manifest with the sha256 of every shard. Byte-identical for any executor and worker count; reruns "
        "resume (complete shards are verified and kept).",
        epilog=examples(
            "rgtools export --root data/synth --out shards/synth",
            "rgtools export --root data/graspnet --out shards/rg --executor process --workers 16",
            "rgtools export --root data/graspnet --out shards/rg --executor ray --address auto",
            "rgtools export --root data/synth --out shards/synth --instructions reviewed.jsonl --split test",
            "rgtools export --root data/synth --out shards/synth --scenes 0-19 --test-scenes 18,19 --rgb-format png",
            "rgtools export --root data/synth --out cornell/synth --format cornell --cornell-level part",
        ),
    )(export_command)


def _split_list(values: list[str] | None) -> tuple[str, ...]:
    if not values:
        return ("train", "test")
    return tuple(s.strip() for v in values for s in v.split(",") if s.strip())


def export_command(
    root: Annotated[Path, typer.Option("--root", help="Dataset root (GraspNet-1Billion layout).")],
    out: Annotated[Path, typer.Option("--out", help="Output folder for shards, index and manifest.")],
    workspace: Annotated[Path | None, typer.Option(
        "--workspace", help="Workspace with the per-frame part labels (default: ROOT.rgtools beside the root).")] = None,
    instructions: Annotated[list[Path] | None, typer.Option(
        "--instructions", help="Reviewed instruction JSONL file (repeatable; default: the bundled files).")] = None,
    split: Annotated[list[str] | None, typer.Option(
        "--split", help="Split(s) to write: train, test or train,test (default: both).")] = None,
    scenes: Annotated[str | None, typer.Option(
        "--scenes", help="Scenes to use, e.g. 0-99 (default: the first 100 present, as in the paper).")] = None,
    test_scenes: Annotated[str | None, typer.Option(
        "--test-scenes", help="Test scenes (default: the last 10 % of the used scenes, at least one).")] = None,
    cameras: Annotated[str | None, typer.Option(
        "--cameras", help="Cameras, e.g. kinect or kinect,realsense (default: all present).")] = None,
    executor: Annotated[str, typer.Option("--executor", help="serial, process or ray.")] = "process",
    workers: Annotated[int | None, typer.Option(
        "--workers", help="Worker processes / local Ray CPUs (default: the CPU count).")] = None,
    address: Annotated[str | None, typer.Option(
        "--address", help="Ray cluster: auto (the cluster on this machine) or ray://host:10001; "
        "default: a private local instance.")] = None,
    rgb_format: Annotated[str, typer.Option("--rgb-format", help="RGB member encoding: jpg or png.")] = "jpg",
    jpeg_quality: Annotated[int, typer.Option("--jpeg-quality", help="JPEG quality of the RGB member.")] = 95,
    max_grasps: Annotated[int, typer.Option(
        "--max-grasps", help="At most this many 6D grasps per frame (positive score, best first).")] = 2000,
    frames_per_shard: Annotated[int, typer.Option(
        "--frames-per-shard", help="Frames per shard (the unit of work).")] = 256,
    fmt: Annotated[str, typer.Option("--format", help="webdataset shards, or cornell grasp-rectangle files.")]
    = "webdataset",
    cornell_level: Annotated[str, typer.Option(
        "--cornell-level", help="Cornell export: one image per object target or per part target.")] = "object",
    overwrite: Annotated[bool, typer.Option(
        "--overwrite", help="Rewrite complete shards instead of verifying and keeping them.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print the manifest's counts as JSON.")] = False,
) -> None:
    from rgtools.export import ExportConfig, export

    config = ExportConfig(
        root=root, out=out, workspace=workspace, instructions=list(instructions or []), splits=_split_list(split),
        scenes=scenes, test_scenes=test_scenes,
        cameras=tuple(c.strip() for c in cameras.split(",") if c.strip()) if cameras else None,
        executor=executor, workers=workers, address=address, rgb_format=rgb_format, jpeg_quality=jpeg_quality,
        max_grasps=max_grasps, frames_per_shard=frames_per_shard, format=fmt, cornell_level=cornell_level,
        overwrite=overwrite)
    manifest = export(config)
    if as_json:
        typer.echo(json.dumps(manifest["counts"], indent=2, sort_keys=True))
        return
    typer.echo(f"rgtools export {config.format} → {config.out}")
    for name, counts in manifest["counts"].items():
        line = ", ".join(f"{counts[k]} {k}" for k in ("frames", "shards", "targets", "samples") if k in counts)
        typer.echo(f"  {name}: {line}")
