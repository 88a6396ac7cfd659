"""Tests of the synthetic object library, users' meshes, antipodal labels and gripper collisions."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from rgtools.catalog import bundled_catalog
from rgtools.errors import DataError
from rgtools.grasps import FRICTION_LADDER
from rgtools.synth import antipodal
from rgtools.synth.objects import BUILDERS, build_object, load_user_object, shape_of
from rgtools.synth.scenes import _separated, footprint, frame_poses, look_at, place_objects

CATALOG = bundled_catalog("synthetic")


def test_every_catalog_shape_has_a_builder_and_the_library_has_the_papers_scale():
    assert {shape_of(o) for o in CATALOG} == set(BUILDERS)  # no builder left unused
    assert len(CATALOG) >= 64 and sum(len(o.parts) for o in CATALOG) >= 109
    assert list(CATALOG.objects) == list(range(len(CATALOG)))
    assert len({o.name for o in CATALOG}) == len(CATALOG)  # target names tell every object apart
    # the first 24 ids keep their objects (tests and published figures use them)
    assert [CATALOG[i].name for i in (0, 2, 7, 11, 16, 17)] == ["mug", "knife", "shampoo bottle", "banana",
                                                                 "soup can", "ball"]
    categories = {}
    for o in CATALOG:
        categories.setdefault(o.category, []).append(o.id)
    assert len(categories["mug"]) == 3 and len(categories["knife"]) == 2 and len(categories["power_drill"]) == 2


def _shape_descriptor(obj) -> np.ndarray:
    """Proportions (extent / largest extent, x y z) and a 4×4×4 histogram of surface samples in the
    bounding box: a size-free summary of a shape."""
    lo, hi = obj.vertices.min(0), obj.vertices.max(0)
    samples = antipodal.sample_surface(obj.vertices, obj.faces, 4000, np.random.default_rng(0))
    cells = np.clip(((samples - lo) / (hi - lo) * 4).astype(int), 0, 3)
    hist = np.bincount(cells @ [16, 4, 1], minlength=64) / len(samples)
    return np.concatenate([(hi - lo) / (hi - lo).max(), hist])


@pytest.mark.parametrize("category", ["mug", "knife", "power_drill", "screwdriver", "hammer"])
def test_instances_of_one_category_differ_more_than_seeds_do(category):
    """Several instances of a category are different shapes, not re-seeded sizes of one shape: each
    instance is closer to itself under another seed than to any other instance of its category."""
    members = [o for o in CATALOG if o.category == category]
    assert len(members) >= 2
    desc = {(e.id, s): _shape_descriptor(build_object(e, s)) for e in members for s in (0, 1)}
    for e in members:
        same = np.abs(desc[e.id, 0] - desc[e.id, 1]).sum()
        for other in members:
            if other.id != e.id:
                assert np.abs(desc[e.id, 0] - desc[other.id, 1]).sum() > same, (e.name, other.name)


@pytest.mark.parametrize("seed", [1, 2])
def test_every_part_exists_for_other_seeds(seed):
    for entry in CATALOG:
        obj = build_object(entry, seed)
        want = set(range(1, len(entry.parts) + 1)) if entry.parts else {0}
        assert set(np.unique(obj.face_labels).tolist()) == want, entry.name
        assert (obj.name, obj.parts) == (entry.name, tuple(entry.parts))


@pytest.mark.parametrize("name", ["scissors", "knife", "dish", "pliers"])
def test_flat_objects_get_collision_free_grasps_on_every_part(name):
    from rgtools.synth.library.check import part_grasps

    entry = next(o for o in CATALOG if o.name == name)
    result = part_grasps(build_object(entry, 0), 12, np.random.default_rng(0))
    assert [r.part for r in result] == list(entry.parts)
    assert all(r.graspable_points >= 1 and r.grasps >= 1 for r in result), result


@pytest.mark.parametrize("entry", list(CATALOG), ids=lambda e: shape_of(e))
def test_library_objects_are_watertight_part_labelled_and_graspable(entry):
    obj = build_object(entry, seed=3)
    mesh = trimesh.Trimesh(obj.vertices, obj.faces, process=False)
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0
    assert obj.vertices.dtype == np.float32 and obj.faces.dtype == np.int32
    assert len(obj.face_labels) == len(obj.faces) == len(obj.face_colors)
    np.testing.assert_allclose(obj.vertices[:, 2].min(), 0.0, atol=1e-6)  # rests on z = 0
    lo, hi = obj.vertices.min(0), obj.vertices.max(0)
    np.testing.assert_allclose((lo + hi)[:2] / 2, 0.0, atol=1e-5)
    assert 0.005 < np.sort(hi - lo)[0] <= 0.1  # a 0.1 m parallel gripper can close on it
    assert 0.04 < (hi - lo).max() < 0.25
    if entry.parts:
        assert set(np.unique(obj.face_labels).tolist()) == set(range(1, len(entry.parts) + 1))
        # one colour per part
        for k in range(1, len(entry.parts) + 1):
            assert len(np.unique(obj.face_colors[obj.face_labels == k], axis=0)) == 1
    else:
        assert not obj.face_labels.any()
    assert (obj.name, obj.parts) == (entry.name, tuple(entry.parts))


def test_mug_parts_are_where_they_belong():
    obj = build_object(CATALOG[0], seed=0)
    corners = obj.vertices[obj.faces]  # (F, 3, 3)
    height = obj.vertices[:, 2].max()
    handle, rim, body = (corners[obj.face_labels == k].reshape(-1, 3) for k in (1, 2, 3))
    assert handle[:, 0].max() > body[:, 0].max() + 0.01  # the handle sticks out sideways (+x)
    assert rim[:, 2].min() > 0.85 * height  # the rim is the top band
    assert body[:, 2].min() < 1e-6


def test_instances_are_seeded():
    a, b, c = (build_object(CATALOG[1], s) for s in (5, 5, 6))
    np.testing.assert_array_equal(a.vertices, b.vertices)
    np.testing.assert_array_equal(a.face_colors, b.face_colors)
    assert a.vertices.shape != c.vertices.shape or not np.array_equal(a.vertices, c.vertices)


def test_user_mesh_loads_resting_on_the_table(tmp_path):
    path = tmp_path / "block.obj"
    box = trimesh.creation.box((0.03, 0.05, 0.08))
    box.apply_transform(trimesh.transformations.rotation_matrix(0.7, [1, 1, 0]))
    box.export(path)
    obj = load_user_object(path, 4, seed=0)
    assert (obj.obj_id, obj.name, obj.parts) == (4, "block", ())
    np.testing.assert_allclose(obj.vertices[:, 2].min(), 0.0, atol=1e-6)
    assert obj.vertices[:, 2].max() == pytest.approx(0.03, abs=1e-4)  # most stable: on its largest face


@pytest.mark.parametrize("problem", ["open", "flat", "millimetres"])
def test_bad_user_mesh_is_a_one_line_error_naming_the_file(tmp_path, problem):
    box = trimesh.creation.box((0.03, 0.05, 0.08))
    if problem == "open":
        box = trimesh.Trimesh(box.vertices, box.faces[:-2], process=False)
    elif problem == "flat":
        box = trimesh.Trimesh(box.vertices * [1, 1, 0], box.faces, process=False)
    else:
        box.apply_scale(1000.0)
    path = tmp_path / f"{problem}.ply"
    box.export(path)
    with pytest.raises(DataError) as info:
        load_user_object(path, 0, seed=0)
    message = str(info.value)
    assert str(path) in message and "\n" not in message


# --------------------------------------------------------------------------------------------------
# antipodal labels


def _box(sx, sy, sz):
    box = trimesh.creation.box((sx, sy, sz))
    box.apply_translation([0, 0, sz / 2])
    return np.asarray(box.vertices, np.float32), np.asarray(box.faces, np.int32)


def _top_down(angle=0.0):
    """Approach -z, closing direction turned by ``angle`` from +y about the approach."""
    x = np.array([0.0, 0.0, -1.0])
    y = np.array([-np.sin(angle), np.cos(angle), 0.0])
    return np.stack([x, y, np.cross(x, y)], axis=1)[None]


def test_parallel_faces_give_the_lowest_friction_and_the_contact_width():
    vertices, faces = _box(0.05, 0.04, 0.1)
    scores, widths = antipodal.antipodal_scores(vertices, faces, [[0, 0, 0.1]], _top_down(), [0.01, 0.02])
    np.testing.assert_allclose(scores, FRICTION_LADDER[0])
    np.testing.assert_allclose(widths, 0.04 + antipodal.WIDTH_MARGIN, atol=1e-5)


def test_tilted_closing_line_needs_more_friction():
    vertices, faces = _box(0.05, 0.04, 0.1)
    scores, _ = antipodal.antipodal_scores(vertices, faces, [[0, 0, 0.1]], _top_down(np.deg2rad(30)), [0.01])
    # contact angle 30°: μ_min = tan 30° = 0.577, the next ladder value is 0.6
    assert scores.item() == pytest.approx(0.6)
    scores, _ = antipodal.antipodal_scores(vertices, faces, [[0, 0, 0.1]], _top_down(np.deg2rad(50)), [0.01])
    assert scores.item() == -1  # tan 50° > 1


def test_too_wide_or_missed_objects_are_not_grasps():
    vertices, faces = _box(0.05, 0.14, 0.1)
    scores, _ = antipodal.antipodal_scores(vertices, faces, [[0, 0, 0.1]], _top_down(), [0.01])
    assert scores.item() == -1  # 0.14 m does not fit in a 0.1 m gripper
    vertices, faces = _box(0.05, 0.04, 0.1)
    scores, widths = antipodal.antipodal_scores(vertices, faces, [[0.3, 0, 0.1]], _top_down(), [0.01])
    assert scores.item() == -1 and widths.item() == pytest.approx(antipodal.MAX_WIDTH)


def test_gripper_collisions_find_points_in_fingers_and_palm_only():
    R = _top_down()  # gripper x = -z (down), y = +y, z = +x
    p = np.zeros((1, 3))
    widths = np.full((1, 1, 1), 0.04)
    # gripper frame -> table frame: q = p + R @ g
    def at(g):
        return (R[0] @ np.asarray(g, float))[None]

    cases = {
        (0.0, 0.0, 0.0): False,  # between the fingers
        (0.005, 0.025, 0.0): True,  # in the +y finger
        (0.005, -0.025, 0.0): True,  # in the -y finger
        (0.005, 0.025, 0.015): False,  # beside the finger (height axis)
        (0.015, 0.025, 0.0): False,  # past the fingertips (depth 0.01)
        (-0.025, 0.0, 0.0): True,  # in the palm
        (-0.035, 0.0, 0.0): False,  # behind the palm
    }
    for g, expected in cases.items():
        hit = antipodal.gripper_collisions(p, R, [0.01], widths, at(g))
        assert hit.item() is expected, g


def test_table_collisions_match_the_box_corners():
    rng = np.random.default_rng(0)
    from scipy.spatial.transform import Rotation

    rotations = Rotation.random(40, random_state=1).as_matrix()
    points = rng.uniform([-0.1, -0.1, 0.0], [0.1, 0.1, 0.08], (5, 3))
    depths = np.array([0.01, 0.02, 0.03, 0.04])
    widths = rng.uniform(0.01, 0.1, (5, 40, 4))
    got = antipodal.table_collisions(points, rotations, depths, widths, np.array([0, 0, 1.0]), 0.0)
    for p in range(5):
        for r in range(40):
            for d in range(4):
                w, dep = widths[p, r, d], depths[d]
                h, fw, db = 0.01, antipodal.FINGER_WIDTH, 0.02
                boxes = [((-db, dep), (w / 2, w / 2 + fw)), ((-db, dep), (-w / 2 - fw, -w / 2)),
                         ((-db - fw, -db), (-w / 2 - fw, w / 2 + fw))]
                corners = np.array([[x, y, z] for (xs, ys) in boxes for x in xs for y in ys for z in (-h, h)])
                lowest = (points[p] + corners @ rotations[r].T)[:, 2].min()
                assert got[p, r, d] == (lowest < 0)


def test_label_object_layout():
    vertices, faces = _box(0.05, 0.04, 0.1)
    labels = antipodal.label_object(vertices, faces, 3, np.random.default_rng(0))
    assert labels.points.shape == (3, 3) and labels.offsets.shape == (3, 300, 12, 4, 3)
    assert labels.scores.dtype == np.float32 and labels.collision.dtype == bool
    assert (labels.scores > 0).any() and (labels.scores == -1).any()


# --------------------------------------------------------------------------------------------------
# scenes


def test_placed_footprints_never_overlap():
    objects = [build_object(e, 0) for e in CATALOG]
    prints = {o.obj_id: footprint(o.vertices) for o in objects}
    rng = np.random.default_rng(4)
    layout = place_objects(rng.permutation(len(objects))[:10], prints, rng)
    assert len(layout.obj_ids) >= 6
    polys = [prints[i] @ P[:2, :2].T + P[:2, 3] for i, P in zip(layout.obj_ids, layout.poses, strict=True)]
    for a in range(len(polys)):
        for b in range(a + 1, len(polys)):
            assert _separated(polys[a], polys[b], 0.005)
    np.testing.assert_allclose(layout.poses[:, 2, 3], 0.0)


def test_scenes_use_every_library_object_before_repeating_one():
    from rgtools.synth.scenes import scene_objects

    ids = [o.id for o in CATALOG]
    chosen = [scene_objects(ids, s, 4, 10, 0, 10) for s in range(15)]
    assert all(4 <= len(c) <= 10 and len(set(c.tolist())) == len(c) for c in chosen)
    flat = np.concatenate(chosen)
    assert set(flat[:len(ids)].tolist()) == set(ids)  # the first pass covers the whole library
    np.testing.assert_array_equal(scene_objects(ids, 7, 4, 10, 0, 10), chosen[7])  # any scene on its own
    assert len(scene_objects([3, 5], 0, 4, 10, 0, 10)) == 2


def test_frame_poses_compose_like_graspnet():
    rng = np.random.default_rng(0)
    cams = np.stack([look_at(rng.uniform(-0.3, 0.3, 3) + [0, 0, 0.5], [0, 0, 0]) for _ in range(4)])
    objs = np.tile(np.eye(4), (3, 1, 1))
    objs[:, :3, 3] = rng.uniform(-0.1, 0.1, (3, 3))
    A, C, X = frame_poses(cams, objs)
    np.testing.assert_allclose(C[0], np.eye(4))
    for i in range(4):
        np.testing.assert_allclose(A @ C[i] @ X[i], objs, atol=1e-12)
    R = cams[0][:3, :3]
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
    assert np.linalg.det(R) == pytest.approx(1.0)


def test_scene_collisions_flag_neighbours_and_the_table():
    from types import SimpleNamespace

    from rgtools.grasps import template_rotations
    from rgtools.synth.dataset import scene_collisions

    rotations = template_rotations().reshape(-1, 3, 3)
    # the template closest to a top-down grasp closing along x
    r = int(np.argmin(np.linalg.norm(rotations[:, :, 0] - [0, 0, -1], axis=1) + (1 - np.abs(rotations[:, 0, 1]))))
    vertices, faces = _box(0.04, 0.04, 0.03)
    grid = (1, 300, 12, 4)
    scores = np.full(grid, -1.0, np.float32)
    scores.reshape(1, -1, 4)[0, r, :] = 0.1
    offsets = np.zeros((*grid, 3), np.float32)
    offsets[..., 2] = 0.05  # fingers at 25-35 mm from the closing line
    label = SimpleNamespace(points=np.array([[0, 0, 0.03]], np.float32), offsets=offsets, scores=scores,
                            collision=np.zeros(grid, bool))
    obj = SimpleNamespace()
    cloud = antipodal.collision_cloud(vertices, faces, np.random.default_rng(0), spacing=0.002)

    def flags(gap):
        poses = np.tile(np.eye(4), (2, 1, 1))
        poses[1, 0, 3] = 0.04 + gap  # a second box beside the first along x
        return scene_collisions([obj, obj], poses, [label, label], [cloud, cloud])[0].reshape(1, -1, 4)[0, r]

    far, near = flags(0.03), flags(0.002)
    assert not far[0] and near[0]  # depth 1 cm: only the neighbour can be hit
    assert far[3] and not far[1]  # from 3 cm up, fingertips 4 cm deep go through the table, 2 cm deep do not
    untested = scene_collisions([obj], np.eye(4)[None], [label], [cloud])[0]
    assert not untested[scores <= 0].any()  # non-force-closure candidates are never flagged


def test_degraded_depth_keeps_holes_and_scale():
    from rgtools.synth.render import degrade_depth

    depth = np.full((60, 80), 500, np.uint16)
    depth[:, 40:] = 700
    depth[:5] = 0
    out = degrade_depth(depth, np.random.default_rng(0))
    assert out.dtype == np.uint16 and not out[:5].any()
    assert not out[:, 39:41].any()  # the depth edge becomes a hole
    valid = out > 0
    assert 0.9 < valid[5:].mean() < 1.0
    assert np.abs(out[valid].astype(int) - depth[valid]).max() <= 5


# --------------------------------------------------------------------------------------------------
# appearance


def test_parts_share_colour_schemes_and_patterns_vary_within_a_part():
    from rgtools.synth.appearance import shade_albedo
    from rgtools.synth.objects import surface_of

    shared, multi = 0, 0
    for entry in CATALOG:
        obj = build_object(entry, 0)
        surface = surface_of(obj, 0)
        assert surface.materials.shape[0] == len(entry.parts) + 1
        np.testing.assert_array_equal(surface_of(obj, 0).materials, surface.materials)  # seeded
        for k in set(obj.face_labels.tolist()):
            points = antipodal.sample_surface(obj.vertices, obj.faces[obj.face_labels == k], 300,
                                              np.random.default_rng(k))
            albedo = shade_albedo(points, np.repeat(surface.materials[k][None], len(points), 0))
            assert albedo.std(axis=0).max() > 0.01, (entry.name, k)  # never one flat colour
        if len(entry.parts) >= 2:
            multi += 1
            base = surface.materials[1:, 0:3]
            shared += len(np.unique(base, axis=0)) < len(base)
    assert shared / multi > 0.3  # part boundaries often have no colour edge


def test_textures_change_only_the_rgb():
    from rgtools.synth.appearance import random_lighting, random_table
    from rgtools.synth.objects import surface_of
    from rgtools.synth.render import SceneRenderer

    objects = [build_object(CATALOG[i], 0) for i in (0, 7)]
    poses = [np.eye(4), np.eye(4)]
    poses[1][0, 3] = 0.12
    meshes = [(o.vertices.astype(np.float64) @ P[:3, :3].T + P[:3, 3], o.faces) for o, P in zip(objects, poses, strict=True)]
    K = np.array([[300.0, 0, 80], [0, 300.0, 60], [0, 0, 1]])
    cam = np.linalg.inv(look_at(np.array([0.05, -0.35, 0.4]), np.array([0.05, 0.0, 0.05])))
    args = (meshes, np.array([0, 7]), [o.face_colors for o in objects], np.array([150, 120, 90], np.uint8))
    flat = SceneRenderer(*args, nthreads=1).render(K, cam, 160, 120)
    looks = dict(surfaces=[surface_of(o, 0) for o in objects], table_texture=random_table(np.random.default_rng(1)),
                 lighting=random_lighting(np.random.default_rng(2)))
    textured = SceneRenderer(*args, nthreads=1, **looks).render(K, cam, 160, 120)
    again = SceneRenderer(*args, nthreads=1, **looks).render(K, cam, 160, 120)
    np.testing.assert_array_equal(textured.depth_mm, flat.depth_mm)
    np.testing.assert_array_equal(textured.label, flat.label)
    np.testing.assert_array_equal(textured.rgb, again.rgb)
    assert (textured.label == 1).sum() > 200 and (textured.label == 8).sum() > 200
    table = (textured.label == 0) & (textured.depth_mm > 0)
    assert textured.rgb[table].std(axis=0).max() > 3.0  # the table is textured, not one colour
    assert not np.array_equal(textured.rgb, flat.rgb)
