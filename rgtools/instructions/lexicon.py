"""The name lexicon: which words name each object and part, for the name-leak check.

An implicit instruction must not contain its target's name, category, brand or synonyms; an explicit one must
contain a name. The lexicon is shipped as ``manifests/<dataset>/lexicon.json``::

    {"dataset": "synthetic", "version": 1,
     "objects": [{"id": 0, "names": ["mug"], "category": "mug", "brands": [],
                  "synonyms": ["coffee mug", "tea mug"],
                  "parts": {"handle": ["handle"], "rim": ["rim", "lip"], "body": ["body"]}}, ...]}

Terms are matched on whole words of the normalised text (case-folded; hyphens, underscores and punctuation
become spaces), together with generated variants: plurals (``knife`` → ``knifes``/``knives``, ``box`` → ``boxes``,
``strawberry`` → ``strawberries``, the last word of a phrase), hyphenated and joined spellings
(``toothpaste tube`` also matches ``toothpaste-tube`` and ``toothpastetube``; ``power drill`` matches
``powerdrill``). An object's catalog ``name`` and ``category`` (``shampoo_bottle`` → ``shampoo bottle``) always
count as names.
"""

from __future__ import annotations

import json
import re
import unicodedata
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

from rgtools.catalog import ByObjectId, Catalog
from rgtools.errors import DataError

_IRREGULAR = {"knife": "knives", "leaf": "leaves", "shelf": "shelves", "foot": "feet", "tooth": "teeth",
              "mouse": "mice", "child": "children", "person": "people", "man": "men", "woman": "women"}


def leak_normalise(text: str) -> str:
    """Lower-case words separated by single spaces: NFKC, case-folded, every non-letter/digit a space."""
    text = unicodedata.normalize("NFKC", text).casefold()
    return " ".join(re.sub(r"[\W_]+", " ", text).split())


def plural_forms(word: str) -> set[str]:
    """Plural spellings of one English word by simple rules (plus a few irregular ones)."""
    forms = set()
    if word in _IRREGULAR:
        forms.add(_IRREGULAR[word])
    if re.search(r"(s|x|z|ch|sh)$", word):
        forms.add(word + "es")
    elif re.search(r"[^aeiou]y$", word):
        forms.add(word[:-1] + "ies")
    elif word.endswith("fe"):
        forms.add(word[:-2] + "ves")
    elif word.endswith("f"):
        forms.add(word[:-1] + "ves")
    elif re.search(r"[^aeiou]o$", word):
        forms.add(word + "es")
    forms.add(word + "s")
    return forms


def term_variants(term: str) -> set[str]:
    """Normalised spellings that count as ``term``: itself, plurals, and spaced/joined forms of phrases.

    Hyphens already normalise to spaces, so ``"toothpaste tube"`` covers ``"toothpaste-tube"``.
    """
    words = leak_normalise(term).split()
    if not words:
        return set()
    out = set()
    for last in {words[-1], *plural_forms(words[-1])}:
        phrase = [*words[:-1], last]
        out.add(" ".join(phrase))
        if len(phrase) > 1:
            out.add("".join(phrase))
    return out


@dataclass(frozen=True)
class ObjectTerms:
    """The words that name one object and its parts."""

    id: int
    names: tuple[str, ...]
    category: str
    brands: tuple[str, ...] = ()
    synonyms: tuple[str, ...] = ()
    parts: dict[str, tuple[str, ...]] = field(default_factory=dict)

    def object_terms(self) -> set[str]:
        """Every term naming the object (names, category, brands, synonyms), before variants."""
        return {*self.names, self.category.replace("_", " "), *self.brands, *self.synonyms}

    def naming_terms(self) -> set[str]:
        """Terms that count as naming the object in an explicit instruction (names and synonyms)."""
        return {*self.names, *self.synonyms, self.category.replace("_", " ")}

    def part_terms(self, part: str) -> set[str]:
        return {part, *self.parts.get(part, ())}


class Lexicon(ByObjectId[ObjectTerms]):
    """The naming terms of one dataset's objects, by object id."""


class TermMatcher:
    """Finds whole-word occurrences of a set of terms (with variants) in text."""

    def __init__(self, terms: Iterable[str]):
        variants = sorted({v for t in terms for v in term_variants(t)}, key=lambda v: (-len(v), v))
        self.variants = variants
        body = "|".join(re.escape(v).replace(r"\ ", " ") for v in variants)
        self._pattern = re.compile(rf"(?<!\w)(?:{body})(?!\w)") if variants else None

    def find(self, text: str) -> list[str]:
        """The distinct variants found in ``text``, in order of first occurrence."""
        if self._pattern is None:
            return []
        found: list[str] = []
        for m in self._pattern.finditer(leak_normalise(text)):
            if m.group(0) not in found:
                found.append(m.group(0))
        return found


def read_lexicon(path: str | Path, catalog: Catalog | None = None) -> Lexicon:
    """Read a lexicon file; the catalog's name and category are added to each object's names.

    An object of the catalog that the lexicon lacks gets an entry made of its catalog name and category.
    """
    path = Path(path)
    if not path.is_file():
        raise DataError(path, "lexicon file not found")
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
        objects: dict[int, ObjectTerms] = {}
        for entry in doc["objects"]:
            obj_id = int(entry["id"])
            if obj_id in objects:
                raise ValueError(f"duplicate object id {obj_id}")
            parts = {str(p): tuple(str(t) for t in terms) for p, terms in entry.get("parts", {}).items()}
            names = [str(n) for n in entry.get("names", [])]
            category = str(entry.get("category", ""))
            if catalog is not None and obj_id in catalog:
                cat_obj = catalog[obj_id]
                names = [cat_obj.name, *[n for n in names if n != cat_obj.name]]
                category = category or cat_obj.category
                unknown = set(parts) - set(cat_obj.parts)
                if unknown:
                    raise ValueError(f"object {obj_id}: parts {sorted(unknown)} are not in the catalog")
            if not names:
                raise ValueError(f"object {obj_id} has no names")
            objects[obj_id] = ObjectTerms(obj_id, tuple(names), category,
                                          tuple(str(b) for b in entry.get("brands", [])),
                                          tuple(str(s) for s in entry.get("synonyms", [])), parts)
    except (ValueError, KeyError, TypeError, AttributeError) as exc:
        raise DataError(path, f"malformed lexicon ({exc})") from exc
    if catalog is not None:
        for obj in catalog:
            if obj.id not in objects:
                objects[obj.id] = ObjectTerms(obj.id, (obj.name,), obj.category)
    return Lexicon(str(doc.get("dataset", path.parent.name)), objects)
