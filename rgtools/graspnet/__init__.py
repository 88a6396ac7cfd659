"""rgtools.graspnet: read, write and check the GraspNet-1Billion on-disk layout.

This package is the single place in rgtools that knows the layout's folder names, file names, zero
padding, dtypes and split table (``/work/shared/docs/GRASPNET_FORMAT.md``). Everything else asks it for
paths (:func:`frame_path`, :func:`model_dir`, ...) and arrays (:func:`read_depth`, :func:`read_meta`, ...).

Layout under a dataset root::

    scenes/scene_%04d/object_id_list.txt            0-based object ids, one per line
    scenes/scene_%04d/rs_wrt_kn.npy                 (F, 4, 4) realsense w.r.t. kinect
    scenes/scene_%04d/<camera>/rgb/%04d.png         8-bit RGB
    scenes/scene_%04d/<camera>/depth/%04d.png       16-bit, millimetres, 0 = invalid
    scenes/scene_%04d/<camera>/label/%04d.png       8- or 16-bit, obj_id + 1, 0 = background
    scenes/scene_%04d/<camera>/meta/%04d.mat        poses, cls_indexes, intrinsic_matrix, factor_depth
    scenes/scene_%04d/<camera>/annotations/%04d.xml object poses T_cam_i<-obj (quaternion w x y z)
    scenes/scene_%04d/<camera>/rect/%04d.npy        (N, 7) float32 rectangle grasps (optional)
    scenes/scene_%04d/<camera>/{camK,camera_poses,cam0_wrt_table}.npy
    models/%03d/{nontextured.ply,textured.obj,textured.sdf}
    grasp_label/%03d_labels.npz                     points, offsets, scores, collision
    collision_label/scene_%04d/collision_labels.npz arr_0 .. arr_{n-1}, object_id_list order
    catalog.json                                    rgtools extension: object names, parts
    parts_gt/%03d.npz                               rgtools extension: face_labels, parts

Readers check shapes and dtypes and raise :class:`rgtools.errors.DataError` (one line naming the file)
for a missing, truncated or malformed file. Writers go through :mod:`rgtools.fileio` (temporary file,
then ``os.replace``), so a failed write never leaves a partial file under the final name.
:func:`check_root` (the ``rgtools check`` command) reports what is present, missing or malformed.

Modules: :mod:`~rgtools.graspnet.layout` (names, paths, splits, discovery), :mod:`~rgtools.graspnet.files`
(npy/npz/PNG access), :mod:`~rgtools.graspnet.frames` (per-frame and per-scene files, :class:`Frame`),
:mod:`~rgtools.graspnet.objects` (models, grasp and collision labels, part ground truth) and
:mod:`~rgtools.graspnet.check` (``rgtools check``). Their public names are importable from here.
"""

from rgtools.graspnet.check import (  # noqa: F401
    CheckConfig,
    CheckReport,
    Problem,
    Severity,
    check_root,
)
from rgtools.graspnet.files import (  # noqa: F401
    npy_header,
    npz_headers,
    png_header,
    verify_npz,
)
from rgtools.graspnet.frames import (  # noqa: F401
    Frame,
    Meta,
    check_frame_arrays,
    load_frame,
    matrix_to_quat_wxyz,
    quat_wxyz_to_matrix,
    read_annotation,
    read_annotation_objects,
    read_cam0_wrt_table,
    read_camera_poses,
    read_camK,
    read_depth,
    read_label,
    read_meta,
    read_object_id_list,
    read_rect_labels,
    read_rgb,
    read_rs_wrt_kn,
    write_annotation,
    write_cam0_wrt_table,
    write_camera_poses,
    write_camK,
    write_depth,
    write_label,
    write_meta,
    write_object_id_list,
    write_rect_labels,
    write_rgb,
    write_rs_wrt_kn,
)
from rgtools.graspnet.layout import (  # noqa: F401
    CAMERA_FILES,
    CAMERAS,
    FACTOR_DEPTH,
    FRAME_KINDS,
    GRASP_LABEL_KEYS,
    REQUIRED_FRAME_KINDS,
    SPLITS,
    Camera,
    FrameKind,
    PathLike,
    camera_dir,
    camera_file,
    catalog_path,
    collision_label_path,
    frame_path,
    grasp_label_path,
    grasp_labels_dir,
    list_frame_files,
    list_frames,
    list_grasp_labels,
    list_models,
    list_part_ground_truth,
    list_scenes,
    model_dir,
    model_mesh_path,
    model_obj_path,
    model_sdf_path,
    models_dir,
    object_id_list_path,
    part_ground_truth_path,
    parts_gt_dir,
    rs_wrt_kn_path,
    scene_dir,
    scenes_dir,
    split_scene_ids,
)
from rgtools.graspnet.objects import (  # noqa: F401
    GraspLabel,
    read_collision_label,
    read_collision_labels,
    read_grasp_label,
    read_model_mesh,
    read_model_points,
    read_part_ground_truth,
    write_collision_labels,
    write_grasp_label,
    write_model,
    write_part_ground_truth,
)
from rgtools.graspnet.sdf import (  # noqa: F401
    SignedDistanceField,
    read_model_sdf,
    read_sdf,
    write_model_sdf,
    write_sdf,
)
from rgtools.ids import parse_scene_ids  # noqa: E402,F401  (the one id parser; kept importable here)
