"""Versioned prompt templates (``prompts/<task>/<id>.v<N>.yaml``) and their rendering.

A prompt file holds ``id``, ``version``, ``params`` (sampling parameters sent with the request), ``system`` and
``user`` Jinja2 templates and ``response_schema`` (a JSON Schema file beside it). Templates render with
:class:`jinja2.StrictUndefined`, so a missing variable is an error, not an empty string. The SHA-256 of the
prompt file and its schema is stored with every generated record: changing a template means a new version
file, never an edit in place.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import yaml

from rgtools.errors import DataError
from rgtools.resources import prompts_dir

#: The bundled ``prompts/`` folder; see :mod:`rgtools.resources`.
PROMPTS_DIR = prompts_dir()
DEFAULT_GENERATION_PROMPT = PROMPTS_DIR / "generation" / "instructions.v1.yaml"
DEFAULT_DESCRIPTION_PROMPT = PROMPTS_DIR / "description" / "description.v1.yaml"
DEFAULT_EXPLICIT_TEMPLATES = PROMPTS_DIR / "explicit" / "explicit.v1.yaml"


@lru_cache(maxsize=1)
def _env():
    import jinja2

    return jinja2.Environment(undefined=jinja2.StrictUndefined, autoescape=False, keep_trailing_newline=False)


def render_template(source: str, variables: dict, where: str = "template") -> str:
    """Render one Jinja2 template string strictly; an unknown variable raises :class:`DataError`."""
    import jinja2

    try:
        return _env().from_string(source).render(**variables).strip()
    except jinja2.TemplateError as exc:
        raise DataError(where, f"cannot render template ({' '.join(str(exc).split())})") from exc


def _read_yaml(path: Path) -> dict:
    if not path.is_file():
        raise DataError(path, "prompt file not found")
    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise DataError(path, f"not valid YAML ({' '.join(str(exc).split())})") from exc
    if not isinstance(doc, dict):
        raise DataError(path, "expected a mapping at the top level")
    return doc


@dataclass(frozen=True)
class PromptTemplate:
    """A chat prompt with its answer schema."""

    path: Path
    id: str
    version: int
    system: str
    user: str
    params: dict = field(default_factory=dict)
    response_schema: dict = field(default_factory=dict)
    sha256: str = ""

    @property
    def ref(self) -> str:
        """``"instructions@1"``: how records name the prompt."""
        return f"{self.id}@{self.version}"

    def messages(self, variables: dict) -> list[dict]:
        """The chat messages for one target: ``[{"role": "system", ...}, {"role": "user", ...}]``."""
        return [
            {"role": "system", "content": render_template(self.system, variables, f"{self.path} (system)")},
            {"role": "user", "content": render_template(self.user, variables, f"{self.path} (user)")},
        ]


def load_prompt(path: str | Path) -> PromptTemplate:
    """Read a prompt file and its response schema."""
    path = Path(path)
    doc = _read_yaml(path)
    try:
        schema_path = path.parent / str(doc["response_schema"])
        if not schema_path.is_file():
            raise DataError(schema_path, "response schema file not found")
        schema_bytes = schema_path.read_bytes()
        schema = json.loads(schema_bytes)
        digest = hashlib.sha256(path.read_bytes() + b"\0" + schema_bytes).hexdigest()
        return PromptTemplate(path, str(doc["id"]), int(doc["version"]), str(doc["system"]), str(doc["user"]),
                              dict(doc.get("params") or {}), schema, digest)
    except (KeyError, TypeError, ValueError) as exc:
        raise DataError(path, f"malformed prompt file ({exc})") from exc


@dataclass(frozen=True)
class ExplicitTemplate:
    kind: str
    template: str
    split: str = "train"


def load_explicit_templates(path: str | Path = DEFAULT_EXPLICIT_TEMPLATES) -> dict[str, list[ExplicitTemplate]]:
    """The explicit templates: ``{"object": [...], "part": [...]}``."""
    path = Path(path)
    doc = _read_yaml(path)
    out: dict[str, list[ExplicitTemplate]] = {}
    try:
        for level in ("object", "part"):
            out[level] = [ExplicitTemplate(str(t["kind"]), str(t["template"]), str(t.get("split", "train")))
                          for t in doc[level]]
            for t in out[level]:
                if t.kind not in ("question", "instruction") or t.split not in ("train", "test"):
                    raise ValueError(f"bad kind/split in {t}")
    except (KeyError, TypeError, ValueError) as exc:
        raise DataError(path, f"malformed explicit templates ({exc})") from exc
    return out
