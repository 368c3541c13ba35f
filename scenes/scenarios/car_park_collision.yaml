# A robot drives straight down a car-park aisle into an obstacle, as the dissertation's robot
# drove into a car: the run records the collision and the robot stops there. One minute.
description: Straight drive into an obstacle in the car park; the collision is recorded
world: car_park
seed: 3
world_options: {victims: 2}
duration_s: 60
robots:
  - name: c1
    start: {x: -7, y: -2, heading_deg: 0}
    path:
      waypoints:
        - {x: 12, y: -2, speed_mps: 0.5}
sensors:
  laser: {}
  victim_sensor: {}
  odometry: {}
