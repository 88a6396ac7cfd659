"""Run graspnetAPI 1.2.11's own evaluator (``GraspNetEval.eval_scene``) on a root written by rgtools.

Meant for graspnetAPI's interpreter, which is separate from rgtools' (graspnetAPI pins old NumPy; see
docs/graspnet.md for the install on Python 3.11 / NumPy 2)::

    /work/gnapi-venv/bin/python tests/graspnetapi_eval.py ROOT --scene 0 --camera kinect --frames 3

For every frame it dumps ground-truth-derived grasps, made by graspnetAPI's own ``loadGrasp('6d')``
(force-closure labels at μ ≤ ``--fric``, minus the scene collision labels), to
``dump/scene_%04d/<camera>/%04d.npy``, evaluates them with ``eval_scene`` and prints one JSON line:
``{"frames": n, "grasps": [per frame], "gt": {"ap": ..., "ap_mu": [AP at μ = 0.2 .. 1.2], "accuracy_shape":
[n, 50, 6]}, "control": {...}}`` (``control`` with ``--control``).

Two shims, both needed only because the installed graspnetAPI is older than the interpreter:

- ``np.int`` (removed in NumPy 1.24) is used by the vendored dex-net (``meshpy/sdf.py``, ``meshpy/mesh.py``);
  it is set back to ``int`` before graspnetAPI is imported.
- ``eval_scene`` loops over ``range(256)`` frames, GraspNet-1Billion's fixed count; a small synthetic
  scene has fewer, so the loop's ``range`` is bounded to ``--frames`` (nothing else in the function changes).
"""

from __future__ import annotations

import argparse
import builtins
import json
import os
import sys
import tempfile

import numpy as np


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("root")
    parser.add_argument("--scene", type=int, default=0)
    parser.add_argument("--camera", default="kinect")
    parser.add_argument("--frames", type=int, required=True, help="frames of the scene (annotations written)")
    parser.add_argument("--fric", type=float, default=0.4, help="μ threshold of the ground-truth grasps")
    parser.add_argument("--dump", default=None, help="dump folder (default: a temporary one)")
    parser.add_argument("--control", action="store_true",
                        help="also evaluate the same grasps moved 10 cm along their approach (past the objects): "
                        "a negative control whose AP must be about 0")
    args = parser.parse_args()

    if not hasattr(np, "int"):
        setattr(np, "int", int)  # noqa: B010  (the removed alias graspnetAPI's dex-net still uses)
    import graspnetAPI.graspnet_eval as ge
    from graspnetAPI import GraspNet, GraspNetEval

    frames = args.frames
    ge.range = lambda n, *rest: builtins.range(min(n, frames), *rest) if not rest else builtins.range(n, *rest)

    api = GraspNet(args.root, camera=args.camera, split="custom", sceneIds=[args.scene])
    dump = args.dump or tempfile.mkdtemp(prefix="gnapi_dump_")
    counts = []
    for ann in range(frames):
        gg = api.loadGrasp(args.scene, ann, format="6d", camera=args.camera, fric_coef_thresh=args.fric)
        for name, shift in [("gt", 0.0)] + ([("control", 0.10)] if args.control else []):
            out = os.path.join(dump, name, f"scene_{args.scene:04d}", args.camera)
            os.makedirs(out, exist_ok=True)
            array = gg.grasp_group_array.copy()
            # column 4:13 is R row-major: R[:, 0] (the approach) is columns 4, 7, 10
            array[:, 13:16] += shift * array[:, [4, 7, 10]]
            np.save(os.path.join(out, f"{ann:04d}.npy"), array)
        counts.append(len(gg))
    evaluator = GraspNetEval(args.root, args.camera, split="custom")
    result = {"frames": frames, "grasps": counts}
    for name in ["gt"] + (["control"] if args.control else []):
        acc = np.asarray(evaluator.eval_scene(args.scene, os.path.join(dump, name)))  # (frames, 50, 6)
        print()  # eval_scene ends its progress line without a newline
        result[name] = {"ap": float(acc.mean()), "ap_mu": [float(v) for v in acc.mean(axis=(0, 1))],
                        "accuracy_shape": list(acc.shape)}
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
