# A face_lying classifier (train set), which the dissertation did not have (its cascades
# missed every lying victim): heads tilted more than 45 deg from upright whose face shows
# (|yaw| <= 90 deg: lying on the back or the side, not the back of the head); sizes as the
# frontal set's. 400x300 images from the train worlds, four a built scene.
# Generate: mjrescue generate training/configs/face_lying_train.yaml --out data/face_lying_train
name: face_lying_train
image: {width: 400, height: 300, fovy_deg: 45}
worlds: [office, park, reactor_hall, street, warehouse]
classes:
  face_lying: {positives: 4000, negatives: 8000}
viewpoint:
  # Cameras up to 1.6 m, as for the upright face classes: lying heads are seen from above.
  height_m: [0.3, 1.6]
  min_distance_m: 0.4
  max_box_fraction: 0.8
  aim_jitter_deg: 6
  clearance_m: 0.2
  images_per_scene: 4
  max_attempts: 300
filters:
  min_box_px: 20
  min_visible_fraction: 0.9
  max_truncation: 0.0
  yaw_bins: {face_lying: [-90, 90]}
