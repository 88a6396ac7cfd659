"""Part-label storage: round trips, schema, atomicity, ground-truth import, export."""

import json

import numpy as np
import pytest
from rgtools.annotator.sample_data import MUG_PARTS, mug_mesh

from rgtools import parts
from rgtools.errors import ConfigError, DataError
from rgtools.testing import run_cli
from rgtools.workspace import Workspace


def test_new_mesh_object_keeps_face_index(sample_root):
    obj = parts.new_object_parts(sample_root, 0, num_points=3000, seed=1)
    mesh, _ = mug_mesh()
    assert obj.parts == MUG_PARTS and obj.status == "todo" and obj.is_mesh
    assert obj.points.shape == (3000, 3) and obj.points.dtype == np.float32
    assert obj.point_faces.dtype == np.int32 and obj.point_labels.dtype == np.int16
    # every point lies on the triangle it claims
    tri = mesh.triangles[obj.point_faces]
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    dist = np.abs(np.einsum("ij,ij->i", obj.points - tri[:, 0], normals))
    assert dist.max() < 1e-5
    assert obj.manifest["source"]["sha256"] == parts.sha256_file(parts.model_path(sample_root, 0))


def test_point_cloud_object_uses_file_points(sample_root):
    obj = parts.new_object_parts(sample_root, 1)
    assert obj.num_points == 2000 and not obj.is_mesh and obj.point_faces is None


def test_round_trip(sample_root, ws):
    obj = parts.new_object_parts(sample_root, 0, num_points=2000)
    rng = np.random.default_rng(0)
    obj.point_labels[:] = rng.integers(0, 4, obj.num_points)
    parts.set_status(obj, "in_progress")
    parts.save_object_parts(ws, obj, event={"op": "commit", "user": "ann"})
    back = parts.load_object_parts(ws, 0)
    assert back is not None
    np.testing.assert_array_equal(back.point_labels, obj.point_labels)
    np.testing.assert_array_equal(back.points, obj.points)
    np.testing.assert_array_equal(back.point_faces, obj.point_faces)
    np.testing.assert_array_equal(back.face_labels, obj.face_labels)
    assert back.parts == MUG_PARTS and back.status == "in_progress"
    assert back.manifest["counts"]["unlabelled"] == int((obj.point_labels == 0).sum())
    assert parts.list_annotated(ws) == [0]
    assert [e["op"] for e in parts.read_events(ws, 0)] == ["commit"]
    assert not [p for p in ws.parts(0).iterdir() if p.name.startswith(".")]  # no temp files left


def test_never_annotated_is_none(ws):
    assert parts.load_object_parts(ws, 5) is None
    assert parts.list_annotated(ws) == []


def test_manifest_matches_schema(sample_root, ws):
    import jsonschema

    obj = parts.new_object_parts(sample_root, 1)
    parts.save_object_parts(ws, obj)
    doc = json.loads((ws.parts(1) / "manifest.json").read_text())
    jsonschema.validate(doc, parts.MANIFEST_SCHEMA)
    assert doc["schema_version"] == parts.SCHEMA_VERSION
    assert doc["points_sha256"] == parts.sha256_file(ws.parts(1) / "points.npy")
    doc["status"] = "finished"
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(doc, parts.MANIFEST_SCHEMA)


def test_corrupt_manifest_is_one_line_error_and_not_overwritten(sample_root, ws):
    obj = parts.new_object_parts(sample_root, 1)
    parts.save_object_parts(ws, obj)
    mpath = ws.parts(1) / "manifest.json"
    mpath.write_text('{"schema_version": 1, "obj_id": ')
    with pytest.raises(DataError, match="manifest.json: corrupt manifest") as info:
        parts.load_object_parts(ws, 1)
    assert "\n" not in str(info.value)
    with pytest.raises(DataError):
        parts.save_object_parts(ws, obj)
    assert mpath.read_text() == '{"schema_version": 1, "obj_id": '


def test_schema_violation_names_the_field(sample_root, ws):
    obj = parts.new_object_parts(sample_root, 1)
    parts.save_object_parts(ws, obj)
    mpath = ws.parts(1) / "manifest.json"
    doc = json.loads(mpath.read_text())
    doc["status"] = "done"
    mpath.write_text(json.dumps(doc))
    with pytest.raises(DataError, match="at status"):
        parts.load_object_parts(ws, 1)


def test_changed_points_are_detected(sample_root, ws):
    obj = parts.new_object_parts(sample_root, 1)
    parts.save_object_parts(ws, obj)
    np.save(ws.parts(1) / "points.npy", obj.points + 1)
    with pytest.raises(DataError, match="points_sha256"):
        parts.load_object_parts(ws, 1)


