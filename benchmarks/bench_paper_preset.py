"""Memory and time per epoch of ``rgtools train --preset paper`` (LLaVA-7B + LoRA r 64) on one 80 GB GPU,
*estimated* from one measured training step of a tiny random LLaVA with the same structure.

Run on demand (CPU, about a minute; not part of the test suite)::

    .venv/bin/python benchmarks/bench_paper_preset.py [--grasp-samples 100000] [--mfu 0.35]

Measured on the tiny model (LLaMA-style LLM, 4 layers, hidden 256, FFN 688 — LLaMA's FFN / hidden ratio —,
CLIP vision 224 px / patch 14 = 256 image tokens as LLaVA-v0, batch 8, the paper's prompt): the FLOPs of
one training step (``torch.utils.flop_counter``), the bytes of the tensors autograd saves for the backward
pass (activations), the parameter counts (total, LoRA), and the CPU step time. Scaled to LLaVA-7B:

* compute: LLM FLOPs ∝ LLM linear parameters × tokens (the tiny step's measured FLOPs per parameter-token
  carried over; attention's s² term is < 0.1 % at ~300 tokens), the vision tower's forward by its
  parameters; GPU time = FLOPs / (peak bf16 dense FLOP/s × MFU);
* memory: bf16 frozen weights (2 B / parameter) + LoRA in fp32 with its gradient and Adam's two moments
  (16 B / parameter, LoRA counted exactly for LLaMA-7B's shapes) + activations ∝ layers × hidden × tokens
  (the tiny step's measured fp32 bytes, halved for bf16) + 10 % allocator / CUDA context overhead.

It prints the tiny measurements and the 7B estimate; the figures in docs/models.md come from it.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

# LLaMA-7B / LLaVA-7B-v0 shapes (CLIP ViT-L/14 at 224 px: 256 patch tokens, hidden 1024, 24 layers, 304M).
LLAMA7B = {"layers": 32, "hidden": 4096, "ffn": 11008, "vocab": 32000, "params": 6.74e9}
VISION_PARAMS = 3.04e8
PROJECTOR = (1024, 4096, 4096)  # linear_1: 1024 → 4096, linear_2: 4096 → 4096 (HF LLaVA's projector)
GPUS = {"A100 80GB (312 TFLOP/s bf16 dense)": 312e12, "H100 80GB SXM (989 TFLOP/s bf16 dense)": 989e12}


def tiny_llava(path: Path, layers: int, hidden: int, ffn: int):
    from rgtools.testing import tiny_llava as build

    words = "I want to drink some coffee hand me the mug handle cup knife".split()
    build(path, words, layers=layers, hidden=hidden, ffn=ffn, image_size=224, patch_size=14, vision_hidden=64)


def lora_params_7b(rank: int) -> float:
    h, f, n = LLAMA7B["hidden"], LLAMA7B["ffn"], LLAMA7B["layers"]
    per_layer = 4 * rank * (h + h) + 3 * rank * (h + f)  # q, k, v, o; gate, up, down
    proj = rank * (PROJECTOR[0] + PROJECTOR[1]) + rank * (PROJECTOR[1] + PROJECTOR[2])
    return n * per_layer + proj


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grasp-samples", type=int, default=100_000, help="grasping samples per epoch (the paper: 100k)")
    ap.add_argument("--mfu", type=float, default=0.35, help="assumed model FLOP utilisation on the GPU")
    ap.add_argument("--rank", type=int, default=64)
    args = ap.parse_args()

    import tempfile

    from torch.utils.flop_counter import FlopCounterMode

    from rgtools.models import ModelConfig, build_model

    layers, hidden, ffn, batch = 4, 256, 688, 8
    with tempfile.TemporaryDirectory() as tmp:
        tiny_llava(Path(tmp), layers, hidden, ffn)
        cfg = ModelConfig(name="reasoning-grconvnet", backend="llava", llava_path=tmp, image_size=224, channels=32,
                          lora_rank=args.rank, lora_alpha=2 * args.rank)
        model = build_model(cfg)
    g = torch.Generator().manual_seed(0)
    batch_d = {"rgb": torch.rand(batch, 3, 224, 224, generator=g), "depth": torch.rand(batch, 1, 224, 224, generator=g),
               "maps": torch.rand(batch, 4, 224, 224, generator=g),
               "instruction": ["I want to drink some coffee"] * batch, "target_name": ["mug handle"] * batch}
    llm = model.reasoner.model.base_model.model.model.language_model
    vision = model.reasoner.model.base_model.model.model.vision_tower
    # frozen linear weights of the LLM (a LoRA wrapper's base layer once) and the LoRA matrices
    n_llm_linear = sum(m.weight.numel() for name, m in llm.named_modules()
                       if isinstance(m, torch.nn.Linear) and "lora_" not in name)
    n_lora = sum(p.numel() for n, p in model.named_parameters() if "lora_" in n)
    n_vision = sum(p.numel() for p in vision.parameters())
    tokens = len(model.reasoner.prompt_ids(batch_d["instruction"][0])) + len(
        model.reasoner.tokenizer("[SPT] mug handle [SPT]", add_special_tokens=False)["input_ids"]) + 1

    # one step: FLOPs by op, then the saved-activation bytes, then the wall time of a plain step
    model.train()
    model.on_epoch_start(0)
    with FlopCounterMode(display=False) as fc:
        loss, _ = model.training_loss(batch_d, 0)
        loss.backward()
    total_flops = fc.get_total_flops()
    saved = {"llm": 0, "all": 0}

    def pack(t):
        saved["all"] += t.numel() * t.element_size()
        return t

    model.zero_grad(set_to_none=True)
    with torch.autograd.graph.saved_tensors_hooks(pack, lambda t: t):
        loss, _ = model.training_loss(batch_d, 0)
    act_all = saved["all"]
    loss.backward()
    # the same with the LLM alone, to split the activations (its inputs embedded once)
    saved["all"] = 0
    emb = torch.randn(batch, tokens, hidden, requires_grad=True)  # as in training: gradients reach the input
    with FlopCounterMode(display=False) as fc_llm:
        with torch.autograd.graph.saved_tensors_hooks(pack, lambda t: t):
            out = llm(inputs_embeds=emb).last_hidden_state.sum()
        act_llm = saved["all"]
        out.backward()
    flops_llm = fc_llm.get_total_flops()
    model.zero_grad(set_to_none=True)
    t0 = time.perf_counter()
    loss, _ = model.training_loss(batch_d, 0)
    loss.backward()
    step_s = time.perf_counter() - t0

    # FLOP model: frozen linears 2 (forward) + 2 (input gradient) per parameter and token; LoRA matrices
    # 2 + 2 + 2 (their own weight gradient). Checked against the measured count of the tiny LLM.
    n_lora_llm = sum(p.numel() for n, p in llm.named_parameters() if "lora_" in n)
    predicted = (4 * n_llm_linear + 6 * n_lora_llm) * tokens * batch
    print(f"tiny LLaVA (LLM {layers} × {hidden}, FFN {ffn}; CLIP 224/14), batch {batch}, {tokens} tokens/sample:")
    print(f"  parameters: LLM linear {n_llm_linear / 1e6:.2f} M, vision {n_vision / 1e6:.2f} M, LoRA r{args.rank} "
          f"{n_lora / 1e6:.2f} M")
    print(f"  one training step: {total_flops / 1e9:.2f} GFLOP, CPU {step_s:.2f} s; the LLM alone "
          f"{flops_llm / 1e9:.2f} GFLOP measured vs {predicted / 1e9:.2f} from the FLOP model "
          f"(4 per frozen parameter-token + 6 per LoRA parameter-token)")
    print(f"  activations saved for backward: {act_all / 2**20:.1f} MiB (LLM alone {act_llm / 2**20:.1f} MiB, fp32)")

    lora7 = lora_params_7b(args.rank)
    n7 = LLAMA7B["params"] - 2 * LLAMA7B["vocab"] * LLAMA7B["hidden"]  # decoder linears (no embedding, lm_head)
    lm_head = LLAMA7B["vocab"] * LLAMA7B["hidden"]
    flops7 = (4 * (n7 + lm_head) + 6 * lora7) * tokens * batch * (flops_llm / predicted)
    flops7 += 2 * VISION_PARAMS * 257 * batch  # vision tower: forward only (frozen, no input gradient needed)
    flops_grasp = total_flops - flops_llm - 2 * n_vision * 257 * batch  # GR-ConvNet C = 32 etc., unchanged
    flops7 += max(flops_grasp, 0)
    scale = (LLAMA7B["layers"] * LLAMA7B["hidden"]) / (layers * hidden)
    act7 = act_llm * scale * 0.5 + (act_all - act_llm)  # bf16 LLM activations; the rest as measured
    weights7 = 2 * (LLAMA7B["params"] + VISION_PARAMS)
    mem7 = 1.1 * (weights7 + 16 * lora7 + act7)
    steps = args.grasp_samples / batch
    instruct_factor = 1.5  # epochs 1-2: one LLaVA-Instruct batch every 2 steps (similar length)
    print(f"\nLLaVA-7B + LoRA r{args.rank}, batch {batch}, {tokens} tokens/sample — ESTIMATE:")
    print(f"  LoRA parameters {lora7 / 1e6:.0f} M; FLOPs per step {flops7 / 1e12:.1f} TFLOP")
    print(f"  memory: weights {weights7 / 2**30:.1f} GiB + LoRA/grad/Adam {16 * lora7 / 2**30:.1f} GiB + "
          f"activations {act7 / 2**30:.1f} GiB (+10 %) = {mem7 / 2**30:.0f} GiB")
    for gpu, peak in GPUS.items():
        s = flops7 / (peak * args.mfu)
        print(f"  {gpu}, MFU {args.mfu:.0%}: {s:.2f} s/step; an epoch of {args.grasp_samples:,} grasp samples "
              f"({steps:,.0f} steps) {steps * s / 3600:.1f} h, {steps * s * instruct_factor / 3600:.1f} h with the "
              "LLaVA-Instruct mixing (epochs 1-2)")


if __name__ == "__main__":
    main()
