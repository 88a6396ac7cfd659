"""``rgtools train | eval | predict``: the bundled grasp models on exported shards."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from rgtools.cli import examples
from rgtools.errors import ConfigError

MODEL_NAMES = "grconvnet, text-grconvnet, reasoning-grconvnet or vlm-bbox-grconvnet"


def register(app: typer.Typer) -> None:
    app.command(
        "train",
        help="Train a bundled model on exported shards: GR-ConvNet alone, fused with a frozen text encoder, "
        "with a reasoning backend that generates '[SPT] target [SPT]' (offline MiniLM + GRU, or LLaVA + LoRA), "
        "or the modular bbox baseline. CPU by default, CUDA when present, DDP under torchrun. Writes "
        "model.safetensors, config.json, training_state.pt (for --resume), history.json and loss.png.",
        epilog=examples(
            "rgtools train --data shards/synth --model reasoning-grconvnet --out runs/reasoning",
            "rgtools train --data shards/synth --model reasoning-grconvnet --instructions-per-target 1 "
            "--text-warmup-steps 400 --quality-weight 20 --lr 1e-3 --grad-clip 1",
            "rgtools train --data shards/synth --model text-grconvnet --depth --image-size 112 --channels 16",
            "rgtools train --data shards/synth --model grconvnet --epochs 10 --resume --out runs/grconvnet",
            "rgtools train --data shards/rg --model reasoning-grconvnet --backend llava --llava-path llava-7b/",
            "torchrun --standalone --nproc_per_node 2 --no-python rgtools train --data shards/synth --model grconvnet",
        ),
    )(train_command)
    app.command(
        "eval",
        help="Evaluate trained models (--ckpt, repeatable) or another model's predictions (--predictions JSONL) "
        "with the rectangle metric (IoU > 0.25 and angle difference < 30°): R@1 / R@3 in the four scenarios "
        "(table3.md, the paper's Table III), text-generation accuracy of reasoning models (table2.md), "
        "metrics.json and overlay PNGs of the top-3 predictions.",
        epilog=examples(
            "rgtools eval --ckpt runs/grconvnet --ckpt runs/reasoning --data shards/synth --out runs/eval",
            "rgtools eval --predictions other.jsonl --data shards/synth --out runs/eval_other",
            "rgtools eval --ckpt runs/reasoning --data shards/synth --scenario part/implicit --json",
        ),
    )(eval_command)
    app.command(
        "predict",
        help="Top-k grasp rectangles for one image and instruction, and top-down 6D grasps in the camera frame "
        "when a depth image and intrinsics are given (height from the depth at the grasp point). Writes "
        "<image stem>.json and an overlay <image stem>.png.",
        epilog=examples(
            'rgtools predict --ckpt runs/reasoning --rgb scene.png --instruction "I want to drink some coffee"',
            'rgtools predict --ckpt runs/reasoning --rgb rgb.png --depth depth.png --camera K.json '
            '--instruction "hand me the mug by its handle" -k 5 --out pred/',
        ),
    )(predict_command)


def train_command(
    data: Annotated[str, typer.Option("--data", help="Exported shard folder (rgtools export --out).")],
    model: Annotated[str, typer.Option("--model", help=f"Model: {MODEL_NAMES}.")] = "grconvnet",
    out: Annotated[str | None, typer.Option("--out", help="Run folder (default runs/<model>).")] = None,
    depth: Annotated[bool, typer.Option("--depth", help="Feed depth to the grasp module (RGB-D).")] = False,
    no_rgb: Annotated[bool, typer.Option("--no-rgb", help="Depth only (with --depth).")] = False,
    epochs: Annotated[int, typer.Option("--epochs", help="Passes over the training split.")] = 5,
    batch_size: Annotated[int, typer.Option("--batch-size", help="Samples per step and process.")] = 8,
    lr: Annotated[float, typer.Option("--lr", help="Peak learning rate (cosine annealing).")] = 5e-4,
    grad_clip: Annotated[float, typer.Option("--grad-clip", help="Clip the gradient norm to this (0: off).")] = 0.0,
    image_size: Annotated[int, typer.Option("--image-size", help="Input crop size in pixels.")] = 224,
    channels: Annotated[int, typer.Option("--channels", help="GR-ConvNet channel width C.")] = 32,
    feature_dim: Annotated[int, typer.Option("--feature-dim", help="Size D of the fused target feature.")] = 64,
    dropout: Annotated[float, typer.Option("--dropout", help="Dropout before the heads.")] = 0.0,
    quality_weight: Annotated[float, typer.Option(
        "--quality-weight", help="Weight of grasp pixels in the map losses (1 = GR-ConvNet's plain mean).")] = 1.0,
    text_encoder: Annotated[str, typer.Option("--text-encoder", help="minilm (bundled) or clip.")] = "minilm",
    clip_weights: Annotated[str | None, typer.Option("--clip-weights", help="Local open_clip checkpoint.")] = None,
    clip_arch: Annotated[str, typer.Option("--clip-arch", help="open_clip architecture.")] = "ViT-B-32",
    backend: Annotated[str, typer.Option("--backend", help="Reasoning backend: offline or llava.")] = "offline",
    decoder_hidden: Annotated[int, typer.Option("--decoder-hidden", help="Offline backend GRU size.")] = 256,
    llava_path: Annotated[str | None, typer.Option("--llava-path", help="Local LLaVA model folder.")] = None,
    lora_rank: Annotated[int, typer.Option("--lora-rank", help="LoRA rank (LLaVA backend).")] = 64,
    instruct_json: Annotated[str | None, typer.Option(
        "--instruct-json", help="LLaVA-Instruct-style conversations mixed in for the first two epochs.")] = None,
    max_steps: Annotated[int, typer.Option("--max-steps", help="Steps per epoch at most (0: all).")] = 0,
    per_target: Annotated[int, typer.Option(
        "--instructions-per-target", help="At most this many instructions per target and frame each epoch, "
        "drawn anew (0: all); 1 sees every frame once per epoch.")] = 0,
    warmup: Annotated[int, typer.Option(
        "--text-warmup-steps", help="Offline reasoning backend: text-only warm-up steps before training.")] = 0,
    scenario: Annotated[list[str] | None, typer.Option("--scenario", help="Train on these scenarios only.")] = None,
    seed: Annotated[int, typer.Option("--seed", help="Random seed.")] = 0,
    workers: Annotated[int, typer.Option("--workers", help="DataLoader worker processes.")] = 0,
    device: Annotated[str, typer.Option("--device", help="auto, cpu or cuda.")] = "auto",
    resume: Annotated[bool, typer.Option("--resume", help="Continue the run in --out.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print the result as JSON.")] = False,
) -> None:
    from rgtools.models.config import ModelConfig
    from rgtools.train import TrainConfig, train

    if no_rgb and not depth:
        raise ConfigError("--no-rgb needs --depth (the grasp module needs an input)")
    mcfg = ModelConfig(name=model, image_size=image_size, channels=channels, use_rgb=not no_rgb, use_depth=depth,
                       dropout=dropout, quality_weight=quality_weight, feature_dim=feature_dim, text_encoder=text_encoder, clip_weights=clip_weights,
                       clip_arch=clip_arch, backend=backend, decoder_hidden=decoder_hidden, llava_path=llava_path,
                       lora_rank=lora_rank, lora_alpha=2 * lora_rank)
    cfg = TrainConfig(data=data, model=mcfg, out=out or "", epochs=epochs, batch_size=batch_size, lr=lr,
                      grad_clip=grad_clip, seed=seed,
                      scenarios=scenario or None, max_steps_per_epoch=max_steps, num_workers=workers, device=device,
                      resume=resume, instruct_json=instruct_json, instructions_per_target=per_target,
                      text_warmup_steps=warmup)
    result = train(cfg)
    summary = {"run": str(result.run_dir), "checkpoint": str(result.checkpoint), "loss_png": str(result.loss_png),
               "epochs": result.epochs, "steps": result.steps, "final_loss": result.final_loss,
               "samples_per_s": round(result.samples_per_s, 2)}
    if as_json:
        typer.echo(json.dumps(summary, indent=2))
    else:
        typer.echo(f"trained {model} for {result.epochs} epochs ({result.steps} steps, "
                   f"{result.samples_per_s:.1f} samples/s); final loss {result.final_loss:.4f}")
        typer.echo(f"checkpoint: {result.checkpoint}\nloss curve: {result.loss_png}")


def eval_command(
    data: Annotated[str, typer.Option("--data", help="Exported shard folder.")],
    ckpt: Annotated[list[str] | None, typer.Option("--ckpt", help="Run folder of a trained model (repeatable).")]
    = None,
    predictions: Annotated[list[str] | None, typer.Option(
        "--predictions", help="JSONL of another model's top-k rects (repeatable; format in docs/models.md).")] = None,
    out: Annotated[str, typer.Option("--out", help="Output folder.")] = "runs/eval",
    split: Annotated[str, typer.Option("--split", help="Split to evaluate.")] = "test",
    scenario: Annotated[list[str] | None, typer.Option("--scenario", help="Only these scenarios.")] = None,
    iou: Annotated[float, typer.Option("--iou-threshold", help="IoU must exceed this.")] = 0.25,
    angle: Annotated[float, typer.Option("--angle-threshold", help="Angle difference (deg) below this.")] = 30.0,
    image_size: Annotated[int, typer.Option("--image-size", help="Crop size for --predictions.")] = 224,
    batch_size: Annotated[int, typer.Option("--batch-size", help="Samples per forward pass.")] = 16,
    max_samples: Annotated[int, typer.Option("--max-samples", help="At most this many samples (0: all).")] = 0,
    overlays: Annotated[int, typer.Option("--overlays", help="Overlay PNGs per model.")] = 8,
    constrain_names: Annotated[bool, typer.Option(
        "--constrain-names", help="Offline reasoner: choose the most likely catalog target name.")] = False,
    device: Annotated[str, typer.Option("--device", help="auto, cpu or cuda.")] = "auto",
    workers: Annotated[int, typer.Option("--workers", help="DataLoader worker processes.")] = 0,
    as_json: Annotated[bool, typer.Option("--json", help="Print metrics.json's rows as JSON.")] = False,
) -> None:
    from rgtools.evaluate import EvalConfig, evaluate

    cfg = EvalConfig(data=data, ckpts=list(ckpt or []), predictions=list(predictions or []), out=out, split=split,
                     scenarios=scenario or None, iou_threshold=iou, angle_threshold_deg=angle, image_size=image_size,
                     batch_size=batch_size, max_samples=max_samples, num_overlays=overlays, device=device,
                     num_workers=workers, constrain_names=constrain_names)
    result = evaluate(cfg)
    if as_json:
        rows = [{k: r[k] for k in ("label", "scenarios", "text_accuracy", "samples", "seconds_per_1000")}
                for r in result.metrics["rows"]]
        typer.echo(json.dumps(rows, indent=2))
        return
    typer.echo(result.table_md.read_text(encoding="utf-8"))
    if result.text_md:
        typer.echo(result.text_md.read_text(encoding="utf-8"))
    typer.echo(f"metrics: {result.metrics_json}\noverlays: {Path(cfg.out) / 'overlays'}")


def _parse_crop(text: str | None) -> tuple[int, int, int] | None:
    if not text:
        return None
    try:
        x0, y0, side = (int(v) for v in text.split(","))
    except ValueError as exc:
        raise ConfigError(f"--crop: expected X0,Y0,SIDE (integers), got {text!r}") from exc
    return x0, y0, side


def predict_command(
    ckpt: Annotated[str, typer.Option("--ckpt", help="Run folder of a trained model.")],
    rgb: Annotated[str, typer.Option("--rgb", help="Colour image.")],
    instruction: Annotated[str, typer.Option("--instruction", help="The instruction, explicit or implicit.")],
    depth: Annotated[str | None, typer.Option("--depth", help="Depth: 16-bit PNG (mm) or .npy.")] = None,
    camera: Annotated[str | None, typer.Option(
        "--camera", help="Intrinsics JSON ({\"K\": 3x3} or fx, fy, cx, cy) or kinect/realsense.")] = None,
    crop: Annotated[str | None, typer.Option("--crop", help="Square crop X0,Y0,SIDE in image pixels.")] = None,
    k: Annotated[int, typer.Option("-k", "--top-k", help="Number of grasps.")] = 3,
    out: Annotated[str, typer.Option("--out", help="Output folder.")] = "predictions",
    device: Annotated[str, typer.Option("--device", help="auto, cpu or cuda.")] = "auto",
    as_json: Annotated[bool, typer.Option("--json", help="Print the JSON result.")] = False,
) -> None:
    from rgtools.predict import PredictConfig, predict

    result = predict(PredictConfig(ckpt=ckpt, rgb=rgb, instruction=instruction, depth=depth, camera=camera,
                                   crop=_parse_crop(crop), k=k, out=out, device=device))
    if as_json:
        typer.echo(result.json_path.read_text(encoding="utf-8"))
        return
    if result.text is not None:
        typer.echo(f"target: [SPT] {result.text} [SPT]")
    for i, r in enumerate(result.rects):
        typer.echo(f"#{i + 1}: center ({r[0]:.1f}, {r[1]:.1f}) px, opening {2 * ((r[2] - r[0]) ** 2 + (r[3] - r[1]) ** 2) ** 0.5:.1f} px, "
                   f"quality {r[5]:.3f}")
    if result.grasps is not None:
        typer.echo(f"{len(result.grasps)} top-down 6D grasps in the camera frame")
    typer.echo(f"json: {result.json_path}\noverlay: {result.overlay_path}")
