"""Annotator without a browser: selection maths, z-buffer, session edits, undo/redo, assists, crash safety."""

import os
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from rgtools.annotator import assists
from rgtools.annotator import selection as sel
from rgtools.annotator.sample_data import mug_mesh
from rgtools.annotator.session import AnnotationSession, ReadOnlyError

from rgtools import parts
from rgtools.errors import ConfigError
from rgtools.workspace import Workspace

IDENTITY = sel.Camera((1.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0), np.deg2rad(90.0), 400, 200)


def sphere(n, radius=1.0, seed=0):
    v = np.random.default_rng(seed).normal(size=(n, 3))
    return (v / np.linalg.norm(v, axis=1, keepdims=True) * radius).astype(np.float32)


SAMPLE_BALL_SIZE = 3000  # of the conftest's sample_root


@pytest.fixture
def session(sample_root, tmp_path):
    ws = Workspace.for_root(sample_root, tmp_path / "ws")
    return AnnotationSession.open(sample_root, ws, 0, user="ana", num_points=4000)


# ------------------------------------------------------------------------------------------ projection


def test_identity_camera_projection():
    # fov 90°: tan(fov/2) = 1; aspect 2. OpenCV: +x right, +y down, +z forward.
    pts = np.array([[0, 0, 1], [2, 0, 1], [-2, 0, 1], [0, 1, 1], [0, -1, 1], [1, 0.5, 2], [0, 0, -1]], np.float32)
    uv, depth = sel.project(pts, IDENTITY)
    np.testing.assert_allclose(uv[:6], [[0.5, 0.5], [1, 0.5], [0, 0.5], [0.5, 1], [0.5, 0], [0.625, 0.625]],
                               atol=1e-6)
    np.testing.assert_allclose(depth, [1, 1, 1, 1, 1, 2, -1])


def test_translated_rotated_camera():
    # camera at (0, 0, 5) rotated 180° about x: looks down -z, image y points along +y world... check by hand
    cam = sel.Camera((0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 5.0), np.deg2rad(90.0), 100, 100)
    uv, depth = sel.project(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32), cam)
    np.testing.assert_allclose(depth, [5, 5, 5])
    np.testing.assert_allclose(uv, [[0.5, 0.5], [0.6, 0.5], [0.5, 0.4]], atol=1e-6)


def test_looking_at_centres_target_and_keeps_up():
    cam = sel.Camera.looking_at((1.0, 2.0, 3.0), (0.2, -0.1, 0.4), up=(0, 0, 1))
    uv, depth = sel.project(np.array([[0.2, -0.1, 0.4], [0.2, -0.1, 0.5]], np.float32), cam)
    np.testing.assert_allclose(uv[0], [0.5, 0.5], atol=1e-5)
    assert uv[1, 1] < uv[0, 1]  # higher in the world = higher on screen (smaller v)
    np.testing.assert_allclose(sel.quat_to_matrix(sel.matrix_to_quat(cam.rotation)), cam.rotation, atol=1e-9)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.floats(-1, 1), min_size=4, max_size=4).filter(lambda q: np.linalg.norm(q) > 0.1))
def test_quaternion_round_trip(q):
    r = sel.quat_to_matrix(np.array(q))
    np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-9)
    np.testing.assert_allclose(sel.quat_to_matrix(sel.matrix_to_quat(r)), r, atol=1e-8)


def test_rect_mask_by_hand():
    pts = np.array([[0, 0, 1], [0.5, 0.2, 1], [1.5, 0, 1], [0, 0, -1], [-0.1, -0.1, 1]], np.float32)
    uv, depth = sel.project(pts, IDENTITY)  # u = 0.5 + x/4, v = 0.5 + y/2
    mask = sel.rect_mask(uv, depth, (0.45, 0.45), (0.7, 0.65))
    np.testing.assert_array_equal(mask, [True, True, False, False, False])
    np.testing.assert_array_equal(sel.rect_mask(uv, depth, (0.7, 0.65), (0.45, 0.45)), mask)  # corner order


