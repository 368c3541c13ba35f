# The full grid of the range sweep: every test world under every lighting, every posture,
# approached face on and at 30, 60 and 90 degrees: 3 x 3 x 7 x 4 = 252 jobs of 57 stops
# (about 14 400 stops: hours on two cores; see docs/range_sweep.md).
description: full grid over test worlds, lightings, postures and approach angles
seed: 1
worlds: [car_park, house, rubble]
lightings: [sun, lamps, emergency]
postures: [standing, sitting, kneeling, lying_back, lying_front, lying_side, buried]
approach_deg: [0, 30, 60, 90]
distances: {from_m: 15, to_m: 1, step_m: 0.25}
resolutions: [[400, 300], [1024, 768]]
victim: {height_m: 1.75}
camera: {height_m: 0.5, hfov_deg: 45, shadows: false}
victim_sensor: {range_m: 6}