def test_import_ground_truth(sample_root, ws):
    assert parts.import_ground_truth(sample_root, ws, num_points=4000) == [0]  # object 1 has no ground truth
    obj = parts.load_object_parts(ws, 0)
    _, gt = mug_mesh()
    assert obj.status == "auto" and parts.is_usable(obj)
    np.testing.assert_array_equal(obj.face_labels, gt)
    np.testing.assert_array_equal(obj.point_labels, gt[obj.point_faces])
    assert set(np.unique(obj.point_labels)) == {1, 2, 3}


def test_import_does_not_overwrite_human_work(sample_root, ws):
    obj = parts.new_object_parts(sample_root, 0, num_points=500)
    obj.point_labels[:10] = 2
    obj.status = "submitted"
    parts.save_object_parts(ws, obj)
    assert parts.import_ground_truth(sample_root, ws) == []
    assert parts.load_object_parts(ws, 0).status == "submitted"
    assert parts.import_ground_truth(sample_root, ws, overwrite=True) == [0]
    assert parts.load_object_parts(ws, 0).status == "auto"


def test_face_labels_from_points_majority():
    point_faces = np.array([0, 0, 0, 1, 1, 2], dtype=np.int32)
    point_labels = np.array([1, 1, 2, 0, 3, 2], dtype=np.int16)
    previous = np.array([0, 0, 0, 4], dtype=np.int16)
    out = parts.face_labels_from_points(point_labels, point_faces, 4, previous=previous)
    np.testing.assert_array_equal(out, [1, 0, 2, 4])  # tie on face 1 -> lower label; face 3 keeps its label


def test_status_transitions(sample_root):
    obj = parts.new_object_parts(sample_root, 1)
    with pytest.raises(ConfigError, match="cannot change status"):
        parts.set_status(obj, "approved")
    parts.set_status(obj, "in_progress")
    parts.set_status(obj, "submitted")
    with pytest.raises(ConfigError, match="comment"):
        parts.set_status(obj, "rejected", user="rev")
    parts.set_status(obj, "rejected", user="rev", comment="handle is missing")
    assert obj.manifest["review"]["comment"] == "handle is missing"
    assert not parts.is_usable(obj)
    parts.set_status(obj, "in_progress")
    parts.set_status(obj, "submitted")
    parts.set_status(obj, "approved", user="rev")
    assert parts.is_usable(obj) and obj.manifest["review"]["decision"] == "approved"


def test_part_edits(sample_root):
    obj = parts.new_object_parts(sample_root, 0, num_points=100)
    obj.point_labels[:] = np.arange(100) % 4
    assert parts.add_part(obj, "spout") == 4
    parts.rename_part(obj, 4, "lip")
    with pytest.raises(ConfigError):
        parts.add_part(obj, "../etc")
    with pytest.raises(ConfigError):
        parts.rename_part(obj, 1, "rim")
    before = obj.point_labels.copy()
    parts.remove_part(obj, 2)
    assert obj.parts == ["handle", "body", "lip"]
    np.testing.assert_array_equal(obj.point_labels[before == 2], 0)
    np.testing.assert_array_equal(obj.point_labels[before == 3], 2)
    np.testing.assert_array_equal(obj.point_labels[before == 1], 1)


@pytest.mark.parametrize("bad", ["../1", "1/2", -1, 1000, "x", True, 1.5, ""])
def test_object_ids_are_validated(bad):
    with pytest.raises(ConfigError):
        parts.check_obj_id(bad)


def test_parse_obj_ids():
    assert parts.parse_obj_ids("0,3,5-7") == [0, 3, 5, 6, 7]
    assert parts.parse_obj_ids(None) is None
    with pytest.raises(ConfigError):
        parts.parse_obj_ids("3-1")


def test_export_ply_round_trip(sample_root, ws, tmp_path):
    import trimesh

    parts.import_ground_truth(sample_root, ws, num_points=1000)
    obj = parts.load_object_parts(ws, 0)
    out = parts.export_ply(obj, tmp_path / "mug.ply")
    points, labels, names = parts.read_ply_labels(out)
    np.testing.assert_array_equal(points, obj.points)
    np.testing.assert_array_equal(labels, obj.point_labels)
    assert names == obj.parts
    cloud = trimesh.load(out)  # a standard reader sees the points too
    assert len(cloud.vertices) == obj.num_points


def test_torn_event_line_is_skipped(sample_root, ws):
    obj = parts.new_object_parts(sample_root, 1)
    parts.save_object_parts(ws, obj, event={"op": "a"})
    with open(ws.parts(1) / "events.jsonl", "a") as f:
        f.write('{"op": "b", "ti')
    assert [e["op"] for e in parts.read_events(ws, 1)] == ["a"]