def test_lasso_and_brush_by_hand():
    grid = np.stack(np.meshgrid(np.linspace(-1.9, 1.9, 39), np.linspace(-0.95, 0.95, 39)), -1).reshape(-1, 2)
    pts = np.column_stack([grid, np.ones(len(grid))]).astype(np.float32)
    uv, depth = sel.project(pts, IDENTITY)
    tri = np.array([[0.2, 0.2], [0.8, 0.2], [0.5, 0.8]])
    inside = sel.lasso_mask(uv, depth, tri, IDENTITY)
    # barycentric check in pixels
    from matplotlib.path import Path as MplPath

    expect = MplPath(tri * [400, 200]).contains_points(uv * [400, 200])
    np.testing.assert_array_equal(inside, expect)
    assert 0 < inside.sum() < len(pts)
    stroke = np.array([[0.25, 0.5], [0.75, 0.5]])
    brush = sel.brush_mask(uv, depth, stroke, 10.0, IDENTITY)
    px = uv * [400, 200]
    dist = np.where((px[:, 0] >= 100) & (px[:, 0] <= 300), np.abs(px[:, 1] - 100),
                    np.minimum(np.hypot(px[:, 0] - 100, px[:, 1] - 100), np.hypot(px[:, 0] - 300, px[:, 1] - 100)))
    np.testing.assert_array_equal(brush, dist <= 10.0)


def test_zbuffer_visibility_on_sphere():
    pts = sphere(200_000, 0.05)
    cam = sel.Camera.looking_at((0.3, 0.1, 0.2), (0, 0, 0), image_width=1280, image_height=720)
    uv, depth = sel.project(pts, cam)
    vis = sel.visible_mask(uv, depth, cam)
    exact = np.einsum("ij,ij->i", pts, np.asarray(cam.position, np.float32) - pts) > 0
    assert (vis == exact).mean() >= 0.95
    assert (vis & ~exact).mean() < 0.005  # hidden points are (almost) never selected


def test_zbuffer_sparse_cloud_with_point_size():
    pts = sphere(20_000, 0.05)
    cam = sel.Camera.looking_at((0.3, 0.1, 0.2), (0, 0, 0), image_width=1280, image_height=720)
    uv, depth = sel.project(pts, cam)
    spacing = np.sqrt(4 * np.pi * 0.05**2 / len(pts))
    vis = sel.visible_mask(uv, depth, cam, point_size=1.5 * spacing)
    exact = np.einsum("ij,ij->i", pts, np.asarray(cam.position, np.float32) - pts) > 0
    assert (vis == exact).mean() >= 0.95
    assert (vis & ~exact).mean() < 0.01


def test_pick_takes_front_point():
    pts = np.array([[0, 0, 2], [0, 0, 1], [0.01, 0, 1.5], [1, 0, 1]], np.float32)
    uv, depth = sel.project(pts, IDENTITY)
    assert sel.pick(uv, depth, (0.5, 0.5), IDENTITY, radius_px=3) == 1
    assert sel.pick(uv, depth, (0.5, 0.5), IDENTITY, eligible=np.array([1, 0, 1, 1], bool)) == 2
    assert sel.pick(uv, depth, (0.1, 0.1), IDENTITY) is None


# ------------------------------------------------------------------------------------------ session


def front_view(session):
    centre = session.obj.points.mean(axis=0)
    return sel.Camera.looking_at(centre + np.array([0.0, -0.35, 0.05]), centre, image_width=800, image_height=600)


def test_rect_commit_autosaves_visible_points(session):
    cam = front_view(session)
    mask = session.rect_mask(cam, (0.0, 0.0), (1.0, 1.0))
    uv, depth = sel.project(session.obj.points, cam)
    through = sel.rect_mask(uv, depth, (0.0, 0.0), (1.0, 1.0))
    assert 0 < mask.sum() < through.sum() * 0.75  # visible-only drops the back
    session.visible_only = False
    np.testing.assert_array_equal(session.rect_mask(cam, (0.0, 0.0), (1.0, 1.0)), through)  # X-ray
    session.visible_only = True
    session.select_rect(cam, (0.0, 0.0), (1.0, 1.0))
    assert session.commit(part=3) == mask.sum()
    stored = parts.load_object_parts(session.ws, 0)
    np.testing.assert_array_equal(stored.point_labels, np.where(mask, 3, 0))
    assert stored.status == "in_progress"
    assert [e["op"] for e in parts.read_events(session.ws, 0)] == ["commit"]


