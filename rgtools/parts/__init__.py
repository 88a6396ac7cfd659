"""Part-label storage: which named part every annotation point (and mesh face) of an object belongs to.

Shared by the browser annotator (``annotator/``), the batch commands (``rgtools parts``) and the pipeline
(``rgtools.assign`` / ``rgtools.project``, which consume :func:`is_usable` objects). One folder per object
in the workspace, ``Workspace.parts(obj_id)`` = ``<ws>/parts/%03d/``::

    point_labels.npy   (N,) int16     part index per annotation point: 0 = unlabelled, k = parts[k-1]
    points.npy         (N, 3) float32 annotation points, model frame, metres
    point_faces.npy    (N,) int32     source face of each point (meshes only)
    normals.npy        (N, 3) float32 unit normal per point (optional; meshes: the face normal)
    face_labels.npy    (F,) int16     part index per face of ``nontextured.ply`` (meshes only)
    manifest.json      schema-versioned metadata (parts, status, review, hashes, counts); see MANIFEST_SCHEMA
    events.jsonl       append-only log, one JSON object per line ({"time", "user", "op", ...})

A save is one atomic commit (:mod:`rgtools.parts.storage`): the new labels, face labels and manifest go
into one journal file first, so a kill at any instant leaves the previous or the new state, never a mix.
A manifest that cannot be read or does not match the schema raises a one-line :class:`~rgtools.errors.DataError` and is never overwritten.

The package (``from rgtools import parts``; every name below is importable from ``rgtools.parts``):

- :mod:`~rgtools.parts.schema`: statuses, transitions, manifest schema, :class:`ObjectParts`, label rules;
- :mod:`~rgtools.parts.source`: models, catalog part names and ground truth of the dataset root; sampling;
- :mod:`~rgtools.parts.storage`: load / crash-safe save / events / status of the workspace folders;
- :mod:`~rgtools.parts.exchange`: ground-truth import, PLY export, statistics;
- :mod:`~rgtools.parts.commands`: the ``rgtools parts`` batch commands.
"""

from rgtools.parts.commands import (
    ExportConfig,
    ImportConfig,
    StatusConfig,
    run_export,
    run_import,
    run_set_status,
)
from rgtools.parts.exchange import (
    export_ply,
    import_ground_truth,
    object_stats,
    read_ply_labels,
    workspace_stats,
)
from rgtools.parts.schema import (
    DEFAULT_NUM_POINTS,
    EVENTS,
    MANIFEST,
    MANIFEST_SCHEMA,
    MAX_PARTS,
    SCHEMA_VERSION,
    STATUSES,
    TRANSITIONS,
    ObjectParts,
    add_part,
    check_obj_id,
    check_part_name,
    face_labels_from_points,
    now_iso,
    parse_obj_ids,
    point_labels_from_faces,
    remove_part,
    rename_part,
    set_status,
    sha256_array,
    sha256_file,
    sync_face_labels,
)
from rgtools.parts.source import (
    catalog_parts,
    face_fill_map,
    list_models,
    model_path,
    new_object_parts,
    read_model,
    read_part_ground_truth,
    sample_mesh_points,
)
from rgtools.parts.storage import (
    JOURNAL,
    append_event,
    clean_temp_files,
    is_usable,
    list_annotated,
    load_object_parts,
    load_or_new,
    read_events,
    read_manifest,
    read_status,
    recover,
    save_object_parts,
)

__all__ = [
    "DEFAULT_NUM_POINTS", "EVENTS", "JOURNAL", "MANIFEST", "MANIFEST_SCHEMA", "MAX_PARTS", "SCHEMA_VERSION",
    "STATUSES", "TRANSITIONS", "ExportConfig", "ImportConfig", "ObjectParts", "StatusConfig", "add_part",
    "append_event", "catalog_parts", "check_obj_id", "check_part_name", "clean_temp_files", "export_ply",
    "face_fill_map", "face_labels_from_points", "import_ground_truth", "is_usable", "list_annotated",
    "list_models", "load_object_parts", "load_or_new", "model_path", "new_object_parts", "now_iso",
    "object_stats", "parse_obj_ids", "point_labels_from_faces", "read_events", "read_manifest",
    "read_model", "read_part_ground_truth", "read_ply_labels", "read_status", "recover", "remove_part",
    "rename_part", "run_export", "run_import", "run_set_status", "sample_mesh_points", "save_object_parts",
    "set_status", "sha256_array", "sha256_file", "sync_face_labels", "workspace_stats",
]
