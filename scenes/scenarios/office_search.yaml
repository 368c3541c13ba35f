# Example scenario: the office floor with two extra victims placed by hand, one of them
# lying half hidden beside a desk, and a plant by the entrance.
description: Office search with two hand-placed victims
world: office
seed: 7
world_options:
  victims: 3
  chairs: 8
  plants: 3
  lighting: lamps
  layout: open_plan
objects:
  - kind: victim
    variant: lying_side
    id: extra1
    pose: {x: 2.0, y: 1.0, z: 0, yaw_deg: 90}
    head_yaw_deg: 20
    head_pitch_deg: -10
  - kind: victim
    variant: sitting
    id: extra2
    pose: {x: -4.0, y: -2.0, yaw_deg: 180}
    params: {height_m: 1.62}
  - kind: plant
    id: entrance
    pose: {x: 6.0, y: 3.0}
robots: []          # none: this scenario only places objects
sensors: []
corruptions: []
duration_s: 60
expectations: {}
