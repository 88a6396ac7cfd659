"""The procedural object library of ``rgtools synth``, by family.

Each family module maps shape names to builders ``(rng, tag) -> manifold3d.Manifold``; a catalog entry's
``shape`` (default: its category) picks the builder. Builders draw every size from ``rng`` (so an instance
depends only on the seed and the object id) and tag every solid with one of the entry's parts.
"""

from __future__ import annotations

from collections.abc import Callable

from rgtools.synth.library import food_toys, household, kitchen, tools

#: Builder of every shape name.
SHAPES: dict[str, Callable] = {**kitchen.SHAPES, **tools.SHAPES, **household.SHAPES, **food_toys.SHAPES}
