"""End to end in headless Debian Chromium: open an object, Shift+drag a rectangle, commit, undo, redo,
save; the saved labels equal what the server-side maths selects. A second tab on the same object is
read-only (edit lock)."""

import shutil

import numpy as np
import pytest
from rgtools.annotator.sample_data import make_sample_root

from rgtools import parts
from rgtools.workspace import Workspace

pytestmark = pytest.mark.browser

pytest.importorskip("viser")
pytest.importorskip("playwright")
if shutil.which("chromium") is None and not __import__("os").path.exists("/usr/bin/chromium"):
    pytest.skip("Debian chromium is not installed", allow_module_level=True)

from rgtools.annotator import selection as select  # noqa: E402
from rgtools.annotator.app import AnnotateConfig, AnnotatorApp  # noqa: E402
from rgtools.annotator.browser import chromium_page, gesture_until, open_app, settled_camera, wait_for  # noqa: E402
from rgtools.annotator.selection import project  # noqa: E402


@pytest.fixture(scope="module")
def app(tmp_path_factory):
    root = make_sample_root(tmp_path_factory.mktemp("e2e") / "root", ball_size=2000)
    app = AnnotatorApp(AnnotateConfig(root=root, port=0, user="e2e", num_points=15_000))
    app.start()
    yield app
    app.stop()


def test_rect_commit_undo_redo_save(app):
    ws = Workspace.for_root(app.root, app.ws.path)
    with chromium_page(1000, 700) as page:
        state = open_app(page, app)
        camera = settled_camera(state)
        s = state.session
        # a rectangle around the projected centre of the mug body, in page pixels
        uv, _ = project(s.obj.points, camera)
        centre = np.median(uv, axis=0) * [camera.image_width, camera.image_height]
        x0, y0 = centre - [70, 50]
        x1, y1 = centre + [40, 50]

        def rectangle():
            page.keyboard.down("Shift")
            page.mouse.move(x0, y0)
            page.mouse.down()
            page.mouse.move(x1, y1, steps=8)
            page.mouse.up()
            page.keyboard.up("Shift")

        gesture_until(rectangle, lambda: state.last_rect is not None and s.selection.any(), "the rectangle selection")
        cam, smin, smax = state.last_rect
        np.testing.assert_allclose(smin, [(x0 + 0.5) / cam.image_width, (y0 + 0.5) / cam.image_height], atol=2e-3)
        expected = s.rect_mask(cam, smin, smax)  # the server-side maths, recomputed
        np.testing.assert_array_equal(s.selection, expected)
        assert 0 < expected.sum() < s.num_points * 0.5

        page.keyboard.press("2")  # hotkey: active part 2 ("rim")
        wait_for(lambda: s.active_part == 2, 10, what="hotkey 2")
        page.keyboard.press("Enter")
        wait_for(lambda: (s.labels == 2).sum() == expected.sum(), 10, what="the commit")
        page.keyboard.press("Control+z")
        wait_for(lambda: not s.labels.any(), 10, what="undo")
        page.keyboard.press("Control+Shift+z")
        wait_for(lambda: (s.labels == 2).sum() == expected.sum(), 10, what="redo")
        page.keyboard.press("Control+s")
        wait_for(lambda: any(e["op"] == "save" for e in parts.read_events(ws, 0)), 10, what="save")

        stored = parts.load_object_parts(ws, 0)
        np.testing.assert_array_equal(stored.point_labels, np.where(expected, 2, 0))
        ops = [e["op"] for e in parts.read_events(ws, 0)]
        assert ops[:1] == ["create"] and ops[1:] == ["commit", "undo", "redo", "save"]

        # Alt+drag on the object paints with the brush: every selected point lies under the stroke
        page.keyboard.press("Escape")
        wait_for(lambda: not s.selection.any(), 10, what="clear")
        cam = settled_camera(state)  # re-read: the gesture must land on the object as drawn now
        uv, _ = project(s.obj.points, cam)
        bx, by = np.median(uv, axis=0) * [cam.image_width, cam.image_height]

        def brush():
            page.mouse.move(bx - 30, by)
            page.wait_for_timeout(400)  # let the (software-rendered) client catch up before the gesture
            page.keyboard.down("Alt")
            page.mouse.down()
            for step in range(1, 7):
                page.mouse.move(bx - 30 + 10 * step, by)
                page.wait_for_timeout(60)
            page.mouse.up()
            page.keyboard.up("Alt")

        gesture_until(brush, lambda: s.selection.any(), "the brush selection")
        wait_for(lambda: state.stroke_log and not state.stroke, 15, what="the end of the stroke")
        expected = np.zeros(s.num_points, bool)
        for step_camera, segment in state.stroke_log:  # the server maths, replayed with each step's camera
            suv, sdepth = s.project(step_camera)
            brushed = select.brush_mask(suv, sdepth, np.asarray(segment), state.brush_radius_px, step_camera)
            expected |= s._visible(step_camera, suv, sdepth, brushed)
        np.testing.assert_array_equal(s.selection, expected)
        start = np.asarray(state.stroke_log[0][1][0]) * [cam.image_width, cam.image_height]
        np.testing.assert_allclose(start, [bx - 30, by], atol=3)  # the stroke starts where the mouse went down

        # Ctrl+Alt+drag draws a lasso: the selection lies inside the polygon's bounding box
        page.keyboard.press("Escape")
        wait_for(lambda: not s.selection.any(), 10, what="clear")
        # the drag must start on the (transparent) object proxy, so start and end at the object's centre
        corners = [(bx, by), (bx - 40, by - 40), (bx + 30, by - 30), (bx + 20, by + 40), (bx - 35, by + 30), (bx, by)]

        def lasso():
            state.last_lasso = None
            page.mouse.move(*corners[0])
            page.wait_for_timeout(400)
            page.keyboard.down("Control")
            page.keyboard.down("Alt")
            page.mouse.down()
            for corner in corners[1:]:
                page.mouse.move(*corner, steps=4)
                page.wait_for_timeout(120)  # drag updates are throttled to about 20 Hz
            page.mouse.up()
            page.keyboard.up("Alt")
            page.keyboard.up("Control")

        def clear():
            page.keyboard.press("Escape")
            wait_for(lambda: not s.selection.any(), 10, what="clear")

        gesture_until(lasso, lambda: s.selection.any() and state.last_lasso, "the lasso selection", reset=clear)
        lasso_camera, polygon = state.last_lasso
        luv, ldepth = s.project(lasso_camera)
        expected = s._visible(lasso_camera, luv, ldepth, select.lasso_mask(luv, ldepth, np.asarray(polygon), lasso_camera))
        np.testing.assert_array_equal(s.selection, expected)
        poly_px = np.asarray(polygon) * [cam.image_width, cam.image_height]
        assert np.abs(poly_px.min(axis=0) - [bx - 40, by - 40]).max() < 4  # the polygon follows the mouse
        assert np.abs(poly_px.max(axis=0) - [bx + 30, by + 40]).max() < 4

        # a click selects the over-segment under the cursor: the handle is its own mesh component
        page.keyboard.press("Escape")
        wait_for(lambda: not s.selection.any(), 10, what="clear")
        cam = settled_camera(state)
        uv, _ = project(s.obj.points, cam)
        handle = np.asarray(parts.read_part_ground_truth(app.root, 0)[0])[s.obj.point_faces] == 1
        hx, hy = np.median(uv[handle], axis=0) * [cam.image_width, cam.image_height]
        near = np.linalg.norm(uv[handle] * [cam.image_width, cam.image_height] - [hx, hy], axis=1)
        hx, hy = (uv[handle][np.argmin(near)] * [cam.image_width, cam.image_height])  # a pixel on the handle
        gesture_until(lambda: page.mouse.click(hx, hy), lambda: s.selection.any(), "the segment click")
        np.testing.assert_array_equal(s.selection, handle)

        # a second tab on the same object is read-only while the first holds it
        other = page.context.browser.new_page()
        other.goto(f"http://127.0.0.1:{app.port}/")
        second = wait_for(lambda: next((x for x in app.states.values() if x is not state and x.session), None),
                          60, what="the second tab")
        assert second.session.read_only and not state.session.read_only
        app.enqueue(state, app.open_object, 1)  # the first tab moves on (as if picked in the dropdown)
        wait_for(lambda: state.session.obj.obj_id == 1 and not second.session.read_only, 30,
                 what="the second tab to get the released object")
        assert second.session.obj.obj_id == 0 and app.locks.holder(0) == second.client.client_id
        other.close()


