"""Crash-safe part storage, edit locks, face labels, bad input, one-piece meshes and part proposals."""

import json
import os
import random
import signal
import socket
import time

import numpy as np
import pytest
from rgtools.annotator import locks as L
from rgtools.annotator.sample_data import make_sample_root
from rgtools.annotator.session import AnnotationSession

from rgtools import parts
from rgtools.errors import ConfigError, DataError
from rgtools.workspace import Workspace

SAMPLE_BALL_SIZE = 1500  # of the conftest's sample_root


# ------------------------------------------------------------------------------------------ face labels


def test_face_labels_follow_points_even_on_unsampled_faces(sample_root, ws):
    s = AnnotationSession.open(sample_root, ws, 0, user="ana", num_points=1500)  # far fewer points than faces
    obj = s.obj
    unsampled = np.setdiff1d(np.arange(len(obj.face_labels)), obj.point_faces)
    assert unsampled.size > 100  # the drill case of the issue: many faces hold no sample
    gt = parts.read_part_ground_truth(sample_root, 0)[0]
    s.import_ground_truth()
    assert (s.labels > 0).all()
    stored = parts.load_object_parts(ws, 0)
    assert (stored.face_labels > 0).all()  # no face left unlabelled when every point is labelled
    sampled = np.unique(obj.point_faces)
    votes = parts.face_labels_from_points(stored.point_labels, obj.point_faces, len(gt))
    np.testing.assert_array_equal(stored.face_labels[sampled], votes[sampled])  # majority where sampled
    assert (stored.face_labels == gt).mean() > 0.97  # nearest-sampled-face fill agrees with the truth


def test_face_label_rule_by_hand():
    # faces 0..3; face 1 has no sample; face 2's points disagree (majority 2, tie-free); face 3: tie -> lower
    point_faces = np.array([0, 0, 2, 2, 2, 3, 3])
    labels = np.array([1, 1, 2, 2, 1, 2, 1])
    fill = np.array([0, 0, 2, 3])  # face 1 takes face 0's label
    out = parts.face_labels_from_points(labels, point_faces, 4, fill=fill)
    np.testing.assert_array_equal(out, [1, 1, 2, 1])


# ------------------------------------------------------------------------------------------ commits


def test_commit_is_one_journal_and_recovers(sample_root, ws):
    s = AnnotationSession.open(sample_root, ws, 0, user="ana", num_points=2000)
    s.set_selection(np.arange(s.num_points) < 500, "replace")
    s.commit(1)
    folder = ws.parts(0)
    assert not (folder / parts.JOURNAL).exists()
    before = parts.load_object_parts(ws, 0)
    # a save killed after its commit point: the journal is there, the files are old
    after_labels = before.point_labels.copy()
    after_labels[:700] = 2
    doc = json.loads((folder / "manifest.json").read_text())
    obj = parts.load_object_parts(ws, 0)
    obj.point_labels = after_labels
    obj.face_fill = s.obj.face_fill
    real_apply = parts.storage._apply
    parts.storage._apply = lambda folder, pending: None  # "killed" right after the journal was written
    try:
        parts.save_object_parts(ws, obj, event={"op": "commit", "user": "ana"})
    finally:
        parts.storage._apply = real_apply
    assert (folder / parts.JOURNAL).is_file()
    assert json.loads((folder / "manifest.json").read_text())["seq"] == doc["seq"]  # files still old
    seen = parts.load_object_parts(ws, 0)  # readers see the new state without writing
    np.testing.assert_array_equal(seen.point_labels, after_labels)
    assert parts.read_status(ws, 0)[1] == pytest.approx(seen.labelled_fraction())
    assert parts.recover(ws, 0) and not (folder / parts.JOURNAL).exists()
    again = parts.load_object_parts(ws, 0)
    np.testing.assert_array_equal(again.point_labels, after_labels)
    events = parts.read_events(ws, 0)
    assert events[-1]["seq"] == again.manifest["seq"] and [e["seq"] for e in events].count(events[-1]["seq"]) == 1


