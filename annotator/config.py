"""Options of ``rgtools annotate`` (light: the CLI builds its options from this dataclass without importing
the app or viser)."""

from __future__ import annotations

import getpass
from dataclasses import dataclass
from pathlib import Path

from rgtools import parts as P
from rgtools.errors import ConfigError


def default_user() -> str:
    """The login name (recorded as annotator / reviewer when ``--user`` is not given)."""
    try:
        return getpass.getuser() or "unknown"
    except (KeyError, OSError):  # no passwd entry (containers)
        return "unknown"


@dataclass
class AnnotateConfig:
    """Options of ``rgtools annotate``."""

    root: Path
    """Dataset root (GraspNet-1Billion layout, or a root written by ``rgtools synth``)."""
    workspace: Path | None = None
    """Workspace folder (default ``<root parent>/<root name>.rgtools``); labels go to ``parts/%03d/``."""
    objects: list[int] | None = None
    """Object ids to offer (default: every model under the root)."""
    host: str = "127.0.0.1"
    """Address to bind. viser has no authentication: anything but localhost exposes the labels."""
    port: int = 8080
    """Port (the next free one is used when busy; 0 picks any free port)."""
    user: str | None = None
    """Annotator name written to manifests and event logs (default: the login name)."""
    reviewer: bool = False
    """Reviewer mode: objects open read-only; approve / reject with a comment."""
    num_points: int = P.DEFAULT_NUM_POINTS
    """Annotation points sampled from a mesh the first time it is opened."""

    def validate(self) -> None:
        if not Path(self.root).is_dir():
            raise ConfigError(f"--root: expected a dataset folder, found no folder at {self.root}")
        if not 0 <= int(self.port) <= 65535:
            raise ConfigError(f"--port: expected 0..65535, found {self.port}")
        if not 100 <= int(self.num_points) <= 5_000_000:
            raise ConfigError(f"--num-points: expected 100..5000000, found {self.num_points}")
        if self.objects is not None:
            self.objects = [P.check_obj_id(i) for i in self.objects]
        if self.user is None:
            self.user = default_user()
        if not self.user.strip() or len(self.user) > 64 or not self.user.isprintable():
            raise ConfigError(f"--user: expected 1-64 printable characters, found {self.user!r}")
