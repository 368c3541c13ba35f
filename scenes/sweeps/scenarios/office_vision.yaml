# The base of office_dust_seeds.yaml: one robot drives up the west side of the open-plan
# office and turns east along its north side for 45 s, its camera sweeping ±30°, with the
# vision sensor (frontal and lying faces on every frame at 5 Hz) beside the VictimSensor.
# Two victims stand and sit by the path facing the robot; the world adds three at random.
description: Short office drive with camera, vision and VictimSensor (base of a sweep)
world: office
seed: 7
world_options: {victims: 3, layout: open_plan}
duration_s: 45
objects:
  - {kind: victim, variant: standing, id: s1, pose: {x: -9.8, y: 2.5, yaw_deg: -90}}
  - {kind: victim, variant: sitting, id: s2, pose: {x: -5.0, y: 4.9, yaw_deg: 180}}
robots:
  - name: p1
    start: {x: -9, y: -1.5, heading_deg: 90}
    path:
      turn_rate_deg_s: 45
      waypoints:
        - {x: -9, y: 4, speed_mps: 0.3}
        - {x: 0, y: 4, speed_mps: 0.3}
    pan_tilt:
      repeat_s: 10
      keys:
        - {t_s: 0, pan_deg: -30, tilt_deg: 5}
        - {t_s: 5, pan_deg: 30, tilt_deg: 5}
sensors:
  camera: {rate_hz: 5, labels: true}
  vision: {every_n: 1, cascades: [face_frontal, face_lying]}
  laser: {}
  victim_sensor: {range_m: 6}
  odometry: {}
