# The dissertation's plant classifier, test set (Table 5.1: 100 positives,
# 500 negatives): potted plants, 3:4 training boxes, 15x20 samples
# (the dissertation: 1:2, 10x20). 400x300 images from the test worlds.
# Generate: mjrescue generate training/configs/plant_test.yaml --out data/plant_test
name: plant_test
image: {width: 400, height: 300, fovy_deg: 45}
worlds: [car_park, house, rubble]
classes:
  plant: {positives: 100, negatives: 500}
viewpoint:
  height_m: [0.3, 1.0]
  min_distance_m: 0.4
  max_box_fraction: 0.8
  aim_jitter_deg: 6
  clearance_m: 0.2
  # Four images per built scene: a test set of 300 positives shows well over 100 distinct
  # victims (mjrescue dataset stats counts them), so no few faces decide a score.
  images_per_scene: 4
  max_attempts: 300
filters:
  min_box_px: 20
  min_visible_fraction: 0.9
  max_truncation: 0.0
