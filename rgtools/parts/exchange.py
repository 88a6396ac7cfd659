"""Ground-truth import, PLY export / import of labelled points, and statistics."""

import logging
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np

from rgtools import fileio, graspnet
from rgtools.errors import DataError
from rgtools.parts.schema import (
    DEFAULT_NUM_POINTS,
    ObjectParts,
    check_obj_id,
    check_part_name,
    point_labels_from_faces,
)
from rgtools.parts.source import (
    catalog_parts,
    list_models,
    model_path,
    new_object_parts,
    read_part_ground_truth,
)
from rgtools.parts.storage import list_annotated, load_object_parts, save_object_parts
from rgtools.progress import track
from rgtools.workspace import Workspace

log = logging.getLogger(__name__)


def import_ground_truth(
    root: str | Path,
    ws: Workspace,
    obj_ids: Iterable[int] | None = None,
    *,
    num_points: int = DEFAULT_NUM_POINTS,
    seed: int = 0,
    overwrite: bool = False,
) -> list[int]:
    """Import ``<root>/parts_gt/%03d.npz`` face labels as annotations with status ``auto``.

    Points are sampled from each model mesh; point labels are their face's label. Part names follow the
    catalog (ground-truth names are matched by name; unknown ones are appended). Objects that already have
    human work (any status but ``todo`` / ``auto``) are skipped unless ``overwrite``. Returns the imported ids.
    """
    ids = list_models(root) if obj_ids is None else [check_obj_id(i) for i in obj_ids]
    done: list[int] = []
    for obj_id in track(ids, "import parts"):
        gt = read_part_ground_truth(root, obj_id)
        if gt is None:
            log.info("object %03d: no part ground truth, skipped", obj_id)
            continue
        existing = load_object_parts(ws, obj_id)
        if existing is not None and existing.status not in ("todo", "auto") and not overwrite:
            log.warning("object %03d: status %s (human work), not overwritten; use overwrite", obj_id,
                        existing.status)
            continue
        gt_labels, gt_names = gt
        obj = new_object_parts(root, obj_id, num_points=num_points, seed=seed)
        if not obj.is_mesh:
            raise DataError(model_path(root, obj_id), "part ground truth needs a triangle mesh")
        if len(gt_labels) != len(obj.face_labels):
            raise DataError(graspnet.part_ground_truth_path(root, obj_id),
                            f"face_labels has {len(gt_labels)} entries, the mesh has {len(obj.face_labels)} faces")
        names = list(obj.parts)
        remap = np.zeros(len(gt_names) + 1, dtype=np.int16)
        for k, name in enumerate(gt_names, start=1):
            if name not in names:
                names.append(check_part_name(name))
            remap[k] = names.index(name) + 1
        obj.parts = names
        obj.face_labels = remap[gt_labels.astype(np.int64)]
        obj.face_fill = None  # the ground truth labels every face: unsampled faces keep it
        obj.point_labels = point_labels_from_faces(obj.face_labels, obj.point_faces)
        obj.status = "auto"
        obj.manifest["annotator"] = "ground-truth import"
        if existing is not None:
            obj.manifest["created"] = existing.manifest.get("created", obj.manifest["created"])
        save_object_parts(ws, obj, event={"op": "import_gt", "user": "rgtools", "parts": names,
                                          "n_points": obj.num_points})
        done.append(obj_id)
    return done




def export_ply(obj: ObjectParts, path: str | Path) -> Path:
    """Write the annotation points as a binary little-endian PLY with a ``label`` (int16) vertex property.

    Vertex properties: ``x y z`` float32 (metres, model frame), ``nx ny nz`` float32 when normals are
    known, ``label`` short (0 = unlabelled, k = part k). The header carries one ``comment part k name``
    line per part.
    """
    fields = [("x", "<f4"), ("y", "<f4"), ("z", "<f4")]
    if obj.normals is not None:
        fields += [("nx", "<f4"), ("ny", "<f4"), ("nz", "<f4")]
    fields.append(("label", "<i2"))
    rows = np.zeros(obj.num_points, dtype=fields)
    rows["x"], rows["y"], rows["z"] = obj.points.T
    if obj.normals is not None:
        rows["nx"], rows["ny"], rows["nz"] = obj.normals.T
    rows["label"] = obj.point_labels
    ply_types = {"<f4": "float", "<i2": "short"}
    header = ["ply", "format binary_little_endian 1.0", f"comment rgtools obj_id {obj.obj_id} status {obj.status}"]
    header += [f"comment part {k} {name}" for k, name in enumerate(obj.parts, start=1)]
    header.append(f"element vertex {obj.num_points}")
    header += [f"property {ply_types[t]} {n}" for n, t in fields]
    header.append("end_header")
    data = ("\n".join(header) + "\n").encode("ascii") + rows.tobytes()
    fileio.write_bytes(path, data)
    return Path(path)


def read_ply_labels(path: str | Path) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Read back a PLY written by :func:`export_ply`: ``(points (N,3) float32, labels (N,) int16, parts)``.

    The vertex data is read by trimesh; the part names come from the header's ``comment part k name``
    lines (trimesh does not keep comments).
    """
    import trimesh

    path = Path(path)
    try:
        with open(path, "rb") as f:
            head = f.read(65536)
        end = head.find(b"end_header")
        if not head.startswith(b"ply") or end < 0:
            raise DataError(path, "not a PLY file (no ply / end_header)")
        cloud = trimesh.load(path, file_type="ply", process=False)
        vertex = cloud.metadata["_ply_raw"]["vertex"]["data"]
        labels = np.asarray(vertex["label"], dtype=np.int16)
    except DataError:
        raise
    except Exception as exc:  # trimesh raises many types on malformed files
        raise DataError(path, f"not a labelled PLY ({type(exc).__name__}: {exc})") from exc
    names: dict[int, str] = {}
    for line in head[:end].decode("ascii", errors="replace").splitlines():
        tok = line.split()
        if tok[:2] == ["comment", "part"] and len(tok) >= 4 and tok[2].isdigit():
            names[int(tok[2])] = " ".join(tok[3:])
    points = np.asarray(cloud.vertices, dtype=np.float32)
    return points, labels, [names[k] for k in sorted(names)]


def object_stats(obj: ObjectParts) -> dict[str, Any]:
    """A summary row: id, status, points, labelled fraction, points per part."""
    counts = obj.counts()
    return {
        "obj_id": obj.obj_id,
        "name": obj.manifest.get("name"),
        "status": obj.status,
        "points": counts["points"],
        "labelled": round(obj.labelled_fraction(), 4),
        "parts": counts["per_part"],
        "annotator": obj.manifest.get("annotator"),
        "updated": obj.manifest.get("updated"),
    }


def workspace_stats(root: str | Path, ws: Workspace) -> list[dict[str, Any]]:
    """One row per model under the root (``status`` = ``todo`` for objects never annotated)."""
    rows = []
    ids = sorted(set(list_models(root)) | set(list_annotated(ws)))
    for obj_id in ids:
        obj = load_object_parts(ws, obj_id)
        if obj is None:
            name, parts = catalog_parts(root, obj_id)
            rows.append({"obj_id": obj_id, "name": name, "status": "todo", "points": 0, "labelled": 0.0,
                         "parts": dict.fromkeys(parts, 0), "annotator": None, "updated": None})
        else:
            rows.append(object_stats(obj))
    return rows


