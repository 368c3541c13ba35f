# The dissertation's plant classifier, train set (Table 5.1: 400 positives,
# 1000 negatives): potted plants, 3:4 training boxes, 15x20 samples
# (the dissertation: 1:2, 10x20). 400x300 images from the train worlds.
# Generate: mjrescue generate training/configs/plant_train.yaml --out data/plant_train
name: plant_train
image: {width: 400, height: 300, fovy_deg: 45}
worlds: [office, park, reactor_hall, street, warehouse]
classes:
  plant: {positives: 400, negatives: 1000}
viewpoint:
  height_m: [0.3, 1.0]
  min_distance_m: 0.4
  max_box_fraction: 0.8
  aim_jitter_deg: 6
  clearance_m: 0.2
  images_per_scene: 4  # four views of a built scene: more distinct plants (16 until session 11)
  max_attempts: 300
filters:
  min_box_px: 20
  min_visible_fraction: 0.9
  max_truncation: 0.0
