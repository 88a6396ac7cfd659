"""Tests of the Cornell export (rgtools.export.cornell): GR-ConvNet's loader logic replayed on a real export,
windows, inpainted depth, names, resume and byte-reproducibility across executors."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from test_export_support import CATALOG, FakeSource, export_config, export_tree

from rgtools.errors import ConfigError, RgtoolsError
from rgtools.export import ExportConfig, export, read_manifest, verify_shards
from rgtools.export.cornell import (
    cpos_text,
    crop_window,
    inpaint_depth,
    part_slugs,
    rect_corners,
    window_origin,
)
from rgtools.export.encode import decode_image
from rgtools.grasps import rect_angles, rect_widths

# ------------------------------------------------------------------------------------- GR-ConvNet replay
# What skumra/robotic-grasping does with a Cornell folder (utils/data/cornell_data.py, grasp_data.py and
# utils/dataset_processing/grasp.py), rewritten here so the test needs neither its code nor scikit-image.

CORNELL_W, CORNELL_H = 640, 480  # the constants of its _get_crop_attrs / get_depth / get_rgb


def grconvnet_rectangles(path: Path) -> list[np.ndarray]:
    """``GraspRectangles.load_from_cornell_file``: 4 lines "x y" per rectangle → (4, 2) int [row, col]."""
    lines = path.read_text().splitlines()
    assert len(lines) % 4 == 0, f"{path}: {len(lines)} lines is not a multiple of 4"
    out = []
    for i in range(0, len(lines), 4):
        pts = []
        for line in lines[i:i + 4]:
            x, y = line.split()
            pts.append([int(round(float(y))), int(round(float(x)))])
        out.append(np.array(pts, np.int64))
    return out


def grconvnet_angle_length_width(points: np.ndarray) -> tuple[float, float, float]:
    """``GraspRectangle.angle`` (anticlockwise-positive), ``length`` (p0→p1) and ``width`` (p1→p2)."""
    dy, dx = (points[1] - points[0]).tolist()
    angle = (np.arctan2(-dy, dx) + np.pi / 2) % np.pi - np.pi / 2
    return angle, float(np.hypot(dx, dy)), float(np.hypot(*(points[2] - points[1])))


def _polygon_pixels(rows: np.ndarray, cols: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Pixel centres (r, c) inside a polygon, clipped to ``shape`` (what ``skimage.draw.polygon`` returns)."""
    r0, r1 = max(int(np.floor(rows.min())), 0), min(int(np.ceil(rows.max())), shape[0] - 1)
    c0, c1 = max(int(np.floor(cols.min())), 0), min(int(np.ceil(cols.max())), shape[1] - 1)
    if r1 < r0 or c1 < c0:
        return np.zeros((0, 2), np.int64)
    rr, cc = np.mgrid[r0:r1 + 1, c0:c1 + 1]
    rr, cc = rr.ravel(), cc.ravel()
    inside = np.zeros(rr.shape, bool)
    for k in range(len(rows)):  # even-odd crossings
        ra, ca, rb, cb = rows[k - 1], cols[k - 1], rows[k], cols[k]
        crosses = (ra > rr) != (rb > rr)
        with np.errstate(divide="ignore", invalid="ignore"):
            at = ca + (rr - ra) * (cb - ca) / (rb - ra)
        inside ^= crosses & (cc < at)
    return np.stack([rr[inside], cc[inside]], axis=1)


