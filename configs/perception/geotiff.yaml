# Real orthophoto backend: crops a GeoTIFF (any CRS; reprojected with rasterio.warp).
perception:
  observer: geotiff
  geotiff_path: data/orthophoto.tif
  segmenter: opencv
  image_format: jpeg
