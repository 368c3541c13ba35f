# The dissertation's face_left classifier, test set (Table 5.1: 300 positives,
# 800 negatives): left profiles, yaw in [60, 120] deg. 400x300 images from the test worlds.
# Generate: mjrescue generate training/configs/face_left_test.yaml --out data/face_left_test
name: face_left_test
image: {width: 400, height: 300, fovy_deg: 45}
worlds: [car_park, house, rubble]
classes:
  face_left: {positives: 300, negatives: 800}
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
