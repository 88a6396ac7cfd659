"""Per-part graspability of the whole synthetic library (docs/synthetic.md, "Every part is graspable").

For every object and part: grasp points spread over the part's faces, labelled like ``rgtools synth``
(force closure, self-collision) and tested against the table (``rgtools.synth.library.check``)::

    .venv/bin/python benchmarks/library_grasps.py                  # 12 points per part, seed 0
    .venv/bin/python benchmarks/library_grasps.py --points 24 --seed 1 --ids 2 3 14

Prints one line per object: ``part:graspable points/points/collision-free grasps``, and flags parts with
none. Slow (seconds per part): run on demand, not in the tests.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from rgtools.catalog import bundled_catalog
from rgtools.synth.library.check import part_grasps
from rgtools.synth.objects import build_object


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=12, help="grasp points per part")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--ids", type=int, nargs="*", help="object ids (default: all)")
    args = parser.parse_args()
    catalog = bundled_catalog("synthetic")
    failed = 0
    for obj_id in args.ids or [o.id for o in catalog]:
        t0 = time.perf_counter()
        obj = build_object(catalog[obj_id], args.seed)
        result = part_grasps(obj, args.points, np.random.default_rng([args.seed, 9, obj_id]))
        none = [r.part or "(object)" for r in result if r.graspable_points == 0]
        failed += len(none)
        cells = " ".join(f"{r.part or '(object)'}:{r.graspable_points}/{r.points}/{r.grasps}" for r in result)
        print(f"{obj_id:2d} {obj.name:20s} {time.perf_counter() - t0:5.1f}s {cells}"
              + (f"  <-- no grasps: {', '.join(none)}" if none else ""), flush=True)
    print(f"targets without a collision-free grasp: {failed}")


if __name__ == "__main__":
    main()
