"""Observers: ``observe(view) -> (Observation, image)`` for the synthetic renderer and for real
orthophotos (GeoTIFF). A MAVLink camera backend implements the same protocol (it flies to the view,
triggers the camera and orthorectifies the frame); nothing here depends on how the pixels are made.

Every observation is north-up, square, ``contract.observation.image_px`` pixels wide, covering the
view's footprint (width ``footprint_width(alt)``), georeferenced as `records.Observation` documents:
pixel (col, row) centre -> x = x_min + (col + 0.5) * gsd_m, y = y_max - (row + 0.5) * gsd_m.
"""

from __future__ import annotations

import hashlib
import time
from pathlib import Path
from typing import Literal, Protocol, runtime_checkable

import cv2
import numpy as np

from worlds_flow.errors import SensingError
from worlds_flow.fileio import atomic_write_bytes
from worlds_flow.geo import LocalFrame
from worlds_flow.planning.contract import Contract
from worlds_flow.records import Observation, View
from worlds_flow.sim.render import SceneRenderer
from worlds_flow.sim.scene import Scene
from worlds_flow.sws.prior import PriorLayer

ImageFormat = Literal["png", "jpeg"]


@runtime_checkable
class Observer(Protocol):
    """Produces one georeferenced image per view; writes it into ``out_dir``."""

    source: str

    def observe(self, view: View, *, ref: str, out_dir: Path) -> tuple[Observation, np.ndarray]:
        ...


def view_grid(view: View, contract: Contract) -> tuple[float, float, float, int]:
    """(x_min, y_max, gsd_m, image_px) of a view's delivered image."""
    geo = contract.observation
    w = geo.footprint_width(view.alt)
    return view.x - w / 2, view.y + w / 2, geo.effective_gsd(view.alt), geo.image_px


def check_altitude(view: View, contract: Contract) -> None:
    geo = contract.observation
    if not geo.alt_min_m <= view.alt <= geo.alt_max_m:
        raise SensingError(
            f"view altitude {view.alt:g} m is outside the contract's [{geo.alt_min_m:g}, "
            f"{geo.alt_max_m:g}] m",
            where=f"view {view.view_id}",
            fix="choose an altitude inside the contract (contract.observation.alt_min_m/alt_max_m)",
        )


def write_image(rgb: np.ndarray, out_dir: Path, ref: str, image_format: ImageFormat) -> tuple[
        Path, str, np.ndarray]:
    """Write the image (PNG lossless / JPEG q92); return path, sha256 and the pixels on disk."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    bgr = np.ascontiguousarray(rgb[..., ::-1])
    if image_format == "png":
        ok, buf = cv2.imencode(".png", bgr, [cv2.IMWRITE_PNG_COMPRESSION, 1])
        disk = rgb
    elif image_format == "jpeg":
        ok, buf = cv2.imencode(".jpg", bgr, [cv2.IMWRITE_JPEG_QUALITY, 92])
        disk = cv2.imdecode(buf, cv2.IMREAD_COLOR)[..., ::-1] if ok else rgb
    else:
        raise SensingError(f"unknown image format {image_format!r}", where="image_format",
                           fix="use png or jpeg")
    if not ok:
        raise SensingError("image encoding failed", where=ref, fix="check the image array")
    data = buf.tobytes()
    path = out_dir / f"{ref}.{'png' if image_format == 'png' else 'jpg'}"
    atomic_write_bytes(path, data)  # a full disk leaves no partial image behind
    return path, hashlib.sha256(data).hexdigest(), np.ascontiguousarray(disk)


def map_extent(prior: PriorLayer) -> tuple[float, float, float, float]:
    """The map's area in the local frame: its header bbox when it has one, else its bounds."""
    if prior.bbox_wgs84 is not None:
        w, s, e, n = prior.bbox_wgs84
        xs, ys = prior.frame.to_local(np.array([w, e, e, w]), np.array([s, s, n, n]))
        return float(xs.min()), float(ys.min()), float(xs.max()), float(ys.max())
    return prior.bounds()


class SyntheticObserver:
    """Renders the view from the prior and the scene truth layer (the default observer)."""

    source = "synthetic"

    def __init__(self, prior: PriorLayer, scene: Scene, contract: Contract | None = None,
                 image_format: ImageFormat = "png") -> None:
        if image_format not in ("png", "jpeg"):
            raise SensingError(f"unknown image format {image_format!r}", where="image_format",
                               fix="use png or jpeg")
        self.prior = prior
        self.scene = scene
        self.contract = contract or Contract().with_frame(prior.frame)
        self.image_format: ImageFormat = image_format
        self.renderer = SceneRenderer(prior, scene, self.contract)
        self.extent = map_extent(prior)
        self.last_render_s = 0.0

    def observe(self, view: View, *, ref: str, out_dir: Path) -> tuple[Observation, np.ndarray]:
        check_altitude(view, self.contract)
        x0, y0, x1, y1 = self.extent
        if not (x0 <= view.x <= x1 and y0 <= view.y <= y1):
            raise SensingError(
                f"view centre ({view.x:.1f}, {view.y:.1f}) is outside the map "
                f"[{x0:.0f}..{x1:.0f}] x [{y0:.0f}..{y1:.0f}] m",
                where=f"view {view.view_id}",
                fix="pick a view over the map (local ENU metres of the prior's frame)",
            )
        t = time.perf_counter()
        rgb = self.renderer.render(view.x, view.y, view.alt)
        self.last_render_s = time.perf_counter() - t
        path, sha, disk = write_image(rgb, out_dir, ref, self.image_format)
        x_min, y_max, gsd, px = view_grid(view, self.contract)
        obs = Observation(ref=ref, view=view, image_path=str(path), sha256=sha, width_px=px,
                          height_px=px, x_min=x_min, y_max=y_max, gsd_m=gsd, source=self.source)
        return obs, disk


