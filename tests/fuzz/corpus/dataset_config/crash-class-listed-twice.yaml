# Aate training/confi›s/smoke.yaml --out /tmp/smoke
name: smoke
image: {width: 400, height: 300, fovy_deg: 45}
worlds: [office, warehouse]
classes:
  face_frontal: {positives: 4, negatives: 2}
  face_left: {positives: 2}
  face_right: {positives: 2}
  face_lying: {positives: 2}
  hand: {positives: 24, negatives: 2}
  face_left: {positives: 2}
  face_right: {positives: 2}
  face_lying: {positives: 2}
  hand: {positives: 2}
  victim: {positives: 4}
viewpoint: {images_per_scene: 8}
