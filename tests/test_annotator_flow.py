"""The annotator's keyboard and review flow in headless Debian Chromium ([annotator-v2]).

Keyboard focus after dropdowns and checkboxes, the hover preview, the ``?`` overlay, N / reload
navigation, reviewer mode (read-only controls, A / R hotkeys, per-object comment, the status after a
resubmit) and the edit lock across two real server processes. Every wait is on a condition; gestures that
a loaded software-GL client can drop are repeated with ``gesture_until``.
"""

import os
import shutil
import signal

import numpy as np
import pytest
from rgtools.annotator.sample_data import make_sample_root

from rgtools import parts
from rgtools.workspace import Workspace

pytestmark = pytest.mark.browser

pytest.importorskip("viser")
pytest.importorskip("playwright")
if shutil.which("chromium") is None and not os.path.exists("/usr/bin/chromium"):
    pytest.skip("Debian chromium is not installed", allow_module_level=True)

from rgtools.annotator.app import AnnotateConfig, AnnotatorApp  # noqa: E402
from rgtools.annotator.browser import chromium_page, gesture_until, open_app, settled_camera, wait_for  # noqa: E402
from rgtools.annotator.selection import project  # noqa: E402
from rgtools.annotator.session import AnnotationSession  # noqa: E402


def _pick_option(page, label: str, option: str) -> None:
    """Choose ``option`` in the viser dropdown labelled ``label`` with the mouse (as a user would)."""
    box = page.locator(f"xpath=//label[normalize-space()='{label}']/ancestor::div[.//input][1]//input[not(@type='hidden')]")
    box.first.click()
    page.get_by_role("option", name=option, exact=True).click()


def _help_display(page) -> str:
    return page.evaluate("(document.getElementById('rg-help') || {style: {}}).style.display")


def test_keyboard_focus_hover_help_and_navigation(tmp_path):
    root = make_sample_root(tmp_path / "root", ball_size=2000)
    app = AnnotatorApp(AnnotateConfig(root=root, port=0, user="kim", num_points=12_000))
    app.start()
    try:
        with chromium_page(1100, 750) as page:
            state = open_app(page, app)
            s = state.session
            assert s.obj.obj_id == 0 and app.cfg.user == "kim"
            # 1. a hotkey right after using a dropdown and a checkbox goes to the app, not the widget
            _pick_option(page, "Show", "needs work")
            wait_for(lambda: state.filter == "needs work", 15, what="the filter dropdown")
            page.keyboard.press("2")
            wait_for(lambda: s.active_part == 2, 15, what="hotkey 2 after the dropdown")
            page.get_by_text("Visible only (V)").click()
            wait_for(lambda: not s.visible_only, 15, what="the checkbox")
            page.keyboard.press("3")
            wait_for(lambda: s.active_part == 3, 15, what="hotkey 3 after the checkbox")
            assert state.ui.filter.value == "needs work"  # the key did not go into the dropdown

            # 2. hovering the handle highlights exactly what a click takes (its mesh component)
            camera = settled_camera(state)
            uv, _ = project(s.obj.points, camera)
            px = uv * [camera.image_width, camera.image_height]
            handle = parts.read_part_ground_truth(root, 0)[0][s.obj.point_faces] == 1
            centre = np.median(px[handle], axis=0)
            hx, hy = px[handle][np.argmin(np.linalg.norm(px[handle] - centre, axis=1))]

            def hover():
                page.mouse.move(hx + 25, hy + 25)
                page.mouse.move(hx, hy, steps=4)

            gesture_until(hover, lambda: state.last_hover is not None and state.last_hover[1][handle].all(),
                          "the hover preview of the handle")
            np.testing.assert_array_equal(state.last_hover[1], s.segment_mask(state.last_hover[0]))
            assert state.hover_handles  # drawn
            assert s.segments_method == "components"
            # Shift+1 with nothing selected names the highlighted region part 1
            page.keyboard.press("Shift+1")
            wait_for(lambda: (s.labels[handle] == 1).all(), 15, what="Shift+1 to name the hovered handle")
            assert (s.labels == 1).sum() == handle.sum() and s.active_part == 1

            # 3. "?" shows every shortcut, Escape hides it
            page.mouse.move(20, 700)
            page.keyboard.press("?")
            wait_for(lambda: _help_display(page) == "block", 10, what="the help overlay")
            text = page.locator("#rg-help").inner_text()
            for needle in ("Shift+1–3", "Next object needing work", "Propose parts", "Submit for review", "Ctrl+Z"):
                assert needle in text
            page.keyboard.press("Escape")
            wait_for(lambda: _help_display(page) == "none", 10, what="the overlay to close")
            # the brush circle follows the pointer while Alt is held, sized by the brush radius
            page.mouse.move(hx, hy)
            page.keyboard.down("Alt")
            page.mouse.move(hx + 3, hy + 3)
            ring = "(() => { const r = document.getElementById('rg-brush'); return [r.style.display, r.style.width]; })()"
            wait_for(lambda: page.evaluate(ring) == ["block", f"{2 * state.brush_radius_px:g}px"], 10, what="the ring")
            page.keyboard.up("Alt")

            # 4. N opens the next object needing work; a reload reopens it
            page.keyboard.press("n")
            wait_for(lambda: state.session is not None and state.session.obj.obj_id == 1, 30, what="N → object 1")
            assert "0 of 2 approved" in state.ui.overview.content
            known = set(app.states)
            page.reload()
            again = wait_for(lambda: next((x for c, x in app.states.items() if c not in known and x.session), None),
                             60, what="the reloaded tab")
            assert again.session.obj.obj_id == 1
            # a manifest with an unknown status: a clear message in the browser, nothing overwritten
            manifest = app.ws.parts(0) / "manifest.json"
            doc = __import__("json").loads(manifest.read_text())
            doc["status"] = "finished?"
            manifest.write_text(__import__("json").dumps(doc))
            before = manifest.read_bytes()
            app.enqueue(again, app.open_object, 0)
            page.get_by_text("manifest does not match schema").first.wait_for(timeout=20_000)
            assert again.session.obj.obj_id == 1 and manifest.read_bytes() == before
    finally:
        app.stop()


