"""Object catalogs: for each object id its name, category and named parts.

A dataset root may carry its own ``catalog.json`` (``rgtools synth`` writes one); otherwise the catalog
bundled in ``manifests/`` for that dataset is used (``manifests/graspnet/catalog.json`` for a
GraspNet-1Billion download). Format::

    {"dataset": "synthetic", "version": 1,
     "objects": [{"id": 0, "category": "mug", "name": "mug", "parts": ["handle", "rim", "body"]}, ...]}

Part indices are 1-based positions in ``parts`` (0 = unlabelled) everywhere in rgtools.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Generic, TypeVar

from rgtools.errors import DataError
from rgtools.resources import manifests_dir

#: The bundled ``manifests/`` folder (catalogs, lexicons, instruction files); see :mod:`rgtools.resources`.
MANIFESTS_DIR = manifests_dir()

T = TypeVar("T")


@dataclass(frozen=True)
class CatalogObject:
    id: int
    name: str
    category: str
    parts: list[str] = field(default_factory=list)
    shape: str = ""
    """Builder of a procedural object (``rgtools synth``'s library); "" = the category."""

    def target_name(self, part: str | None = None) -> str:
        """The name a model must generate for this target: ``"mug"`` or ``"mug handle"``."""
        return self.name if part is None else f"{self.name} {part}"

    def part_index(self, part: str) -> int:
        """1-based index of ``part`` (as stored in part-label arrays)."""
        return self.parts.index(part) + 1


@dataclass(frozen=True)
class ByObjectId(Generic[T]):
    """One dataset's entries per object id (a :class:`Catalog`'s objects, a lexicon's terms)."""

    dataset: str
    objects: dict[int, T]

    def __getitem__(self, obj_id: int) -> T:
        return self.objects[obj_id]

    def __contains__(self, obj_id: int) -> bool:
        return obj_id in self.objects


class Catalog(ByObjectId[CatalogObject]):
    """A dataset's objects (names, categories, parts) by object id; iterates in id order."""

    def __iter__(self):
        return iter(self.objects[k] for k in sorted(self.objects))

    def __len__(self) -> int:
        return len(self.objects)

    def to_json(self) -> dict:
        return {
            "dataset": self.dataset,
            "version": 1,
            "objects": [
                {"id": o.id, "category": o.category, "name": o.name, "parts": list(o.parts)}
                | ({"shape": o.shape} if o.shape else {}) for o in self
            ],
        }


def read_catalog(path: str | Path) -> Catalog:
    """Read a catalog JSON file; a malformed file raises a one-line :class:`DataError`."""
    path = Path(path)
    if not path.is_file():
        raise DataError(path, "catalog file not found")
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
        objects = {}
        for entry in doc["objects"]:
            obj = CatalogObject(int(entry["id"]), str(entry["name"]), str(entry["category"]),
                                [str(p) for p in entry.get("parts", [])], str(entry.get("shape", "")))
            if obj.id in objects:
                raise ValueError(f"duplicate object id {obj.id}")
            objects[obj.id] = obj
        return Catalog(str(doc.get("dataset", path.stem)), objects)
    except (ValueError, KeyError, TypeError) as exc:
        raise DataError(path, f"malformed catalog ({exc})") from exc


def bundled_catalog(dataset: str) -> Catalog:
    """The catalog shipped in ``manifests/<dataset>/catalog.json``."""
    return read_catalog(MANIFESTS_DIR / dataset / "catalog.json")


def catalog_for_root(root: str | Path) -> Catalog:
    """The catalog of a dataset root: its own ``catalog.json``, else the bundled GraspNet-1Billion one."""
    own = Path(root) / "catalog.json"
    return read_catalog(own) if own.is_file() else bundled_catalog("graspnet")


def catalog_names(data: str | Path) -> list[str]:
    """Every target name (objects and "object part") of the catalog an export was made from, sorted: the
    candidates of constrained decoding (``rgtools eval --constrain-names``) and of the name verifier.

    ``data`` is the export folder; its ``manifest.json`` names the dataset."""
    manifest = Path(data) / "manifest.json"
    try:
        dataset = json.loads(manifest.read_text(encoding="utf-8"))["dataset"]
    except (OSError, ValueError, KeyError) as exc:
        raise DataError(manifest, f"cannot read the export's dataset name ({exc})") from exc
    names = []
    for obj in bundled_catalog(dataset):
        names.append(obj.target_name(None))
        names.extend(obj.target_name(p) for p in obj.parts)
    return sorted(set(names))
