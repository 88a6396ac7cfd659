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

from rgtools.graspnet.check import *  # noqa: F403
from rgtools.graspnet.files import *  # noqa: F403
from rgtools.graspnet.frames import *  # noqa: F403
from rgtools.graspnet.layout import *  # noqa: F403
from rgtools.graspnet.objects import *  # noqa: F403
from rgtools.graspnet.sdf import *  # noqa: F403
from rgtools.ids import parse_scene_ids  # noqa: E402,F401  (the one id parser; kept importable here)
