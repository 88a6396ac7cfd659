"""Benchmark rgtools.export and rgtools.data: export frames/s (serial vs process), GraspNet extrapolation,
reader samples/s.

Builds a GraspNet-layout root of 1280×720 frames in a temporary folder (per scene and camera one frame
is written, with its [parts] frame labels, and hard-linked to every ann id, so building is quick while
the export still reads and decodes every file), then prints:

- export frames/s with ``--executor serial`` and ``--executor process --workers N`` (same shards: the
  sha256s are compared), and the speed-up;
- the per-core rate extrapolated to GraspNet-1Billion (97,280 frames) on 16 cores, ideal and with the
  measured parallel efficiency;
- the Cornell export (``--format cornell``, object level, 640×480 windows, serial): CPU per frame, images
  per frame, MB per image, and the cost of inpainting a 1280×720 depth image with 1, 10 and 30 % holes
  (``--no-cornell`` skips it);
- reader samples/s of ``ReasoningGraspDataset`` at 224 px with 0 and N DataLoader workers (each sample
  is one (frame, target, instruction); a frame has ``--objects`` objects with 2 parts each), next to
  the GR-ConvNet training rate measured by ``benchmarks/bench_model.py``'s ``bench_train`` (the
  reader should be ≥ 3× faster).

Usage::

    .venv/bin/python benchmarks/bench_export.py                          # 2 scenes × 24 frames, 2 workers
    .venv/bin/python benchmarks/bench_export.py --frames 64 --workers 4 --rects 5000
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from rgtools import graspnet as g
from rgtools.instructions.records import InstructionRecord, write_records
from rgtools.project import FrameLabels, save_frame_labels
from rgtools.workspace import Workspace

W, H = 1280, 720
GRASPNET_FRAMES = 97_280


def _frame_images(rng: np.random.Generator, obj_ids: list[int]):
    """A plausible frame: smooth shaded table and objects with sensor-like noise."""
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    depth = 700 + 0.05 * yy + rng.normal(0, 2, (H, W)).astype(np.float32)
    label = np.zeros((H, W), np.uint8)
    part = np.zeros((H, W), np.uint8)
    rgb = np.stack([120 + 40 * np.sin(xx / 90), 110 + 30 * np.cos(yy / 70), 100 + 0 * xx], -1)
    for k, o in enumerate(obj_ids):
        cx, cy = 380 + 110 * (k % 5), 260 + 160 * (k // 5)
        inside = ((xx - cx) / 50) ** 2 + ((yy - cy) / 40) ** 2 < 1
        label[inside] = o + 1
        part[inside & (xx < cx)] = 1
        part[inside & (xx >= cx)] = 2
        depth[inside] -= 40 + 10 * np.cos((xx[inside] - cx) / 30)
        rgb[inside] = (60 + 17 * k, 200 - 11 * k, 90 + 7 * k)
    rgb = np.clip(rgb + rng.normal(0, 4, rgb.shape), 0, 255).astype(np.uint8)
    return rgb, depth.astype(np.uint16), label, part


def build_root(base: Path, num_scenes: int, num_frames: int, num_objects: int, num_rects: int,
               num_grasps: int, seed: int = 0) -> tuple[Path, Path]:
    rng = np.random.default_rng(seed)
    root = base / "root"
    obj_ids = list(range(num_objects))
    catalog = {"dataset": "synthetic", "version": 1,
               "objects": [{"id": o, "name": f"thing{o}", "category": "thing", "parts": ["handle", "body"]}
                           for o in obj_ids]}
    root.mkdir(parents=True)
    (root / "catalog.json").write_text(json.dumps(catalog))
    ws = Workspace.for_root(root)
    K = np.array([[631.55, 0, 638.43], [0, 631.21, 366.50], [0, 0, 1]])
    for s in range(num_scenes):
        cam = "kinect"
        g.write_camK(g.camera_file(root, s, cam, "camK"), K)
        g.write_camera_poses(g.camera_file(root, s, cam, "camera_poses"), np.tile(np.eye(4), (num_frames, 1, 1)))
        rgb, depth, label, part = _frame_images(rng, obj_ids)
        first = {kind: g.frame_path(root, s, cam, kind, 0) for kind in ("rgb", "depth", "label", "meta")}
        g.write_rgb(first["rgb"], rgb)
        g.write_depth(first["depth"], depth)
        g.write_label(first["label"], label)
        poses = np.tile(np.eye(4), (num_objects, 1, 1))
        poses[:, 2, 3] = 0.6
        g.write_meta(first["meta"], poses, obj_ids, K)
        rect_obj = rng.integers(0, num_objects, num_rects)
        cx, cy = 380 + 110 * (rect_obj % 5), 260 + 160 * (rect_obj // 5)
        centre = np.stack([cx + rng.uniform(-30, 30, num_rects), cy + rng.uniform(-25, 25, num_rects)], 1)
        angle = rng.uniform(0, np.pi, num_rects)
        half = rng.uniform(10, 40, num_rects)
        rects = np.concatenate([centre, centre + half[:, None] * np.stack([np.cos(angle), np.sin(angle)], 1),
                                rng.uniform(10, 20, (num_rects, 1)), rng.uniform(0.1, 1, (num_rects, 1)),
                                rect_obj[:, None]], 1).astype(np.float32)
        rect_parts = np.where(centre[:, 0] < cx, 1, 2).astype(np.int16)
        grasps = rng.normal(size=(num_grasps, 17)).astype(np.float32)
        labels = FrameLabels(
            scene_id=s, camera=cam, ann_id=0, obj_ids=np.array(obj_ids), obj_has_parts=np.ones(num_objects, bool),
            obj_mask_areas=np.full(num_objects, 6000), obj_num_grasps=np.zeros(num_objects),
            obj_num_rects=np.zeros(num_objects), dropped_obj_ids=np.zeros(0), part_mask=part, rects=rects,
            rect_parts=rect_parts, grasps=grasps, grasp_parts=rng.integers(0, 3, num_grasps).astype(np.int16),
            part_obj_ids=np.repeat(obj_ids, 2), part_indices=np.tile([1, 2], num_objects),
            part_names=np.tile(["handle", "body"], num_objects), part_areas=np.zeros(2 * num_objects),
            part_num_grasps=np.zeros(2 * num_objects), part_num_rects=np.zeros(2 * num_objects))
        save_frame_labels(ws.frame(s, cam, 0), labels)
        for a in range(1, num_frames):
            for kind, path in first.items():
                dst = g.frame_path(root, s, cam, kind, a)
                dst.parent.mkdir(parents=True, exist_ok=True)
                os.link(path, dst)
            os.link(ws.frame(s, cam, 0), ws.frame(s, cam, a))
    records = [InstructionRecord.create("synthetic", o, p, "instruction", style, f"{split} {style} {o} {p}",
                                        status="approved", split=split)
               for o in obj_ids for p in (None, "handle", "body") for style in ("explicit", "implicit")
               for split in ("train", "test")]
    write_records(base / "instructions.jsonl", records)
    return root, base / "instructions.jsonl"


def timed_shard_job(job):
    """Run one shard job; also return its CPU seconds in the worker (for the CPU accounting)."""
    from rgtools.export.writer import run_shard_job

    c0 = time.process_time()
    record = run_shard_job(job)
    return record["name"], time.process_time() - c0, os.getpid()


def cpu_accounting(cfg, workers: int) -> None:
    """Per-job CPU time in serial and in pool workers, and the pool's start-up cost.

    On a shared machine the wall-clock speed-up depends on the other jobs; the CPU seconds a job needs
    do not, so these figures show whether the pool loses anything per frame.
    """
    from rgtools.export.pipeline import instruction_table, instructions_by_target, plan_export
    from rgtools.export.sample import SampleSettings
    from rgtools.export.writer import ShardJob
    from rgtools.jobs import run_jobs

    cfg.validate()
    source, _, _, plans = plan_export(cfg)
    catalog = source.catalog()
    table = instruction_table(cfg, source.dataset_name(), catalog)
    settings = SampleSettings(cfg.rgb_format, cfg.jpeg_quality, cfg.max_grasps, source.dataset_name())
    jobs = [ShardJob(p, cfg.out, source, settings, catalog, instructions_by_target(table, p.split), True)
            .with_fingerprint() for p in plans]
    frames = sum(len(p.frames) for p in plans)
    per_worker: dict[int, float] = {}
    serial_cpu = 0.0
    for executor in ("serial", "process"):
        t0 = time.perf_counter()
        results = [r for _, r in run_jobs(timed_shard_job, jobs, executor, workers)]
        wall = time.perf_counter() - t0
        cpu = sum(c for _, c, _ in results)
        if executor == "serial":
            serial_cpu = cpu
        else:
            for _, c, pid in results:
                per_worker[pid] = per_worker.get(pid, 0.0) + c
        print(f"  {executor:7s}: CPU {1000 * cpu / frames:5.0f} ms/frame summed over jobs, "
              f"wall {wall:.2f} s (load average {os.getloadavg()[0]:.1f})")
    t0 = time.perf_counter()
    list(run_jobs(_noop, list(range(workers)), "process", workers))
    startup = time.perf_counter() - t0
    print(f"  process pool start-up + teardown with {workers} workers: {startup:.2f} s")
    busiest = max(per_worker.values())
    print(f"  projected speed-up on an idle {workers}-core machine: {serial_cpu / (busiest + startup):.2f}× "
          f"(serial CPU {serial_cpu:.2f} s / (busiest worker's CPU {busiest:.2f} s + start-up))")


def _noop(x):
    return x


def bench_cornell(cfg, num_frames: int) -> None:
    """Cornell export figures (serial, one thread) and the inpainting cost of a full frame."""
    from rgtools.export import export
    from rgtools.export.cornell import inpaint_depth

    t0, c0 = time.perf_counter(), time.process_time()
    manifest = export(cfg)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    counts = manifest["counts"].values()
    images = sum(c["images"] for c in counts)
    size = sum(c["bytes"] for c in counts)
    print(f"cornell export serial (object level, 640×480): {1000 * cpu / num_frames:.0f} ms CPU/frame "
          f"(wall {1000 * wall / num_frames:.0f}), {images / num_frames:.1f} images/frame, "
          f"{size / max(images, 1) / 1e6:.2f} MB/image; paper split (51,200 frames) on 16 cores: "
          f"{51_200 * cpu / num_frames / 16 / 3600:.2f} h, {51_200 * size / num_frames / 1e9:.0f} GB")
    rng = np.random.default_rng(0)
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    depth = (0.7 + 0.00005 * yy + 0.02 * np.sin(xx / 90)).astype(np.float32)
    for frac in (0.01, 0.1, 0.3):
        holed = np.where(rng.random((H, W)) < frac, np.float32(0), depth)
        best = min(_timed(inpaint_depth, holed) for _ in range(2))
        print(f"  inpaint 1280×720 depth, {frac:.0%} holes: {1000 * best:.0f} ms")


def _timed(fn, *args) -> float:
    t0 = time.perf_counter()
    fn(*args)
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenes", type=int, default=2)
    parser.add_argument("--frames", type=int, default=24, help="frames per scene (one camera)")
    parser.add_argument("--objects", type=int, default=6)
    parser.add_argument("--rects", type=int, default=3000, help="rect grasps per frame")
    parser.add_argument("--grasps", type=int, default=5000, help="6D grasps per frame before the bound")
    parser.add_argument("--max-grasps", type=int, default=2000)
    parser.add_argument("--frames-per-shard", type=int, default=4)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--reader-samples", type=int, default=200)
    parser.add_argument("--repeat", type=int, default=2, help="export runs per executor (the best is kept)")
    parser.add_argument("--train-steps", type=int, default=5, help="GR-ConvNet steps timed for the comparison")
    parser.add_argument("--no-cornell", action="store_true", help="skip the Cornell export figures")
    args = parser.parse_args()

    os.environ.setdefault("RGTOOLS_NO_PROGRESS", "1")
    autogroup = Path("/proc/sys/kernel/sched_autogroup_enabled")
    if autogroup.is_file() and autogroup.read_text().strip() == "1" and os.getloadavg()[0] > os.cpu_count():
        print(f"note: load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs with autogroup scheduling: "
              "this session gets a fixed share of the CPUs, so wall-clock speed-ups are capped while other "
              "sessions are busy; see the CPU accounting below")
    import cv2

    from rgtools.export import ExportConfig, export

    # One thread in this process too, as in every pool worker: the serial run is the per-core rate.
    cv2.setNumThreads(1)

    with tempfile.TemporaryDirectory() as tmp:
        base = Path(tmp)
        t0 = time.perf_counter()
        root, instructions = build_root(base, args.scenes, args.frames, args.objects, args.rects, args.grasps)
        print(f"built root: {args.scenes} scenes × {args.frames} frames, {W}×{H}, {args.objects} objects, "
              f"{args.rects} rects, {args.grasps} 6D grasps per frame ({time.perf_counter() - t0:.1f} s)")
        num_frames = args.scenes * args.frames
        results = {}
        for executor, workers in (("serial", 1), ("process", args.workers)):
            times, cpu = [], []
            for rep in range(args.repeat):
                cfg = ExportConfig(root=root, out=base / f"out-{executor}", instructions=[instructions],
                                   executor=executor, workers=workers, frames_per_shard=args.frames_per_shard,
                                   max_grasps=args.max_grasps, scenes=f"0-{args.scenes - 1}",
                                   test_scenes=str(args.scenes - 1), overwrite=True)
                load = os.getloadavg()[0]
                t0, c0 = time.perf_counter(), time.process_time()
                manifest = export(cfg)
                times.append(time.perf_counter() - t0)
                cpu.append(time.process_time() - c0)
                print(f"  {executor} run {rep + 1}: {times[-1]:.2f} s (load average {load:.1f})")
            dt = min(times)
            results[executor] = (dt, manifest, min(cpu))
            size = sum(s["bytes"] for s in manifest["shards"]) / num_frames / 1e6
            print(f"export {executor:7s} workers={workers}: best {dt:6.2f} s, {num_frames / dt:6.2f} frames/s, "
                  f"{size:.2f} MB/frame")
        serial_dt, serial_manifest, serial_cpu = results["serial"]
        process_dt, process_manifest, _ = results["process"]
        same = [s["sha256"] for s in serial_manifest["shards"]] == [s["sha256"] for s in process_manifest["shards"]]
        speedup = serial_dt / process_dt
        efficiency = speedup / args.workers
        print(f"speed-up process/serial on {args.workers} workers: {speedup:.2f}× (target ≥ 1.7×); "
              f"identical shards: {same}")
        print(f"serial CPU time {1000 * serial_cpu / num_frames:.0f} ms/frame "
              f"(wall {1000 * serial_dt / num_frames:.0f} ms/frame; the gap is time spent waiting for the CPU/disk)")
        for label, per_core in (("wall-clock", num_frames / serial_dt), ("CPU-time", num_frames / serial_cpu)):
            ideal_h = GRASPNET_FRAMES / (per_core * 16) / 3600
            print(f"per-core rate ({label}) {per_core:.2f} frames/s → GraspNet-1Billion ({GRASPNET_FRAMES} frames) "
                  f"on 16 cores: {ideal_h:.2f} h at 100 % efficiency, {ideal_h / min(max(efficiency, 1e-9), 1):.2f} h "
                  f"at the measured {min(efficiency, 1):.0%} (goal ≤ 2 h)")

        print("CPU accounting (same shard jobs):")
        cpu_accounting(ExportConfig(root=root, out=base / "out-cpu", instructions=[instructions],
                                    frames_per_shard=args.frames_per_shard, max_grasps=args.max_grasps,
                                    scenes=f"0-{args.scenes - 1}", test_scenes=str(args.scenes - 1)), args.workers)

        if not args.no_cornell:
            bench_cornell(ExportConfig(root=root, out=base / "out-cornell", instructions=[instructions],
                                       executor="serial", format="cornell", frames_per_shard=args.frames_per_shard,
                                       scenes=f"0-{args.scenes - 1}", test_scenes=str(args.scenes - 1)), num_frames)

        import torch

        from rgtools.data import ReasoningGraspDataset, collate

        out = base / "out-serial"
        rates: dict[int, float] = {}
        for workers in (0, args.workers):
            ds = ReasoningGraspDataset(out, split="train", image_size=224)  # no shuffle buffer to fill or drain
            loader = torch.utils.data.DataLoader(ds, batch_size=8, num_workers=workers, collate_fn=collate)
            count, t0 = 0, None
            for batch in loader:
                if t0 is None:  # skip worker start-up and the first batch
                    t0 = time.perf_counter()
                    continue
                count += len(batch["key"])
                if count >= args.reader_samples:
                    break
            dt = time.perf_counter() - t0
            rates[workers] = count / dt
            print(f"reader 224 px, DataLoader workers={workers}: {rates[workers]:7.1f} samples/s "
                  f"({ds.count()} train samples in one pass)")
        if args.train_steps <= 0:  # --train-steps 0 skips the comparison with training
            return
        # The model stage's training rate on this machine, right now (benchmarks/bench_model.py).
        sys.path.insert(0, str(Path(__file__).resolve().parent))
        from bench_model import bench_train

        train_rate = bench_train("grconvnet", 224, 32, 8, args.train_steps)
        print(f"training GR-ConvNet (C=32, batch 8, 224 px): {train_rate:.1f} samples/s → reader/training "
              f"{rates[0] / train_rate:.1f}× with 0 workers, {rates[args.workers] / train_rate:.1f}× with "
              f"{args.workers} (target ≥ 3×)")


if __name__ == "__main__":
    main()
