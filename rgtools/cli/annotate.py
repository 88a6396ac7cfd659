"""``rgtools annotate``: serve the browser part annotator (viser) for a dataset root.

The options are the fields of :class:`rgtools.annotator.config.AnnotateConfig` (:mod:`rgtools.cli.options`).
"""

from __future__ import annotations

from rgtools.annotator.config import AnnotateConfig
from rgtools.cli.options import command, config_command


@command("annotate", examples=(
    "rgtools annotate --root data/synth",
    "rgtools annotate --root data/graspnet --objects 0-9 --user ana --port 8081",
    "rgtools annotate --root data/synth --review --user lead",
))
@config_command(AnnotateConfig, required=("root",), flags={"reviewer": "--review"})
def annotate(cfg: AnnotateConfig) -> None:
    """Serve the part annotator in the browser: pick an object, propose parts (P) and name them (Shift+1..9),
    select points (Shift+drag rectangle, Alt+drag brush, Ctrl+Alt+drag lasso, click segments), commit them to
    named parts, submit for review; N opens the next object needing work, ? lists every shortcut. Labels
    autosave to `<workspace>/parts/%03d/`. Binds 127.0.0.1 unless --host says otherwise."""
    from rgtools.annotator.app import serve

    # a --host other than localhost logs a warning: viser has no authentication
    serve(cfg)
