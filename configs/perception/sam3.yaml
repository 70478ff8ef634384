# SAM 3 segmenter (extra `sam3`): a local Sam3Model folder, the paper's tiling and NMS.
perception:
  observer: synthetic
  segmenter: sam3
  sam3:
    model_path: models/sam3      # folder with config.json + weights (Sam3Model.from_pretrained)
    tile_px: 1008
    overlap: 0.2
    nms_iou: 0.5
    score_threshold: 0.5
    device: cuda
