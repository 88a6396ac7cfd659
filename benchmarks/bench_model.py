"""Model benchmarks: training throughput at 224 px on CPU, data loading, evaluation time per 1,000 samples.

Run on demand (not part of the test suite)::

    .venv/bin/python benchmarks/bench_model.py --data shards/synth            # all figures
    .venv/bin/python benchmarks/bench_model.py --steps 5 --models grconvnet  # compute only, no shards

Prints, for each model and channel width: optimiser steps/s and samples/s of training on in-memory
batches (pure compute, batch 8, 224 px unless --image-size), and with --data the shard reader's own
rate (samples/s, decode + crop + target maps) next to it — loading is not the bottleneck when the
reader is several times faster than training. Evaluation: inference + decoding + rectangle metric per
1,000 samples.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from rgtools.evaluate import recall_at_k  # noqa: E402
from rgtools.maps import maps_to_rects, rects_to_maps  # noqa: E402
from rgtools.models import ModelConfig, build_model  # noqa: E402


def fake_batch(size: int, n: int, seed: int = 0) -> dict:
    rng = np.random.default_rng(seed)
    rects = []
    for _ in range(n):
        m = 20
        c = rng.uniform(size * 0.3, size * 0.7, (m, 2))
        th = rng.uniform(-np.pi, np.pi, m)
        w = rng.uniform(size * 0.1, size * 0.3, m)
        r = np.zeros((m, 7), np.float32)
        r[:, :2] = c
        r[:, 2] = c[:, 0] + w / 2 * np.cos(th)
        r[:, 3] = c[:, 1] + w / 2 * np.sin(th)
        r[:, 4] = w / 3
        rects.append(r)
    return {"rgb": torch.rand(n, 3, size, size), "depth": torch.rand(n, 1, size, size) + 0.5,
            "maps": torch.from_numpy(np.stack([rects_to_maps(r, size) for r in rects])),
            "bbox": torch.tensor([[size * 0.3, size * 0.3, size * 0.7, size * 0.7]] * n),
            "rects": [torch.from_numpy(r) for r in rects],
            "instruction": [f"I would like item number {i % 7}" for i in range(n)],
            "target_name": [f"object {i % 7}" for i in range(n)],
            "scenario": ["object/implicit"] * n}


def bench_train(name: str, size: int, channels: int, batch: int, steps: int) -> float:
    torch.manual_seed(0)
    model = build_model(ModelConfig(name=name, image_size=size, channels=channels))
    model.train()
    opt = torch.optim.Adam([p for p in model.parameters() if p.requires_grad], lr=5e-4)
    data = fake_batch(size, batch)
    for _ in range(2):  # warm-up (text caches, allocator)
        loss, _ = model.training_loss(data)
        opt.zero_grad()
        loss.backward()
        opt.step()
    t0 = time.perf_counter()
    for _ in range(steps):
        loss, _ = model.training_loss(data)
        opt.zero_grad()
        loss.backward()
        opt.step()
    dt = time.perf_counter() - t0
    return steps * batch / dt


def bench_eval(name: str, size: int, channels: int, n: int) -> float:
    model = build_model(ModelConfig(name=name, image_size=size, channels=channels)).eval()
    data = fake_batch(size, 16)
    model.infer(data)
    done, t0 = 0, time.perf_counter()
    while done < n:
        inf = model.infer(data)
        maps = inf.maps.numpy()
        for i in range(len(maps)):
            pred = maps_to_rects(*maps[i], k=3, min_distance=max(2, round(20 * size / 224)))
            recall_at_k(pred, data["rects"][i].numpy())
        done += len(maps)
    return 1000 * (time.perf_counter() - t0) / done


def bench_reader(path: str, size: int, n: int) -> float:
    from rgtools.data import ReasoningGraspDataset

    ds = ReasoningGraspDataset(path, split="train", image_size=size)
    t0, count = time.perf_counter(), 0
    for _ in ds:
        count += 1
        if count >= n:
            break
    return count / (time.perf_counter() - t0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", help="exported shards for the reader benchmark")
    ap.add_argument("--image-size", type=int, default=224)
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--steps", type=int, default=5)
    ap.add_argument("--channels", default="32,16")
    ap.add_argument("--models", default="grconvnet,text-grconvnet,reasoning-grconvnet,vlm-bbox-grconvnet")
    ap.add_argument("--eval-samples", type=int, default=64)
    args = ap.parse_args()
    os.environ.setdefault("RGTOOLS_NO_PROGRESS", "1")
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads, CPU count {os.cpu_count()}")
    size = args.image_size
    if args.data:
        rate = bench_reader(args.data, size, 200)
        print(f"reader ({args.data}, {size} px, 1 process): {rate:.1f} samples/s")
    print(f"\n| model | C | train samples/s @ {size} px (batch {args.batch}) | eval s / 1,000 samples |")
    print("| --- | ---: | ---: | ---: |")
    for name in args.models.split(","):
        for c in (int(v) for v in args.channels.split(",")):
            tr = bench_train(name, size, c, args.batch, args.steps)
            ev = bench_eval(name, size, c, args.eval_samples)
            print(f"| {name} | {c} | {tr:.2f} | {ev:.1f} |", flush=True)


if __name__ == "__main__":
    main()
