# A validation set for choosing a lying-face cascade's options (stages, hit rate) without
# looking at the test set: the test set's sampling, but from the train worlds, with a seed
# of its own (7) so that its scenes are not the train set's.
# Generate: mjrescue generate training/configs/face_lying_val.yaml --seed 7 --out data/face_lying_val
name: face_lying_val
image: {width: 400, height: 300, fovy_deg: 45}
worlds: [office, park, reactor_hall, street, warehouse]
classes:
  face_lying: {positives: 300, negatives: 400}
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
