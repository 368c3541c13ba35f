# The office patrol (scenes/scenarios/office_patrol.yaml) without vision and without
# expectations: camera, laser, odometry and the VictimSensor. The base of the test sweep
# tiny_no_render.yaml and of the sweep tests, which run it without rendering.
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
sensors:
  camera: {rate_hz: 10}
  laser: {}
  victim_sensor: {range_m: 6}
  odometry: {}
