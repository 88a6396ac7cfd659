"""Per-browser state of the annotator and the closed sets of actions its controls send.

Every control's choices are a ``Literal`` type here; the handlers (:mod:`rgtools.annotator.handlers`)
dispatch on them with ``match`` and end in ``assert_never``, so an action without a handler is a type
error (and a runtime ``ConfigError``), never a silent fall-through to some other action.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal, Protocol, get_args

import numpy as np
from rgtools.annotator import selection as sel
from rgtools.annotator.navigation import Filter
from rgtools.annotator.session import AnnotationSession

if TYPE_CHECKING:
    import viser
    from rgtools.annotator.locks import EditLocks

    from rgtools.workspace import Workspace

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
class Handles:
    """Every GUI handle the handlers read or update (viser types)."""

    object: viser.GuiDropdownHandle
    filter: viser.GuiDropdownHandle
    overview: viser.GuiMarkdownHandle
    status: viser.GuiMarkdownHandle
    progress: viser.GuiProgressBarHandle
    comment: viser.GuiTextHandle
    parts_folder: viser.GuiFolderHandle
    part_name: viser.GuiTextHandle
    mode: viser.GuiButtonGroupHandle
    click_tool: viser.GuiButtonGroupHandle
    visible_only: viser.GuiCheckboxHandle
    lock: viser.GuiCheckboxHandle
    brush: viser.GuiSliderHandle
    selected: viser.GuiMarkdownHandle
    angle: viser.GuiSliderHandle
    history: viser.GuiMarkdownHandle
    point_size: viser.GuiSliderHandle
    cursor: viser.GuiHtmlHandle
    hover: viser.GuiTextHandle
    help: viser.GuiHtmlHandle
    edit_folders: list[viser.GuiFolderHandle] = field(default_factory=list)
    object_map: dict[str, int] = field(default_factory=dict)
    part_commands: list[viser.CommandHandle] = field(default_factory=list)


class App(Protocol):
    """What handlers, layout and panel use of :class:`rgtools.annotator.app.AnnotatorApp` (a protocol, so
    these modules need not import the app: no import cycle)."""

    cfg: Any
    ws: Workspace
    locks: EditLocks
    names: dict[int, str]
    obj_ids: list[int]

    def notify(self, state: ClientState, title: str, body: str, color: str | None = None) -> None: ...
    def bind(self, state: ClientState, func: Callable) -> Callable: ...
    def enqueue(self, state: ClientState, func: Callable, *args: Any) -> None: ...
    def open_object(self, state: ClientState, obj_id: int, reload: bool = False) -> None: ...
    def open_from_dropdown(self, state: ClientState) -> None: ...
    def draw_object(self, state: ClientState) -> None: ...
    def refresh_object_lists(self) -> None: ...
    def status_of(self, obj_id: int) -> tuple[str, float]: ...
    def update_cursor(self, state: ClientState) -> None: ...
    def rebuild_part_commands(self, state: ClientState) -> None: ...
    def apply_access(self, state: ClientState) -> None: ...
    def hover(self, state: ClientState, text: str) -> None: ...
    def on_part_button(self, state: ClientState, event: Any, k: int) -> None: ...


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
    hover_last: str | None = None  # the last position the page sent (tests)
    css_size: tuple[float, float] | None = None  # the canvas's CSS (width, height), from the page helper
    plane_sign: float = 1.0
    plane_scope: np.ndarray | None = None
    suppress_dropdown: bool = False
    framed: bool = False
    shading: np.ndarray | None = None
    read_only_reason: str | None = None
    opened_at: float = field(default_factory=time.monotonic)
    lock: threading.RLock = field(default_factory=threading.RLock)
    worker: ThreadPoolExecutor = field(default_factory=lambda: ThreadPoolExecutor(max_workers=1))
