# The sweep the tests run: the office patrol without rendering (laser, VictimSensor and
# odometry only), two seeds and two dust levels, 30 simulated seconds a job (about half a
# second of wall time each). Dust hazes the cameras only, so here it changes nothing but
# the job's scenario.
description: Office patrol without cameras, two seeds and two dust levels (tests)
scenario: scenarios/office_laser.yaml
duration_s: 30
render: false
grid:
  seeds: [1, 2]
  dust: [0, 8]
  sensors: [[laser, victim_sensor, odometry]]