def _submitted_root(tmp_path):
    root = make_sample_root(tmp_path / "root", ball_size=2000)
    ws = Workspace.for_root(root)
    s = AnnotationSession.open(root, ws, 0, user="ana", num_points=8000)
    s.import_ground_truth()
    assert s.submit() == 0
    return root, ws


def test_reviewer_mode_is_read_only_with_hotkeys(tmp_path):
    root, ws = _submitted_root(tmp_path)
    app = AnnotatorApp(AnnotateConfig(root=root, port=0, user="lead", reviewer=True))
    app.start()
    try:
        with chromium_page(1100, 750) as page:
            state = open_app(page, app)
            assert state.session.obj.obj_id == 0 and state.session.read_only  # the submitted one first
            wait_for(lambda: state.ui.edit_folders and all(not f.visible for f in state.ui.edit_folders)
                     and state.ui.status.content, 15, what="the editing controls to hide")
            # the server hid the folders; the page applies that a moment later under load
            wait_for(lambda: page.get_by_role("button", name="Commit to part (Enter)").count() == 0, 15,
                     what="the page to hide the editing buttons")
            assert "annotator **ana**" in state.ui.status.content
            page.locator("textarea").first.fill("rim too short")
            wait_for(lambda: state.ui.comment.value == "rim too short", 15, what="the comment to reach the server")
            page.keyboard.press("Escape")  # leave the text box
            page.keyboard.press("r")
            wait_for(lambda: state.session.obj.status == "rejected", 15, what="R rejects")
            assert parts.load_object_parts(ws, 0).manifest["review"]["comment"] == "rim too short"
            page.keyboard.press("n")  # no other submitted object: a notice, nothing opens
            # the annotator fixes and resubmits
            fix = AnnotationSession.open(root, ws, 0, user="ana")
            fix.set_selection(np.arange(fix.num_points) < 10, "replace")
            fix.commit(2)
            assert fix.obj.status == "in_progress" and fix.submit() == 0
            app.enqueue(state, app.open_object, 0, True)
            wait_for(lambda: state.session.obj.status == "submitted", 30, what="the reopened object")
            wait_for(lambda: "previous review: rejected" in state.ui.status.content, 10, what="the status line")
            assert "\nreview:" not in state.ui.status.content.replace("  \n", "\n")
            page.keyboard.press("a")
            wait_for(lambda: state.session.obj.status == "approved", 15, what="A approves")
            stored = parts.load_object_parts(ws, 0)
            assert stored.status == "approved" and stored.manifest["review"]["reviewer"] == "lead"
            np.testing.assert_array_equal(stored.point_labels, fix.labels)  # the labels the reviewer saw
            # the comment box shows each object's own comment
            app.enqueue(state, app.open_object, 1)
            wait_for(lambda: state.session.obj.obj_id == 1 and "001" in state.ui.status.content, 30, what="object 1")
            assert state.ui.comment.value == ""
    finally:
        app.stop()


def test_edit_lock_across_two_server_processes(tmp_path):
    from rgtools.annotator.browser import annotate_server

    root = make_sample_root(tmp_path / "root", ball_size=500)
    ws = Workspace.for_root(root)
    app = None
    try:
        with (annotate_server(root, tmp_path / "bob.log", "--num-points", "6000", "--user", "bob",
                              what="bob's server") as (bob, port),
              chromium_page(900, 650) as page):
            page.goto(f"http://127.0.0.1:{port}/")
            lock_file = ws.parts(0) / "edit.lock"
            wait_for(lambda: lock_file.is_file() and '"bob"' in lock_file.read_text(), 60, what="bob's lock file")
            app = AnnotatorApp(AnnotateConfig(root=root, port=0, user="ana", num_points=6000))
            app.start()
            other = page.context.browser.new_page()
            state = open_app(other, app)
            assert state.session.obj.obj_id == 0 and state.session.read_only
            assert "bob" in state.read_only_reason and str(bob.pid) in state.read_only_reason
            wait_for(lambda: all(not f.visible for f in state.ui.edit_folders), 15, what="read-only controls")
            os.kill(bob.pid, signal.SIGKILL)  # bob's server dies holding the lock
            bob.wait(timeout=10)
            app.enqueue(state, app.open_object, 0, True)
            wait_for(lambda: not state.session.read_only, 30, what="the stale lock to be taken over")
            assert '"ana"' in lock_file.read_text()
            state.session.set_selection(np.arange(state.session.num_points) < 100, "replace")
            state.session.commit(1)
            assert (parts.load_object_parts(ws, 0).point_labels == 1).sum() == 100
    finally:
        if app is not None:
            app.stop()
