"""Fault injection: malformed inputs across every stage, concurrent runs and kills.

Each row of :data:`CASES` plants one fault in a private copy of a small, complete world (a GraspNet root
with its workspace, shards exported from it, a training run, instruction files), runs one ``rgtools``
command in-process and asserts the contract of the CLI:

- exit code 1;
- exactly one ``error:`` line on stderr, naming the file (or option) at fault; ``check`` instead lists the
  fault as ``error`` lines that all name it;
- no traceback, and not the last-resort "unexpected ..." message (the fault was recognised);
- no file that existed before the run was changed or removed.

:func:`test_kill_project_at_random_instants` SIGKILLs ``rgtools project`` at random instants and checks
that what is on disk is always a consistent state and that a restart completes it byte-identically.
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import shutil
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import pytest
import scipy.io

from rgtools import fileio
from rgtools import graspnet as g
from rgtools.testing import run_cli

# ---------------------------------------------------------------------------------------------------
# The world every case starts from
# ---------------------------------------------------------------------------------------------------


class World:
    """The files of one fault case, all under ``base``."""

    def __init__(self, base: Path):
        self.base = base
        self.root, self.ws = base / "root", base / "root.rgtools"
        self.shards, self.run = base / "shards", base / "run"
        self.instr, self.preds = base / "instr.jsonl", base / "preds.jsonl"

    def frame(self, kind: str, scene: int = 0, camera: str = "kinect", ann: int = 1) -> Path:
        return g.frame_path(self.root, scene, camera, kind, ann)

    def cam(self, kind: str, scene: int = 0, camera: str = "kinect") -> Path:
        return g.camera_file(self.root, scene, camera, kind)


@pytest.fixture(scope="module")
def base_world(tiny_graspnet_root, tmp_path_factory) -> World:
    """Root + workspace (ground-truth parts, assign, project), shards, a run folder and instruction files."""
    import torch

    from rgtools.assign import AssignConfig, run_assign
    from rgtools.export import ExportConfig, export
    from rgtools.models import build_model
    from rgtools.models.config import ModelConfig
    from rgtools.parts import import_ground_truth
    from rgtools.project import ProjectConfig, run_project
    from rgtools.train import TrainConfig, save_checkpoint
    from rgtools.workspace import Workspace

    w = World(tmp_path_factory.mktemp("faults") / "world")
    shutil.copytree(tiny_graspnet_root.root, w.root)
    import_ground_truth(w.root, Workspace.for_root(w.root))
    run_assign(AssignConfig(root=w.root))
    run_project(ProjectConfig(root=w.root, workers=1))
    export(ExportConfig(root=w.root, out=w.shards, executor="serial", frames_per_shard=2))
    mcfg = ModelConfig(name="grconvnet", image_size=32, channels=4)
    model = build_model(mcfg)
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    save_checkpoint(w.run, model, TrainConfig(data=str(w.shards), model=mcfg, out=str(w.run)), epoch=0, step=0,
                    optimizer=opt)
    lines = Path("manifests/synthetic/instructions.jsonl").read_text(encoding="utf-8").splitlines()[:20]
    w.instr.write_text("\n".join(lines) + "\n", encoding="utf-8")
    w.preds.write_text(json.dumps({"key": "a", "instruction_id": "i", "image_size": 32,
                                   "rects": [[1, 2, 3, 4, 5, 0.5, 0]]}) + "\n", encoding="utf-8")
    return w


# ---------------------------------------------------------------------------------------------------
# Fault planting helpers (they write malformed files directly, bypassing rgtools' checking writers)
# ---------------------------------------------------------------------------------------------------


def edit_mat(path: Path, fn: Callable[[dict], None]) -> None:
    mat = {k: v for k, v in scipy.io.loadmat(path).items() if not k.startswith("__")}
    fn(mat)
    scipy.io.savemat(path, mat)


def scale_rotation(mat: dict) -> None:
    mat["poses"] = mat["poses"].copy()
    mat["poses"][:3, :3, 0] *= 3.0


def set_item(key: str, index: tuple, value) -> Callable[[dict], None]:
    def fn(mat: dict) -> None:
        arr = np.array(mat[key], dtype=np.float64)
        arr[index] = value
        mat[key] = arr
    return fn


def edit_npy(path: Path, fn: Callable[[np.ndarray], np.ndarray | None]) -> None:
    arr = np.load(path)
    out = fn(arr)
    np.save(path, arr if out is None else out)


def edit_npz(path: Path, fn: Callable[[dict], None], compressed: bool = True) -> None:
    with np.load(path) as z:
        arrays = {k: z[k] for k in z.files}
    fn(arrays)
    (np.savez_compressed if compressed else np.savez)(path, **arrays)


def truncate(path: Path, keep: float = 0.5) -> None:
    data = path.read_bytes()
    path.write_bytes(data[: int(len(data) * keep)])


def flip_byte(path: Path, at: int) -> None:
    data = bytearray(path.read_bytes())
    data[at] ^= 0xFF
    path.write_bytes(bytes(data))


def replace_text(path: Path, old: str, new: str) -> None:
    text = path.read_text(encoding="utf-8")
    assert old in text, (path, old)
    path.write_text(text.replace(old, new, 1), encoding="utf-8")


def set_xml_position(path: Path, text: str, tag: str = "pos_in_world") -> None:
    """Replace the first object's ``<tag>`` values."""
    import re

    xml = path.read_text(encoding="utf-8")
    path.write_text(re.sub(rf"<{tag}>[^<]*</{tag}>", f"<{tag}>{text}</{tag}>", xml, count=1), encoding="utf-8")


def write_ply_vertices(w: World, obj_id: int, fn: Callable[[np.ndarray], None]) -> None:
    import trimesh

    mesh = g.read_model_mesh(w.root, obj_id)
    vertices = np.array(mesh.vertices)
    fn(vertices)
    g.write_model(w.root, obj_id, trimesh.Trimesh(vertices, mesh.faces, process=False))


