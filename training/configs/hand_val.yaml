# A validation set for choosing a hand cascade's depth without looking at the test set: the
# test set's sampling (training/configs/hand_test.yaml), but from the train worlds, with a
# seed of its own (7) so that its scenes are not the train set's.
# Generate: mjrescue generate training/configs/hand_val.yaml --seed 7 --out data/hand_val
name: hand_val
image: {width: 400, height: 300, fovy_deg: 45}
worlds: [office, park, reactor_hall, street, warehouse]
classes:
  hand: {positives: 200, negatives: 800}
viewpoint:
  height_m: [0.3, 1.0]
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
