# A town park with paths, trees and picnic tables, or the same ground as a disaster site.
name: park
split: train
description: Park with paths, trees, low walls and picnic tables, or a disaster site with wrecked cars and rubble
layout: park
variants: [park, disaster_site]
size_m: {x: [26, 36], y: [24, 32], z: [8, 10]}
lighting: [sun]
time_of_day_h: [6, 19]
floor: [grass]
walls: [concrete]
victims: [3, 6]
chairs: [2, 5]
plants: [1, 3]
clutter: [8, 14]
clutter_kinds: [ball, tyre, round_sign, barrel, debris, box, poster]
postures: [standing, sitting, kneeling, lying_back, lying_front, lying_side, buried]
