"""The root ``rgtools`` command: the typer app, global options, the stage modules' commands, one-line user errors.

Each stage module in this package defines ``register(app)``, which adds that stage's commands; the
modules only parse options and call library functions that Python users can call too. User errors
(:class:`rgtools.errors.RgtoolsError`) print one line and exit 1; ``--debug`` shows the traceback.
"""

from __future__ import annotations

import logging
import os
import sys

import typer
from rich.console import Console

from rgtools import __version__, progress
from rgtools.cli import annotate, check, demo, export, instructions, model, parts, pipeline, synth
from rgtools.errors import RgtoolsError

app = typer.Typer(
    name="rgtools",
    help="Reasoning-grasping datasets in the GraspNet-1Billion layout: synthesise, annotate parts, "
    "assign, project, write instructions, export shards, train and evaluate.",
    no_args_is_help=True,
    context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 120},
    rich_markup_mode="markdown",
    pretty_exceptions_enable=False,
)
err_console = Console(stderr=True)
_state = {"debug": False}


def _version(value: bool) -> None:
    if value:
        typer.echo(f"rgtools {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    verbose: bool = typer.Option(False, "--verbose", "-v", help="Log debug messages."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Only warnings and errors; no progress bars."),
    debug: bool = typer.Option(False, "--debug", help="Show the full traceback of errors."),
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Print the version."),
) -> None:
    level = logging.DEBUG if verbose else logging.WARNING if quiet else logging.INFO
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s", force=True)
    if quiet:
        progress.set_enabled(False)
    _state["debug"] = debug or bool(os.environ.get("RGTOOLS_DEBUG"))


# Stage modules in pipeline order; each adds its commands to the app.
STAGES = (check, synth, annotate, parts, pipeline, instructions, export, model, demo)
for _stage in STAGES:
    _stage.register(app)


def main(argv: list[str] | None = None) -> None:
    """Console-script entry point: run the app, turn user errors into one line and exit code 1.

    Usage errors (unknown option, missing value) are reported by typer itself in standalone mode.
    """
    try:
        app(args=argv, standalone_mode=True)
    except SystemExit as exc:
        if exc.code not in (0, None):
            raise  # usage errors (2), commands that exit 1
    except RgtoolsError as exc:
        if _state["debug"]:
            raise
        err_console.print(f"[bold red]error:[/] {exc}", highlight=False, soft_wrap=True)
        sys.exit(1)
