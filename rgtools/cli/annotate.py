"""``rgtools annotate``: serve the browser part annotator (viser) for a dataset root."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from rgtools.cli.options import examples


def register(app: typer.Typer) -> None:
    app.command(
        "annotate",
        help="Serve the part annotator in the browser: pick an object, select points (Shift+drag rectangle, "
        "Alt+drag brush, Ctrl+Alt+drag lasso, click segments), commit them to named parts, submit for review. "
        "Labels autosave to `<workspace>/parts/%03d/`. Binds 127.0.0.1 unless --host says otherwise.",
        epilog=examples(
            "rgtools annotate --root data/synth",
            "rgtools annotate --root data/graspnet --objects 0-9 --user ana --port 8081",
            "rgtools annotate --root data/synth --review --user lead",
        ),
    )(annotate)


def annotate(
    root: Annotated[Path, typer.Option("--root", help="Dataset root (models/%03d/nontextured.ply, catalog).")],
    objects: Annotated[str | None, typer.Option("--objects", help="Object ids and ranges, e.g. 0,3,5-7.")] = None,
    host: Annotated[str, typer.Option("--host", help="Address to bind; viser has no authentication.")] = "127.0.0.1",
    port: Annotated[int, typer.Option("--port", help="Port (the next free one is used when busy).")] = 8080,
    user: Annotated[str | None, typer.Option("--user", help="Your name, written to manifests and event logs (default: your login name).")] = None,
    review: Annotated[bool, typer.Option("--review", help="Reviewer mode: read-only, approve or reject.")] = False,
    workspace: Annotated[Path | None, typer.Option(
        "--workspace", help="Workspace folder; default `<root parent>/<root name>.rgtools`.")] = None,
    num_points: Annotated[int, typer.Option(
        "--num-points", help="Points sampled from a mesh the first time it is opened.")] = 20_000,
) -> None:
    """Serve the annotator until Ctrl+C."""
    from rgtools.annotator.app import AnnotateConfig, serve
    from rgtools.parts import parse_obj_ids

    # a --host other than localhost logs a warning: viser has no authentication
    serve(AnnotateConfig(root=root, workspace=workspace, objects=parse_obj_ids(objects), host=host, port=port,
                         user=user, reviewer=review, num_points=num_points))