def test_sigkill_server_after_browser_commit(tmp_path):
    """``rgtools annotate`` in its own process, a commit from the browser, then SIGKILL: nothing is lost."""
    import os
    import signal

    from rgtools.annotator.browser import annotate_server

    root = make_sample_root(tmp_path / "root", ball_size=500)
    ws = Workspace.for_root(root)
    with annotate_server(root, tmp_path / "server.log", "--num-points", "6000") as (server, port):
        with chromium_page(900, 650) as page:
            page.goto(f"http://127.0.0.1:{port}/")
            wait_for(lambda: any(e["op"] == "create" for e in parts.read_events(ws, 0)), 60, what="the object")
            page.wait_for_timeout(1500)  # let the camera framing arrive
            page.keyboard.down("Shift")
            page.mouse.move(250, 200)
            page.mouse.down()
            page.mouse.move(500, 450, steps=8)
            page.mouse.up()
            page.keyboard.up("Shift")
            page.wait_for_timeout(500)
            page.keyboard.press("Enter")
            commit = wait_for(lambda: next((e for e in parts.read_events(ws, 0) if e["op"] == "commit"), None), 30,
                              what="the commit")
            os.kill(server.pid, signal.SIGKILL)  # right after the commit's event line was written
            server.wait(timeout=10)
    stored = parts.load_object_parts(ws, 0)  # manifest and arrays intact, nothing committed lost
    assert commit["n_points"] > 0
    assert int((stored.point_labels == commit["part"]).sum()) == commit["n_points"]
    assert stored.status == "in_progress"
