"""GraspNet-1Billion-size rehearsal: parts import-gt → assign → candidates → project → export on a
graspnet-size root, measured per stage and extrapolated to all 97,280 frames on 16 cores.

Builds (or, with ``--root``, reuses) a root written by ``rgtools synth --preset graspnet-size`` (dense
models, stored grasp labels of ``--grasp-points`` points × 300 views × 12 angles × 4 depths per object,
9 objects per scene, both cameras) with ``--scenes`` scenes of ``--frames-per-camera`` frames: a subset of
GraspNet's 256 per camera, since what is extrapolated is the cost per frame. Every stage runs as the
``rgtools`` command in a subprocess, with ``--workers N`` (the candidates, the per-object step that
``rgtools project`` runs before its first frame, as a Python process calling the same function), while a
sampler (every 50 ms, psutil and ``/proc/<pid>/status``) follows the whole process tree: driver, fork
server and pool workers. Per stage it prints:

- frames/s (wall) and CPU-seconds per frame (user + system summed over the tree: each process's last
  sample, so up to 50 ms per process is missed; ``getrusage`` cannot see the pool's workers, which are
  the fork server's children);
- peak RSS per worker (``VmHWM``, which counts the pages of memory-mapped grasp labels it touched) and
  peak anonymous memory (``RssAnon``: what the worker holds privately; mapped labels are page cache
  shared by all workers), and the same for the driver;
- output bytes per frame (per object for import-gt, assign and the candidates).

With ``--compare-scenes`` (the default when the root has ≥ 2 scenes) the project and export stages run
twice into separate workspaces, on scene 0 alone and on every scene, to show that the cost per frame does
not grow with the number of scenes. Then the extrapolation to GraspNet-1Billion: 97,280 frames, 88
objects, 16 cores, with the assumptions printed, against the goals (assign + project + export ≤ 2 h on
16 cores, peak ≤ 4 GB per worker).

Usage::

    .venv/bin/python benchmarks/bench_pipeline_scale.py --scenes 2 --frames-per-camera 4 --workers 2
    .venv/bin/python benchmarks/bench_pipeline_scale.py --root /data/gn-size --workers 2   # reuse a root
    .venv/bin/python benchmarks/bench_pipeline_scale.py --grasp-points 3500 --scenes 1 --frames-per-camera 8
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

GRASPNET_FRAMES = 97_280
GRASPNET_OBJECTS = 88
GRASPNET_POINTS = 3_459  # grasp points of GraspNet's object 000 (GRASPNET_FORMAT.md §3.1)
CORES = 16
GOAL_HOURS = 2.0
GOAL_RSS_GB = 4.0
#: Nine part-labelled objects of the built-in library (mug, cup, knife, scissors, screwdriver, marker,
#: toothpaste tube, shampoo bottle, soap bottle): every scene holds all nine, as GraspNet's hold ~9.
OBJECT_IDS = "0-8"


def _rgtools() -> str:
    local = Path(sys.executable).with_name("rgtools")
    return str(local) if local.is_file() else "rgtools"


def _status_kb(pid: int) -> dict[str, int]:
    """``VmHWM``, ``VmRSS``, ``RssAnon`` of a process in kB (empty if it is gone)."""
    out = {}
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                key, _, value = line.partition(":")
                if key in ("VmHWM", "VmRSS", "RssAnon"):
                    out[key] = int(value.split()[0])
    except OSError:
        pass
    return out


@dataclass
class ProcStats:
    role: str
    cpu_s: float = 0.0
    hwm_kb: int = 0
    anon_kb: int = 0


@dataclass
class StageResult:
    name: str
    wall_s: float
    units: int
    unit: str
    out_bytes: int
    procs: dict[int, ProcStats] = field(default_factory=dict)
    fixed: StageResult | None = None
    """The same command rerun with every output up to date (its cost per run, not per unit)."""

    @property
    def cpu_s(self) -> float:
        return sum(p.cpu_s for p in self.procs.values())

    @property
    def net_cpu_per_unit(self) -> float:
        """CPU-seconds per unit without the cost per run (the rerun's CPU)."""
        fixed = self.fixed.cpu_s if self.fixed is not None else 0.0
        return max(0.0, self.cpu_s - fixed) / self.units

    @property
    def net_wall_s(self) -> float:
        return max(1e-9, self.wall_s - (self.fixed.wall_s if self.fixed is not None else 0.0))

    def peak(self, role: str, key: str) -> float:
        values = [getattr(p, key) for p in self.procs.values() if p.role == role]
        return max(values, default=0) / 2**20  # GB


class TreeSampler(threading.Thread):
    """Samples CPU time and memory of a process and all its descendants until :meth:`stop`."""

    def __init__(self, pid: int, interval: float = 0.05):
        super().__init__(daemon=True)
        self.pid, self.interval = pid, interval
        self.procs: dict[int, ProcStats] = {}
        self._done = threading.Event()

    def _sample(self) -> None:
        import psutil

        try:
            root = psutil.Process(self.pid)
            tree = [root, *root.children(recursive=True)]
        except psutil.NoSuchProcess:
            return
        for p in tree:
            try:
                t = p.cpu_times()
                if p.pid not in self.procs:
                    cmd = " ".join(p.cmdline())
                    # the pool's workers are forked from the fork server and share its command line
                    helper = p.ppid() == self.pid and ("forkserver" in cmd or "resource_tracker" in cmd)
                    role = "driver" if p.pid == self.pid else ("helper" if helper else "worker")
                    self.procs[p.pid] = ProcStats(role)
            except (psutil.NoSuchProcess, psutil.AccessDenied):
                continue
            s = self.procs[p.pid]
            s.cpu_s = max(s.cpu_s, t.user + t.system)
            mem = _status_kb(p.pid)
            s.hwm_kb = max(s.hwm_kb, mem.get("VmHWM", 0))
            s.anon_kb = max(s.anon_kb, mem.get("RssAnon", 0))

    def run(self) -> None:
        while not self._done.is_set():
            self._sample()
            self._done.wait(self.interval)

    def stop(self) -> dict[int, ProcStats]:
        self._sample()
        self._done.set()
        self.join()
        return self.procs


def _size(path: Path) -> int:
    if path.is_file():
        return path.stat().st_size
    return sum(p.stat().st_size for p in path.rglob("*") if p.is_file()) if path.is_dir() else 0


def run_stage(name: str, args: list[str], units: int, unit: str, outputs: Path, log_dir: Path,
              command: list[str] | None = None) -> StageResult:
    """Run ``rgtools ARGS`` (or ``command``) under the sampler; returns its figures (stops the benchmark if
    it fails)."""
    log = log_dir / f"{name.replace(' ', '_')}.log"
    env = {**os.environ, "RGTOOLS_NO_PROGRESS": "1"}
    start = time.perf_counter()
    with open(log, "w") as f:
        proc = subprocess.Popen(command or [_rgtools(), *args], stdout=f, stderr=subprocess.STDOUT, env=env)
        sampler = TreeSampler(proc.pid)
        sampler.start()
        rc = proc.wait()
        procs = sampler.stop()
    wall = time.perf_counter() - start
    if rc != 0:
        sys.exit(f"{name} failed ({rc}): {log.read_text()[-2000:]}")
    return StageResult(name, wall, units, unit, _size(outputs), procs)


def synth_root(root: Path, args: argparse.Namespace) -> None:
    cmd = [_rgtools(), "synth", "--out", str(root), "--preset", "graspnet-size", "--scenes", str(args.scenes),
           "--frames", str(args.frames_per_camera), "--grasp-points", str(args.grasp_points),
           "--object-ids", args.object_ids, "--workers", str(args.workers), "--no-sdf"]
    print("building:", " ".join(cmd[1:]), flush=True)
    start = time.perf_counter()
    subprocess.run(cmd, check=True, env={**os.environ, "RGTOOLS_NO_PROGRESS": "1"})
    print(f"  synth took {time.perf_counter() - start:.0f} s wall", flush=True)


def _root_facts(root: Path) -> dict:
    import numpy as np

    from rgtools import graspnet

    scenes = graspnet.list_scenes(root)
    frames = sum(len(graspnet.list_frames(root, s, c)) for s in scenes for c in graspnet.CAMERAS
                 if graspnet.camera_dir(root, s, c).is_dir())
    objects = graspnet.list_grasp_labels(root)
    shapes = [graspnet.npz_headers(graspnet.grasp_label_path(root, o))["scores"][0] for o in objects]
    vertices = [len(graspnet.read_model_mesh(root, o).vertices) for o in objects]
    per_scene = [len(graspnet.read_object_id_list(graspnet.object_id_list_path(root, s))) for s in scenes]
    points = float(np.mean([s[0] for s in shapes]))  # the per-part floor adds points to some objects
    return {"scenes": scenes, "frames": frames, "objects": objects, "points": points,
            "points_range": (min(s[0] for s in shapes), max(s[0] for s in shapes)),
            "labels_per_object": float(np.mean([np.prod(s) for s in shapes])),
            "vertices": (min(vertices), max(vertices)),
            "objects_per_scene": per_scene, "label_bytes": _size(graspnet.grasp_labels_dir(root))}


def _frames_of(root: Path, scenes: list[int]) -> int:
    from rgtools import graspnet

    return sum(len(graspnet.list_frames(root, s, c)) for s in scenes for c in graspnet.CAMERAS
               if graspnet.camera_dir(root, s, c).is_dir())


def _grasps_per_frame(frames_dir: Path) -> tuple[float, float]:
    """Mean 6D grasps per frame before the cap (sum of ``obj_num_grasps``) and rects per frame."""
    from rgtools.project import load_frame_labels

    files = sorted(frames_dir.glob("scene_*/*/[0-9][0-9][0-9][0-9].npz"))
    grasps = rects = 0
    for f in files:
        fl = load_frame_labels(f)
        grasps += int(fl.obj_num_grasps.sum())
        rects += len(fl.rects)
    return grasps / max(1, len(files)), rects / max(1, len(files))


def _line(r: StageResult) -> str:
    rate = r.units / r.wall_s if r.wall_s else float("nan")
    net = ""
    if r.fixed is not None:
        net_rate = f"{r.units / r.net_wall_s:.3f} {r.unit}/s" if r.net_wall_s > 0.05 else "n/a"
        net = (f" (net of the {r.fixed.wall_s:.1f} s / {r.fixed.cpu_s:.1f} CPU-s rerun: {net_rate}, "
               f"{r.net_cpu_per_unit:.2f} CPU-s/{r.unit})")
    return (f"{r.name:<20} {r.units:>4} {r.unit:<5} {r.wall_s:7.1f} s  {rate:7.3f} {r.unit}/s  "
            f"{r.cpu_s / r.units:7.2f} CPU-s/{r.unit}{net}\n{'':<20} worker peak RSS {r.peak('worker', 'hwm_kb'):5.2f} GB "
            f"(anon {r.peak('worker', 'anon_kb'):5.2f})  driver {r.peak('driver', 'hwm_kb'):5.2f} GB "
            f"(anon {r.peak('driver', 'anon_kb'):5.2f})  out {r.out_bytes / r.units / 1e6:8.3f} MB/{r.unit}")


def _candidates_command(root: Path, ws: Path, workers: int) -> list[str]:
    """A Python process that builds the grasp candidates of every object as ``rgtools project`` does."""
    code = ("import sys; from rgtools import graspnet; from rgtools.candidates import build_stale_candidates, "
            "candidate_files; from rgtools.project import ProjectConfig; from rgtools.workspace import Workspace; "
            "root = sys.argv[1]; t = ProjectConfig.__dataclass_fields__['fric_thresh'].default; "
            "files = candidate_files(root, Workspace.for_root(root, sys.argv[2]), graspnet.list_grasp_labels(root), t); "
            "print(len(build_stale_candidates(root, files, t, int(sys.argv[3]))), 'built')")
    return [sys.executable, "-c", code, str(root), str(ws), str(workers)]


def warm_frame_cpu(root: Path, ws: Path, scene: int, out: Path) -> tuple[list[float], list[float]]:
    """CPU-seconds of each frame of ``scene`` in one worker (this process), cold then warm.

    The stage's worker function is run twice over the scene's frames with the inputs ``rgtools project``
    gives its workers: the first pass pays what a worker pays once per object and scene (building the
    models' ray-casting scenes, reading the scene's collision labels and the objects' candidates), the
    second is the steady state of a worker that stays on a scene, as on GraspNet's 256 frames per camera.
    """
    from rgtools import graspnet, project
    from rgtools.workspace import Workspace

    cfg = project.ProjectConfig(root=root, workspace=ws)
    w = Workspace.for_root(root, ws)
    label_ids = graspnet.list_grasp_labels(root)
    models = project.load_part_models(root, w, label_ids)
    files = project.candidate_files(root, w, label_ids, cfg.fric_thresh)
    project.build_stale_candidates(root, files, cfg.fric_thresh)
    project._init_worker(project._Inputs(
        root=root, settings_hash="bench", filters=cfg.filters(), fric_thresh=cfg.fric_thresh, models=models,
        assign_paths={o: w.assign(o) for o in models}, candidates=files))
    out.mkdir(parents=True, exist_ok=True)
    tasks = [(scene, c, a) for c in graspnet.CAMERAS if graspnet.camera_dir(root, scene, c).is_dir()
             for a in graspnet.list_frames(root, scene, c)]
    passes = []
    for _ in range(2):
        cpu = []
        for s, c, a in tasks:
            t0 = os.times()
            project._run_frame((s, c, a, str(out / f"{c}_{a:04d}.npz")))
            t1 = os.times()
            cpu.append(t1.user - t0.user + t1.system - t0.system)
        passes.append(cpu)
    project._worker.clear()
    return passes[0], passes[1]


def run_pipeline(root: Path, ws: Path, out: Path, scenes: list[int], workers: int, log_dir: Path,
                 with_objects: bool) -> list[StageResult]:
    """import-gt + assign + candidates (``with_objects``), project and export of ``scenes`` into ``ws`` /
    ``out``."""
    ids = ",".join(map(str, scenes))
    n_frames = _frames_of(root, scenes)
    results = []
    common = ["--root", str(root), "--workspace", str(ws)]
    if with_objects:
        from rgtools import graspnet

        n_obj = len(graspnet.list_grasp_labels(root))
        results.append(run_stage("parts import-gt", ["parts", "import-gt", *common], n_obj, "obj", ws / "parts",
                                 log_dir))
        results.append(run_stage("assign", ["assign", *common, "--workers", str(workers)], n_obj, "obj",
                                 ws / "assign", log_dir))
        # project's first step, once per object: the label entries that pass --fric-thresh (what
        # `rgtools project` builds before its first frame), measured on its own
        results.append(run_stage("candidates", [], n_obj, "obj", ws / "candidates", log_dir,
                                 command=_candidates_command(root, ws, workers)))
    else:
        results.extend([None, None, None])
    tag = f"{len(scenes)} scene{'s' if len(scenes) > 1 else ''}"
    project = ["project", *common, "--scenes", ids, "--workers", str(workers)]
    # export: the paper's split of the used scenes (the last one is the test split; one scene is test only)
    split = ["--split", "test"] if len(scenes) == 1 else []
    export = ["export", *common, "--out", str(out), "--scenes", ids, *split, "--executor", "process",
              "--workers", str(workers)]
    for name, args, outputs in (("project", project, ws / "frames"), ("export", export, out)):
        result = run_stage(f"{name} ({tag})", args, n_frames, "frame", outputs, log_dir)
        # the same command again, every output up to date: start-up, imports, the pool and the checks that
        # skip the frames, a cost per run and not per frame (subtracted in the net figures)
        result.fixed = run_stage(f"{name} ({tag}) rerun", args, n_frames, "frame", outputs, log_dir)
        results.append(result)
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--root", type=Path, help="reuse this graspnet-size root (default: build one)")
    parser.add_argument("--work", type=Path, help="folder for the built root, workspaces and shards "
                        "(default: a temporary folder, removed at the end)")
    parser.add_argument("--scenes", type=int, default=2, choices=(1, 2), help="scenes to build")
    parser.add_argument("--frames-per-camera", type=int, default=4, help="frames per camera to build (GraspNet: 256)")
    parser.add_argument("--grasp-points", type=int, default=1000,
                        help="grasp points per object when building (the preset's 3,500 takes ~0.1 s CPU per "
                        "point and object to label)")
    parser.add_argument("--object-ids", default=OBJECT_IDS, help="library objects when building")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--no-compare-scenes", action="store_true", help="skip the scene-0-only run")
    args = parser.parse_args()

    work = args.work or Path(tempfile.mkdtemp(prefix="bench_scale_"))
    work.mkdir(parents=True, exist_ok=True)
    logs = work / "logs"
    logs.mkdir(exist_ok=True)
    try:
        root = args.root
        if root is None:
            root = work / "gn-size"
            if not (root / "config.json").is_file():
                synth_root(root, args)
        facts = _root_facts(root)
        print(f"root {root}: {len(facts['scenes'])} scene(s), {facts['frames']} frames, {len(facts['objects'])} "
              f"objects ({facts['objects_per_scene']} per scene), {facts['points']:,.0f} grasp points per object "
              f"({facts['points_range'][0]:,}–{facts['points_range'][1]:,}) = "
              f"{facts['labels_per_object'] / 1e6:.1f}M labels, models {facts['vertices'][0]:,}–"
              f"{facts['vertices'][1]:,} vertices, labels {facts['label_bytes'] / 1e9:.2f} GB", flush=True)
        runs = {}
        compare = len(facts["scenes"]) > 1 and not args.no_compare_scenes
        ws_all = work / "ws_all"
        for d in (ws_all, work / "shards_all", work / "ws_one", work / "shards_one"):
            shutil.rmtree(d, ignore_errors=True)
        runs["all"] = run_pipeline(root, ws_all, work / "shards_all", facts["scenes"], args.workers, logs, True)
        if compare:  # scene 0 alone: the same objects' part labels and assignments, a workspace of its own
            ws_one = work / "ws_one"
            for name in ("parts", "assign", "candidates"):
                shutil.copytree(ws_all / name, ws_one / name)
            runs["one"] = run_pipeline(root, ws_one, work / "shards_one", facts["scenes"][:1], args.workers,
                                       logs, False)
        grasps, rects = _grasps_per_frame(ws_all / "frames")
        warm = warm_frame_cpu(root, ws_all, facts["scenes"][0], work / "warm_frames")
        report(runs, facts, grasps, rects, args.workers, warm)
    finally:
        if args.work is None:
            shutil.rmtree(work, ignore_errors=True)


def report(runs: dict, facts: dict, grasps: float, rects: float, workers: int,
           warm: tuple[list[float], list[float]]) -> None:
    load = os.getloadavg()
    print(f"\nmachine: {os.cpu_count()} cores, load average {load[0]:.1f} / {load[1]:.1f} / {load[2]:.1f}; "
          f"--workers {workers}; frames hold {grasps:,.0f} 6D grasps (before the per-part cap) and {rects:,.0f} "
          f"rects on average")
    for key in ("all", "one"):
        for r in runs.get(key, []):
            if r is not None:
                print(_line(r))
    _, assign, candidates, project, export = runs["all"]
    if "one" in runs:
        _, _, _, p1, e1 = runs["one"]
        print(f"\nnet CPU per frame, 1 scene → {len(facts['scenes'])} scenes: project {p1.net_cpu_per_unit:.2f} → "
              f"{project.net_cpu_per_unit:.2f} s, export {e1.net_cpu_per_unit:.3f} → "
              f"{export.net_cpu_per_unit:.3f} s (every frame reads only its own scene's files)")

    density = GRASPNET_POINTS / facts["points"]
    a_obj = assign.cpu_s / assign.units
    p_frame = project.net_cpu_per_unit
    e_frame = export.net_cpu_per_unit
    c_obj = candidates.cpu_s / candidates.units
    hours = {
        "assign": a_obj * density * GRASPNET_OBJECTS / CORES / 3600,
        "candidates": c_obj * density * GRASPNET_OBJECTS / CORES / 3600,
        "project": p_frame * max(1.0, density) * GRASPNET_FRAMES / CORES / 3600,
        "export": e_frame * GRASPNET_FRAMES / CORES / 3600,
    }
    total = sum(hours.values())
    # A worker on GraspNet stays on a scene for its share of the scene's 2 × 256 frames: it pays the cold
    # extra (models, the scene's collision labels, the candidates) once per scene over that many frames.
    cold, hot = warm
    frames_per_worker_scene = 2 * 256 / CORES
    cold_extra = max(0.0, sum(cold) - sum(hot))
    steady = sum(hot) / max(1, len(hot)) + cold_extra / frames_per_worker_scene
    steady_hours = {**hours, "project": steady * max(1.0, density) * GRASPNET_FRAMES / CORES / 3600}
    steady_total = sum(steady_hours.values())
    stages = (assign, candidates, project, export)
    peak = max(r.peak("worker", "hwm_kb") or r.peak("driver", "hwm_kb") for r in stages)
    anon = max(r.peak("worker", "anon_kb") or r.peak("driver", "anon_kb") for r in stages)
    print(f"\nextrapolation to GraspNet-1Billion ({GRASPNET_FRAMES:,} frames, {GRASPNET_OBJECTS} objects, {CORES} cores)")
    print("assumptions: net CPU per frame (without the cost per run) and per object (with it); CPU time divides "
          "linearly over the cores (the stages are embarrassingly parallel; reading the dataset keeps up); "
          "assign's and the candidates' cost grow linearly with grasp points (Np × 1,200 grasp centres, "
          "Np × 14,400 label entries) and "
          f"project's whole per-frame cost is scaled by the same {density:.2f}× for GraspNet's {GRASPNET_POINTS:,} "
          f"points against these {facts['points']:,.0f} (an upper bound: part masks do not grow with the labels); "
          "export does not depend on the label density (frames keep ≤ 256 grasps per part, shards ≤ 2,000).")
    print(f"project in one worker, scene {facts['scenes'][0]}'s {len(hot)} frames twice (in this process): cold "
          f"{' '.join(f'{x:.2f}' for x in cold)} CPU-s, warm {' '.join(f'{x:.2f}' for x in hot)} CPU-s; steady "
          f"state = warm mean + the cold extra ({cold_extra:.1f} CPU-s per scene and worker) over "
          f"{frames_per_worker_scene:.0f} frames per scene and worker = {steady:.3f} CPU-s per frame")
    print(f"  {'stage':<10} {'as run':>8} {'steady':>8}")
    for name, h in hours.items():
        print(f"  {name:<10} {h:6.2f} h {steady_hours[name]:6.2f} h")
    print(f"  {'total':<10} {total:6.2f} h {steady_total:6.2f} h   goal ≤ {GOAL_HOURS:.0f} h: as run "
          f"{'met' if total <= GOAL_HOURS else 'NOT met'}, steady state {'met' if steady_total <= GOAL_HOURS else 'NOT met'}")
    print(f"  peak RSS per worker {peak:.2f} GB (anonymous {anon:.2f} GB)   goal ≤ {GOAL_RSS_GB:.0f} GB: "
          f"{'met' if peak <= GOAL_RSS_GB else 'NOT met'} (at {facts['points']:,.0f} points; mapped label pages "
          "grow with the density, anonymous memory with the grasps of one frame)")
    print(json.dumps({"hours": hours, "total_hours": total, "steady_hours": steady_hours,
                      "steady_total_hours": steady_total, "warm_frame_cpu_s": steady, "peak_rss_gb": peak,
                      "peak_anon_gb": anon}))


if __name__ == "__main__":
    main()
