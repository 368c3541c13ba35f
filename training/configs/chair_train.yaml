# The dissertation's chair classifier, train set (Table 5.1: 1000 positives,
# 5000 negatives): chairs, 2:3 training boxes, 20x30 samples. 400x300 images from the train worlds.
# Generate: mjrescue generate training/configs/chair_train.yaml --out data/chair_train
name: chair_train
image: {width: 400, height: 300, fovy_deg: 45}
worlds: [office, park, reactor_hall, street, warehouse]
classes:
  chair: {positives: 1000, negatives: 5000}
viewpoint:
  height_m: [0.3, 1.0]
  min_distance_m: 0.4
  max_box_fraction: 0.8
  aim_jitter_deg: 6
  clearance_m: 0.2
  # Four images per built scene (16 until session 10): with --count 5000 its positives show
  # 3503 distinct chairs (mjrescue dataset stats counts them).
  images_per_scene: 4
  max_attempts: 300
filters:
  min_box_px: 20
  min_visible_fraction: 0.9
  max_truncation: 0.0
