# A street between two rows of facades, cars parked along both kerbs.
name: street
split: train
description: Street with parked cars, facades with doors and windows, cafe tables; victims behind cars
layout: street
variants: [straight, crossing]
size_m: {x: [30, 40], y: [14, 18], z: [8, 10]}
lighting: [sun]
time_of_day_h: [7, 18]
floor: [asphalt]
walls: [brick, plaster, concrete]
victims: [3, 6]
chairs: [3, 6]
plants: [2, 5]
clutter: [8, 14]
clutter_kinds: [tyre, barrel, box, debris, ball, round_sign, poster]
postures: [standing, sitting, lying_back, lying_front, lying_side, kneeling]