@pytest.mark.parametrize("reader", ["read_status", "load_object_parts"])
def test_a_journal_finished_while_a_reader_looks_is_no_error(sample_root, ws, monkeypatch, reader):
    """The writer applies and deletes ``commit.npz`` between a reader seeing it and opening it (another tab
    polling the status while a commit lands): the reader reads the finished files, not "unreadable"."""
    from pathlib import Path

    s = AnnotationSession.open(sample_root, ws, 0, user="ana", num_points=2000)
    s.set_selection(np.arange(s.num_points) < 500, "replace")
    s.commit(1)
    folder = ws.parts(0)
    obj = parts.load_object_parts(ws, 0)
    obj.point_labels = obj.point_labels.copy()
    obj.point_labels[:700] = 2
    obj.face_fill = s.obj.face_fill
    real_apply = parts.storage._apply
    monkeypatch.setattr(parts.storage, "_apply", lambda folder, pending: None)  # leave the journal pending
    parts.save_object_parts(ws, obj, event={"op": "commit", "user": "ana"})
    monkeypatch.setattr(parts.storage, "_apply", real_apply)
    assert (folder / parts.JOURNAL).is_file()
    real_load, finished = np.load, []

    def load(path, *args, **kwargs):
        if Path(path).name == parts.JOURNAL and not finished:  # the writer finishes the commit right now
            finished.append(path)
            real_apply(folder, parts.storage._read_journal(Path(path)))
        return real_load(path, *args, **kwargs)

    monkeypatch.setattr(np, "load", load)
    got = getattr(parts, reader)(ws, 0)
    assert finished and not (folder / parts.JOURNAL).exists()
    if reader == "read_status":
        assert got[1] == pytest.approx(float((obj.point_labels > 0).mean()))
    else:
        np.testing.assert_array_equal(got.point_labels, obj.point_labels)


def test_labels_out_of_step_with_manifest_are_detected(sample_root, ws):
    s = AnnotationSession.open(sample_root, ws, 0, user="ana", num_points=2000)
    s.set_selection(np.arange(s.num_points) < 300, "replace")
    s.commit(2)
    path = ws.parts(0) / "point_labels.npy"
    stale = np.zeros(s.num_points, np.int16)
    np.save(path, stale)  # what an old non-atomic save (or another program) could leave
    with pytest.raises(DataError, match="labels_sha256"):
        parts.load_object_parts(ws, 0)


def test_edit_after_approval_reopens_atomically(sample_root, ws):
    s = AnnotationSession.open(sample_root, ws, 0, user="ana", num_points=2000)
    s.import_ground_truth()
    s.submit()
    s.review("approved", reviewer="lead")
    assert parts.load_object_parts(ws, 0).status == "approved"
    s.set_selection(np.arange(s.num_points) < 50, "replace")
    s.commit(3)
    stored = parts.load_object_parts(ws, 0)
    assert stored.status == "in_progress" and not parts.is_usable(stored)


def test_orphan_temp_files_are_cleaned_on_start(sample_root, ws):
    from rgtools.annotator.app import AnnotateConfig, AnnotatorApp

    s = AnnotationSession.open(sample_root, ws, 0, user="ana", num_points=2000)
    s.save("create")
    orphan = ws.parts(0) / ".point_labels.abc12345.tmp.npy"
    orphan.write_bytes(b"partial")
    app = AnnotatorApp(AnnotateConfig(root=sample_root, workspace=ws.path, port=0))
    app._startup_cleanup()
    assert not orphan.exists() and (ws.parts(0) / "point_labels.npy").is_file()


KILL_ROUNDS = 24


def _commit_forever(sample_root, ws_path) -> None:
    """The child: commits, submits, approves and edits after approval, as fast as it can, until killed."""
    ws = Workspace.for_root(sample_root, ws_path)
    s = AnnotationSession.open(sample_root, ws, 0, user="kid", num_points=3000)
    rng = np.random.default_rng(os.getpid())
    step = 0
    while True:
        step += 1
        if step % 4 == 0 and s.obj.status in ("in_progress", "todo"):
            s.submit(force=True)
        elif s.obj.status == "submitted":
            s.review("approved", reviewer="lead")
        else:
            s.set_selection(rng.random(s.num_points) < 0.3, "replace")
            s.commit(int(rng.integers(1, 4)))


def _check_consistent(sample_root, ws) -> dict:
    folder = ws.parts(0)
    mid_commit = (folder / parts.JOURNAL).exists() or any(folder.glob(".*.tmp*"))
    parts.recover(ws, 0)
    parts.clean_temp_files(ws, [0])
    obj = parts.load_object_parts(ws, 0)  # raises on labels out of step with their manifest
    doc = json.loads((folder / "manifest.json").read_text())
    assert doc["counts"] == json.loads(json.dumps(obj.counts()))
    assert doc["labels_sha256"] == parts.sha256_array(obj.point_labels)
    mesh = parts.read_model(sample_root, 0)
    fill = parts.face_fill_map(mesh, obj.point_faces)
    np.testing.assert_array_equal(obj.face_labels, parts.face_labels_from_points(
        obj.point_labels, obj.point_faces, len(obj.face_labels), fill=fill))
    events = parts.read_events(ws, 0)
    last = events[-1]
    assert last["seq"] == doc["seq"]  # the last commit's event is in the log, once
    assert len({e["seq"] for e in events if "seq" in e}) == sum(1 for e in events if "seq" in e)
    if obj.status == "approved":  # approved labels are exactly what the reviewer approved
        assert last["op"] == "review" and last["decision"] == "approved"
    assert not list(folder.glob(".*.tmp*")) and not (folder / parts.JOURNAL).exists()
    return {"mid_commit": mid_commit, "seq": doc["seq"], "status": obj.status}


