"""``rgtools synth``: a part-aware synthetic dataset in the GraspNet-1Billion layout.

- :mod:`~rgtools.synth.objects`: the procedural object library (manifold3d) with per-face part labels,
  and users' own meshes.
- :mod:`~rgtools.synth.antipodal`: antipodal 6D grasp labels (300 views × 12 angles × 4 depths per point)
  and vectorised gripper collision tests.
- :mod:`~rgtools.synth.scenes`: table layouts and camera trajectories.
- :mod:`~rgtools.synth.render`: RGB, depth and label images with Open3D's ``RaycastingScene``.
- :mod:`~rgtools.synth.dataset`: :class:`SynthConfig` and :func:`synthesize`, which write the dataset
  with :mod:`rgtools.graspnet`.
"""

from rgtools.synth.dataset import SynthConfig, SynthResult, synthesize

__all__ = ["SynthConfig", "SynthResult", "synthesize"]
