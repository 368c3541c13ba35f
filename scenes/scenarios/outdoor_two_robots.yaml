# The dissertation's section 6.8 experiment, rebuilt: two P2AT-like robots patrol a street
# for 20 minutes (a RoboCup Rescue run), cameras on pan-tilt mounts sweeping the sidewalks,
# with USARSim's VictimSensor (range 6 m) alongside. Seven victims, two of them lying down,
# one standing behind a parked car so that only the head shows above it; parked cars, signs,
# tyres and posters are the confusers along the way.
description: Two robots, 20 minutes, seven victims on a street (dissertation section 6.8)
world: street
seed: 68
world_options:
  victims: 0
  clutter: 0
  layout: straight
objects:
  - {kind: victim, variant: standing, id: v1, pose: {x: -12, y: -5.6, yaw_deg: 90}}
  - {kind: victim, variant: sitting, id: v2, pose: {x: -4, y: 6.2, yaw_deg: -90}}
  - {kind: victim, variant: lying_back, id: v3, pose: {x: 4, y: -5.4, yaw_deg: 0}}
  - {kind: victim, variant: lying_side, id: v4, pose: {x: 12.5, y: 5.8, yaw_deg: 180}}
  # Behind a parked car: only the head is visible from the road.
  - {kind: car, id: hide, pose: {x: -0.5, y: 2.7, yaw_deg: 0}}
  - {kind: victim, variant: standing, id: v5, pose: {x: -0.5, y: 4.4, yaw_deg: -90}}
  - {kind: victim, variant: kneeling, id: v6, pose: {x: 12, y: -5.6, yaw_deg: 100}}
  - {kind: victim, variant: sitting, id: v7, pose: {x: -16, y: 5.6, yaw_deg: -80}}
  - {kind: round_sign, id: s1, pose: {x: -8, y: -5.2}}
  - {kind: tyre, id: t1, pose: {x: 8, y: 5.2}}
  - {kind: ball, id: b1, pose: {x: 1.5, y: -5.0}}
  - {kind: barrel, id: k1, pose: {x: -14, y: -5.2}}
duration_s: 1200
robots:
  - name: r1
    start: {x: -17.5, y: -0.7, heading_deg: 0}
    camera: {height_m: 0.5, width: 400, height: 300, hfov_deg: 45}
    path:
      loop: true
      turn_rate_deg_s: 30
      waypoints:
        - {x: 17.5, y: -0.7, speed_mps: 0.25, dwell_s: 10, heading_deg: 180}
        - {x: -17.5, y: -0.7, speed_mps: 0.25, dwell_s: 10, heading_deg: 0}
    pan_tilt:
      repeat_s: 16
      keys:
        - {t_s: 0, pan_deg: -60, tilt_deg: 8}
        - {t_s: 8, pan_deg: 60, tilt_deg: 8}
  - name: r2
    start: {x: 17.5, y: 0.7, heading_deg: 180}
    camera: {height_m: 0.5, width: 400, height: 300, hfov_deg: 45}
    path:
      loop: true
      turn_rate_deg_s: 30
      waypoints:
        - {x: -17.5, y: 0.7, speed_mps: 0.25, dwell_s: 10, heading_deg: 0}
        - {x: 17.5, y: 0.7, speed_mps: 0.25, dwell_s: 10, heading_deg: 180}
    pan_tilt:
      repeat_s: 16
      keys:
        - {t_s: 0, pan_deg: 60, tilt_deg: 8}
        - {t_s: 8, pan_deg: -60, tilt_deg: 8}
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