class GeoTiffObserver:
    """Crops a real orthophoto for the view, resampled north-up into the local frame.

    The GeoTIFF may be in any CRS (UTM, Web Mercator, WGS84 ...): the crop is produced with
    ``rasterio.warp.reproject`` into an orthographic projection centred on the frame's origin,
    which is the local ENU plane. A raster without a CRS is refused. A view whose centre falls
    outside the raster raises SensingError; parts of a footprint beyond the raster edge are black.
    """

    source = "geotiff"

    def __init__(self, path: str | Path, frame: LocalFrame, contract: Contract | None = None,
                 image_format: ImageFormat = "png") -> None:
        import rasterio
        from pyproj import Transformer
        from rasterio.crs import CRS

        self.path = Path(path)
        self.frame = frame
        self.contract = contract or Contract().with_frame(frame)
        self.image_format: ImageFormat = image_format
        try:
            self._ds = rasterio.open(self.path)
        except (rasterio.errors.RasterioIOError, OSError) as e:
            raise SensingError(f"cannot open the GeoTIFF ({e})", where=str(self.path),
                               fix="pass a readable GeoTIFF orthophoto") from e
        ds = self._ds
        if ds.crs is None:
            raise SensingError("the GeoTIFF has no CRS, so it cannot be placed on the map",
                               where=str(self.path),
                               fix="assign one (gdal_edit.py -a_srs EPSG:xxxx) or reproject it")
        if ds.count < 3 and ds.count != 1:
            raise SensingError(f"expected 1 or 3+ bands, found {ds.count}", where=str(self.path),
                               fix="use an RGB (or gray) orthophoto")
        self.local_crs = CRS.from_proj4(
            f"+proj=ortho +lat_0={frame.lat0!r} +lon_0={frame.lon0!r} +ellps=WGS84 +units=m "
            "+no_defs")
        self._to_src = Transformer.from_crs(self.local_crs, ds.crs, always_xy=True)

    def close(self) -> None:
        self._ds.close()

    def observe(self, view: View, *, ref: str, out_dir: Path) -> tuple[Observation, np.ndarray]:
        import rasterio
        from affine import Affine
        from rasterio.warp import Resampling, reproject

        check_altitude(view, self.contract)
        ds = self._ds
        sx, sy = self._to_src.transform(view.x, view.y)
        b = ds.bounds
        if not (min(b.left, b.right) <= sx <= max(b.left, b.right)
                and min(b.bottom, b.top) <= sy <= max(b.bottom, b.top)):
            raise SensingError(
                f"view centre ({view.x:.1f}, {view.y:.1f}) is outside the orthophoto",
                where=f"{self.path} (view {view.view_id})",
                fix="pick a view over the raster, or use a raster that covers the map area",
            )
        x_min, y_max, gsd, px = view_grid(view, self.contract)
        bands = [1, 2, 3] if ds.count >= 3 else [1]
        dst = np.zeros((len(bands), px, px), dtype=ds.dtypes[0])
        t = time.perf_counter()
        dst_transform = Affine(gsd, 0.0, x_min, 0.0, -gsd, y_max)
        for k, band in enumerate(bands):
            reproject(source=rasterio.band(ds, band), destination=dst[k],
                      src_transform=ds.transform, src_crs=ds.crs,
                      dst_transform=dst_transform, dst_crs=self.local_crs,
                      resampling=Resampling.bilinear, src_nodata=ds.nodata, dst_nodata=0)
        self.last_render_s = time.perf_counter() - t
        if dst.shape[0] == 1:
            dst = np.repeat(dst, 3, axis=0)
        rgb = np.clip(np.moveaxis(dst, 0, -1), 0, 255).astype(np.uint8)
        path, sha, disk = write_image(rgb, out_dir, ref, self.image_format)
        obs = Observation(ref=ref, view=view, image_path=str(path), sha256=sha, width_px=px,
                          height_px=px, x_min=x_min, y_max=y_max, gsd_m=gsd, source=self.source)
        return obs, disk


MAX_IMAGE_PIXELS = 50_000_000  # 50 MP (~150 MB as RGB): far above any view the observer writes


def image_size(path: Path) -> tuple[int, int] | None:
    """(width, height) from the file header, without decoding the pixels (None if unknown)."""
    try:
        from PIL import Image

        with Image.open(path) as im:
            return int(im.width), int(im.height)
    except Exception:  # not an image PIL knows: OpenCV's own check below decides
        return None


def load_image(path: str | Path) -> np.ndarray:
    """Read an image file as RGB uint8, or raise SensingError saying why. The pixel count is read
    from the header first: a small file that decodes to gigabytes is refused, not decoded."""
    p = Path(path)
    size = image_size(p) if p.is_file() else None
    if size is not None and size[0] * size[1] > MAX_IMAGE_PIXELS:
        raise SensingError(
            f"image is {size[0]} x {size[1]} px, over the {MAX_IMAGE_PIXELS // 1_000_000} MP cap",
            where=str(p), fix="crop or downscale it (views the observer writes are a few MP)")
    img = cv2.imread(str(p), cv2.IMREAD_COLOR) if p.is_file() else None
    if img is None:
        raise SensingError("cannot read the image" if p.is_file() else "no such image file",
                           where=str(p), fix="pass a PNG or JPEG file the observer wrote")
    return np.ascontiguousarray(img[..., ::-1])