def put(value):
    def fn(arr):
        arr.flat[0] = value
    return fn


def nan_key(key: str, everywhere: bool = False):
    def fn(arrays):
        a = arrays[key].astype(np.float32)
        if everywhere:
            a[:] = np.nan
        else:
            a.flat[a.size // 2] = np.inf
        arrays[key] = a
    return fn


def first_record_line(w: World) -> str:
    return w.instr.read_text(encoding="utf-8").splitlines()[0]


def shard_name(w: World, split: str = "train") -> Path:
    manifest = json.loads((w.shards / "manifest.json").read_text(encoding="utf-8"))
    return w.shards / next(s["name"] for s in manifest["shards"] if s["split"] == split)


def corrupt_manifest_entry(w: World) -> None:
    doc = json.loads((w.shards / "manifest.json").read_text(encoding="utf-8"))
    del doc["shards"][0]["sha256"]
    (w.shards / "manifest.json").write_text(json.dumps(doc), encoding="utf-8")


def write_catalog(w: World, objects: list[dict]) -> None:
    (w.root / "catalog.json").write_text(json.dumps({"dataset": "t", "objects": objects}), encoding="utf-8")


def other_files(path: Path) -> None:
    path.mkdir()
    (path / "thesis.tex").write_text("precious", encoding="utf-8")


def fake_export_of_other_root(w: World, out: Path) -> None:
    out.mkdir()
    (out / "config.json").write_text(json.dumps({"root": "/data/other", "format": "webdataset"}), encoding="utf-8")
    (out / "manifest.json").write_text("{}", encoding="utf-8")


def fail_writes(code: int, under: str):
    """Patch os.replace so that every atomic write under ``under`` fails with OSError ``code``."""
    def plant(w: World, monkeypatch) -> None:
        real = os.replace
        target = str(w.base / under)

        def replace(src, dst, *a, **kw):
            if str(dst).startswith(target):
                raise OSError(code, os.strerror(code), str(dst))
            return real(src, dst, *a, **kw)

        monkeypatch.setattr(os, "replace", replace)
    return plant


# ---------------------------------------------------------------------------------------------------
# The table
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Case:
    id: str
    argv: Callable[[World], list]
    plant: Callable[[World], None] | None
    names: Callable[[World], str]
    """The text the error line must contain: the file's path relative to the world, or an option."""
    check: bool = False
    """``rgtools check`` reports problems as ``error`` lines on stdout instead of one ``error:`` line."""
    patch: Callable | None = None
    """``patch(world, monkeypatch)``: a fault injected into the process (a full disk, a read-only folder)."""


def CHECK(w):
    return ["check", "--root", w.root]


def DEEP(w):
    return ["check", "--root", w.root, "--deep"]


def PROJECT(w):
    return ["project", "--root", w.root, "--workers", "1", "--force"]


def ASSIGN(w):
    return ["assign", "--root", w.root, "--force"]


def IMPORT_GT(w):
    return ["parts", "import-gt", "--root", w.root, "--overwrite"]


def EXPORT(out: str = "out"):
    return lambda w: ["export", "--root", w.root, "--out", w.base / out, "--executor", "serial"]


def EXPORT_INSTR(w):
    return [*EXPORT()(w), "--instructions", w.instr]


def TRAIN(out: str = "newrun", *extra: str):
    return lambda w: ["train", "--data", w.shards, "--out", w.base / out, "--image-size", "32", "--channels", "4",
                      "--epochs", "1", "--max-steps", "1", *extra]


def RESUME(w):
    return ["train", "--data", w.shards, "--out", w.run, "--image-size", "32", "--channels", "4",
            "--epochs", "2", "--max-steps", "1", "--resume"]


def EVAL(w):
    return ["eval", "--ckpt", w.run, "--data", w.shards, "--out", w.base / "eval", "--overlays", "0"]


def EVAL_PREDS(w):
    return ["eval", "--predictions", w.preds, "--data", w.shards, "--out", w.base / "eval", "--overlays", "0"]


def VALIDATE(w):
    return ["instructions", "validate", w.instr, "--no-coverage"]


def VALIDATE_COVERAGE(w):
    return ["instructions", "validate", w.instr]


def MERGE(out: str = "merged.jsonl"):
    return lambda w: ["instructions", "merge", w.instr, "-o", w.base / out]


def rel(p: str) -> Callable[[World], str]:
    return lambda w: p


F = "scenes/scene_0000/kinect"
CASES: list[Case] = [
    # -- check, fast: non-finite values and non-orthonormal rotations are found without --deep -------------
    Case("check-meta-nan-pose", CHECK, lambda w: edit_mat(w.frame("meta"), set_item("poses", (0, 3, 0), np.nan)),
         rel(f"{F}/meta/0001.mat"), check=True),
    Case("check-meta-scaled-rotation", CHECK, lambda w: edit_mat(w.frame("meta"), scale_rotation),
         rel(f"{F}/meta/0001.mat"), check=True),
    Case("check-meta-translation-1e30", CHECK,
         lambda w: edit_mat(w.frame("meta"), set_item("poses", (2, 3, 1), 1e30)), rel(f"{F}/meta/0001.mat"),
         check=True),
    Case("check-meta-zero-focal", CHECK,
         lambda w: edit_mat(w.frame("meta"), set_item("intrinsic_matrix", (0, 0), 0.0)),
         rel(f"{F}/meta/0001.mat"), check=True),
    Case("check-meta-factor-depth-nan", CHECK,
         lambda w: edit_mat(w.frame("meta"), set_item("factor_depth", (0, 0), np.nan)),
         rel(f"{F}/meta/0001.mat"), check=True),
    Case("check-meta-truncated", CHECK, lambda w: truncate(w.frame("meta")), rel(f"{F}/meta/0001.mat"), check=True),
    Case("check-meta-missing-key", CHECK, lambda w: edit_mat(w.frame("meta"), lambda m: m.pop("intrinsic_matrix")),
         rel(f"{F}/meta/0001.mat"), check=True),
    Case("check-camera-poses-nan", CHECK, lambda w: edit_npy(w.cam("camera_poses"), put(np.nan)),
         rel(f"{F}/camera_poses.npy"), check=True),
    Case("check-camera-poses-scaled", CHECK,
         lambda w: edit_npy(w.cam("camera_poses"), lambda a: a * np.diag([2.0, 2, 2, 1])),
         rel(f"{F}/camera_poses.npy"), check=True),
    Case("check-camK-inf", CHECK, lambda w: edit_npy(w.cam("camK"), put(np.inf)), rel(f"{F}/camK.npy"), check=True),
    Case("check-table-pose-shear", CHECK,
         lambda w: edit_npy(w.cam("cam0_wrt_table"), lambda a: a + np.array([[0, 0.5, 0, 0]] + [[0] * 4] * 3)),
         rel(f"{F}/cam0_wrt_table.npy"), check=True),
    Case("check-rs-wrt-kn-nan", CHECK, lambda w: edit_npy(g.rs_wrt_kn_path(w.root, 0), put(np.nan)),
         rel("scenes/scene_0000/rs_wrt_kn.npy"), check=True),
    Case("check-xml-nan", CHECK, lambda w: set_xml_position(w.frame("annotations"), "nan 0 0"),
         rel(f"{F}/annotations/0001.xml"), check=True),
    Case("check-xml-translation-1e30", CHECK, lambda w: set_xml_position(w.frame("annotations"), "1e30 0 0"),
         rel(f"{F}/annotations/0001.xml"), check=True),
    Case("check-xml-zero-quaternion", CHECK,
         lambda w: set_xml_position(w.frame("annotations"), "0 0 0 0", "ori_in_world"),
         rel(f"{F}/annotations/0001.xml"), check=True),
    Case("check-xml-truncated", CHECK, lambda w: truncate(w.frame("annotations")), rel(f"{F}/annotations/0001.xml"),
         check=True),
    Case("check-object-list-not-utf8", CHECK, lambda w: g.object_id_list_path(w.root, 0).write_bytes(b"0\n\xff2\n"),
         rel("scenes/scene_0000/object_id_list.txt"), check=True),
    Case("check-object-list-text", CHECK, lambda w: g.object_id_list_path(w.root, 0).write_text("0\nmug\n"),
         rel("scenes/scene_0000/object_id_list.txt"), check=True),
    Case("check-object-list-negative", CHECK, lambda w: g.object_id_list_path(w.root, 0).write_text("0\n-2\n"),
         rel("scenes/scene_0000/object_id_list.txt"), check=True),
    Case("check-depth-wrong-size", CHECK,
         lambda w: g.write_depth(w.frame("depth"), np.ones((12, 16), np.uint16)), rel(f"{F}/depth/0001.png"),
         check=True),
    Case("check-depth-8-bit", CHECK, lambda w: cv2.imwrite(str(w.frame("depth")), np.ones((24, 32), np.uint8)),
         rel(f"{F}/depth/0001.png"), check=True),
    Case("check-rgb-truncated", CHECK, lambda w: truncate(w.frame("rgb")), rel(f"{F}/rgb/0001.png"), check=True),
    Case("check-grasp-label-truncated", CHECK, lambda w: truncate(g.grasp_label_path(w.root, 2)),
         rel("grasp_label/002_labels.npz"), check=True),
    Case("check-grasp-label-missing-array", CHECK,
         lambda w: edit_npz(g.grasp_label_path(w.root, 2), lambda a: a.pop("offsets")),
         rel("grasp_label/002_labels.npz"), check=True),
    Case("check-grasp-label-folder-missing", CHECK, lambda w: shutil.rmtree(w.root / "grasp_label"),
         rel("grasp_label"), check=True),
    Case("check-collision-truncated", CHECK, lambda w: truncate(g.collision_label_path(w.root, 1)),
         rel("collision_label/scene_0001/collision_labels.npz"), check=True),
    Case("check-collision-count", CHECK,
         lambda w: edit_npz(g.collision_label_path(w.root, 1), lambda a: a.pop("arr_1")),
         rel("collision_label/scene_0001/collision_labels.npz"), check=True),
    Case("check-ply-garbage", CHECK, lambda w: g.model_mesh_path(w.root, 2).write_bytes(b"\x00garbage" * 10),
         rel("models/002/nontextured.ply"), check=True),
    Case("check-catalog-unknown-id", CHECK, lambda w: write_catalog(w, [{"id": 0, "name": "a", "category": "a"}]),
         rel("catalog.json"), check=True),
    Case("check-catalog-malformed", CHECK, lambda w: (w.root / "catalog.json").write_text("{\"objects\": [1,"),
         rel("catalog.json"), check=True),
    Case("check-symlink-loop", CHECK,
         lambda w: (w.frame("rgb").unlink(), os.symlink(w.frame("rgb").name, w.frame("rgb"))),
         rel(f"{F}/rgb/0001.png"), check=True),
    # -- check --deep: what corrupts a stage downstream ---------------------------------------------------
    Case("deep-grasp-scores-all-nan", DEEP, lambda w: edit_npz(g.grasp_label_path(w.root, 2), nan_key("scores", True)),
         rel("grasp_label/002_labels.npz"), check=True),
    Case("deep-grasp-points-nan", DEEP, lambda w: edit_npz(g.grasp_label_path(w.root, 0), nan_key("points")),
         rel("grasp_label/000_labels.npz"), check=True),
    Case("deep-grasp-offsets-inf", DEEP, lambda w: edit_npz(g.grasp_label_path(w.root, 0), nan_key("offsets")),
         rel("grasp_label/000_labels.npz"), check=True),
    Case("deep-ply-vertices-1e30", DEEP, lambda w: write_ply_vertices(w, 0, lambda v: v.__setitem__((3, 1), 1e30)),
         rel("models/000/nontextured.ply"), check=True),
    Case("deep-ply-vertices-nan", DEEP, lambda w: write_ply_vertices(w, 2, lambda v: v.__setitem__((0, 0), np.nan)),
         rel("models/002/nontextured.ply"), check=True),
    Case("deep-label-value-200", DEEP, lambda w: g.write_label(w.frame("label"), np.full((24, 32), 200)),
         rel(f"{F}/label/0001.png"), check=True),
    Case("deep-rect-nan", DEEP, lambda w: edit_npy(w.frame("rect"), put(np.nan)), rel(f"{F}/rect/0001.npy"),
         check=True),
    Case("deep-parts-gt-out-of-range", DEEP,
         lambda w: edit_npz(g.part_ground_truth_path(w.root, 0), lambda a: a.__setitem__(
             "face_labels", np.full_like(a["face_labels"], 9))),
         rel("parts_gt/000.npz"), check=True),
    # -- project: every reader at the stage's boundary ----------------------------------------------------
    Case("project-depth-wrong-size", PROJECT, lambda w: g.write_depth(w.frame("depth"), np.ones((12, 16), np.uint16)),
         rel(f"{F}/depth/0001.png")),
    Case("project-meta-nan", PROJECT, lambda w: edit_mat(w.frame("meta"), set_item("poses", (0, 3, 0), np.nan)),
         rel(f"{F}/meta/0001.mat")),
    Case("project-meta-scaled-rotation", PROJECT, lambda w: edit_mat(w.frame("meta"), scale_rotation),
         rel(f"{F}/meta/0001.mat")),
    Case("project-label-value-200", PROJECT, lambda w: g.write_label(w.frame("label"), np.full((24, 32), 200)),
         rel(f"{F}/label/0001.png")),
    Case("project-label-truncated", PROJECT, lambda w: truncate(w.frame("label")), rel(f"{F}/label/0001.png")),
    Case("project-camK-zero-focal", PROJECT, lambda w: edit_npy(w.cam("camK"), lambda a: a * 0),
         rel(f"{F}/camK.npy")),
    Case("project-grasp-scores-nan", PROJECT, lambda w: edit_npz(g.grasp_label_path(w.root, 2), nan_key("scores", True)),
         rel("grasp_label/002_labels.npz")),
    Case("project-grasp-label-folder-missing", PROJECT, lambda w: shutil.rmtree(w.root / "grasp_label"),
         rel("grasp_label")),
    Case("project-collision-truncated", PROJECT, lambda w: truncate(g.collision_label_path(w.root, 0)),
         rel("collision_label/scene_0000/collision_labels.npz")),
    Case("project-object-list-not-utf8", PROJECT,
         lambda w: g.object_id_list_path(w.root, 0).write_bytes(b"0\n2\xc3\n"), rel("scenes/scene_0000/object_id_list.txt")),
    Case("project-read-only-workspace", PROJECT, None, rel("root.rgtools/frames"), patch=fail_writes(errno.EROFS, "root.rgtools")),
    Case("project-disk-full", PROJECT, None, rel("root.rgtools/frames"), patch=fail_writes(errno.ENOSPC, "root.rgtools")),
    Case("project-ply-nan", PROJECT, lambda w: write_ply_vertices(w, 2, lambda v: v.__setitem__((0, 0), np.nan)),
         rel("models/002/nontextured.ply")),
    Case("import-gt-ply-1e30", IMPORT_GT, lambda w: write_ply_vertices(w, 0, lambda v: v.__setitem__((3, 1), 1e30)),
         rel("models/000/nontextured.ply")),
    Case("import-gt-parts-out-of-range", IMPORT_GT,
         lambda w: edit_npz(g.part_ground_truth_path(w.root, 0), lambda a: a.__setitem__(
             "face_labels", np.full_like(a["face_labels"], 7))), rel("parts_gt/000.npz")),
    Case("assign-grasp-label-folder-missing", ASSIGN, lambda w: shutil.rmtree(w.root / "grasp_label"),
         rel("root/grasp_label")),
    Case("assign-grasp-points-nan", ASSIGN, lambda w: edit_npz(g.grasp_label_path(w.root, 0), nan_key("points")),
         rel("grasp_label/000_labels.npz")),
    # -- export: never write into something else ----------------------------------------------------------
    Case("export-out-is-another-root", EXPORT("other"), lambda w: shutil.copytree(w.root, w.base / "other"),
         rel("--out")),
    Case("export-out-inside-root", EXPORT("root/shards"), None, rel("--out")),
    Case("export-out-inside-workspace", EXPORT("root.rgtools/shards"), None, rel("--out")),
    Case("export-out-contains-root", EXPORT("."), None, rel("--out")),
    Case("export-out-is-a-file", EXPORT("instr.jsonl"), None, rel("--out")),
    Case("export-out-is-a-run", EXPORT("run"), None, rel("--out")),
    Case("export-out-holds-other-files", EXPORT("thesis"), lambda w: other_files(w.base / "thesis"), rel("--out")),
    Case("export-out-other-export", EXPORT("old"), lambda w: fake_export_of_other_root(w, w.base / "old"),
         rel("--out")),
    Case("export-instructions-not-utf8", EXPORT_INSTR,
         lambda w: w.instr.write_bytes(w.instr.read_bytes() + b'{"id": "caf\xe9"}\n'), rel("instr.jsonl:21")),
    Case("export-instructions-nul", EXPORT_INSTR,
         lambda w: w.instr.write_bytes(w.instr.read_bytes()[:50] + b"\x00" + w.instr.read_bytes()[50:]),
         rel("instr.jsonl:1")),
    Case("export-disk-full", EXPORT(), None, rel("out"), patch=fail_writes(errno.ENOSPC, "out")),
    Case("export-locked-by-another-run", EXPORT(), None, rel("another rgtools run"),
         patch=lambda w, mp: _hold_lock(w.base / "out", "export")),
    # -- instructions validate / merge ------------------------------------------------------------------
    Case("validate-empty-file", VALIDATE_COVERAGE, lambda w: w.instr.write_text(""), rel("instr.jsonl")),
    Case("validate-nul-byte", VALIDATE, lambda w: w.instr.write_bytes(b"\x00" + w.instr.read_bytes()),
         rel("instr.jsonl:1")),
    Case("validate-latin1", VALIDATE,
         lambda w: w.instr.write_bytes(first_record_line(w).replace("mug", "caf\u00e9").encode("latin-1") + b"\n"),
         rel("instr.jsonl:1")),
    Case("validate-bad-json", VALIDATE, lambda w: w.instr.write_text(first_record_line(w)[:-5] + "\n"),
         rel("instr.jsonl:1")),
    Case("validate-missing-field", VALIDATE,
         lambda w: w.instr.write_text(json.dumps({k: v for k, v in json.loads(first_record_line(w)).items()
                                                  if k != "split"}) + "\n"), rel("instr.jsonl:1")),
    Case("merge-out-is-a-folder", MERGE("run"), None, rel("-o")),
    Case("merge-input-not-utf8", MERGE(), lambda w: w.instr.write_bytes(b"\xfe\xff" + w.instr.read_bytes()),
         rel("instr.jsonl:1")),
    Case("merge-bad-time", MERGE(), lambda w: w.instr.write_text(
        first_record_line(w).replace("2026-12-13T00:00:00+00:00", "yesterday") + "\n"), rel("instr.jsonl:1")),
    Case("stats-instructions-not-utf8", lambda w: ["stats", "--root", w.root, "--instructions", w.instr, "--no-plots"],
         lambda w: w.instr.write_bytes(w.instr.read_bytes() + b"\xc0\xaf\n"), rel("instr.jsonl:21")),
    Case("assemble-texts-not-utf8", lambda w: ["instructions", "assemble", w.base / "texts.yaml", "-o", w.base / "a.jsonl"],
         lambda w: (w.base / "texts.yaml").write_bytes(b"synthetic:\n  mug: [caf\xe9]\n"), rel("texts.yaml:2")),
    # -- train: shards, run folders, options -----------------------------------------------------------
    Case("train-existing-run-without-resume", TRAIN("run"), None, rel("--out")),
    Case("train-out-inside-shards", TRAIN("shards/run"), None, rel("--out")),
    Case("train-out-is-a-root", TRAIN("root"), None, rel("--out")),
    Case("train-out-is-a-file", TRAIN("instr.jsonl"), None, rel("--out")),
    Case("train-lr-nan", TRAIN("newrun", "--lr", "nan"), None, rel("--lr")),
    Case("train-grad-clip-inf", TRAIN("newrun", "--grad-clip", "inf"), None, rel("--grad-clip")),
    Case("train-manifest-garbage", TRAIN(), lambda w: (w.shards / "manifest.json").write_text("{\"shards\": [tru"),
         rel("shards/manifest.json")),
    Case("train-manifest-zero-bytes", TRAIN(), lambda w: (w.shards / "manifest.json").write_bytes(b""),
         rel("shards/manifest.json")),
    Case("train-manifest-entry", TRAIN(), corrupt_manifest_entry, rel("shards/manifest.json")),
    Case("train-shard-truncated", TRAIN(), lambda w: truncate(shard_name(w)), lambda w: shard_name(w).name),
    Case("train-shard-missing", TRAIN(), lambda w: shard_name(w).unlink(), lambda w: shard_name(w).name),
    Case("train-shard-bit-flip-verify", TRAIN("newrun", "--verify"), lambda w: flip_byte(shard_name(w), 700),
         lambda w: shard_name(w).name),
    Case("eval-samples-index-garbage", EVAL_PREDS,
         lambda w: (w.shards / "index" / "samples.jsonl").write_text('{"key": "s0"}\n'),
         rel("shards/index/samples.jsonl:1")),
    Case("train-index-not-utf8", TRAIN(),
         lambda w: (w.shards / "index" / "instructions.jsonl").write_bytes(b"\xff\n"),
         rel("shards/index/instructions.jsonl:1")),
    Case("train-locked-by-another-run", RESUME, None, rel("another rgtools run"),
         patch=lambda w, mp: _hold_lock(w.run, "train")),
    Case("resume-state-truncated", RESUME, lambda w: truncate(w.run / "training_state.pt"),
         rel("run/training_state.pt")),
    Case("resume-weights-zero-bytes", RESUME, lambda w: (w.run / "model.safetensors").write_bytes(b""),
         rel("run/model.safetensors")),
    Case("resume-config-garbage", RESUME, lambda w: (w.run / "config.json").write_text("model: grconvnet"),
         rel("run/config.json")),
    # -- eval: checkpoints and predictions -------------------------------------------------------------
    Case("eval-weights-truncated", EVAL, lambda w: truncate(w.run / "model.safetensors"), rel("run/model.safetensors")),
    Case("eval-weights-garbage", EVAL, lambda w: (w.run / "model.safetensors").write_bytes(os.urandom(4096)),
         rel("run/model.safetensors")),
    Case("eval-config-zero-bytes", EVAL, lambda w: (w.run / "config.json").write_bytes(b""), rel("run/config.json")),
    Case("eval-config-not-a-run", EVAL, lambda w: (w.run / "config.json").write_text("[1, 2]"), rel("run/config.json")),
    Case("eval-predictions-not-utf8", EVAL_PREDS, lambda w: w.preds.write_bytes(w.preds.read_bytes() + b"\x80\n"),
         rel("preds.jsonl:2")),
    Case("eval-predictions-duplicate", EVAL_PREDS, lambda w: w.preds.write_bytes(w.preds.read_bytes() * 2),
         rel("preds.jsonl:2")),
    Case("eval-manifest-garbage", EVAL_PREDS, lambda w: (w.shards / "manifest.json").write_text("nope"),
         rel("shards/manifest.json")),
]


_HELD: list = []


def _hold_lock(folder: Path, stage: str) -> None:
    """Another run holding the folder's lock (an open lock file: flock conflicts across open files)."""
    cm = fileio.output_lock(folder, stage)
    cm.__enter__()
    _HELD.append(cm)


LOG_PREFIXES = ("WARNING ", "INFO ", "DEBUG ")


def _snapshot(base: Path) -> dict[str, str]:
    out = {}
    for p in sorted(base.rglob("*")):
        if p.is_file() and not p.is_symlink() and p.name != fileio.LOCK_NAME:
            out[p.relative_to(base).as_posix()] = hashlib.sha256(p.read_bytes()).hexdigest()
    return out


def run_cli_output(argv: list, capsys) -> tuple[int, str, str]:
    capsys.readouterr()
    code = run_cli(["-q", *argv])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_the_table_is_large_and_unique():
    ids = [c.id for c in CASES]
    assert len(ids) == len(set(ids))
    assert len(CASES) >= 60
    assert len({c.argv(World(Path("w")))[0] for c in CASES}) >= 6  # check, project, assign, export, train, ...


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_malformed_input(case: Case, base_world: World, tmp_path, capsys, monkeypatch):
    w = World(tmp_path / "world")
    shutil.copytree(base_world.base, w.base, symlinks=True)
    monkeypatch.chdir(Path(__file__).resolve().parent.parent)
    if case.plant is not None:
        case.plant(w)
    before = _snapshot(w.base)
    if case.patch is not None:
        case.patch(w, monkeypatch)
    try:
        code, out, err = run_cli_output(case.argv(w), capsys)
    finally:
        while _HELD:
            _HELD.pop().__exit__(None, None, None)
    assert "Traceback" not in out + err
    assert code == 1, (out, err)
    expected = case.names(w)
    if case.check:
        errors = [line for line in out.splitlines() if line.startswith("error ")]
        assert errors, out
        assert all(expected in line for line in errors), (expected, errors)
    else:  # one line on stderr besides log records: the CLI's "error: ..." (validate: the issue itself)
        lines = [line for line in err.splitlines() if line.strip() and not line.startswith(LOG_PREFIXES)]
        assert len(lines) == 1, err
        assert expected in lines[0], (expected, lines[0])
        assert "unexpected" not in lines[0], lines[0]
    if os.environ.get("RGTOOLS_FAULTS_SHOW"):  # review the messages: RGTOOLS_FAULTS_SHOW=1 pytest -s
        shown = errors if case.check else lines
        sys.__stderr__.write(f"\n{case.id}: {shown[0].replace(str(w.base) + '/', '')}\n")
    after = _snapshot(w.base)
    changed = sorted(k for k, v in before.items() if after.get(k) != v)
    assert not changed, changed


# ---------------------------------------------------------------------------------------------------
# Kills: SIGKILL `rgtools project` at random instants; the state on disk is always consistent
# ---------------------------------------------------------------------------------------------------


def _frame_files(frames: Path) -> dict[str, bytes]:
    return {p.relative_to(frames).as_posix(): p.read_bytes() for p in sorted(frames.rglob("*"))
            if p.is_file() and p.name != fileio.LOCK_NAME and not fileio._TEMP_RE.match(p.name)}


def _temp_files(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.rglob("*") if fileio._TEMP_RE.match(p.name))


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    # zombies count as gone: only processes that can still write matter
    for proc in Path("/proc").iterdir():
        if proc.name.isdigit():
            try:
                fields = (proc / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[2]) == pgid and fields[0] != "Z":
                return True
    return False


def _processes_mentioning(text: str) -> list[int]:
    pids = []
    for proc in Path("/proc").iterdir():
        if proc.name.isdigit():
            try:
                if text in (proc / "cmdline").read_bytes().decode("utf-8", "replace"):
                    pids.append(int(proc.name))
            except OSError:
                continue
    return pids


KILLS = 20


@pytest.mark.slow
def test_kill_project_at_random_instants(base_world: World, tmp_path):
    """SIGKILL ``rgtools project --force`` (every frame rewritten) at 20 random instants, one worker and two.

    After every kill: each frame file and ``settings.json`` is byte-identical to a clean run's (a write is
    all or nothing), no worker outlives the killed run, and the next run is not blocked by the dead run's
    lock. A final restart completes, leaves no temporary file and the same bytes.
    """
    import random
    import signal
    import subprocess
    import time

    w = World(tmp_path / "world")
    shutil.copytree(base_world.base, w.base, symlinks=True)
    frames = w.ws / "frames"
    reference = _frame_files(frames)
    assert len([k for k in reference if k.endswith(".npz")]) == 12
    env = {**os.environ, "RGTOOLS_NO_PROGRESS": "1"}
    repo = Path(__file__).resolve().parent.parent
    base_cmd = [sys.executable, "-c", "from rgtools.cli import main; main()", "-q", "project", "--root", str(w.root)]

    durations = []
    for _ in range(2):  # the second (warm) run is the one the kills are spread over
        t0 = time.monotonic()
        subprocess.run([*base_cmd, "--workers", "1", "--force"], check=True, env=env, cwd=repo,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        durations.append(time.monotonic() - t0)
    full = 0.9 * min(durations)
    rng = random.Random(2026)
    killed = finished = temps_seen = 0
    rewritten: list[int] = []  # per kill: frames rewritten before it (0 = killed while starting up)
    for i in range(KILLS):
        workers = "2" if i % 4 == 3 else "1"
        stamps = {p: p.stat().st_mtime_ns for p in frames.rglob("*.npz") if not fileio._TEMP_RE.match(p.name)}
        log = tmp_path / f"kill{i}.err"  # a file, not a pipe: an orphan holding a pipe would hang the test
        with open(log, "wb") as err_file:
            proc = subprocess.Popen([*base_cmd, "--workers", workers, "--force"], env=env, cwd=repo,
                                    stdout=subprocess.DEVNULL, stderr=err_file, start_new_session=True)
        time.sleep(rng.uniform(0.05, full))
        proc.send_signal(signal.SIGKILL)  # the run's main process only: its workers must follow by themselves
        proc.wait()
        err = log.read_bytes()
        deadline = time.monotonic() + 20
        while _group_alive(proc.pid) and time.monotonic() < deadline:
            time.sleep(0.1)
        orphans = _group_alive(proc.pid)
        if orphans:
            os.killpg(proc.pid, signal.SIGKILL)
        assert not orphans, f"kill {i}: processes of the killed run outlived it"
        if proc.returncode == -signal.SIGKILL:
            killed += 1
            rewritten.append(sum(p.stat().st_mtime_ns != t for p, t in stamps.items()))
        else:
            assert proc.returncode == 0, err.decode()  # finished before the kill (never refused or failed)
            finished += 1
        deadline = time.monotonic() + 10
        while _processes_mentioning(str(w.root)) and time.monotonic() < deadline:
            time.sleep(0.1)  # pool workers get SIGKILL from the kernel when their parent dies
        assert not _processes_mentioning(str(w.root)), "a worker outlived the killed run"
        assert _frame_files(frames) == reference, f"kill {i}: a frame file differs from the clean run's"
        temps_seen += len(_temp_files(frames))
    assert killed >= KILLS // 2, (killed, finished)
    done = subprocess.run(base_cmd + ["--workers", "1"], env=env, cwd=repo, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert _frame_files(frames) == reference
    assert _temp_files(frames) == []  # orphans of killed runs are removed when the next run starts
    print(f"\nkills: {killed} killed mid-run ({sum(0 < r < 12 for r in rewritten)} while writing frames, "
          f"frames rewritten before each kill: {sorted(rewritten)}), {finished} finished first; {temps_seen} "
          "orphan temp file(s) seen after kills and cleaned on restart; every state consistent")


# ---------------------------------------------------------------------------------------------------
# Nothing silent, nothing destroyed, one run per folder, reproducible bytes
# ---------------------------------------------------------------------------------------------------


def test_text_errors_name_file_line_and_column(tmp_path):
    from rgtools.errors import DataError
    from rgtools.validate import iter_text_lines, read_json

    path = tmp_path / "t.jsonl"
    path.write_bytes(b"ok\n\x0cstill line 2\nbad \xff here\n")
    with pytest.raises(DataError) as exc:
        iter_text_lines(path)
    assert str(exc.value).startswith(f"{path}:3: not UTF-8 text (byte 0xff at column 5")
    path.write_bytes("\ufeffa\r\nb\n".encode())
    assert iter_text_lines(path) == [(1, "a"), (2, "b")]  # BOM and CRLF tolerated, form feed is not a break
    path.write_text('{\n  "a": [1,\n}\n')
    with pytest.raises(DataError, match=r"t.jsonl:3: not valid JSON"):
        read_json(path)


def test_rotation_checks():
    from scipy.spatial.transform import Rotation

    from rgtools.validate import rotation_error

    R = Rotation.random(5, random_state=0).as_matrix()
    assert rotation_error(R).max() < 1e-12
    assert rotation_error(R * 3).min() > 1
    mirrored = R.copy()
    mirrored[:, :, 0] *= -1  # orthonormal but det −1: not a rotation
    assert rotation_error(mirrored).min() > 1.5


def test_merge_orders_times_as_datetimes(tmp_path):
    from rgtools.instructions.merge import MergeConfig, merge_files
    from rgtools.instructions.records import InstructionRecord, read_records, write_records

    rec = InstructionRecord.create("synthetic", 0, None, "question", "implicit", "What can I drink coffee from?",
                                   status="approved", split="train")
    # 10:00+05:00 is 05:00 UTC: earlier than 09:00Z although it sorts later as text
    write_records(tmp_path / "ann.jsonl", [rec.with_(reviewer="ann", time="2026-12-13T10:00:00+05:00", note="a")])
    write_records(tmp_path / "bob.jsonl", [rec.with_(reviewer="bob", time="2026-12-13T09:00:00Z", note="b")])
    merge_files(MergeConfig(inputs=(tmp_path / "ann.jsonl", tmp_path / "bob.jsonl"), out=tmp_path / "m.jsonl"))
    (merged,) = read_records(tmp_path / "m.jsonl")
    assert merged.time == "2026-12-13T09:00:00Z"


def test_eval_max_samples_counts_samples_not_batches(tmp_path):
    from rgtools.evaluate import EvalConfig, evaluate_predictions

    preds = tmp_path / "p.jsonl"
    preds.write_text("".join(json.dumps({"key": f"k{i}", "instruction_id": "i", "image_size": 32,
                                         "rects": [[10, 10, 20, 10, 5, 1, 0]]}) + "\n" for i in range(40)))

    def batches(size):
        for b in range(3):
            n = 16
            yield {"key": [f"k{b * n + i}" for i in range(n)], "instruction_id": ["i"] * n,
                   "rects": [np.array([[10, 10, 20, 10, 5, 1, 0]], np.float32)] * n,
                   "scenario": ["object/explicit"] * n, "instruction": ["x"] * n, "target_name": ["mug"] * n}

    cfg = EvalConfig(data="unused", predictions=[str(preds)], out=str(tmp_path / "e"), batch_size=16, max_samples=3,
                     num_overlays=0, image_size=32)
    row = evaluate_predictions(str(preds), cfg, tmp_path / "e", batches_for=batches)
    assert row["samples"] == 3 and row["scenarios"]["all"]["n"] == 3
    assert row["scenarios"]["all"]["r1"] == 1.0  # the rows are the ground truth: every one a hit


def test_orphan_temps_cleaned_but_nothing_else(tmp_path):
    keep = ["a.npz", ".hidden", "x.tmp", "shard.tar", ".notes.txt"]
    orphans = [".0000.abcd1234.tmp.npz", ".settings.Zz_9y8x7.tmp.json", "train-000003.tar.tmp"]
    for name in keep + orphans:
        (tmp_path / "sub").mkdir(exist_ok=True)
        (tmp_path / "sub" / name).write_text("x")
    with fileio.atomic_path(tmp_path / "sub" / "real.json") as tmp:  # what atomic_path names really look like
        assert fileio._TEMP_RE.match(tmp.name)
        tmp.write_text("{}")
    assert fileio.clean_orphan_temps(tmp_path) == len(orphans)
    assert sorted(p.name for p in (tmp_path / "sub").iterdir()) == sorted([*keep, "real.json"])


def test_output_lock_refuses_waits_and_is_not_inherited(tmp_path):
    import multiprocessing as mp

    from rgtools.errors import ConfigError

    with fileio.output_lock(tmp_path, "export"):
        with pytest.raises(ConfigError, match=r"another rgtools run is writing here \(rgtools export, pid \d+\)"):
            with fileio.output_lock(tmp_path, "export", wait=0.3):
                pass
        # a forked worker of the holder closes its copy of the lock: it must not keep the folder locked
        child = mp.get_context("fork").Process(target=time_sleep, args=(60,))
        child.start()
    try:
        # the child drops its copy in its at-fork hook, which a busy machine may schedule a little late:
        # wait up to 10 s (an inherited lock would hold for the child's whole 60 s)
        with fileio.output_lock(tmp_path, "export", wait=10):
            pass
    finally:
        child.kill()
        child.join()
    assert (tmp_path / fileio.LOCK_NAME).read_bytes() == b""  # no stale holder text after release


def time_sleep(seconds: float) -> None:
    import time

    time.sleep(seconds)


def test_second_export_into_a_locked_folder_refuses_then_runs_after_a_kill(base_world: World, tmp_path):
    """Another process holds ``--out`` (a run in progress): export refuses with one line; once that process is
    SIGKILLed the kernel drops its lock and the same export runs."""
    import signal
    import subprocess

    out = tmp_path / "out"
    env = {**os.environ, "RGTOOLS_NO_PROGRESS": "1"}
    holder = subprocess.Popen(
        [sys.executable, "-c", "import sys, time\nfrom rgtools import fileio\n"
         "with fileio.output_lock(sys.argv[1], 'export'):\n    print('locked', flush=True)\n    time.sleep(120)",
         str(out)], env=env, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        cmd = [sys.executable, "-c", "from rgtools.cli import main; main()", "-q", "export", "--root",
               str(base_world.root), "--out", str(out), "--executor", "serial"]
        second = subprocess.run(cmd, env=env, capture_output=True, text=True)
        assert second.returncode == 1 and "Traceback" not in second.stderr
        assert second.stderr.strip().splitlines() == [
            f"error: {out}: another rgtools run is writing here (rgtools export, pid {holder.pid}); wait for it to "
            "finish or choose another output folder"]
        assert sorted(p.name for p in out.iterdir()) == [fileio.LOCK_NAME]  # nothing written meanwhile
    finally:
        holder.send_signal(signal.SIGKILL)
        holder.wait()
    third = subprocess.run(cmd, env=env, capture_output=True, text=True)
    assert third.returncode == 0, third.stderr
    assert (out / "manifest.json").is_file()


def test_write_meta_is_byte_reproducible(tmp_path, monkeypatch):
    import time

    poses = np.tile(np.eye(4), (2, 1, 1))
    K = np.array([[100.0, 0, 16], [0, 100.0, 12], [0, 0, 1]])
    g.write_meta(tmp_path / "a.mat", poses, [0, 2], K)
    monkeypatch.setattr(time, "asctime", lambda *a: "Thu Jan  1 00:00:00 2099")  # scipy's "Created on" clock
    g.write_meta(tmp_path / "b.mat", poses, [0, 2], K)
    assert (tmp_path / "a.mat").read_bytes() == (tmp_path / "b.mat").read_bytes()
    assert (tmp_path / "a.mat").read_bytes().startswith(b"MATLAB 5.0 MAT-file Platform: posix, Created by: rgtools")
    meta = g.read_meta(tmp_path / "b.mat")
    assert meta.obj_ids.tolist() == [0, 2] and np.allclose(meta.poses, poses)


def test_synth_twice_is_byte_identical(tmp_path):
    from rgtools.synth import SynthConfig, synthesize

    common = dict(scenes=1, frames=2, object_ids=(16, 17), cameras=("realsense",), grasp_points=3,
                  min_objects=2, max_objects=2, seed=3)
    trees = []
    for name in ("one", "two"):
        root = synthesize(SynthConfig(out=tmp_path / name, **common)).root
        files = {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}
        doc = json.loads(files.pop("config.json"))
        doc.pop("git_sha", None)
        doc.pop("out", None)
        trees.append((files, doc))
    assert trees[0][0].keys() == trees[1][0].keys() and any(k.endswith(".mat") for k in trees[0][0])
    assert [k for k in trees[0][0] if trees[0][0][k] != trees[1][0][k]] == []
    assert trees[0][1] == trees[1][1]


def test_shards_checked_against_the_manifest(base_world: World, tmp_path):
    from rgtools.data import check_shards, read_shard_manifest
    from rgtools.errors import DataError

    shards = tmp_path / "shards"
    shutil.copytree(base_world.shards, shards)
    manifest = read_shard_manifest(shards)
    check_shards(shards, manifest, verify=True)
    name = shards / manifest["shards"][-1]["name"]
    flip_byte(name, 600)
    check_shards(shards, manifest)  # same size: only the hash sees a flipped bit
    with pytest.raises(DataError, match="sha256 differs"):
        check_shards(shards, manifest, verify=True)
