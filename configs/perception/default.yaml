# Perception defaults: synthetic renderer + OpenCV colour/shape segmenter (offline).
perception:
  observer: synthetic        # synthetic | geotiff
  segmenter: opencv          # opencv | sam3
  image_format: png          # png | jpeg
  scene:
    parking_occupancy: 0.55
    street_parking: 1.0
    pool_prob: 0.2
    park_trees_per_ha: 40
    forest_trees_per_ha: 120
    grass_trees_per_ha: 8
    street_trees: 0.35
    park_courts: 0.15
