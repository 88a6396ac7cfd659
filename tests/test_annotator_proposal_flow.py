"""The proposal flow driven through the page ([annotator-v2] #16): P, the pointer on each proposed region
+ Shift+k, k + F, a plane cut where a part has no crease, Ctrl+Enter; the labels on disk are checked
against the ground truth. Plus the script's pure helpers (naming plan, gizmo rotation)."""

import os
import shutil

import numpy as np
import pytest
from rgtools.annotator.browser import _z_to, naming_plan, plane_actions
from rgtools.annotator.selection import quat_to_matrix

from rgtools import parts


def test_naming_plan_leaves_the_largest_part_for_label_rest():
    # regions 0, 1 are mostly part 2 (the largest), region 2 is part 1, region 3 is part 3
    segments = np.array([0] * 50 + [1] * 30 + [2] * 15 + [3] * 5)
    truth = np.array([2] * 48 + [1] * 2 + [2] * 30 + [1] * 15 + [3] * 5)
    plan, last = naming_plan(segments, truth)
    assert last == 2
    assert sorted(plan) == [(2, 1), (3, 3)]  # one Shift+k per region of the other parts


@pytest.mark.parametrize("normal", [(0, 0, 1), (0, 0, -1), (1, 0, 0), (0.3, -0.5, 0.8), (-0.6, 0.0, -0.8)])
def test_gizmo_rotation_points_z_along_the_normal(normal):
    n = np.asarray(normal, dtype=float) / np.linalg.norm(normal)
    rotation = quat_to_matrix(np.asarray(_z_to(n)))
    np.testing.assert_allclose(rotation[:, 2], n, atol=1e-9)
    np.testing.assert_allclose(rotation.T @ rotation, np.eye(3), atol=1e-9)
    # Place, drag, Select side, Shift+k; + a rotation drag unless horizontal; + Flip if it points down
    assert plane_actions(n) == 4 + (abs(n[2]) < 1 - 1e-9) + (n[2] < 0)


def _need_browser():
    pytest.importorskip("viser")
    pytest.importorskip("playwright")
    if shutil.which("chromium") is None and not os.path.exists("/usr/bin/chromium"):
        pytest.skip("Debian chromium is not installed")


@pytest.mark.browser
def test_hover_reports_where_the_pointer_came_to_rest(tmp_path):
    """The page helper throttles pointer positions; its trailing send must carry the latest one (it used to
    send the first position of a burst, so the highlight was a few pixels behind a pointer at rest). Pixel
    sizes are CSS pixels whatever the device pixel ratio."""
    _need_browser()
    from rgtools.annotator.app import AnnotateConfig, AnnotatorApp
    from rgtools.annotator.browser import chromium_page, open_app, settled_camera, wait_for
    from rgtools.annotator.sample_data import make_sample_root

    app = AnnotatorApp(AnnotateConfig(root=make_sample_root(tmp_path / "root", ball_size=500), port=0,
                                      user="hover", num_points=6000))
    app.start()
    try:
        with chromium_page(1100, 750) as first:
            # a HiDPI page: viser's camera reports the drawing buffer (CSS pixels × 2, or less while viser
            # lowers the resolution), the handlers must use the CSS pixels the brush circle is drawn in
            page = first.context.browser.new_page(viewport={"width": 1100, "height": 750}, device_scale_factor=2)
            state = open_app(page, app)
            wait_for(lambda: state.css_size is not None, 20, what="the canvas size from the page helper")
            cam = settled_camera(state)
            assert (cam.image_width, cam.image_height) == (1100, 750)
            assert state.client.camera.image_width != 1100  # what viser reports: device pixels
            for x, y in [(420, 300), (560, 430), (480, 360)]:  # left of the panel, over the 3D canvas
                page.mouse.move(x - 40, y - 30)
                page.mouse.move(x, y, steps=3)  # a burst of moves well inside the 90 ms throttle
                want = f"{(x + 0.5) / 1100:.5f},{(y + 0.5) / 750:.5f}"
                wait_for(lambda want=want: ",".join((state.hover_last or "").split(",")[:2]) == want, 10,
                         what=f"the hover position {want} (last sent: {state.hover_last})")
    finally:
        app.stop()