def test_sigkill_during_commits_always_leaves_a_consistent_state(sample_root, tmp_path):
    """SIGKILL the committing process at random instants; after each restart the state is consistent."""
    ws = Workspace.for_root(sample_root, tmp_path / "ws")
    AnnotationSession.open(sample_root, ws, 0, user="kid", num_points=3000).save("create")
    rnd = random.Random(7)
    results = []
    for _ in range(KILL_ROUNDS):
        pid = os.fork()
        if pid == 0:  # the child never returns to pytest
            try:
                _commit_forever(sample_root, tmp_path / "ws")
            finally:
                os._exit(1)
        time.sleep(rnd.uniform(0.3, 1.2))  # past start-up, into the commit loop
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        results.append(_check_consistent(sample_root, ws))
    seqs = [r["seq"] for r in results]
    assert seqs == sorted(seqs) and seqs[-1] > seqs[0]  # work went on across the kills
    print(f"\n{len(results)} kills, {sum(r['mid_commit'] for r in results)} mid-commit, "
          f"statuses {sorted({r['status'] for r in results})}, last seq {seqs[-1]}")


# ------------------------------------------------------------------------------------------ lock files


def test_lock_files_exclude_other_processes_and_stale_ones_are_taken_over(ws):
    a, b = L.FileLocks(ws, "ana"), L.FileLocks(ws, "bob")
    assert a.acquire(5)[0]
    ok, holder, _ = b.acquire(5)
    assert not ok and holder.owner == "ana" and holder.pid == os.getpid() and holder.host == socket.gethostname()
    assert a.still_held(5) and b.holder(5).owner == "ana"
    # a dead process on this host: stale at once
    path = a.path(5)
    doc = json.loads(path.read_text())
    doc.update(pid=2 ** 22 + 12345, server="gone")
    path.write_text(json.dumps(doc))
    ok, _, message = b.acquire(5)
    assert ok and "took over the stale edit lock" in message and "ana" in message
    assert not a.still_held(5) and a.heartbeat() == [5]  # ana's server notices it lost the lock
    # an old heartbeat (another host, or a hung process): stale after STALE_S
    c = L.FileLocks(ws, "cy", stale_s=0.5)
    assert not c.acquire(5)[0]
    doc = json.loads(path.read_text())
    doc.update(heartbeat=time.time() - 5, host="elsewhere")
    path.write_text(json.dumps(doc))
    assert c.acquire(5)[0] and not b.still_held(5)
    c.release(5)
    assert not path.exists()


def test_edit_locks_report_who_holds_the_object(ws):
    files_a, files_b = L.FileLocks(ws, "ana"), L.FileLocks(ws, "bob")
    tabs_a, tabs_b = L.EditLocks(files_a), L.EditLocks(files_b)
    assert tabs_a.acquire(3, client_id=1) == (True, None)
    ok, reason = tabs_b.acquire(3, client_id=1)
    assert not ok and "another annotator server" in reason and "ana" in reason
    tabs_a.release(3, 1)
    assert tabs_b.acquire(3, client_id=7)[0]


def test_saves_refuse_after_the_lock_was_lost(sample_root, ws):
    from rgtools.annotator.session import ReadOnlyError

    s = AnnotationSession.open(sample_root, ws, 0, user="ana", num_points=2000)
    lost = {"flag": False}

    def check():
        if lost["flag"]:
            raise ReadOnlyError("lock lost")

    s.before_save = check
    s.set_selection(np.arange(s.num_points) < 10, "replace")
    s.commit(1)
    lost["flag"] = True
    s.set_selection(np.arange(s.num_points) < 20, "replace")
    with pytest.raises(ReadOnlyError):
        s.commit(2)
    assert (parts.load_object_parts(ws, 0).point_labels == 2).sum() == 0


# ------------------------------------------------------------------------------------------ bad input


