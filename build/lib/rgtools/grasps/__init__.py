"""Grasp geometry of the GraspNet-1Billion labels, as arrays in and arrays out.

- :mod:`~rgtools.grasps.columns`: the (N, 17) 6D and (N, 7) rect column layout and the label grids.
- :mod:`~rgtools.grasps.rotations`: the 300 template views, view + angle → rotation, cached templates.
- :mod:`~rgtools.grasps.scene`: scene grasps of a frame from object labels (``loadGrasp``).
- :mod:`~rgtools.grasps.rects`: 6D ↔ rect, rect corners / angles / exact polygon IoU.
- :mod:`~rgtools.grasps.nms`: 6D grasp NMS.
- :mod:`~rgtools.grasps.camera`: intrinsics, projection, back-projection.
- :mod:`~rgtools.grasps.groups`: ``GraspGroup`` / ``RectGraspGroup`` wrappers.

Everything public is importable from ``rgtools.grasps``. File paths and formats live in
``rgtools.graspnet``; only :func:`load_scene_grasps` reads files, through it.
"""

from rgtools.grasps.camera import (
    CAMERA_INTRINSICS,
    DEPTH_SCALE,
    HARDCODED_INTRINSICS,
    IMAGE_HEIGHT,
    IMAGE_WIDTH,
    camera_matrix,
    depth_to_points,
    pixels_to_points,
    project_points,
)
from rgtools.grasps.columns import (
    ANGLES,
    APPROACH_THRESH,
    DEFAULT_FRIC_COEF_THRESH,
    DEPTH,
    DEPTH_BASE,
    DEPTHS,
    FRICTION_LADDER,
    GRASP_ARRAY_LEN,
    GRASP_HEIGHT,
    HEIGHT,
    NMS_ROTATION_THRESH,
    NMS_TRANSLATION_THRESH,
    NUM_ANGLES,
    NUM_DEPTHS,
    NUM_VIEWS,
    OBJECT_ID,
    RECT_ARRAY_LEN,
    RECT_CENTER,
    RECT_GRASP_DEPTH,
    RECT_HEIGHT,
    RECT_OBJECT_ID,
    RECT_OPEN,
    RECT_SCORE,
    ROTATION,
    SCORE,
    SCORE_BASE,
    TRANSLATION,
    WIDTH,
)
from rgtools.grasps.groups import GraspGroup, RectGraspGroup
from rgtools.grasps.nms import nms_grasps
from rgtools.grasps.rects import (
    angle_difference,
    grasps_to_rects,
    polygon_iou,
    rect_angles,
    rect_corners,
    rect_from_center_angle,
    rect_iou,
    rect_widths,
    rects_to_grasps,
    wrap_angle,
)
from rgtools.grasps.rotations import generate_views, rotation_angles, template_rotations, viewpoint_to_matrix
from rgtools.grasps.scene import (
    GraspLabelArrays,
    SceneObject,
    load_scene_grasps,
    object_grasps,
    scene_grasps,
    select_label_grasps,
)

__all__ = [
    "ANGLES",
    "APPROACH_THRESH",
    "CAMERA_INTRINSICS",
    "DEFAULT_FRIC_COEF_THRESH",
    "DEPTH",
    "DEPTHS",
    "DEPTH_BASE",
    "DEPTH_SCALE",
    "FRICTION_LADDER",
    "GRASP_ARRAY_LEN",
    "GRASP_HEIGHT",
    "HARDCODED_INTRINSICS",
    "HEIGHT",
    "IMAGE_HEIGHT",
    "IMAGE_WIDTH",
    "NMS_ROTATION_THRESH",
    "NMS_TRANSLATION_THRESH",
    "NUM_ANGLES",
    "NUM_DEPTHS",
    "NUM_VIEWS",
    "OBJECT_ID",
    "RECT_ARRAY_LEN",
    "RECT_CENTER",
    "RECT_GRASP_DEPTH",
    "RECT_HEIGHT",
    "RECT_OBJECT_ID",
    "RECT_OPEN",
    "RECT_SCORE",
    "ROTATION",
    "SCORE",
    "SCORE_BASE",
    "TRANSLATION",
    "WIDTH",
    "GraspGroup",
    "GraspLabelArrays",
    "RectGraspGroup",
    "SceneObject",
    "angle_difference",
    "camera_matrix",
    "depth_to_points",
    "generate_views",
    "grasps_to_rects",
    "load_scene_grasps",
    "nms_grasps",
    "object_grasps",
    "pixels_to_points",
    "polygon_iou",
    "project_points",
    "rect_angles",
    "rect_corners",
    "rect_from_center_angle",
    "rect_iou",
    "rect_widths",
    "rects_to_grasps",
    "rotation_angles",
    "scene_grasps",
    "select_label_grasps",
    "template_rotations",
    "viewpoint_to_matrix",
    "wrap_angle",
]
