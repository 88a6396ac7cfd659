"""What can be grasped in a dataset: the catalog, its descriptions and the lexicon, in one place.

The bundled catalogs (``manifests/<dataset>/catalog.json``) carry, besides what :mod:`rgtools.catalog` reads,
``description`` (function, physical attributes, typical uses) and ``part_descriptions`` (part name → text) per
object, and optionally ``"instructions": false`` for objects outside the instruction set (GraspNet objects that
the paper's object/part table does not list); coverage is checked for every other object and each of its parts.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from rgtools.catalog import MANIFESTS_DIR, Catalog, read_catalog
from rgtools.errors import DataError
from rgtools.instructions.lexicon import Lexicon, read_lexicon


@dataclass(frozen=True)
class TargetInfo:
    """One grasp target with the text a prompt needs."""

    object_id: int
    part: str | None
    name: str
    """The name a model generates: ``catalog[object_id].target_name(part)``."""
    object_name: str
    category: str
    description: str
    part_description: str
    parts: tuple[str, ...]


@dataclass(frozen=True)
class DatasetTargets:
    dataset: str
    catalog: Catalog
    lexicon: Lexicon
    descriptions: dict[int, str]
    part_descriptions: dict[int, dict[str, str]]
    covered: frozenset[int]
    """Object ids whose targets must be covered by approved implicit instructions."""

    def has_target(self, object_id: int, part: str | None) -> bool:
        return object_id in self.catalog and (part is None or part in self.catalog[object_id].parts)

    def targets(self, covered_only: bool = True) -> list[tuple[int, str | None]]:
        """``(object_id, part)`` of every object and every part, in catalog order."""
        out: list[tuple[int, str | None]] = []
        for obj in self.catalog:
            if covered_only and obj.id not in self.covered:
                continue
            out.append((obj.id, None))
            out.extend((obj.id, p) for p in obj.parts)
        return out

    def info(self, object_id: int, part: str | None) -> TargetInfo:
        obj = self.catalog[object_id]
        return TargetInfo(object_id, part, obj.target_name(part), obj.name, obj.category.replace("_", " "),
                          self.descriptions.get(object_id, ""),
                          "" if part is None else self.part_descriptions.get(object_id, {}).get(part, ""),
                          tuple(obj.parts))

    def describe(self, object_id: int, part: str | None) -> str:
        """``"synthetic object 0 (mug) part handle"``: how messages name a target."""
        name = self.catalog[object_id].name if object_id in self.catalog else "?"
        return f"{self.dataset} object {object_id} ({name})" + ("" if part is None else f" part {part!r}")


def load_targets(dataset: str, catalog_path: str | Path | None = None,
                 lexicon_path: str | Path | None = None) -> DatasetTargets:
    """The catalog (bundled unless ``catalog_path``), its descriptions and the lexicon of ``dataset``."""
    cat_path = Path(catalog_path) if catalog_path else MANIFESTS_DIR / dataset / "catalog.json"
    lex_path = Path(lexicon_path) if lexicon_path else MANIFESTS_DIR / dataset / "lexicon.json"
    catalog = read_catalog(cat_path)
    doc = json.loads(cat_path.read_text(encoding="utf-8"))
    descriptions: dict[int, str] = {}
    part_descriptions: dict[int, dict[str, str]] = {}
    covered = set()
    try:
        for entry in doc["objects"]:
            obj_id = int(entry["id"])
            descriptions[obj_id] = str(entry.get("description", ""))
            part_descriptions[obj_id] = {str(k): str(v) for k, v in entry.get("part_descriptions", {}).items()}
            if entry.get("instructions", True):
                covered.add(obj_id)
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise DataError(cat_path, f"malformed catalog extras ({exc})") from exc
    lexicon = read_lexicon(lex_path, catalog) if lex_path.is_file() else read_lexicon_from_catalog(catalog)
    return DatasetTargets(dataset, catalog, lexicon, descriptions, part_descriptions, frozenset(covered))


def read_lexicon_from_catalog(catalog: Catalog) -> Lexicon:
    """A minimal lexicon (catalog names and categories only) for a catalog without a lexicon file."""
    from rgtools.instructions.lexicon import ObjectTerms

    return Lexicon(catalog.dataset, {o.id: ObjectTerms(o.id, (o.name,), o.category) for o in catalog})
