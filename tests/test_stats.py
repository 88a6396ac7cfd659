"""rgtools.stats: the object/part table and the dataset row from hand-written frame files."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from rgtools import fileio, stats
from rgtools.errors import DataError
from rgtools.project import FrameLabels, save_frame_labels
from rgtools.testing import run_cli
from rgtools.workspace import Workspace


def frame(scene_id, ann_id, objs, parts_rows):
    """objs: [(obj_id, has_parts, num_grasps, num_rects)]; parts_rows: [(obj_id, k, name, area, g, r)]."""
    o = np.array(objs, dtype=object).reshape(-1, 4)
    p = np.array(parts_rows, dtype=object).reshape(-1, 6)
    return FrameLabels(
        scene_id=scene_id, camera="kinect", ann_id=ann_id, obj_ids=o[:, 0].astype(np.int32),
        obj_has_parts=o[:, 1].astype(bool), obj_mask_areas=np.full(len(o), 500, np.int32),
        obj_num_grasps=o[:, 2].astype(np.int32), obj_num_rects=o[:, 3].astype(np.int32),
        dropped_obj_ids=np.zeros(0, np.int32), part_mask=np.zeros((4, 6), np.uint8),
        rects=np.zeros((0, 7), np.float32), rect_parts=np.zeros(0, np.int16),
        grasps=np.zeros((0, 17), np.float32), grasp_parts=np.zeros(0, np.int16),
        part_obj_ids=p[:, 0].astype(np.int32), part_indices=p[:, 1].astype(np.int16),
        part_names=p[:, 2].astype(str), part_areas=p[:, 3].astype(np.int32),
        part_num_grasps=p[:, 4].astype(np.int32), part_num_rects=p[:, 5].astype(np.int32), settings_hash="x")


@pytest.fixture()
def projected(tmp_path):
    root = tmp_path / "data"
    root.mkdir()
    fileio.write_json(root / "catalog.json", {"dataset": "t", "version": 1, "objects": [
        {"id": 0, "name": "mug", "category": "mug", "parts": ["handle", "body"]},
        {"id": 3, "name": "ball", "category": "ball", "parts": []}]})
    ws = Workspace.for_root(root)
    frames = [
        (0, 0, [(0, True, 100, 10), (3, False, 50, 4)],
         [(0, 1, "handle", 40, 30, 2), (0, 2, "body", 60, 70, 8)]),
        (0, 1, [(0, True, 200, 20)], [(0, 1, "handle", 0, 50, 0), (0, 2, "body", 80, 150, 20)]),
        (2, 0, [(3, False, 70, 6)], []),
    ]
    for scene_id, ann_id, objs, rows in frames:
        save_frame_labels(ws.frame(scene_id, "kinect", ann_id), frame(scene_id, ann_id, objs, rows))
    return root, ws


def test_compute_stats(projected):
    root, _ = projected
    s = stats.compute_stats(root)
    by_id = {o.obj_id: o for o in s.objects}
    assert by_id[0].name == "mug" and by_id[0].parts == ["handle", "body"]
    assert (by_id[0].samples, by_id[0].scenes) == (2, 1)
    assert by_id[0].grasps_6d_per_sample == pytest.approx(150) and by_id[0].rects_per_sample == pytest.approx(15)
    assert (by_id[3].samples, by_id[3].scenes, by_id[3].grasps_6d_per_sample) == (2, 2, 60)
    handle = next(p for p in s.parts if p.part == "handle")
    assert handle.samples_visible == 1 and handle.mean_area == pytest.approx(40)
    assert handle.grasps_6d_per_sample == pytest.approx(40) and handle.rects_per_sample == pytest.approx(1)
    assert (s.num_objects, s.num_parts, s.num_samples, s.num_grasps) == (2, 2, 3, 420)
    assert s.grasps_per_object == pytest.approx(420 / 4)
    assert s.num_instructions is None and s.dataset_row()["instructions"] == "n/a"
    assert s.objects_without_parts == [3]
    # handle: visible in 1 sample, with rects there; body: visible in 2, with rects in both
    assert (handle.samples_with_target, handle.target_share) == (1, 1.0)
    json.dumps(s.to_json())


def test_target_share_and_never_target_warning(tmp_path, caplog):
    root = tmp_path / "data"
    root.mkdir()
    fileio.write_json(root / "catalog.json", {"dataset": "t", "version": 1, "objects": [
        {"id": 2, "name": "knife", "category": "knife", "parts": ["handle", "blade"]}]})
    ws = Workspace.for_root(root)
    # blade visible in 3 samples, never with a rect; handle visible in 3, with rects in 2 of them;
    # a sample where the handle is hidden but has rects (centres elsewhere) does not count as a target
    rows = [[(2, 1, "handle", 50, 10, 3), (2, 2, "blade", 30, 5, 0)],
            [(2, 1, "handle", 60, 10, 0), (2, 2, "blade", 30, 0, 0)],
            [(2, 1, "handle", 70, 10, 1), (2, 2, "blade", 25, 0, 0)],
            [(2, 1, "handle", 0, 10, 4), (2, 2, "blade", 0, 0, 0)]]
    for ann_id, r in enumerate(rows):
        save_frame_labels(ws.frame(0, "kinect", ann_id), frame(0, ann_id, [(2, True, 30, 4)], r))
    with caplog.at_level("WARNING", logger="rgtools.stats"):
        s = stats.run_stats(stats.StatsConfig(root=root, plots=False))
    handle, blade = sorted(s.parts, key=lambda p: p.part_index)
    assert (handle.samples_visible, handle.samples_with_target) == (3, 2)
    assert handle.target_share == pytest.approx(2 / 3) and blade.target_share == 0.0
    assert [p.part for p in s.parts_never_target()] == ["blade"]
    assert "never a target" in caplog.text and "2 knife / blade" in caplog.text and "handle" not in caplog.text
    header, table = stats.stats_tables(s)["parts"]
    assert header[-1] == "Visible with a target (%)" and [r[-1] for r in table] == [66.7, 0.0]
    assert json.loads((ws.stats_dir / "stats.json").read_text())["parts"][0]["target_share"] == pytest.approx(2 / 3)


def test_instruction_counts(projected, tmp_path):
    root, _ = projected
    path = tmp_path / "instr.jsonl"
    records = [{"id": "a", "object_id": 0, "part": "handle"}, {"id": "b", "object_id": 0, "part": None},
               {"id": "c", "object_id": 0, "part": "handle"}, {"id": "d", "object_id": 3},
               {"id": "e", "object_id": 3, "status": "draft"}, {"id": "f", "object_id": 0, "status": "approved"}]
    path.write_text("\n".join(json.dumps(r) for r in records) + "\n")
    s = stats.compute_stats(root, instructions=path)
    assert s.num_instructions == 5
    assert {o.obj_id: o.instructions for o in s.objects} == {0: 4, 3: 1}
    assert {p.part: p.instructions for p in s.parts} == {"handle": 2, "body": 0}
    path.write_text('{"id": "x"}\n')
    with pytest.raises(DataError, match="line 1"):
        stats.compute_stats(root, instructions=path)


def test_run_stats_writes_tables_and_plots(projected):
    root, ws = projected
    assert run_cli(["stats", "--root", str(root)]) == 0
    out = ws.stats_dir
    for name in ("objects", "parts", "dataset"):
        assert (out / f"{name}.md").read_text().count("|") > 6
    rows = list(csv.reader((out / "objects.csv").open()))
    assert rows[0][:3] == ["Object id", "Object name", "Part names"]
    assert rows[1][:3] == ["0", "mug", "handle, body"] and rows[2][2] == "-"
    assert float(rows[1][3]) == pytest.approx(150)
    ds = list(csv.reader((out / "dataset.csv").open()))
    assert ds[1] == ["2", "2", "n/a", "420", "105.0", "3"]
    for png in ("grasps_per_object.png", "parts_per_object.png", "part_areas.png"):
        assert (out / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_stats_without_frames_is_a_clear_error(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(DataError, match="rgtools project"):
        stats.compute_stats(tmp_path / "empty")
