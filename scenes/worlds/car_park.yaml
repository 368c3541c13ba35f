# An underground car park: pillars, rows of bays with parked cars, dim emergency light.
name: car_park
split: test
description: Dim underground car park with pillars and parked cars; victims between and behind cars
layout: carpark
variants: [bays]
size_m: {x: [26, 34], y: [20, 24], z: [2.5, 2.8]}
lighting: [emergency, emergency, lamps]
floor: [asphalt, concrete]
walls: [concrete]
victims: [3, 6]
chairs: [1, 2]
plants: [1, 2]
clutter: [8, 12]
clutter_kinds: [tyre, barrel, box, debris, round_sign, ball]
postures: [standing, sitting, kneeling, lying_back, lying_front, lying_side]
