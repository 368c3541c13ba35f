# The shipped range sweep (`mjrescue range-sweep scenes/range_sweeps/default.yaml --out DIR`):
# a camera moved towards one victim, standing or sitting, from 15 m to 1 m in 0.25 m steps in
# each test world, face on and from 60 degrees to its left: 12 jobs of 57 stops, a few
# minutes on two cores (the four face cascades on each 1024 x 768 frame take most of it).
# The full grid is scenes/range_sweeps/full.yaml (docs/range_sweep.md).
description: test worlds, standing and sitting victims, face on and at 60 degrees
seed: 1
worlds: [car_park, house, rubble]
lightings: [template]
postures: [standing, sitting]
approach_deg: [0, 60]
distances: {from_m: 15, to_m: 1, step_m: 0.25}
resolutions: [[400, 300], [1024, 768]]
victim: {height_m: 1.75}
camera: {height_m: 0.5, hfov_deg: 45, shadows: false}
victim_sensor: {range_m: 6}
