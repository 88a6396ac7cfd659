"""The root ``rgtools`` command: the typer app, global options, the stage modules' commands, one-line user errors.

Each stage module in this package declares its commands with :func:`rgtools.cli.options.command`; the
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
from rgtools.cli.options import add_commands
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


# Stage modules in pipeline order: their @command functions become commands; a module with a group of
# sub-commands (`rgtools parts ...`, `rgtools instructions ...`) adds that group itself in register(app).
STAGES = (check, synth, annotate, parts, pipeline, instructions, export, model, demo)
for _stage in STAGES:
    if hasattr(_stage, "register"):
        _stage.register(app)
    else:
        add_commands(app, _stage.__name__)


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
        _fail(str(exc))
    except KeyboardInterrupt:
        if _state["debug"]:
            raise
        err_console.print("[bold red]interrupted[/]", highlight=False)
        sys.exit(130)
    except Exception as exc:  # last resort: one line, never a traceback without --debug
        if _state["debug"]:
            raise
        _fail(describe_exception(exc))


def _fail(message: str) -> None:
    # one line: newlines inside a message (e.g. from a library) would read as several errors
    err_console.print(f"[bold red]error:[/] {' '.join(message.split())}", highlight=False, soft_wrap=True)
    sys.exit(1)


def describe_exception(exc: BaseException) -> str:
    """One line for an exception that is not an :class:`RgtoolsError` (the CLI's last resort)."""
    import errno

    if isinstance(exc, OSError):
        # permission denied, read-only file system, disk full, a symlink loop...: name the file and the cause
        where = exc.filename if exc.filename is not None else "(file system)"
        if exc.filename2 is not None:
            where = f"{where} -> {exc.filename2}"
        name = errno.errorcode.get(exc.errno or 0, "")
        cause = exc.strerror or str(exc)
        hint = {errno.ENOSPC: "; free some space and rerun (completed outputs are kept)",
                errno.EROFS: "; choose an output folder on a writable file system",
                errno.EACCES: "; check the permissions or choose another folder"}.get(exc.errno or 0, "")
        return f"{where}: {cause}{f' ({name})' if name else ''}{hint}"
    if isinstance(exc, UnicodeDecodeError):
        return f"a text input is not UTF-8 ({exc.reason} at byte {exc.start}); rerun with --debug to see which"
    return (f"unexpected {type(exc).__name__}: {exc} (a bug in rgtools or an unchecked input; "
            "rerun with --debug for the traceback)")

