image: {width: 400, height: 300, fovy_deg: 45}
worlds: [office]
classes: {plant: {positives: 1, negatives: 1}}
filters:
  yaw_bins: {? [face_frontal]: [-20, 20]}
