# The CI check (.ci/run): one robot drives the south lane of the rubble field, a world no
# cascade was trained on, for 80 simulated seconds with every shipped cascade and the
# VictimSensor, and the run must show what the expectations below ask. A change to a
# detector, the world or the controller that loses victims fails CI with the measured values
# (docs/ci.md). The objects are rubble_two_robots.yaml's; the south lane holds v1 (standing),
# v2 (sitting) and v3 (lying on its back), a chair and a plant.
description: CI check, one robot, 80 s on the rubble field's south lane (test world)
world: rubble
seed: 12
world_options:
  layout: rubble_field
  lighting: sun
  time_of_day_h: 11
  victims: 0
  chairs: 0
  plants: 0
  clutter: 0
objects:
  # South lane (y = -6.5), r1's.
  - {kind: victim, variant: standing, id: v1, pose: {x: -6, y: -4, yaw_deg: -90}}
  - {kind: victim, variant: sitting, id: v2, pose: {x: 4, y: -9.3, yaw_deg: 90}}
  - {kind: victim, variant: lying_back, id: v3, pose: {x: -1.5, y: -9.3, yaw_deg: 0}}
  - {kind: chair, variant: wooden, id: c1, pose: {x: 7.5, y: -9.3, yaw_deg: 120}}
  - {kind: plant, variant: ficus, id: p1, pose: {x: -8.5, y: -9.3, yaw_deg: 0}}
  - {kind: chair, variant: plastic, id: c2, pose: {x: -3, y: -4.2, yaw_deg: -60}}
  # North lane (y = 6.8), r2's. v4 stands behind the car: only head and shoulders show.
  - {kind: car, id: wreck, pose: {x: -6.3, y: 5, yaw_deg: 0}}
  - {kind: victim, variant: standing, id: v4, pose: {x: -6.3, y: 3.3, yaw_deg: 90}}
  - {kind: victim, variant: kneeling, id: v5, pose: {x: 7, y: 9.6, yaw_deg: -90}}
  - {kind: victim, variant: lying_side, id: v6, pose: {x: -8.5, y: 9.6, yaw_deg: 0}}
  - {kind: victim, variant: sitting, id: v7, pose: {x: 2, y: 9.7, yaw_deg: -100}}
  - {kind: plant, variant: palm, id: p2, pose: {x: 5, y: 5, yaw_deg: 0}}
  - {kind: chair, variant: office, id: c3, pose: {x: -1, y: 9.7, yaw_deg: -70}}
  - {kind: plant, variant: bush, id: p3, pose: {x: 9.5, y: 9.6, yaw_deg: 0}}
  # USARSim's false-alarm volumes (scenes/false_alarm.h): invisible, for the VictimSensor.
  - {kind: false_alarm, variant: Hand, id: fa1, pose: {x: 8, y: -4.5, z: 0.3}}
  - {kind: false_alarm, variant: Head, id: fa2, pose: {x: -2, y: 5.8, z: 0.6}}
duration_s: 80
robots:
  - name: r1
    start: {x: -9, y: -6.5, heading_deg: 0}
    camera: {height_m: 0.5, width: 400, height: 300, hfov_deg: 45}
    path:
      loop: true
      turn_rate_deg_s: 30
      waypoints:
        - {x: 9, y: -6.5, speed_mps: 0.25, dwell_s: 10, heading_deg: 180}
        - {x: -9, y: -6.5, speed_mps: 0.25, dwell_s: 10, heading_deg: 0}
    pan_tilt:
      repeat_s: 16
      keys:
        - {t_s: 0, pan_deg: -60, tilt_deg: 8}
        - {t_s: 8, pan_deg: 60, tilt_deg: 8}
# Vision's detections are placed by their box width; one whose width disagrees with the
# depth image at its centre by more than 30 % is dropped, and so is an upright face below
# 0.5 m or above 2.3 m (a head sitting on the ground is about 0.8 m up; a tyre's hub, 0.3 m)
# (run/object_mapping.h).
mapping:
  pose: true
  range: width
  size_gate: 0.3
  height_gate: {face_frontal: [0.5, 2.3], face_left: [0.5, 2.3], face_right: [0.5, 2.3]}
  # A vision track stays an object while it was detected in at least a fifth of the
  # examined frames that showed its place (run/object_mapping.h); false faces on tyres and
  # car bodies were detected in 2-15 % of them, the victims' best tracks in 13-98 %.
  hit_ratio: 0.2
sensors:
  camera: {rate_hz: 10, labels: true}
  laser: {rate_hz: 10, fov_deg: 180, step_deg: 1, max_range_m: 20, noise_sigma_m: 0.01}
  victim_sensor: {range_m: 6}
  odometry: {rate_hz: 10}
  # Every shipped cascade on every 3rd camera frame, edge-pruned (docs/robots.md) but for
  # hands, which lose recall pruned; a face or hand detection is kept only when at least
  # 15 % of its box centre is skin-coloured (sensor/skin.h). Chairs and plants, which
  # stand still, are looked for on every 6th frame only.
  vision:
    every_n: 3
    edge_pruning: true
    skin_gate: 0.15
    cascades: [face_frontal, face_left, face_right, face_lying,
               {class: hand, edge_pruning: false},
               {class: chair, every: 2}, {class: plant, every: 2}]
# What the run must show; a failed bound exits 3 and names the measured value. Set below
# what this scenario measured with the shipped cascades (docs/ci.md gives the figures), so
# that a real loss fails and the run's own variation does not: it is the same bytes every
# run but for the real-time factor, which depends on the machine.
expectations:
  victims_found: {vision: 2, victim_sensor: 2}
  median_error_m: {vision: 0.6, victim_sensor: 0.3}
  false_reports: {vision: 3, victim_sensor: 2}
  range_ratio: 0.8
  collisions: 0
  real_time_factor: 0.1
