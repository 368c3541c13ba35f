# An industrial hall: a reactor vessel and tanks, or a row of turbines; control desks.
name: reactor_hall
split: train
description: Industrial reactor or turbine hall with tanks, pillars, barrels and control desks
layout: hall
variants: [reactor, turbine]
size_m: {x: [26, 36], y: [18, 24], z: [7, 9]}
lighting: [lamps, lamps, emergency]
floor: [concrete, tiles]
walls: [concrete, tiles, brick]
victims: [3, 5]
chairs: [2, 4]
plants: [1, 2]
clutter: [8, 14]
clutter_kinds: [barrel, box, debris, tyre, shelf, round_sign, poster]
postures: [standing, sitting, kneeling, lying_back, lying_front, lying_side]
