"""rgtools.export: training shards (WebDataset) from a dataset root, its part labels and instructions.

- :func:`export` / :class:`ExportConfig`: the ``rgtools export`` command as a function.
- :mod:`rgtools.export.sample`: what one sample holds and how it is encoded (:func:`decode_sample`).
- :mod:`rgtools.export.units`: frame ids, the scene split, the frame → shard mapping.
- :mod:`rgtools.export.writer`: one job → one atomic, verified, resumable shard.
- :mod:`rgtools.export.cornell`: Cornell-style grasp rectangle files for GR-ConvNet trainers.

The reader is :mod:`rgtools.data`. Formats and commands: ``docs/shards.md``.
"""

from rgtools.export.pipeline import ExportConfig, export, read_manifest, verify_shards
from rgtools.export.sample import LabelledFrame, SampleSettings, decode_sample, encode_frame
from rgtools.export.units import FrameId, SceneSplit, ShardPlan, paper_split, plan_shards

__all__ = [
    "ExportConfig",
    "LabelledFrame",
    "FrameId",
    "SampleSettings",
    "SceneSplit",
    "ShardPlan",
    "decode_sample",
    "encode_frame",
    "export",
    "paper_split",
    "plan_shards",
    "read_manifest",
    "verify_shards",
]
