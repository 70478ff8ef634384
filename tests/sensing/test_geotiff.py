"""GeoTIFF orthophoto backend on tiny rasters written here (UTM and WGS84), and bad rasters."""

from __future__ import annotations

import numpy as np
import pytest
import rasterio
from affine import Affine
from pyproj import Transformer

from worlds_flow.errors import SensingError
from worlds_flow.perception.project import map_to_pixels
from worlds_flow.records import View
from worlds_flow.sim.observers import GeoTiffObserver

from .conftest import FRAME

RED_BOX = (10.0, 10.0, 20.0, 20.0)  # local metres


def _write(path, crs: str, res: float, half_extent_m: float = 60.0, with_crs: bool = True):
    """An RGB raster around the frame origin: gray, with a red square at RED_BOX (local frame)."""
    to_crs = Transformer.from_crs("EPSG:4326", crs, always_xy=True)
    to_wgs = Transformer.from_crs(crs, "EPSG:4326", always_xy=True)
    lon, lat = FRAME.to_wgs84(np.array([-half_extent_m, half_extent_m]),
                              np.array([-half_extent_m, half_extent_m]))
    xs, ys = to_crs.transform(lon, lat)
    x0, y1 = float(min(xs)), float(max(ys))
    w = int((max(xs) - min(xs)) / res)
    h = int((max(ys) - min(ys)) / res)
    cols, rows = np.meshgrid(np.arange(w), np.arange(h))
    px = x0 + (cols + 0.5) * res
    py = y1 - (rows + 0.5) * res
    plon, plat = to_wgs.transform(px, py)
    lx, ly = FRAME.to_local(plon, plat)
    inside = (lx >= RED_BOX[0]) & (lx <= RED_BOX[2]) & (ly >= RED_BOX[1]) & (ly <= RED_BOX[3])
    rgb = np.full((3, h, w), 120, dtype=np.uint8)
    rgb[0][inside], rgb[1][inside], rgb[2][inside] = 210, 30, 30
    kw = dict(driver="GTiff", width=w, height=h, count=3, dtype="uint8",
              transform=Affine(res, 0.0, x0, 0.0, -res, y1))
    if with_crs:
        kw["crs"] = crs
    with rasterio.open(path, "w", **kw) as ds:
        ds.write(rgb)
    return path


@pytest.mark.parametrize("crs,res", [("EPSG:32630", 0.2), ("EPSG:4326", 2e-6),
                                     ("EPSG:3857", 0.3)])
def test_crop_lands_on_the_map(tmp_path, crs, res):
    tif = _write(tmp_path / "ortho.tif", crs, res)
    obs_er = GeoTiffObserver(tif, FRAME)
    obs, img = obs_er.observe(View(view_id="v", x=15, y=12, alt=20), ref="t", out_dir=tmp_path)
    assert img.shape == (2016, 2016, 3) and obs.source == "geotiff"
    col, row = map_to_pixels(obs, 15.0, 15.0)  # centre of the red square
    assert tuple(img[int(row), int(col)]) == pytest.approx((210, 30, 30), abs=3)
    # the square's edges land within ~2 source pixels (in metres) of where the map says
    red = (img[..., 0] > 160) & (img[..., 1] < 80)
    rr, cc = np.nonzero(red)
    x_min = obs.x_min + (cc.min() + 0.5) * obs.gsd_m
    y_max = obs.y_max - (rr.min() + 0.5) * obs.gsd_m
    tol = 0.5
    assert abs(x_min - RED_BOX[0]) < tol and abs(y_max - RED_BOX[3]) < tol
    col, row = map_to_pixels(obs, 0.0, 0.0)
    assert tuple(img[int(row), int(col)]) == pytest.approx((120, 120, 120), abs=3)
    obs_er.close()


def test_bad_rasters_and_views(tmp_path):
    tif = _write(tmp_path / "ortho.tif", "EPSG:32630", 0.5)
    o = GeoTiffObserver(tif, FRAME)
    with pytest.raises(SensingError, match="outside the orthophoto"):
        o.observe(View(view_id="far", x=900, y=0, alt=20), ref="x", out_dir=tmp_path)
    nocrs = _write(tmp_path / "nocrs.tif", "EPSG:32630", 0.5, with_crs=False)
    with pytest.raises(SensingError, match="no CRS"):
        GeoTiffObserver(nocrs, FRAME)
    junk = tmp_path / "junk.tif"
    junk.write_bytes(b"II*\x00garbage")
    with pytest.raises(SensingError, match="cannot open"):
        GeoTiffObserver(junk, FRAME)