def grconvnet_position_map(cpos: Path, size: int) -> np.ndarray:
    """The ``pos`` target GR-ConvNet draws for a Cornell file (no augmentation), (size, size) float."""
    grs = grconvnet_rectangles(cpos)
    centre = np.mean(np.vstack(grs), axis=0).astype(np.int64)
    left = max(0, min(int(centre[1]) - size // 2, CORNELL_W - size))
    top = max(0, min(int(centre[0]) - size // 2, CORNELL_H - size))
    pos = np.zeros((size, size))
    for gr in grs:
        pts = gr - np.array([top, left])
        angle, length, width = grconvnet_angle_length_width(pts)
        cy, cx = pts.mean(axis=0).astype(np.int64).tolist()
        length /= 3  # compact_polygon_coords: the middle third along the opening
        xo, yo = np.cos(angle), np.sin(angle)
        y1, x1 = cy + length / 2 * yo, cx - length / 2 * xo
        y2, x2 = cy - length / 2 * yo, cx + length / 2 * xo
        poly = np.array([[y1 - width / 2 * xo, x1 - width / 2 * yo], [y2 - width / 2 * xo, x2 - width / 2 * yo],
                         [y2 + width / 2 * xo, x2 + width / 2 * yo], [y1 + width / 2 * xo, x1 + width / 2 * yo]])
        px = _polygon_pixels(poly[:, 0], poly[:, 1], (size, size))
        pos[px[:, 0], px[:, 1]] = 1.0
    return pos


def grconvnet_files(dataset_path: Path) -> list[tuple[Path, Path, Path]]:
    """``CornellDataset``'s file lists: sorted ``*/pcd*cpos.txt`` and the names it derives from them."""
    cpos = sorted(Path(p) for p in dataset_path.glob("*/pcd*cpos.txt"))
    out = []
    for f in cpos:
        depth = Path(str(f).replace("cpos.txt", "d.tiff"))
        out.append((f, depth, Path(str(depth).replace("d.tiff", "r.png"))))
    return out


# ------------------------------------------------------------------------------------- on a real export


@pytest.fixture(scope="module")
def cornell_exports(tiny_shards, tmp_path_factory):
    """Object- and part-level Cornell exports of the projected 1280×720 tiny dataset."""
    base = tmp_path_factory.mktemp("cornell")
    out = {}
    for level in ("object", "part"):
        config = ExportConfig(root=tiny_shards.root, out=base / level, executor="serial", frames_per_shard=2,
                              format="cornell", cornell_level=level, cornell_raw_depth=level == "part")
        out[level] = (config.out, export(config))
    return out


@pytest.mark.parametrize("level", ["object", "part"])
def test_grconvnet_loader_finds_every_target_in_its_crop(cornell_exports, tiny_shards, level):
    imageio = pytest.importorskip("imageio.v2")
    out, manifest = cornell_exports[level]
    rows = {r["path"]: r for r in map(json.loads, (out / "index.jsonl").read_text().splitlines())}
    for split in ("train", "test"):
        files = grconvnet_files(out / split)
        assert len(files) == manifest["counts"][split]["images"]
        for cpos, depth_path, rgb_path in files:
            row = rows[str(cpos.relative_to(out))]
            rgb, depth = imageio.imread(rgb_path), imageio.imread(depth_path)  # as CornellDataset reads them
            assert rgb.shape == (CORNELL_H, CORNELL_W, 3) and rgb.dtype == np.uint8
            assert depth.shape == (CORNELL_H, CORNELL_W) and depth.dtype == np.float32
            assert (depth > 0).all() and np.isfinite(depth).all(), f"{depth_path}: holes left after inpainting"
            assert len(grconvnet_rectangles(cpos)) == row["num_rects"] > 0
            for size in (224, 300):  # train_network.py's --input-size default, evaluate.py's dataset default
                assert grconvnet_position_map(cpos, size).any(), f"{cpos}: empty position map at {size} px"
    assert sum(manifest["counts"][s]["images"] for s in ("train", "test")) == len(rows) > 0


def test_cornell_rectangles_read_back_as_the_source_rects(cornell_exports, tiny_shards):
    """Window shift, corner order and GR-ConvNet's angle convention: anticlockwise = −rect_angles."""
    from rgtools.export.units import FrameId

    out, _ = cornell_exports["part"]
    rows = [json.loads(line) for line in (out / "index.jsonl").read_text().splitlines()]
    checked = 0
    for row in rows[:12]:
        scene, camera, ann = row["key"][1:].split("_")
        frame = tiny_shards.source.load(FrameId(int(scene), camera, int(ann)))
        catalog = tiny_shards.source.catalog()
        part_index = catalog[row["obj_id"]][1].index(row["part"]) + 1
        select = (np.rint(frame.rects[:, 6]) == row["obj_id"]) & (frame.rect_parts == part_index)
        x0, y0 = row["window"][:2]
        rects = frame.rects[select]
        rects = rects[(rects[:, 0] - x0 >= 0) & (rects[:, 0] - x0 <= 639) & (rects[:, 1] - y0 >= 0)
                      & (rects[:, 1] - y0 <= 479)]
        grs = grconvnet_rectangles(out / row["path"])
        assert len(grs) == len(rects) == row["num_rects"]
        for gr, rect in zip(grs, rects, strict=True):
            angle, length, _ = grconvnet_angle_length_width(gr)
            centre = gr.mean(axis=0)[::-1] + [x0, y0]
            assert np.abs(centre - rect[:2]).max() <= 1.0
            if rect_widths(rect) > 8:  # the angle of a short edge between rounded corners is coarse
                d = (angle + rect_angles(rect) + np.pi / 2) % np.pi - np.pi / 2
                assert abs(d) < np.deg2rad(8)
            assert abs(length - rect_widths(rect)) <= 1.5
            checked += 1
    assert checked > 0


def test_cornell_window_mask_depth_and_layout(cornell_exports, tiny_shards):
    from rgtools.export.units import FrameId

    out, manifest = cornell_exports["part"]
    row = json.loads((out / "index.jsonl").read_text().splitlines()[0])
    stem = out / row["path"].removesuffix("cpos.txt")
    assert Path(f"{stem}cneg.txt").read_bytes() == b""
    scene, camera, ann = row["key"][1:].split("_")
    frame = tiny_shards.source.load(FrameId(int(scene), camera, int(ann)))
    x0, y0, w, h = row["window"]
    assert (w, h) == (640, 480) and row["image_size"] == [1280, 720]
    raw = decode_image(Path(f"{stem}d_raw.tiff").read_bytes())
    np.testing.assert_array_equal(raw, frame.depth[y0:y0 + h, x0:x0 + w].astype(np.float32) / np.float32(1000))
    filled = decode_image(Path(f"{stem}d.tiff").read_bytes())
    assert int((raw == 0).sum()) == row["depth_holes"]
    np.testing.assert_array_equal(filled[raw > 0], raw[raw > 0])  # only the holes change
    rgb = decode_image(Path(f"{stem}r.png").read_bytes())
    np.testing.assert_array_equal(rgb, frame.rgb[y0:y0 + h, x0:x0 + w])
    mask = decode_image(Path(f"{stem}mask.png").read_bytes())
    part_index = tiny_shards.source.catalog()[row["obj_id"]][1].index(row["part"]) + 1
    want = (frame.inst == row["obj_id"] + 1) & (frame.part == part_index)
    np.testing.assert_array_equal(mask == 255, want[y0:y0 + h, x0:x0 + w])
    assert manifest["settings"] == {"level": "part", "size": [640, 480], "raw_depth": True}
    assert verify_shards(out) == []


# ------------------------------------------------------------------------------------- units


def test_window_centres_on_grconvnet_crop_centre_and_clamps():
    corners = np.array([[[600.2, 300.0], [620.0, 300.0], [620.0, 310.0], [600.0, 310.0]]])
    assert window_origin(corners, (1280, 720), (640, 480)) == (610 - 320, 305 - 240)
    assert window_origin(corners - [590, 290], (1280, 720), (640, 480)) == (0, 0)
    assert window_origin(corners + [600, 400], (1280, 720), (640, 480)) == (640, 240)
    assert window_origin(corners, (64, 48), (640, 480)) == (0, 0)  # smaller image: padded
    img = np.arange(12, dtype=np.float32).reshape(3, 4)
    win = crop_window(img, (2, 1), (4, 3))
    np.testing.assert_array_equal(win, [[6, 7, 7, 7], [10, 11, 11, 11], [10, 11, 11, 11]])
    assert crop_window(img, (2, 1), (4, 3), pad="zero")[2, 3] == 0
    rects = np.array([[10, 20, 14, 23, 6, 0.9, 0]], np.float32)
    shifted = cpos_text(rects, (10, 5)).splitlines()
    c = rect_corners(rects)[0]
    assert shifted[0] == f"{c[0, 0] - 10:.2f} {c[0, 1] - 5:.2f}"


def test_inpaint_fills_holes_smoothly_and_keeps_valid_pixels():
    y, x = np.mgrid[0:60, 0:80]
    depth = (0.5 + 0.002 * x + 0.001 * y).astype(np.float32)
    holed = depth.copy()
    holed[20:26, 30:40] = 0
    holed[0, :5] = 0  # at the border too
    filled = inpaint_depth(holed)
    assert filled.dtype == np.float32 and (filled > 0).all()
    np.testing.assert_array_equal(filled[holed > 0], holed[holed > 0])
    assert np.abs(filled - depth).max() < 0.02
    np.testing.assert_array_equal(inpaint_depth(depth), depth)
    assert not inpaint_depth(np.zeros((4, 4), np.float32)).any()


# ------------------------------------------------------------------------------------- names


@dataclass(frozen=True)
class _CollidingSource(FakeSource):
    def catalog(self):
        return {**CATALOG, 0: ("mug", ["Left handle", "left-handle"])}


def test_colliding_part_names_are_refused_naming_both(tmp_path):
    with pytest.raises(ConfigError, match=r"parts 'Left handle' and 'left-handle' of object 0 \(mug\)") as exc:
        export(_config(tmp_path, "out", cornell_level="part"), source=_CollidingSource())
    assert "\n" not in str(exc.value)
    assert not list((tmp_path / "out").glob("*/*/pcd*"))  # refused before anything is written
    assert part_slugs({1: ("x", ["Lid", "side wall"])}) == {(1, "Lid"): "lid", (1, "side wall"): "side-wall"}


def test_names_are_unique_and_stable(tmp_path):
    export(_config(tmp_path, "a", cornell_level="part"), source=FakeSource())
    names = sorted(p.name for p in (tmp_path / "a" / "train").glob("*/pcd*cpos.txt"))
    assert len(names) == len(set(names)) == 18
    assert names[0] == "pcds0000_kinect_0000_000_body_cpos.txt"


# ------------------------------------------------------------------------------------- resume, executors


def _config(tmp_path: Path, out: str, **kw) -> ExportConfig:
    return export_config(tmp_path, out, format="cornell", **kw)


def test_serial_and_process_give_identical_bytes(tmp_path):
    serial = export(_config(tmp_path, "serial", cornell_level="part"), source=FakeSource())
    process = export(_config(tmp_path, "process", cornell_level="part", executor="process", workers=2),
                     source=FakeSource())
    assert serial == process
    a, b = export_tree(tmp_path / "serial"), export_tree(tmp_path / "process")
    assert a == b and len(a) > 100
    assert serial["counts"]["train"]["groups"] == 5 and serial["counts"]["test"]["images"] == 6


def test_interrupted_export_resumes_to_identical_bytes(tmp_path):
    export(_config(tmp_path, "ref"), source=FakeSource())
    reference = export_tree(tmp_path / "ref")
    with pytest.raises(RgtoolsError, match="truncated PNG"):  # dies in the third group of frames
        export(_config(tmp_path, "out"), source=FakeSource(fail_key="s0001_kinect_0002"))
    out = tmp_path / "out"
    assert not (out / "manifest.json").exists()
    assert sorted(p.name for p in (out / "_parts").glob("*.json")) == ["train-000000.json", "train-000001.json"]
    kept = out / "train" / "scene_0000" / "pcds0000_kinect_0000_000_r.png"
    stamp = kept.stat().st_mtime_ns
    damaged = out / "train" / "scene_0000" / "pcds0000_kinect_0002_003_d.tiff"
    damaged.write_bytes(damaged.read_bytes()[:-10])
    time.sleep(0.01)
    manifest = export(_config(tmp_path, "out"), source=FakeSource())
    assert export_tree(out) == reference and verify_shards(out) == []
    assert kept.stat().st_mtime_ns == stamp  # its group was verified and kept
    assert manifest == read_manifest(tmp_path / "ref")


def test_verify_reports_damaged_files_and_changed_settings_rewrite(tmp_path):
    export(_config(tmp_path, "out"), source=FakeSource())
    out = tmp_path / "out"
    victim = next((out / "test").glob("*/pcd*_cpos.txt"))
    victim.write_text("0 0\n0 0\n0 0\n0 0\n")
    assert verify_shards(out) == [str(victim.relative_to(out))]
    before = export_tree(out)
    export(_config(tmp_path, "out", cornell_size=(320, 240)), source=FakeSource())
    after = export_tree(out)
    r_png = [k for k in before if k.endswith("_r.png")]
    assert r_png and all(before[k] != after[k] for k in r_png)
    assert decode_image(after[r_png[0]]).shape[:2] == (240, 320)
    assert read_manifest(out)["settings"]["size"] == [320, 240]


def test_cornell_size_option_is_checked(tmp_path):
    for bad in ("640", "0,480", "a,b"):
        with pytest.raises(ConfigError, match="--cornell-size"):
            export(_config(tmp_path, "out", cornell_size=bad), source=FakeSource())
    config = _config(tmp_path, "out", cornell_size="320,240")
    config.validate()
    assert config.cornell_size == (320, 240)


def test_cli_cornell_options(tmp_path):
    from typer.testing import CliRunner

    from rgtools.cli import app

    (tmp_path / "root").mkdir()
    result = CliRunner().invoke(app, ["export", "--root", str(tmp_path / "root"), "--out", str(tmp_path / "o"),
                                      "--format", "cornell", "--cornell-size", "12"])
    assert result.exit_code != 0 and "--cornell-size" in str(result.exception)
    result = CliRunner().invoke(app, ["export", "--help"])
    assert "--cornell-size" in result.output and "--cornell-raw-depth" in result.output