def test_workspace_stats(sample_root, ws):
    parts.import_ground_truth(sample_root, ws, num_points=500)
    rows = {r["obj_id"]: r for r in parts.workspace_stats(sample_root, ws)}
    assert rows[0]["status"] == "auto" and rows[0]["labelled"] == 1.0
    assert rows[1]["status"] == "todo" and rows[1]["parts"] == {"top": 0, "bottom": 0}


# ------------------------------------------------------------------------------------------ CLI


def run_cli_output(args, capsys):
    code = run_cli(args)
    out = capsys.readouterr()
    return code, out.out, out.err


def test_cli_import_stats_export_status(sample_root, tmp_path, capsys):
    ws = str(tmp_path / "ws")
    code, out, _ = run_cli_output(["parts", "import-gt", "--root", str(sample_root), "--workspace", ws,
                                   "--num-points", "800"], capsys)
    assert code == 0 and "1 object(s): 000" in out
    code, out, _ = run_cli_output(["parts", "stats", "--root", str(sample_root), "--workspace", ws, "--json"], capsys)
    rows = json.loads(out)
    assert [r["status"] for r in rows] == ["auto", "todo"] and sum(rows[0]["parts"].values()) == 800
    code, out, _ = run_cli_output(["parts", "export-ply", "--root", str(sample_root), "--workspace", ws,
                                   "--out", str(tmp_path / "ply")], capsys)
    assert code == 0 and (tmp_path / "ply" / "000.ply").is_file()
    code, out, _ = run_cli_output(["parts", "set-status", "--root", str(sample_root), "--workspace", ws,
                                   "--objects", "0", "--status", "rejected"], capsys)
    assert code == 1 and "comment" in out + _
    code, out, _ = run_cli_output(["parts", "set-status", "--root", str(sample_root), "--workspace", ws,
                                   "--objects", "0", "--status", "approved", "--user", "lead"], capsys)
    assert code == 0
    assert parts.load_object_parts(Workspace.for_root(sample_root, ws), 0).manifest["review"]["reviewer"] == "lead"


def test_cli_errors_are_one_line(tmp_path, capsys):
    code, out, err = run_cli_output(["annotate", "--root", str(tmp_path / "missing")], capsys)
    assert code == 1 and "--root" in err and len(err.strip().splitlines()) == 1
    code, out, err = run_cli_output(["parts", "import-gt", "--root", str(tmp_path), "--objects", "1-x"], capsys)
    assert code == 1 and "--objects" in err and len(err.strip().splitlines()) == 1


def test_read_status_is_manifest_only(sample_root, ws):
    assert parts.read_status(ws, 0) == ("todo", 0.0)
    obj = parts.new_object_parts(sample_root, 0, num_points=400)
    obj.point_labels[:100] = 1
    parts.save_object_parts(ws, obj)
    (ws.parts(0) / "points.npy").unlink()  # not read
    assert parts.read_status(ws, 0) == ("todo", 0.25)


def test_import_ground_truth_of_a_graspnet_root(tiny_graspnet_root, tmp_path):
    from rgtools import graspnet

    root = tiny_graspnet_root.root
    ws = Workspace.for_root(root, tmp_path / "ws")
    assert parts.import_ground_truth(root, ws, num_points=300) == tiny_graspnet_root.obj_ids
    for obj_id in tiny_graspnet_root.obj_ids:
        obj = parts.load_object_parts(ws, obj_id)
        gt_labels, gt_names = graspnet.read_part_ground_truth(root, obj_id)
        names = [obj.parts[k - 1] if k else None for k in obj.face_labels]
        assert names == [gt_names[k - 1] if k else None for k in gt_labels]  # same part per face, by name
        assert obj.status == "auto" and parts.is_usable(obj)


def test_import_ground_truth_of_the_synthetic_dataset(tiny_dataset, tmp_path):
    from rgtools import graspnet
    from rgtools.catalog import catalog_for_root

    ws = Workspace.for_root(tiny_dataset, tmp_path / "ws")
    done = parts.import_ground_truth(tiny_dataset, ws, num_points=2000)
    assert done == graspnet.list_part_ground_truth(tiny_dataset) and done
    catalog = catalog_for_root(tiny_dataset)
    for obj_id in done:
        obj = parts.load_object_parts(ws, obj_id)
        assert obj.status == "auto" and obj.parts[: len(catalog[obj_id].parts)] == catalog[obj_id].parts
        np.testing.assert_array_equal(obj.point_labels, obj.face_labels[obj.point_faces])
        assert obj.labelled_fraction() > 0.5 or not catalog[obj_id].parts  # a soup can has no parts