def test_undo_redo_invariants(session):
    rng = np.random.default_rng(3)
    history = [session.labels.copy()]
    for _ in range(12):
        mask = rng.random(session.num_points) < 0.1
        session.set_selection(mask, "replace")
        if session.commit(int(rng.integers(1, 4))):
            history.append(session.labels.copy())
    assert len(history) == 13 and len(session.undo_stack) == 12
    for i in range(12, 0, -1):  # undo walks back through every state
        np.testing.assert_array_equal(session.labels, history[i])
        session.undo()
    np.testing.assert_array_equal(session.labels, history[0])
    assert session.undo() is None
    for i in range(1, 13):
        session.redo()
        np.testing.assert_array_equal(session.labels, history[i])
    assert session.redo() is None
    session.undo()
    session.set_selection(np.ones(session.num_points, bool), "replace")
    session.commit(1)
    assert session.redo_stack == []  # a new edit drops the redo branch
    np.testing.assert_array_equal(parts.load_object_parts(session.ws, 0).point_labels, session.labels)


def test_lock_mode_and_modes(session):
    n = session.num_points
    session.set_selection(np.arange(n) < n // 2, "replace")
    session.commit(1)
    session.lock_labelled = True
    session.set_selection(np.ones(n, bool), "replace")
    session.set_selection(np.arange(n) >= n - 10, "subtract")
    session.commit(2)
    assert (session.labels[: n // 2] == 1).all()
    assert (session.labels[n // 2: n - 10] == 2).all() and (session.labels[n - 10:] == 0).all()


def test_hidden_parts_are_not_selectable(session):
    cam = front_view(session)
    session.set_selection(np.ones(session.num_points, bool), "replace")
    session.commit(1)
    session.hide(1)
    assert session.rect_mask(cam, (0, 0), (1, 1)).sum() == 0
    session.isolate(1)
    assert session.rect_mask(cam, (0, 0), (1, 1)).sum() > 0


def test_part_edits_are_undoable(session):
    session.set_selection(np.ones(session.num_points, bool), "replace")
    session.commit(3)
    session.remove_part(2)
    assert session.obj.parts == ["handle", "body"] and (session.labels == 2).all()
    session.undo()
    assert session.obj.parts == ["handle", "rim", "body"] and (session.labels == 3).all()
    session.add_part("lid")
    session.rename_part(4, "cover")
    assert session.obj.parts[-1] == "cover"
    session.undo()
    session.undo()
    assert session.obj.parts == ["handle", "rim", "body"]


def test_submit_warns_on_unlabelled_and_review(session):
    session.set_selection(np.arange(session.num_points) < 100, "replace")
    session.commit(1)
    assert session.submit() == session.num_points - 100
    assert session.obj.status == "in_progress"
    session.submit(force=True)
    assert parts.load_object_parts(session.ws, 0).status == "submitted"
    reviewer = AnnotationSession.open(session.root, session.ws, 0, user="rev", read_only=True)
    with pytest.raises(ReadOnlyError):
        reviewer.commit(1)
    with pytest.raises(ConfigError, match="comment"):
        reviewer.review("rejected")
    reviewer.review("rejected", comment="rim missing")
    stored = parts.load_object_parts(session.ws, 0)
    assert stored.status == "rejected" and stored.manifest["review"]["reviewer"] == "rev"


def test_ground_truth_and_cleanup_assists(session):
    _, gt = mug_mesh()
    assert session.import_ground_truth() == session.num_points
    np.testing.assert_array_equal(session.labels, gt[session.obj.point_faces])
    truth = session.labels.copy()
    # wipe a patch and refill it from the nearest labelled points
    wipe = np.random.default_rng(12345).random(session.num_points) < 0.2
    session.set_selection(wipe, "replace")
    session.erase()
    session.fill_unlabelled()
    assert (session.labels > 0).all() and (session.labels == truth).mean() > 0.97
    # salt noise is removed by smoothing (away from part borders, where the neighbours agree)
    session.apply(np.arange(session.num_points), truth, "reset")
    flip = np.random.default_rng(54321).random(session.num_points) < 0.05
    session.apply(np.flatnonzero(flip), 1 + (truth[flip] % 3), "noise")
    session.smooth()
    _, nb = assists.knn(session.obj.points, 8)
    interior = (truth[nb] == truth[:, None]).all(axis=1)
    assert (session.labels[interior] == truth[interior]).mean() > 0.99
    assert (session.labels == truth).mean() > 0.95 + 0.005


def test_mesh_components_split_handle_from_body(session):
    seg = session.compute_segments()
    handle = session.labels == 0
    _, gt = mug_mesh()
    pt_gt = gt[session.obj.point_faces]
    assert len(np.unique(seg)) == 3  # handle, rim and body are separate solids
    for part in (1, 2, 3):
        assert len(np.unique(seg[pt_gt == part])) == 1 and seg[pt_gt == part][0] not in seg[pt_gt != part]
    session.select_segment(int(np.flatnonzero(pt_gt == 1)[0]))
    np.testing.assert_array_equal(session.selection, pt_gt == 1)
    assert handle.all()


def test_seed_propagation_recovers_parts(session):
    _, gt = mug_mesh()
    truth = np.minimum(gt[session.obj.point_faces], 2)  # handle vs cup (the rim/body cut is not geometric)
    rng = np.random.default_rng(777)
    for part in (1, 2):
        for i in rng.choice(np.flatnonzero(truth == part), 5, replace=False):
            session.add_seed(int(i), part)
    session.propagate()
    assert (session.labels > 0).all()
    assert (session.labels == truth).mean() > 0.97


def test_region_growing_stops_at_creases(sample_root, tmp_path):
    ws = Workspace.for_root(sample_root, tmp_path / "ws")
    s = AnnotationSession.open(sample_root, ws, 0, num_points=4000)
    top = int(np.argmax(s.obj.points[:, 2] - 10 * np.abs(s.obj.points[:, 0])))  # a point on the flat top cap
    s.grow_region(top, max_angle_deg=10)
    picked = s.obj.points[s.selection]
    assert s.selection.sum() > 20
    np.testing.assert_allclose(picked[:, 2], s.obj.points[top, 2], atol=1e-4)  # only the cap


def test_supervoxels_and_plane(sample_root, tmp_path):
    ws = Workspace.for_root(sample_root, tmp_path / "ws")
    s = AnnotationSession.open(sample_root, ws, 1)  # point cloud: supervoxels on PCA normals
    seg = s.compute_segments(num_segments=50)
    assert 20 <= len(np.unique(seg)) <= 50
    n = s.plane_select((0, 0, 0.05), (0, 0, 1))
    assert s.plane_select((0, 0, 0.05), (0, 0, -1), scope=s.obj.points[:, 0] > 0) == int(
        ((s.obj.points[:, 2] < 0.05) & (s.obj.points[:, 0] > 0)).sum())
    assert n == int((s.obj.points[:, 2] > 0.05).sum())


def test_cut_preview_uses_manifold(sample_root):
    mesh, _ = mug_mesh()
    v, f = assists.merge_close_vertices(mesh.vertices[: 0] if False else mesh.vertices, mesh.faces)
    import trimesh

    body = trimesh.creation.cylinder(radius=0.04, height=0.1)
    out = assists.cut_mesh(body.vertices, body.faces, (0, 0, 0.02), (0, 0, 1))
    assert out is not None
    verts, faces = out
    assert verts[:, 2].min() >= 0.02 - 1e-6 and len(faces) > 0
    assert v.shape[1] == 3 and f.shape[1] == 3


def test_cluster_vertices_coarsens_dense_scans_and_keeps_concavities():
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=7, radius=0.05)  # 327,680 faces
    v, f = assists.cluster_vertices(sphere.vertices, sphere.faces, 20_000)
    assert 5_000 < len(f) <= 20_000 and v.dtype == np.float32 and f.dtype == np.int32
    assert f.max() == len(v) - 1 and (f[:, 0] != f[:, 1]).all()
    assert np.abs(np.linalg.norm(v, axis=1) - 0.05).max() < 1e-3  # on the surface, within a cell
    # a hollow tube: a convex hull would fill the hole; the clustered copy keeps the inner wall
    tube = trimesh.creation.annulus(0.03, 0.04, 0.1, sections=128).subdivide().subdivide().subdivide()
    v, f = assists.cluster_vertices(tube.vertices, tube.faces, 5_000)
    radius = np.linalg.norm(v[:, :2], axis=1)
    assert len(f) <= 5_000 and radius.min() < 0.031 and radius.max() > 0.039
    small_v, small_f = assists.cluster_vertices(sphere.vertices, sphere.faces, 10**6)  # fits: unchanged
    assert len(small_f) == len(sphere.faces)


def test_sigkill_after_commit_loses_nothing(sample_root, tmp_path):
    ws_path = tmp_path / "ws"
    script = textwrap.dedent(f"""
        import sys, time, numpy as np
        from rgtools.annotator.session import AnnotationSession
        from rgtools.workspace import Workspace
        s = AnnotationSession.open({str(sample_root)!r}, Workspace.for_root({str(sample_root)!r}, {str(ws_path)!r}), 0,
                                   num_points=3000)
        s.set_selection(np.arange(s.num_points) % 3 == 0, "replace")
        s.commit(2)
        np.save({str(tmp_path / "expect.npy")!r}, s.labels)
        print("committed", flush=True)
        time.sleep(60)
    """)
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True,
                            cwd=os.path.dirname(os.path.dirname(__file__)))
    try:
        assert proc.stdout.readline().strip() == "committed"
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    stored = parts.load_object_parts(Workspace.for_root(sample_root, ws_path), 0)
    np.testing.assert_array_equal(stored.point_labels, np.load(tmp_path / "expect.npy"))
    assert stored.counts()["per_part"]["rim"] == 1000


# ------------------------------------------------------------------------------------------ app (no browser)


def test_host_warning_and_config(sample_root, tmp_path):
    from rgtools.annotator.app import AnnotateConfig, host_warning

    assert host_warning("127.0.0.1") is None and host_warning("localhost") is None
    assert "no authentication" in host_warning("0.0.0.0")
    with pytest.raises(ConfigError, match="--root"):
        AnnotateConfig(root=tmp_path / "nope").validate()
    with pytest.raises(ConfigError, match="object id"):
        AnnotateConfig(root=sample_root, objects=["../3"]).validate()


def test_browser_choices_are_validated(sample_root, tmp_path):
    from types import SimpleNamespace

    from rgtools.annotator.app import AnnotateConfig, AnnotatorApp

    app = AnnotatorApp(AnnotateConfig(root=sample_root, workspace=tmp_path / "ws", objects=[0]))
    ui = SimpleNamespace(object=SimpleNamespace(value="../../etc/passwd 0"), object_map={"000 mug": 0})
    state = SimpleNamespace(session=None, suppress_dropdown=False, ui=ui)
    with pytest.raises(ConfigError, match="unknown choice"):
        app.open_from_dropdown(state)
    with pytest.raises(ConfigError, match="not offered"):
        app.open_object(SimpleNamespace(session=None), 1)  # exists on disk, but not in --objects
    with pytest.raises(ConfigError):
        app.open_object(SimpleNamespace(session=None), "0/../1")
    with pytest.raises(ConfigError, match="999 not under"):  # an id outside the root is refused at start
        AnnotatorApp(AnnotateConfig(root=sample_root, workspace=tmp_path / "ws", objects=[0, 999]))


def test_edit_locks():
    from rgtools.annotator.locks import EditLocks

    locks = EditLocks()
    assert locks.acquire(3, client_id=1)[0] and locks.acquire(3, client_id=1)[0]
    ok, reason = locks.acquire(3, client_id=2)
    assert not ok and "another browser tab" in reason
    locks.release(3, client_id=2)  # not the holder: no effect
    assert locks.holder(3) == 1
    locks.release_all(1)
    assert locks.acquire(3, client_id=2)[0]
