"""Browser-side helpers that viser has no API for, injected once per tab through ``gui.add_html``.

viser renders ``add_html`` content as HTML, and an ``<img onerror>`` handler runs in the page, which
installs (once per page) these listeners:

- **Keyboard focus.** viser's hotkeys (Mantine ``useHotkeys``) ignore keys typed while an INPUT has focus, so
  after using a dropdown, checkbox or slider the next "4" went into the dropdown. A capture-phase listener
  moves focus off any non-text control and re-sends the key to the page, so hotkeys work whatever widget was
  used last; text boxes keep their keys, and Escape leaves them.
- **Hover.** viser has no hover events. The pointer position over the canvas (throttled to
  :data:`HOVER_MS`; the trailing send carries the latest position, so the server always gets where the
  pointer came to rest) is written into a hidden GUI text field (``HOVER_LABEL``), which viser sends to the
  server like any edit; the server highlights what a click would take there. Every message ends with the
  canvas's CSS size (also sent once at start and on resize): viser's camera reports the drawing-buffer size,
  CSS pixels × a device pixel ratio that viser changes, and the brush radius and pick radius are CSS pixels.
  Format: ``"u,v,seq,width,height"`` or ``"out,seq,width,height"``.
- **Brush cursor.** A circle of the brush radius follows the pointer while Alt is held or the click tool is
  the point brush; red in subtract mode.
- **Help overlay.** ``?`` toggles a panel listing every shortcut (:func:`help_html` builds it).

The server changes the cursor's radius, mode and tool through a ``<div id="rg-config">`` in another
``add_html`` (:func:`config_html`).
"""

from __future__ import annotations

import html

HOVER_LABEL = "rg-hover"
HOVER_MS = 90