@pytest.mark.browser
def test_proposal_flow_in_the_browser_submits_accurate_labels(tmp_path):
    _need_browser()
    from rgtools.annotator.app import AnnotateConfig, AnnotatorApp
    from rgtools.annotator.browser import chromium_page, proposal_flow
    from rgtools.annotator.sample_data import make_sample_root

    root = make_sample_root(tmp_path / "root", ball_size=500)  # object 0: the mug (handle, rim, body)
    app = AnnotatorApp(AnnotateConfig(root=root, port=0, user="flow", num_points=12_000))
    app.start()
    try:
        with chromium_page(1100, 750) as page:
            truth = parts.read_part_ground_truth(root, 0)[0]
            result = proposal_flow(page, app, 0, truth)
    finally:
        app.stop()
    assert result.accuracy >= 0.95 and not result.missed
    # the rim meets the body without a crease, so the proposals keep them together: one plane cut (the
    # documented limit of the proposals), driven through the Plane cut buttons
    assert result.plane_cuts == 1 and result.regions >= 2
    # the actions --proposals counts, one by one: P, Shift+k per named region, k + F, then the cut: C with the
    # pointer on the region (no click to select it first), the gizmo drags, Flip if below, Select side, Shift+k
    counted = [what for what, c in result.log if c]
    assert len(counted) == result.actions and result.extras == len(result.log) - result.actions
    assert counted[0] == "p" and counted.count("c") == 1 and counted[-1].startswith("Shift+")
    cut = counted[counted.index("c"):]
    assert cut[1:-2] in (["gizmo move drag"], ["gizmo move drag", "gizmo rotate drag"],
                         ["gizmo move drag", "Flip"], ["gizmo move drag", "gizmo rotate drag", "Flip"])
    assert cut[-2] == "Select side"
    named = counted[1:counted.index("c") - 2]
    assert all(k.startswith("Shift+") for k in named) and counted[len(named) + 2] == "f"
    assert ("Control+Enter", False) in result.log  # the submit: not counted
    stored = parts.load_object_parts(app.ws, 0)
    assert stored.status == "submitted" and not (stored.point_labels == 0).any()
    assert result.accuracy == pytest.approx(float((stored.point_labels == truth[stored.point_faces]).mean()))
    events = parts.read_events(app.ws, 0)
    ops = [e["op"] for e in events]
    # every label came from the page's actions: Shift+k on regions, F, the plane cut's Shift+k, the submit
    assert ops[0] == "create" and ops[-1] == "submit" and "fill_rest" in ops
    assert ops[ops.index("fill_rest") + 1:-1] == ["commit"] and {e["user"] for e in events} == {"flow"}


@pytest.mark.browser
def test_place_with_the_pointer_on_a_region_scopes_the_cut_to_it(tmp_path):
    """C (Place) with nothing selected limits the plane cut to the region the pointer highlights, so
    "pointer on the region + C" is one action; with a selection the selection is the scope (as before);
    the Place button (pointer on the panel, nothing lit) cuts the whole object."""
    _need_browser()
    from rgtools.annotator import handlers
    from rgtools.annotator.app import AnnotateConfig, AnnotatorApp
    from rgtools.annotator.browser import (
        PLANE_FOLDER,
        _Driver,
        chromium_page,
        drain,
        gesture_until,
        open_app,
        wait_for,
    )
    from rgtools.annotator.sample_data import make_sample_root

    app = AnnotatorApp(AnnotateConfig(root=make_sample_root(tmp_path / "root", ball_size=500), port=0,
                                      user="cut", num_points=6000))
    app.start()
    try:
        with chromium_page(1100, 750) as page:
            state = open_app(page, app)
            page.get_by_text("000 mug", exact=True).first.wait_for(timeout=60_000)  # hotkeys are bound
            s = state.session
            d = _Driver(page, app, state, 0.0)
            d.camera()
            gesture_until(lambda: page.keyboard.press("p"), lambda: s.segments_method == "proposals", "the proposals",
                          timeout_s=60)
            drain(app, state)
            sizes = np.bincount(s.segments)
            assert len(sizes) >= 2
            big, other = (int(r) for r in np.argsort(sizes)[::-1][:2])
            region = s.segments == big
            here = d.point_at(region, "the largest region")
            assert here is not None and not s.selection.any()
            d.key("c")
            wait_for(lambda: state.gizmo is not None, 30, what="C to place the plane")
            drain(app, state)
            np.testing.assert_array_equal(state.plane_scope, region)
            side = handlers.plane_side_mask(state)
            assert side.any() and not (side & ~region).any()  # the preview (and Select side) stay in the region
            # the pointer moving over the object does not replace the preview, whose scope outline is drawn
            sent = state.hover_last
            page.mouse.move(here[0] + 3, here[1] + 2)
            wait_for(lambda: state.hover_last != sent, 15, what="the pointer move to reach the server")
            drain(app, state)
            assert any(h.name.startswith("/hover/scope") for h in state.hover_handles)
            d.button("Select side", folder=PLANE_FOLDER)
            wait_for(lambda: s.selection.any(), 30, what="Select side")
            np.testing.assert_array_equal(s.selection, side)

            # a selection wins over the region under the pointer
            d.button("Done", folder=PLANE_FOLDER)
            wait_for(lambda: state.gizmo is None, 30, what="Done")
            page.keyboard.press("Escape")
            wait_for(lambda: not s.selection.any(), 30, what="Esc (clear the selection)")
            chosen = s.segments == other
            here = d.point_at(chosen, "the second region")
            assert here is not None
            gesture_until(lambda: page.mouse.click(*here), lambda: np.array_equal(s.selection, chosen),
                          "the click selecting the second region")
            assert d.point_at(region, "the largest region") is not None
            d.key("c")
            wait_for(lambda: state.gizmo is not None, 30, what="C with a selection")
            drain(app, state)
            np.testing.assert_array_equal(state.plane_scope, chosen)

            # the Place button, nothing selected: the pointer is on the panel, so the whole object
            d.button("Done", folder=PLANE_FOLDER)
            page.keyboard.press("Escape")
            wait_for(lambda: state.gizmo is None and not s.selection.any(), 30, what="Done and Esc")
            page.get_by_role("button", name="Place", exact=True).first.hover()
            wait_for(lambda: (state.hover_last or "").startswith("out") and state.last_hover is None, 30,
                     what="the pointer on the panel")
            drain(app, state)
            d.button("Place", folder=PLANE_FOLDER)
            wait_for(lambda: state.gizmo is not None, 30, what="the Place button")
            drain(app, state)
            assert state.plane_scope is None
    finally:
        app.stop()
