"""The ``rgtools`` command: one typer app (:mod:`rgtools.cli.root`), one module per pipeline stage.

Each stage module in this package declares its commands with :func:`rgtools.cli.options.command`; the
modules only parse options and call library functions that Python users can call too. Options are
generated from the stages' config dataclasses (:mod:`rgtools.cli.options`). User errors
(:class:`rgtools.errors.RgtoolsError`) print one line and exit 1; ``--debug`` shows the traceback.

This file stays light (the stage modules import :mod:`rgtools.cli.options` through it), so the app is
built on first use of :func:`main` or ``rgtools.cli.root``.
"""

from __future__ import annotations

from typing import Any


def main(argv: list[str] | None = None) -> None:
    """Console-script entry point (see :func:`rgtools.cli.root.main`)."""
    from rgtools.cli.root import main as run

    run(argv)


def __getattr__(name: str) -> Any:
    if name == "app":
        from rgtools.cli.root import app

        return app
    raise AttributeError(name)
