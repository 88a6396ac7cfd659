"""Per-browser state of the annotator and the closed sets of actions its controls send.

Every control's choices are a ``Literal`` type here; the handlers (:mod:`rgtools.annotator.handlers`)
dispatch on them with ``match`` and end in ``assert_never``, so an action without a handler is a type
error (and a runtime ``ConfigError``), never a silent fall-through to some other action.
"""

from __future__ import annotations

import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal, get_args

import numpy as np
from rgtools.annotator import selection as sel
from rgtools.annotator.navigation import Filter
from rgtools.annotator.session import AnnotationSession

if TYPE_CHECKING:
    from rgtools.annotator.layout import Handles

ClickTool = Literal["segment", "region", "seed", "point"]
Mode = Literal["add", "subtract"]
EditAction = Literal["Undo", "Redo", "Erase", "Clear", "Save"]
PartAction = Literal["Add", "Rename", "Remove"]
ShowAction = Literal["Hide part", "Isolate", "Show all"]
SegmentMethod = Literal["proposals", "components", "supervoxels"]
Assist = Literal["Propagate seeds", "Smooth", "Fill unlabelled", "Import ground truth"]
PlaneAction = Literal["Place", "Flip", "Select side", "Done"]
View = Literal["Front", "Top", "Side"]
Decision = Literal["approved", "rejected"]

CLICK_TOOLS: tuple[str, ...] = get_args(ClickTool)
MODES: tuple[str, ...] = get_args(Mode)
EDIT_ACTIONS: tuple[str, ...] = get_args(EditAction)
PART_ACTIONS: tuple[str, ...] = get_args(PartAction)
SHOW_ACTIONS: tuple[str, ...] = get_args(ShowAction)
SEGMENT_METHODS: tuple[str, ...] = get_args(SegmentMethod)
ASSISTS: tuple[str, ...] = get_args(Assist)
PLANE_ACTIONS: tuple[str, ...] = get_args(PlaneAction)
VIEWS: tuple[str, ...] = get_args(View)


@dataclass
class ClientState:
    """Viser handles and tool state of one browser tab (viser ``ClientHandle`` in ``client``)."""

    client: Any
    session: AnnotationSession | None = None
    ui: Handles | None = None
    clouds: dict[int, Any] = field(default_factory=dict)  # part index -> PointCloudHandle
    overlay: list[Any] = field(default_factory=list)  # selection tint + outline clouds
    hover_handles: list[Any] = field(default_factory=list)
    proxy: Any = None
    gizmo: Any = None
    seeds_cloud: Any = None
    part_buttons: list[Any] = field(default_factory=list)
    mode: Mode = "add"
    click_tool: ClickTool = "segment"
    brush_radius_px: float = 20.0
    region_angle_deg: float = 20.0
    filter: Filter = "all"
    stroke: list[tuple[float, float]] = field(default_factory=list)
    lasso_world: list[tuple[float, float, float]] = field(default_factory=list)
    last_rect: tuple[sel.Camera, tuple[float, float], tuple[float, float]] | None = None
    stroke_log: list[tuple[sel.Camera, tuple]] = field(default_factory=list)
    last_lasso: tuple[sel.Camera, list] | None = None
    last_hover: tuple[int, np.ndarray] | None = None  # (point index, mask a click there takes)
    hover_text: str | None = None  # latest position from the page, handled by the worker
    hover_queued: bool = False
    plane_sign: float = 1.0
    plane_scope: np.ndarray | None = None
    suppress_dropdown: bool = False
    framed: bool = False
    shading: np.ndarray | None = None
    read_only_reason: str | None = None
    opened_at: float = field(default_factory=time.monotonic)
    lock: threading.RLock = field(default_factory=threading.RLock)
    worker: ThreadPoolExecutor = field(default_factory=lambda: ThreadPoolExecutor(max_workers=1))