_SCRIPT = r"""
(function () {
  if (window.__rgtools) return; window.__rgtools = true;
  const HOVER_LABEL = "__LABEL__", HOVER_MS = __HOVER_MS__;
  const textLike = (el) => el && (el.tagName === "TEXTAREA" || el.isContentEditable ||
      (el.tagName === "INPUT" && ["text", "search", "number", "password", "email", ""].includes(el.type) &&
       el.getAttribute("role") !== "combobox" && !el.readOnly));
  const control = (el) => el && el !== document.body && (["INPUT", "SELECT", "TEXTAREA"].includes(el.tagName) ||
      ["combobox", "slider", "switch", "checkbox", "radio"].includes(el.getAttribute("role") || ""));
  // 1. hotkeys work whatever widget was used last
  document.addEventListener("keydown", (ev) => {
    const t = ev.target;
    if (ev.__rgtools) return;
    if (ev.key === "?" && !textLike(t)) { ev.preventDefault(); toggleHelp(); return; }
    if (!control(t)) return;
    if (textLike(t)) { if (ev.key === "Escape") t.blur(); return; }
    if (t.getAttribute("aria-expanded") === "true") return;  // choosing in an open list
    if (["Tab", "Shift", "Control", "Alt", "Meta"].includes(ev.key)) return;
    ev.preventDefault(); ev.stopImmediatePropagation();
    t.blur();
    const copy = new KeyboardEvent("keydown", {key: ev.key, code: ev.code, keyCode: ev.keyCode, ctrlKey: ev.ctrlKey,
        shiftKey: ev.shiftKey, altKey: ev.altKey, metaKey: ev.metaKey, bubbles: true, cancelable: true});
    copy.__rgtools = true;
    document.body.dispatchEvent(copy);
  }, true);
  // 2. help overlay
  function toggleHelp(force) {
    const el = document.getElementById("rg-help");
    if (!el) return;
    const show = force === undefined ? el.style.display === "none" : force;
    el.style.display = show ? "block" : "none";
  }
  window.rgToggleHelp = toggleHelp;
  document.addEventListener("keydown", (ev) => { if (ev.key === "Escape") toggleHelp(false); });
  // 3. hover position -> hidden text field; 4. brush cursor
  let hoverInput = null, last = 0, pending = null, latest = "out", altDown = false, seq = 0;
  const setter = Object.getOwnPropertyDescriptor(HTMLInputElement.prototype, "value").set;
  function findHover() {
    if (hoverInput && document.body.contains(hoverInput)) return hoverInput;
    const label = [...document.querySelectorAll("label")].find((l) => l.textContent.trim() === HOVER_LABEL);
    let el = label, input = null;
    for (let i = 0; i < 6 && el && !input; i++) { el = el.parentElement; input = el && el.querySelector("input"); }
    if (input) { el.style.display = "none"; hoverInput = input; }
    return input;
  }
  function send(text) {
    const input = findHover();
    if (!input) return false;
    setter.call(input, text + "," + canvasSize()); input.dispatchEvent(new Event("input", {bubbles: true}));
    return true;
  }
  // the canvas's CSS size: viser reports its drawing-buffer size, which is CSS pixels × the device pixel
  // ratio, and that ratio changes (2 on a HiDPI screen, lowered by viser while frames are slow)
  function canvasSize() {
    const boxes = [...document.querySelectorAll("canvas")].map((c) => c.getBoundingClientRect());
    const b = boxes.sort((p, q) => q.width * q.height - p.width * p.height)[0];
    return b ? b.width.toFixed(1) + "," + b.height.toFixed(1) : "0,0";
  }
  let tries = 0;
  const hello = setInterval(() => { if (send("out," + (++seq)) || ++tries > 60) clearInterval(hello); }, 250);
  window.addEventListener("resize", () => send("out," + (++seq)));
  const ring = document.createElement("div");
  ring.id = "rg-brush";
  ring.style.cssText = "position:fixed;pointer-events:none;border:2px solid #fff;border-radius:50%;" +
      "box-shadow:0 0 0 1px #000;display:none;z-index:1000";
  document.body.appendChild(ring);
  function config() { const c = document.getElementById("rg-config"); return c ? c.dataset : {}; }
  function drawRing(ev, over) {
    const cfg = config();
    const r = parseFloat(cfg.brush || "20");
    const show = over && (altDown || ev.altKey || cfg.tool === "point") && cfg.editable !== "0";
    ring.style.display = show ? "block" : "none";
    if (!show) return;
    ring.style.width = ring.style.height = (2 * r) + "px";
    ring.style.left = (ev.clientX - r) + "px"; ring.style.top = (ev.clientY - r) + "px";
    ring.style.borderColor = cfg.mode === "subtract" ? "#ff4040" : "#ffffff";
  }
  document.addEventListener("keydown", (ev) => { if (ev.key === "Alt") altDown = true; });
  document.addEventListener("keyup", (ev) => { if (ev.key === "Alt") altDown = false; });
  window.addEventListener("blur", () => { altDown = false; });
  document.addEventListener("pointermove", (ev) => {
    const canvas = document.elementFromPoint(ev.clientX, ev.clientY);
    const over = !!canvas && canvas.tagName === "CANVAS";  // the 3D view (the panel and dialogs are not)
    const r = over ? canvas.getBoundingClientRect() : null;
    const x = over ? ev.clientX - r.left : 0, y = over ? ev.clientY - r.top : 0;
    drawRing(ev, over);
    if (ev.buttons) return;  // dragging: orbit or a gesture, no hover
    latest = over ? ((x + 0.5) / r.width).toFixed(5) + "," + ((y + 0.5) / r.height).toFixed(5) : "out";
    const now = performance.now();
    // throttled, and the trailing send carries the *latest* position: where the pointer came to rest
    if (now - last >= HOVER_MS && !pending) { last = now; send(latest + "," + (++seq)); }
    else if (!pending) {
      pending = setTimeout(() => { last = performance.now(); pending = null; send(latest + "," + (++seq)); },
                           Math.max(0, HOVER_MS - (now - last)));
    }
  }, {passive: true});
})();
"""


def script_html() -> str:
    """The ``add_html`` content that installs the page helpers (idempotent per page)."""
    code = _SCRIPT.replace("__LABEL__", HOVER_LABEL).replace("__HOVER_MS__", str(int(HOVER_MS)))
    return f'<img src="data:," alt="" style="display:none" onerror="{html.escape(code, quote=True)}">'


def config_html(brush_px: float, mode: str, tool: str, editable: bool) -> str:
    """The cursor settings read by the page helpers."""
    return (f'<div id="rg-config" data-brush="{float(brush_px):.1f}" data-mode="{html.escape(mode)}" '
            f'data-tool="{html.escape(tool)}" data-editable="{int(editable)}"></div>')


def help_html(rows: list[tuple[str, str]]) -> str:
    """A hidden overlay (shown with ``?``) listing ``(keys, action)`` rows."""
    body = "".join(f"<tr><td style='padding:1px 10px 1px 0;white-space:nowrap'><b>{html.escape(k)}</b></td>"
                   f"<td>{html.escape(a)}</td></tr>" for k, a in rows)
    return ('<div id="rg-help" style="display:none;position:fixed;left:16px;top:60px;z-index:100000;'
            'background:rgba(255,255,255,0.96);color:#111;border:1px solid #888;border-radius:6px;'
            'padding:10px 14px;font-size:13px;max-height:90vh;overflow:auto;box-shadow:0 4px 18px rgba(0,0,0,.3)">'
            '<div style="font-weight:600;margin-bottom:4px">Shortcuts (? or Esc closes)</div>'
            f'<table>{body}</table></div>')
