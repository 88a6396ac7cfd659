"""Headless Debian Chromium through Playwright: for screenshots and browser tests.

Uses ``/usr/bin/chromium`` (Debian's package; never ``playwright install``) with flags that work in
containers and on a machine without network.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from pathlib import Path

from rgtools import fileio
from rgtools._optional import require

CHROMIUM = "/usr/bin/chromium"
#: Headless flags: no sandbox (containers), software WebGL through SwiftShader, no background traffic.
#: (``--disable-gpu --disable-software-rasterizer`` together would disable WebGL.)
CHROMIUM_ARGS = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                 "--disable-background-networking", "--disable-dev-shm-usage", "--no-first-run",
                 "--disable-extensions", "--disable-component-update"]


@contextlib.contextmanager
def chromium_page(width: int = 1280, height: int = 800) -> Iterator:
    """A Playwright ``Page`` in headless Debian Chromium (closed on exit)."""
    sync_api = require("playwright.sync_api")
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        try:
            page = browser.new_page(viewport={"width": width, "height": height})
            yield page
        finally:
            browser.close()


def screenshot_html(html: str | Path, png: str | Path, width: int = 1280, height: int = 900) -> Path:
    """A PNG of the top ``width`` × ``height`` pixels of a local HTML file, written atomically."""
    png = Path(png)
    with chromium_page(width, height) as page:
        page.goto(Path(html).resolve().as_uri())
        page.wait_for_load_state("load")
        data = page.screenshot(type="png")
    fileio.write_bytes(png, data)
    return png
