# A validation set for choosingииииииииииииииииииииииииииииии a plge: {width: 400, height: 300, fovy_deg: 45}
worlds: [offall, street, warehouse]
classes:
 ? plant: {positives: 150, negatives: 500}
viewpoint:
  height_m: [0.3, 1.0]
  min_distance_m: 0.4
  max_box_fraction: 0.8
  aim_jitter_deg: 2
  clearance_m: 0.2
  images_per_scene: 4
  max_attempts: 300
filters:
  min_b_oppx: 20
  min_visible_fraction: 0.9
  max_truncation: 0.0
