"""Dense models (rgtools.synth.remesh), the dex-net SDF (rgtools.graspnet.sdf) and their use in ``rgtools synth``."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from rgtools import graspnet
from rgtools.catalog import bundled_catalog
from rgtools.errors import DataError
from rgtools.synth import antipodal, remesh
from rgtools.synth.objects import build_object


def _box(sx=0.1, sy=0.06, sz=0.04):
    import trimesh

    mesh = trimesh.creation.box((sx, sy, sz))
    return np.asarray(mesh.vertices, float), np.asarray(mesh.faces, np.int64)


def _edge_lengths(vertices, faces):
    tri = vertices[faces]
    return np.linalg.norm(tri - np.roll(tri, -1, axis=1), axis=2)


def _barycentric_inside(points, tri, tol=1e-6):
    """Each point (N,3) lies in its triangle (N,3,3): on its plane and inside its edges."""
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    n = np.cross(b - a, c - a)
    area2 = np.linalg.norm(n, axis=1)
    off_plane = np.abs(np.einsum("ij,ij->i", points - a, n)) / area2
    w = [np.einsum("ij,ij->i", np.cross(q - p, points - p), n) / area2**2 for p, q in ((b, c), (c, a), (a, b))]
    return (off_plane < tol) & np.all(np.stack(w) > -tol, axis=0)


def test_subdivide_splits_every_long_edge_and_stays_closed():
    v, f = _box()
    r = remesh.subdivide(v, f, 0.005)
    assert _edge_lengths(r.vertices, r.faces).max() <= 0.005 + 1e-12
    remesh.check_manifold(r.faces, "box")  # closed, oriented, manifold: no T-junctions
    assert antipodal.surface_area(r.vertices, r.faces) == pytest.approx(antipodal.surface_area(v, f), rel=1e-9)
    assert np.array_equal(r.vertices[: len(v)], v)  # old vertices first, unchanged
    np.testing.assert_allclose(r.weights @ v, r.vertices, atol=1e-12)
    # every new face lies inside its parent: per-face data carried by `parent` is exact
    centroids = r.vertices[r.faces].mean(axis=1)
    assert _barycentric_inside(centroids, v[f][r.parent]).all()
    # orientation kept: new normals point like the parent's
    def normals(vv, ff):
        t = vv[ff]
        return np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    assert (np.einsum("ij,ij->i", normals(r.vertices, r.faces), normals(v, f)[r.parent]) > 0).all()


def test_subdivide_is_a_no_op_on_a_fine_mesh_and_deterministic():
    v, f = _box(0.004, 0.003, 0.002)
    r = remesh.subdivide(v, f, 0.005)
    assert np.array_equal(r.faces, f) and np.array_equal(r.parent, np.arange(len(f)))
    a, b = remesh.subdivide(*_box(), 0.01), remesh.subdivide(*_box(), 0.01)
    assert np.array_equal(a.faces, b.faces) and np.array_equal(a.vertices, b.vertices)


def test_subdivide_size_limit_names_the_source():
    v, f = _box()
    with pytest.raises(DataError, match=r"big\.obj.*more than 1,000 faces"):
        remesh.subdivide(v, f, 0.005, max_faces=1000, source="big.obj")


def test_check_manifold_rejects_open_bowtie_and_doubled_meshes():
    v, f = _box()
    remesh.check_manifold(f, "ok.obj")
    with pytest.raises(DataError, match=r"open\.obj.*not closed"):
        remesh.check_manifold(f[1:], "open.obj")
    with pytest.raises(DataError, match=r"twice\.obj.*same direction"):
        remesh.check_manifold(np.concatenate([f, f]), "twice.obj")
    # two tetrahedra sharing one vertex: every edge has two faces, but the vertex joins two fans
    tet = np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]])
    bowtie = np.concatenate([tet, np.where(tet == 0, 0, tet + 3)])
    with pytest.raises(DataError, match=r"bowtie\.obj.*separate fans"):
        remesh.check_manifold(bowtie, "bowtie.obj")


@pytest.fixture(scope="module")
def library():
    """Every library object, as built and remeshed (id -> (coarse, dense))."""
    return {e.id: (o, remesh.remesh_object(o)) for e in bundled_catalog("synthetic") for o in [build_object(e, 0)]}


def test_every_library_model_covers_its_surface_like_a_scan(library):
    """Deliverable: every surface point within 3 mm of a vertex (95th percentile), every object."""
    worst = {}
    for obj_id, (coarse, dense) in library.items():
        gaps = remesh.surface_gaps(dense.vertices, dense.faces, 5000, np.random.default_rng(obj_id))
        worst[obj_id] = float(np.percentile(gaps, 95))
        assert gaps.max() <= remesh.MAX_EDGE / np.sqrt(3) + 1e-6, coarse.name  # the edge-length bound
        assert len(dense.faces) <= remesh.MAX_FACES
    assert max(worst.values()) <= 0.003, worst


def test_part_labels_stay_exact_on_the_remeshed_faces(library):
    for coarse, dense in library.values():
        r = remesh.subdivide(coarse.vertices, coarse.faces)
        assert np.array_equal(dense.faces, r.faces)
        assert np.array_equal(dense.face_labels, coarse.face_labels[r.parent])
        assert np.array_equal(dense.face_colors, coarse.face_colors[r.parent])
        centroids = r.vertices[r.faces].mean(axis=1)
        assert _barycentric_inside(centroids, coarse.vertices.astype(float)[coarse.faces][r.parent], 1e-5).all()
        # every part keeps its area
        for part in range(len(coarse.parts) + 1):
            a0 = antipodal.surface_area(coarse.vertices, coarse.faces[coarse.face_labels == part])
            a1 = antipodal.surface_area(dense.vertices, dense.faces[dense.face_labels == part])
            assert a1 == pytest.approx(a0, rel=1e-4, abs=1e-9)


def test_remesh_object_interpolates_vertex_fields():
    @dataclasses.dataclass(frozen=True)
    class Thing:
        name: str
        vertices: np.ndarray
        faces: np.ndarray
        face_tag: np.ndarray
        vertex_value: np.ndarray

    v, f = _box()
    thing = Thing("box", v.astype(np.float32), f.astype(np.int32), np.arange(len(f)), v[:, 0].copy())
    out = remesh.remesh_object(thing, 0.02)
    assert np.array_equal(out.face_tag, remesh.subdivide(v, f, 0.02).parent)
    np.testing.assert_allclose(out.vertex_value, out.vertices[:, 0], atol=1e-6)  # x is linear: exact


def test_grasp_labels_agree_on_the_coarse_and_dense_mesh(library):
    """Same surface, same grasps: the antipodal scores and widths do not depend on the triangulation."""
    from rgtools.grasps.rotations import template_rotations

    rotations = template_rotations(300, 12).reshape(-1, 3, 3)[::29]
    depths = np.array([0.01, 0.03], np.float32)
    for obj_id in (0, 7, 15):  # mug, shampoo bottle, cracker box
        coarse, dense = library[obj_id]
        points = antipodal.sample_surface(coarse.vertices, coarse.faces, 16, np.random.default_rng(0))
        s0, w0 = antipodal.antipodal_scores(coarse.vertices, coarse.faces, points, rotations, depths, nthreads=1)
        s1, w1 = antipodal.antipodal_scores(dense.vertices, dense.faces, points, rotations, depths, nthreads=1)
        assert (s0 == s1).mean() > 0.995, coarse.name  # differences only for rays grazing an edge
        same = s0 == s1
        np.testing.assert_allclose(w0[same], w1[same], atol=1e-5)
        cloud = antipodal.collision_cloud(coarse.vertices, coarse.faces, np.random.default_rng(1))
        c0 = antipodal.gripper_collisions(points, rotations, depths, w0, cloud)
        c1 = antipodal.gripper_collisions(points, rotations, depths, w1, cloud)
        assert (c0 == c1).mean() > 0.995


# --------------------------------------------------------------------------------------------------
# SDF


def test_sdf_file_layout_is_x_fastest(tmp_path):
    values = np.arange(2 * 3 * 4, dtype=np.float32).reshape(2, 3, 4) / 1000  # value = index / 1000
    i, j, k = np.indices(values.shape)
    values = ((i + 10 * j + 100 * k) / 1e4).astype(np.float32)
    sdf = graspnet.SignedDistanceField(values, np.array([-0.01, 0.02, -0.03]), 0.0015)
    path = tmp_path / "x.sdf"
    graspnet.write_sdf(path, sdf)
    lines = path.read_text().splitlines()
    assert lines[0] == "2 3 4" and [float(x) for x in lines[1].split()] == [-0.01, 0.02, -0.03]
    assert float(lines[2]) == 0.0015 and len(lines) == 3 + 24
    # SdfFile._read_3d: for k, for j, for i: data[i][j][k] = next line
    expected = [values[a, b, c] for c in range(4) for b in range(3) for a in range(2)]
    np.testing.assert_allclose([float(x) for x in lines[3:]], expected, atol=1e-6)
    back = graspnet.read_sdf(path)
    np.testing.assert_allclose(back.values, values, atol=1e-6)
    assert back.resolution == 0.0015 and np.array_equal(back.origin, sdf.origin)


@pytest.mark.parametrize("text, problem", [
    ("2 2\n0 0 0\n0.1\n" + "0\n" * 4, "header"),
    ("2 2 2\n0 0 0\n-1\n" + "0\n" * 8, "resolution"),
    ("2 2 2\n0 0 0\n0.1\n" + "0\n" * 7, "has 7 values"),
    ("2 2 2\n0 0 0\n0.1\n" + "x\n" * 8, "malformed value"),
])
def test_malformed_sdf_is_a_data_error(tmp_path, text, problem):
    path = tmp_path / "bad.sdf"
    path.write_text(text)
    with pytest.raises(DataError, match=rf"bad\.sdf.*{problem}"):
        graspnet.read_sdf(path)


def test_sdf_of_a_box_is_negative_inside_and_exact_near_the_surface():
    v, f = _box(0.1, 0.06, 0.04)
    sdf = remesh.signed_distance_field(v, f)
    assert sdf.resolution == pytest.approx(0.1 / remesh.SDF_DIM)
    assert sdf.dims == (110, 70, 50)  # floor(extent / dx) + 2 · padding
    np.testing.assert_allclose(sdf.origin, v.min(axis=0) - remesh.SDF_PADDING * sdf.resolution)
    pts = sdf.node_points().reshape(-1, 3)
    half = np.array([0.05, 0.03, 0.02])
    q = np.abs(pts) - half  # exact box SDF
    truth = np.linalg.norm(np.maximum(q, 0), axis=1) + np.minimum(q.max(axis=1), 0)
    values = sdf.values.ravel()
    off = np.abs(truth) > 1e-7  # nodes on the box's faces may take either sign
    assert np.array_equal(values[off] < 0, truth[off] < 0)
    near = np.abs(truth) < 2.5 * sdf.resolution  # the exact band (4 cells of the distance-transform estimate)
    np.testing.assert_allclose(values[near], truth[near], atol=1e-6)
    assert np.abs(values - truth).max() < 1.5 * sdf.resolution
    assert np.abs(sdf.sample(v)).max() < 1e-6  # the surface is the zero level set


def test_synth_writes_dense_models_and_sdfs(tiny_dataset):
    for obj_id in graspnet.list_models(tiny_dataset):
        mesh = graspnet.read_model_mesh(tiny_dataset, obj_id)
        vertices, faces = np.asarray(mesh.vertices), np.asarray(mesh.faces)
        assert _edge_lengths(vertices, faces).max() <= remesh.MAX_EDGE * (1 + 1e-5)
        gt = graspnet.read_part_ground_truth(tiny_dataset, obj_id)
        assert gt is not None and len(gt[0]) == len(faces)
        sdf = graspnet.read_model_sdf(tiny_dataset, obj_id)
        assert np.abs(sdf.sample(vertices[::50])).max() < sdf.resolution  # the SDF's zero set is this surface
        inside = vertices.mean(axis=0)
        assert sdf.sample(inside[None])[0] < 0 or len(gt[1]) > 0  # solid objects: the centroid is inside


# --------------------------------------------------------------------------------------------------
# bad input: users' meshes (--objects)


def _write_obj(path, vertices, faces):
    lines = [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in vertices] + [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
    path.write_text("\n".join(lines) + "\n")


def _synth_cfg(tmp_path, pattern, **kw):
    from rgtools.synth import SynthConfig

    return SynthConfig(out=tmp_path / "out", scenes=1, frames=1, cameras=("kinect",), objects=str(pattern),
                       grasp_points=4, min_objects=1, max_objects=2, **kw)


def _nothing_written(tmp_path):
    return not (tmp_path / "out").exists() and not any(p.name.startswith(".out.") for p in tmp_path.iterdir())


def test_a_coarse_user_mesh_is_remeshed(tmp_path):
    from rgtools.synth import synthesize

    meshes = tmp_path / "meshes"
    meshes.mkdir()
    _write_obj(meshes / "box.obj", *_box(0.08, 0.05, 0.03))
    root = synthesize(_synth_cfg(tmp_path, meshes / "*.obj")).root
    mesh = graspnet.read_model_mesh(root, 0)
    assert len(mesh.faces) > 1000  # was 12
    assert _edge_lengths(np.asarray(mesh.vertices), np.asarray(mesh.faces)).max() <= remesh.MAX_EDGE * (1 + 1e-5)
    gaps = remesh.surface_gaps(np.asarray(mesh.vertices), np.asarray(mesh.faces), 5000)
    assert np.percentile(gaps, 95) <= 0.003
    sdf = graspnet.read_model_sdf(root, 0)
    assert sdf.sample(np.array([[0, 0, 0.015]]))[0] == pytest.approx(-0.015, abs=1.5 * sdf.resolution)  # centre


def test_a_non_manifold_user_mesh_stops_the_run_naming_the_file(tmp_path):
    from rgtools.synth import synthesize

    meshes = tmp_path / "meshes"
    meshes.mkdir()
    _write_obj(meshes / "a_box.obj", *_box(0.08, 0.05, 0.03))
    s = 0.04  # two tetrahedra touching at one vertex: watertight edges, but not a manifold
    tet_v = np.array([[0, 0, 0], [s, 0, 0], [0, s, 0], [0, 0, s]], float)
    tet_f = np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]])
    _write_obj(meshes / "b_bowtie.obj", np.concatenate([tet_v, -tet_v[1:]]),
               np.concatenate([tet_f, np.where(tet_f == 0, 0, tet_f + 3)[:, ::-1]]))
    with pytest.raises(DataError, match=r"b_bowtie\.obj.*non-manifold") as info:
        synthesize(_synth_cfg(tmp_path, meshes / "*.obj"))
    assert "\n" not in str(info.value)
    assert _nothing_written(tmp_path)


def test_a_user_mesh_over_the_size_limit_stops_the_run_naming_the_file(tmp_path):
    from rgtools.synth import synthesize

    meshes = tmp_path / "meshes"
    meshes.mkdir()
    _write_obj(meshes / "crate.obj", *_box(0.4, 0.3, 0.3))
    with pytest.raises(DataError, match=r"crate\.obj.*more than 20,000 faces") as info:
        synthesize(_synth_cfg(tmp_path, meshes / "*.obj", max_model_faces=20_000))
    assert "\n" not in str(info.value)
    assert _nothing_written(tmp_path)
