"""Where rgtools finds the data it ships: the ``manifests/`` and ``prompts/`` folders.

In the repository they sit at the top level (the layout the project was asked for); the wheel installs them
as the packages ``rgtools.manifests`` and ``rgtools.prompts`` (``package-dir`` in ``pyproject.toml``), and an
editable install maps the same names onto the repository's folders. Both cases resolve through
:mod:`importlib.resources`, so commands work from any working directory.
"""

from __future__ import annotations

from functools import cache
from importlib.resources import files
from pathlib import Path


@cache
def _package_dir(package: str) -> Path:
    # wheels are installed unzipped, so the package's Traversable is a real folder on disk
    return Path(str(files(package)))


def manifests_dir() -> Path:
    """The bundled ``manifests/`` folder (catalogs, lexicons, instruction files per dataset)."""
    return _package_dir("rgtools.manifests")


def prompts_dir() -> Path:
    """The bundled ``prompts/`` folder (versioned prompt templates and their schemas)."""
    return _package_dir("rgtools.prompts")
