world: office
seed: 3
duration_s: 10
robots:
  - name: r1
    start: {x: -9, y: -1.5, heading_deg: 90}
    camera: {height_m: 0.5, width: 320, height: 240, hfov_deg: 50}
    path:
      loop: false
      waypoints: [{x: -9, y: 4, speed_mps: 0.3, dwell_s: 1}]
    pan_tilt: {repeat_s: 4, keys: [{t_s: 0, pan_deg: -30, tilt_deg: 0}, {t_s: 2, pan_deg: 30, tilt_deg: 5}]}
sensors:
  camera: {rate_hz: 5, labels: true}
  laser: {fov_deg: 90, step_deg: 2}
  victim_sensor: {range_m: 4}
  odometry: {}
  vision: {every_n: 2, cascades: [face_frontal, {class: hand, edge_pruning: false}]}
corruptions: [{name: gaussian_noise, severity: 2}, {name: depth_haze, visibility_m: 10}]
sim_fog: {visibility_m: 20}
mapping: {pose: true, range: depth, hit_ratio: 0.1, height_gate: {face_frontal: [0.5, 2]}}
expectations: {victims_found: 1, median_error_m: {vision: 0.5}, range_ratio: 0.5, collisions: 0}
