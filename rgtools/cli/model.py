"""``rgtools train | eval | predict``: the bundled grasp models on exported shards."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from rgtools.cli.options import command, config_command
from rgtools.evaluate import EvalConfig
from rgtools.judge import JudgeConfig
from rgtools.models.config import TrainConfig
from rgtools.predict import PredictConfig

MODEL_NAMES = "grconvnet, text-grconvnet, reasoning-grconvnet or vlm-bbox-grconvnet"


@command("train", examples=(
    "rgtools train --data shards/synth --model reasoning-grconvnet --out runs/reasoning",
    "rgtools train --data shards/synth --model reasoning-grconvnet --instructions-per-target 1 "
    "--text-warmup-steps 400 --quality-weight 20 --lr 1e-3 --grad-clip 1",
    "rgtools train --data shards/synth --model text-grconvnet --depth --image-size 112 --channels 16",
    "rgtools train --data shards/synth --model grconvnet --epochs 10 --resume --out runs/grconvnet",
    "rgtools train --data shards/rg --model reasoning-grconvnet --backend llava --llava-path llava-7b/",
    "rgtools train --data shards/synth --model text-grconvnet --text-encoder clip --clip-weights "
    "models/clip-vit-base-patch32",
    "rgtools train --data shards/synth --model vlm-bbox-grconvnet --box-source vlm --box-base-url "
    "http://127.0.0.1:8000/v1 --box-model llava-hf/llava-v1.6-34b-hf",
    "rgtools train --data shards/synth --model grconvnet --depth --dropout 0.1 --depth-fill inpaint",
    "rgtools train --data shards/rg --preset paper --llava-path llava-7b/ --instruct-json "
    "llava_instruct_150k.json",
    "torchrun --standalone --nproc_per_node 2 --no-python rgtools train --data shards/synth --model "
    "grconvnet",
))
@config_command(TrainConfig, nested=("model",), required=("data",), flags={
    "model.name": "--model", "model.use_depth": "--depth", "model.use_rgb": "--rgb/--no-rgb",
    "max_steps_per_epoch": "--max-steps", "scenarios": "--scenario", "num_workers": "--workers"},
    helps={"model.name": f"Model: {MODEL_NAMES}.", "out": "Run folder (default runs/<model>)."})
def train_command(
    cfg: TrainConfig,
    ctx: typer.Context,
    preset: Annotated[str | None, typer.Option(
        "--preset", help="paper: the paper's hyperparameters (LLaVA + LoRA r 64, batch 8, lr 5e-4 cosine, "
        "λt 1 → 0 from epoch 3, 50k LLaVA-Instruct mixing); options given explicitly win.")] = None,
    print_config: Annotated[bool, typer.Option(
        "--print-config", help="Print the resolved configuration as JSON and exit without training.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print the result as JSON.")] = False,
) -> None:
    """Train a bundled model on exported shards: GR-ConvNet alone, fused with a frozen text encoder, with a
    reasoning backend that generates '[SPT] target [SPT]' (offline MiniLM + GRU, or LLaVA + LoRA), or the
    modular bbox baseline. CPU by default, CUDA when present, DDP under torchrun. Writes model.safetensors,
    config.json, training_state.pt (for --resume), history.json and loss.png."""
    from rgtools.train import apply_preset, train

    if preset:
        # options given on the command line win; parameters are named by their field path joined with "_"
        # (typer brings its own copy of click's ParameterSource enum, so compare by name)
        given = {"model." + p[len("model_"):] if p.startswith("model_") else p for p in ctx.params
                 if getattr(ctx.get_parameter_source(p), "name", "") in ("COMMANDLINE", "ENVIRONMENT")}
        cfg = apply_preset(cfg, preset, given)
    if print_config:
        typer.echo(json.dumps(cfg.validate().to_dict(), indent=2))
        return
    model = cfg.model.name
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


@command("eval", examples=(
    "rgtools eval --ckpt runs/grconvnet --ckpt runs/reasoning --data shards/synth --out runs/eval",
    "rgtools eval --predictions other.jsonl --data shards/synth --out runs/eval_other",
    "rgtools eval --ckpt runs/reasoning --data shards/synth --scenario part/implicit --json",
))
@config_command(EvalConfig, required=("data",), flags={
    "ckpts": "--ckpt", "scenarios": "--scenario", "angle_threshold_deg": "--angle-threshold",
    "num_overlays": "--overlays", "num_workers": "--workers"})
def eval_command(
    cfg: EvalConfig,
    as_json: Annotated[bool, typer.Option("--json", help="Print metrics.json's rows as JSON.")] = False,
) -> None:
    """Evaluate trained models (--ckpt, repeatable) or another model's predictions (--predictions JSONL) with
    the rectangle metric (IoU > 0.25 and angle difference < 30°): R@1 / R@3 in the four scenarios (table3.md,
    the paper's Table III), text-generation accuracy of reasoning models (table2.md), metrics.json and overlay
    PNGs of the top-3 predictions."""
    from rgtools.evaluate import evaluate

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


@command("predict", examples=(
    'rgtools predict --ckpt runs/reasoning --rgb scene.png --instruction "I want to drink some coffee"',
    'rgtools predict --ckpt runs/reasoning --rgb rgb.png --depth depth.png --camera K.json --instruction "hand me the mug by its handle" -k 5 --out pred/',
))
@config_command(PredictConfig, required=("ckpt", "rgb", "instruction"), flags={"k": "-k --top-k"})
def predict_command(
    cfg: PredictConfig,
    as_json: Annotated[bool, typer.Option("--json", help="Print the JSON result.")] = False,
) -> None:
    """Top-k grasp rectangles for one image and instruction, and top-down 6D grasps in the camera frame when a
    depth image and intrinsics are given (height from the depth at the grasp point). Writes <image stem>.json
    and an overlay <image stem>.png."""
    from rgtools.predict import predict

    result = predict(cfg)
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


@command("judge", examples=(
    "rgtools judge --items instruct_eval.json --model-a llava:models/llava-7b --model-b "
    "run:runs/reasoning-llava --judge-base-url http://127.0.0.1:8000/v1 --judge-model gpt-4 --out "
    "runs/judge",
    "rgtools judge --items instruct_eval.json --model-a openai:llava-v1.6 --model-b openai:my-finetune "
    "--answer-base-url http://127.0.0.1:8001/v1 --judge-base-url https://api.openai.com/v1 --swap",
))
@config_command(JudgeConfig, required=("items", "model_a", "model_b", "judge_base_url"),
                flags={"timeout_s": "--timeout"})
def judge_command(cfg: JudgeConfig) -> None:
    """The paper's visual-reasoning check: two models (a local LLaVA before / after fine-tuning, or any
    OpenAI-compatible vision endpoint) answer LLaVA-Instruct questions about images; a text-only judge
    (OpenAI-compatible) scores helpfulness, relevance, accuracy, detail and overall 0-10 against the reference
    description. Answers and judgements are cached (resumable); writes items.jsonl, scores.json and report.md
    with the mean scores and their ratio."""
    from rgtools.judge import run_judge

    result = run_judge(cfg)
    typer.echo(result.report_md.read_text(encoding="utf-8"))
    typer.echo(f"items: {result.items_jsonl}")
