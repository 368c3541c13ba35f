# A face_lying classifier (test set), which the dissertation did not have (its cascades
# missed every lying victim): heads tilted more than 45 deg from upright whose face shows (|yaw| <= 90 deg); sizes as
# the frontal set's (300 positives, 800 negatives). 400x300 images from the test worlds.
# Generate: mjrescue generate training/configs/face_lying_test.yaml --out data/face_lying_test
name: face_lying_test
image: {width: 400, height: 300, fovy_deg: 45}
worlds: [car_park, house, rubble]
classes:
  face_lying: {positives: 300, negatives: 800}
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
  # Lying faces that show (as the train set): not the back of the head.
  yaw_bins: {face_lying: [-90, 90]}
