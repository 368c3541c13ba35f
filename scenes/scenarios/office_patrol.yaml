# One robot patrols a loop through an open-plan office for three minutes, sweeping its
# camera left and right; three random victims, chairs and plants as confusers. The README's
# main command runs it: the VictimSensor and vision with every shipped cascade, scored
# against the true objects, with the report in DIR/report.html.
description: One robot on a 29 m loop through an open-plan office, camera sweeping
world: office
seed: 7
world_options: {victims: 3, layout: open_plan}
duration_s: 180
robots:
  - name: p1
    start: {x: -9, y: -1.5, heading_deg: 90}
    path:
      loop: true
      turn_rate_deg_s: 45
      waypoints:
        - {x: -9, y: 4, speed_mps: 0.3}
        - {x: 0, y: 4, speed_mps: 0.3, dwell_s: 3}
        - {x: 0, y: -1.5, speed_mps: 0.3}
        - {x: -9, y: -1.5, speed_mps: 0.3, dwell_s: 3}
    pan_tilt:
      repeat_s: 10
      keys:
        - {t_s: 0, pan_deg: -50, tilt_deg: 5}
        - {t_s: 5, pan_deg: 50, tilt_deg: 5}
# Vision's detections as on the rubble field (rubble_two_robots.yaml): placed by their box
# width, dropped when the depth image disagrees by more than 30 % or an upright face is not
# at a head's height, and kept as objects while seen in a fifth of the frames showing them.
mapping:
  pose: true
  range: width
  size_gate: 0.3
  height_gate: {face_frontal: [0.5, 2.3], face_left: [0.5, 2.3], face_right: [0.5, 2.3]}
  hit_ratio: 0.2
sensors:
  camera: {rate_hz: 10, labels: true}
  laser: {}
  victim_sensor: {range_m: 6}
  odometry: {}
  # Every shipped cascade on every 3rd camera frame (docs/robots.md), as on the rubble field.
  vision:
    every_n: 3
    edge_pruning: true
    skin_gate: 0.15
    cascades: [face_frontal, face_left, face_right, face_lying,
               {class: hand, edge_pruning: false},
               {class: chair, every: 2}, {class: plant, every: 2}]
# What the run must show (run/expectations.h): `mjrescue run` exits 3 when one fails. Set
# below what the shipped cascades measured here (docs/ci.md): one victim comes into view.
expectations:
  victims_found: {vision: 1, victim_sensor: 1}
  median_error_m: {vision: 0.5, victim_sensor: 0.3}
  range_ratio: 0.8
  collisions: 0
