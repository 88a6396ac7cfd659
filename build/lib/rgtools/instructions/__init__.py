"""Reasoning instructions: records, prompts, an OpenAI-compatible generator, merge and validation.

Public API::

    from rgtools.instructions import InstructionRecord, read_records, write_records, load_approved
    records = load_approved(None, "synthetic")          # the bundled, reviewed set
    train = [r for r in records if r.split == "train"]

See ``docs/instructions.md`` for the file formats and the ``rgtools instructions`` commands.
"""

from rgtools.instructions.merge import load_approved
from rgtools.instructions.records import (
    InstructionRecord,
    bundled_instruction_files,
    normalise_text,
    read_records,
    record_id,
    write_records,
)

__all__ = [
    "InstructionRecord",
    "bundled_instruction_files",
    "load_approved",
    "normalise_text",
    "read_records",
    "record_id",
    "write_records",
]