def test_bad_input_is_one_line_and_nothing_is_overwritten(sample_root, ws, tmp_path):
    from rgtools.annotator.app import AnnotateConfig, AnnotatorApp

    s = AnnotationSession.open(sample_root, ws, 0, user="ana", num_points=2000)
    s.set_selection(np.arange(s.num_points) < 10, "replace")
    s.commit(1)
    folder = ws.parts(0)
    snapshot = {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}
    # a corrupt point_labels.npy
    (folder / "point_labels.npy").write_bytes(b"\x93NUMPY garbage")
    with pytest.raises(DataError, match="point_labels.npy"):
        AnnotationSession.open(sample_root, ws, 0, user="ana")
    (folder / "point_labels.npy").write_bytes(snapshot["point_labels.npy"])
    # a manifest with an unknown status
    doc = json.loads(snapshot["manifest.json"])
    doc["status"] = "done?"
    (folder / "manifest.json").write_text(json.dumps(doc))
    with pytest.raises(DataError, match="status"):
        AnnotationSession.open(sample_root, ws, 0, user="ana")
    assert json.loads((folder / "manifest.json").read_text())["status"] == "done?"  # not overwritten
    (folder / "manifest.json").write_bytes(snapshot["manifest.json"])
    assert {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()} == snapshot
    # an object id outside the root / catalog
    with pytest.raises(ConfigError, match="999"):
        AnnotatorApp(AnnotateConfig(root=sample_root, workspace=ws.path, objects=[999]))
    # a mesh that cannot be sampled (no faces, no points)
    bad = make_sample_root(tmp_path / "bad", ball_size=10)
    parts.model_path(bad, 1).write_bytes(b"ply\nformat ascii 1.0\nelement vertex 0\nend_header\n")
    with pytest.raises((DataError, ConfigError), match="001|nontextured"):
        AnnotationSession.open(bad, Workspace.for_root(bad), 1)
    assert not Workspace.for_root(bad).parts(1).exists()


def test_user_defaults_to_the_login_name(sample_root, tmp_path):
    import getpass

    from rgtools.annotator.app import AnnotateConfig

    cfg = AnnotateConfig(root=sample_root)
    cfg.validate()
    assert cfg.user == getpass.getuser()
    s = AnnotationSession.open(sample_root, Workspace.for_root(sample_root, tmp_path / "w"), 0, user=cfg.user,
                               num_points=500)
    s.save("create")
    assert parts.load_object_parts(s.ws, 0).manifest["annotator"] == getpass.getuser()
    assert parts.read_events(s.ws, 0)[-1]["user"] == getpass.getuser()


# ------------------------------------------------------------------------------------------ segments and proposals


def test_one_piece_mesh_falls_back_to_supervoxels_and_says_so(tmp_path):
    import trimesh

    from rgtools import fileio, graspnet

    root = tmp_path / "one"
    mesh = trimesh.creation.capsule(height=0.08, radius=0.03)
    graspnet.write_model(root, 0, mesh)
    fileio.write_json(root / "catalog.json", {"dataset": "x", "version": 1, "objects": [
        {"id": 0, "category": "capsule", "name": "capsule", "parts": ["top", "bottom"]}]})
    s = AnnotationSession.open(root, Workspace.for_root(root), 0, num_points=3000)
    seg = s.compute_segments("components")
    assert s.segments_method == "supervoxels" and "one connected piece" in s.segments_note
    assert 50 < len(np.unique(seg)) <= 300
    assert s.segment_mask(0).sum() < s.num_points * 0.05  # a click takes a small patch, not the whole object


def test_proposals_split_a_synthetic_drill_into_its_parts():
    from rgtools.annotator.proposals import best_assignment_accuracy, propose_parts

    from rgtools.catalog import bundled_catalog
    from rgtools.synth.objects import build_object

    entry = next(e for e in bundled_catalog("synthetic") if e.name == "power drill")
    obj = build_object(entry, 0)
    points, faces, normals = parts.sample_mesh_points(obj.to_trimesh(), 8000, 0)
    truth = obj.face_labels[faces].astype(np.int64)
    proposal = propose_parts(points, normals, len(entry.parts))
    acc, naming = best_assignment_accuracy(proposal, truth)
    assert acc > 0.95 and sorted(set(naming.values())) == [1, 2, 3, 4]
    assert proposal.max() + 1 <= len(entry.parts) + 2


def test_seed_propagation_stops_at_concave_creases():
    from rgtools.annotator.assists import propagate_seeds

    from rgtools.catalog import bundled_catalog
    from rgtools.synth.objects import build_object

    entry = next(e for e in bundled_catalog("synthetic") if e.name == "power drill")
    obj = build_object(entry, 0)
    points, faces, normals = parts.sample_mesh_points(obj.to_trimesh(), 8000, 0)
    truth = obj.face_labels[faces].astype(np.int16)
    rng = np.random.default_rng(0)
    seeds = np.array([rng.choice(np.flatnonzero(truth == k)) for k in range(1, 5)])  # one click per part
    out = propagate_seeds(points, normals, seeds, truth[seeds], oriented=True)
    handle = truth == 1
    assert (out[handle] == 1).mean() > 0.9  # the handle's back does not become battery pack
    assert (out == truth).mean() > 0.9
