"""CPU rendering of synthetic RGB-D frames with Open3D's ``RaycastingScene``.

One :class:`SceneRenderer` holds one ray-casting scene (the objects in the table frame plus the table),
built once per scene and reused for every frame of every camera. A frame is one ray per pixel from
``create_rays_pinhole`` (its direction has camera z = 1, so the hit distance is the z-depth):

- **depth**: z-depth in uint16 millimetres, 0 where a ray hits nothing;
- **label**: obj_id + 1 of the object hit, 0 for the table and background;
- **rgb**: albedo with Lambertian shading (a key light plus a camera headlight and ambient light), the
  background black. The albedo is either flat per face, or procedural (:mod:`rgtools.synth.appearance`:
  per-instance colour schemes and patterns evaluated at the hit point in the object's model frame, a
  textured table, per-scene lighting).

Optional sensor-like degradation (:func:`degrade_depth`): depth-proportional noise and holes at depth
edges, off by default.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from rgtools.constants import DEPTH_SCALE
from rgtools.synth.appearance import Lighting, Surface, TableTexture, shade_albedo

log = logging.getLogger(__name__)

#: Half size of the table quad (m); it fills the view of every trajectory.
TABLE_HALF = 1.5


@dataclass(frozen=True)
class RenderedFrame:
    """One rendered image set.

    Attributes
    ----------
    rgb : (H, W, 3) uint8
    depth_mm : (H, W) uint16
        Millimetres, 0 = no surface.
    label : (H, W) uint8
        obj_id + 1, 0 = table or background.
    """

    rgb: np.ndarray
    depth_mm: np.ndarray
    label: np.ndarray


class SceneRenderer:
    """Ray-casting renderer of one scene (objects + table), reused over frames.

    The objects go into one ``RaycastingScene``; the table (the plane z = 0, ``TABLE_HALF`` wide) is
    intersected analytically, so rays that miss every object stay cheap.

    Parameters
    ----------
    meshes : list of ((V, 3) float, (F, 3) int)
        Object meshes already in the table frame, metres.
    obj_ids : (N,) int
        Object id of each mesh.
    face_colors : list of (F, 3) uint8
        Albedo of each face of each mesh.
    table_color : (3,) uint8
    nthreads : int
        Ray-casting threads (0 = all cores).
    surfaces : list of Surface, optional
        Procedural appearance of each mesh (replaces ``face_colors`` for the RGB).
    table_texture : TableTexture, optional
        Texture of the table (replaces ``table_color``).
    lighting : Lighting, optional
        Default: :meth:`Lighting.default`.
    """

    def __init__(self, meshes: list[tuple[np.ndarray, np.ndarray]], obj_ids: np.ndarray,
                 face_colors: list[np.ndarray], table_color: np.ndarray, nthreads: int = 0,
                 surfaces: list[Surface] | None = None, table_texture: TableTexture | None = None,
                 lighting: Lighting | None = None):
        import open3d as o3d

        self._o3d = o3d
        self.nthreads = nthreads
        self.scene = o3d.t.geometry.RaycastingScene()
        gids, labels, palette, offsets = [], [], [], []
        offset = 0
        for (vertices, faces), obj_id, fc in zip(meshes, obj_ids, face_colors, strict=True):
            gid = self.scene.add_triangles(o3d.core.Tensor(np.ascontiguousarray(vertices, dtype=np.float32)),
                                           o3d.core.Tensor(np.ascontiguousarray(faces, dtype=np.uint32)))
            gids.append(gid)
            labels.append(int(obj_id) + 1)
            offsets.append(offset)
            offset += len(fc)
            palette.append(np.asarray(fc, dtype=np.float32) / 255.0)
        # lookup tables indexed by geometry id (Open3D numbers geometries 0, 1, 2, ...)
        size = max(gids, default=0) + 1
        self._label_of = np.zeros(size, dtype=np.uint8)
        self._face_offset = np.zeros(size, dtype=np.int64)
        self._label_of[gids] = labels
        self._face_offset[gids] = offsets
        self._palette = np.concatenate(palette) if palette else np.zeros((0, 3), np.float32)
        self._table = np.asarray(table_color, dtype=np.float32) / 255.0
        self._vertices = (np.concatenate([np.asarray(v, dtype=np.float64) for v, _ in meshes])
                          if meshes else np.zeros((0, 3)))
        self._light = lighting or Lighting.default()
        self._key = np.asarray(self._light.key_direction, dtype=np.float32)
        self._tint = np.asarray(self._light.tint, dtype=np.float32)
        self._table_texture = table_texture
        if table_texture is not None:
            texels = np.clip(table_texture.image.reshape(-1, 3) * self._tint * 255.0 + 0.5, 0, 255)
            self._table_texels = texels.astype(np.uint16)
        self._surfaces = None
        if surfaces is not None:
            mat_offset = np.cumsum([0] + [len(sf.materials) for sf in surfaces[:-1]])
            self._corners = np.concatenate([sf.corners for sf in surfaces]).astype(np.float32)
            self._face_material = np.concatenate([sf.face_material + o for sf, o in zip(surfaces, mat_offset,
                                                                                         strict=True)])
            self._materials = np.concatenate([sf.materials for sf in surfaces]).astype(np.float32)
            self._surfaces = surfaces

    def _object_window(self, K: np.ndarray, cam_from_table: np.ndarray, width: int, height: int):
        """Pixel rectangle (rows, cols slices) that contains every projected object vertex."""
        full = (slice(0, height), slice(0, width))
        if len(self._vertices) == 0:
            return (slice(0, 0), slice(0, 0))
        cam = self._vertices @ cam_from_table[:3, :3].T + cam_from_table[:3, 3]
        if np.any(cam[:, 2] <= 1e-3):
            return full
        u = K[0, 0] * cam[:, 0] / cam[:, 2] + K[0, 2]
        v = K[1, 1] * cam[:, 1] / cam[:, 2] + K[1, 2]
        c0, c1 = int(np.clip(np.floor(u.min()) - 2, 0, width)), int(np.clip(np.ceil(u.max()) + 3, 0, width))
        r0, r1 = int(np.clip(np.floor(v.min()) - 2, 0, height)), int(np.clip(np.ceil(v.max()) + 3, 0, height))
        return (slice(r0, r1), slice(c0, c1))

    def render(self, K: np.ndarray, cam_from_table: np.ndarray, width: int, height: int) -> RenderedFrame:
        """Render one frame.

        The ray of pixel (column u, row v) goes through ``((u − cx)/fx, (v − cy)/fy, 1)`` in the camera
        frame (pixel centres at integer coordinates, as in :func:`rgtools.grasps.project_points`).

        Parameters
        ----------
        K : (3, 3) float
            Intrinsics.
        cam_from_table : (4, 4) float
            ``T_cam←table`` (the extrinsic matrix).
        width, height : int
            Image size in pixels.
        """
        o3d = self._o3d
        K = np.asarray(K, dtype=np.float64)
        cam_from_table = np.asarray(cam_from_table, dtype=np.float64)
        table_from_cam = np.linalg.inv(cam_from_table)
        R, eye = table_from_cam[:3, :3].astype(np.float32), table_from_cam[:3, 3].astype(np.float32)
        a = ((np.arange(width) - K[0, 2]) / K[0, 0]).astype(np.float32)[None, :]  # (1, W)
        b = ((np.arange(height) - K[1, 2]) / K[1, 1]).astype(np.float32)[:, None]  # (H, 1)

        def direction(axis: int) -> np.ndarray:  # table-frame ray direction component, (H, W)
            return R[axis, 0] * a + (R[axis, 1] * b + R[axis, 2])

        # the table: plane z = 0; directions have camera z = 1, so the ray parameter is the z-depth
        dz = direction(2)
        with np.errstate(divide="ignore"):
            t_table = np.where(dz < 0, -eye[2] / dz, np.float32(0.0))
        table = (t_table > 0) & (np.abs(eye[0] + t_table * direction(0)) < TABLE_HALF)
        table &= np.abs(eye[1] + t_table * direction(1)) < TABLE_HALF
        inv_len = 1.0 / np.sqrt(a * a + (b * b + 1.0))
        light = self._light
        ambient, key, headlight = np.float32(light.ambient), np.float32(light.key), np.float32(light.headlight)
        shade = np.where(table, ambient + key * max(float(self._key[2]), 0.0) + headlight * np.abs(dz) * inv_len,
                         np.float32(0.0))
        depth = np.where(table, t_table, np.float32(0.0))
        if self._table_texture is None:
            # table colour through a lookup table over quantised shading (cheaper than float RGB per pixel)
            levels = np.clip(shade * 200.0 + 0.5, 0, 255).astype(np.uint8)
            color = self._table * self._tint
            lut = np.clip(np.arange(256, dtype=np.float32)[:, None] / 200.0 * color * 255.0 + 0.5, 0, 255)
            rgb = lut.astype(np.uint8)[levels]
        else:  # texel (uint8, tint folded in) × shading level, in uint16 over the whole image
            x = eye[0] + t_table * direction(0)
            y = eye[1] + t_table * direction(1)
            texel = np.take(self._table_texels, self._table_texture.index(x, y), axis=0)  # (H, W, 3) uint16
            level = np.clip(shade * np.float32(256.0), 0, 400).astype(np.uint16)  # 0 off the table
            rgb = np.minimum((texel * level[..., None]) >> 8, 255).astype(np.uint8)
        label = np.zeros((height, width), dtype=np.uint8)

        # objects: cast only the rays of the window that holds them
        rows, cols = self._object_window(K, cam_from_table, width, height)
        aw, bw = a[:, cols], b[rows, :]
        if aw.size and bw.size:
            rays = np.empty((bw.shape[0], aw.shape[1], 6), dtype=np.float32)
            rays[..., :3] = eye
            for axis in range(3):
                rays[..., 3 + axis] = R[axis, 0] * aw + (R[axis, 1] * bw + R[axis, 2])
            hits = self.scene.cast_rays(o3d.core.Tensor(rays), nthreads=self.nthreads)
            t_obj = hits["t_hit"].numpy()
            obj = np.isfinite(t_obj)
            gid = hits["geometry_ids"].numpy()[obj].astype(np.int64)
            face = self._face_offset[gid] + hits["primitive_ids"].numpy()[obj].astype(np.int64)
            normals = hits["primitive_normals"].numpy()[obj]
            facing = -np.einsum("nk,nk->n", normals, rays[..., 3:][obj]) * inv_len[rows, cols][obj]
            normals *= np.where(facing < 0, -1.0, 1.0).astype(np.float32)[:, None]  # towards the camera
            obj_shade = ambient + key * np.clip(normals @ self._key, 0, None) + headlight * np.abs(facing)
            depth[rows, cols][obj] = t_obj[obj]
            label[rows, cols][obj] = self._label_of[gid]
            if self._surfaces is None:
                albedo = self._palette[face] * self._tint
            else:  # the hit point in the model frame from its barycentric coordinates
                uv = hits["primitive_uvs"].numpy()[obj]
                tri = self._corners[face]
                q = tri[:, 0] + uv[:, :1] * (tri[:, 1] - tri[:, 0]) + uv[:, 1:] * (tri[:, 2] - tri[:, 0])
                albedo = shade_albedo(q, self._materials[self._face_material[face]]) * self._tint
            obj_rgb = np.clip(albedo * (obj_shade[:, None] * 255.0) + 0.5, 0, 255)
            rgb[rows, cols][obj] = obj_rgb.astype(np.uint8)
        depth_mm = np.clip(np.round(depth * DEPTH_SCALE), 0, 65535).astype(np.uint16)
        return RenderedFrame(rgb, depth_mm, label)


def degrade_depth(depth_mm: np.ndarray, rng: np.random.Generator, noise_at_1m_mm: float = 2.0,
                  hole_fraction: float = 0.01) -> np.ndarray:
    """Sensor-like depth: Gaussian noise growing with depth², plus holes at depth edges and at random.

    Parameters
    ----------
    depth_mm : (H, W) uint16
    noise_at_1m_mm : float
        Standard deviation at 1 m (scales with depth squared).
    hole_fraction : float
        Fraction of pixels set to 0 at random (edges always are).

    Returns
    -------
    depth_mm : (H, W) uint16
    """
    d = depth_mm.astype(np.float64)
    valid = d > 0
    noisy = d + rng.normal(0.0, 1.0, d.shape) * noise_at_1m_mm * (d / 1000.0) ** 2
    gy, gx = np.gradient(d)
    edges = np.hypot(gx, gy) > 20.0
    holes = edges | (rng.random(d.shape) < hole_fraction)
    out = np.where(valid & ~holes, np.clip(np.round(noisy), 1, 65535), 0)
    return out.astype(np.uint16)
