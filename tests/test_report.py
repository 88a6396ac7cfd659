"""The HTML report builder and its headless-Chromium screenshot."""

import shutil

import numpy as np
import pytest

from rgtools.report import Figure, Section, table_html, write_report


def _png(path):
    import cv2

    cv2.imwrite(str(path), np.full((20, 30, 3), 128, np.uint8))
    return path


def test_report_tables_figures_and_escaping(tmp_path):
    fig = _png(tmp_path / "plot.png")
    out = write_report(tmp_path / "r" / "index.html", "title <x>", [
        Section("Numbers", text="some text", tables=[("caption", [{"a": 1, "b": 0.123456}, {"a": 2, "b": "<b>"}])],
                figures=[Figure(fig, "a plot"), Figure(tmp_path / "missing.png", "skipped")]),
    ])
    html = out.read_text()
    assert "title &lt;x&gt;" in html and "&lt;b&gt;" in html
    assert "<td>0.1235</td>" in html
    copied = list((out.parent / "index_files").iterdir())
    assert [p.name for p in copied] == ["00_00_plot.png"]
    assert html.count("<img") == 1


def test_table_html_empty():
    assert "no rows" in table_html([])


@pytest.mark.browser
@pytest.mark.skipif(shutil.which("chromium") is None, reason="Debian chromium is not installed")
def test_screenshot_of_a_report(tmp_path):
    import cv2

    from rgtools.browser import screenshot_html

    page = write_report(tmp_path / "index.html", "report", [Section("S", tables=[("", [{"k": "v"}])])])
    png = screenshot_html(page, tmp_path / "shot.png", width=400, height=300)
    image = cv2.imread(str(png))
    assert image.shape == (300, 400, 3)
    assert image.std() > 1  # something was drawn, not a blank page
